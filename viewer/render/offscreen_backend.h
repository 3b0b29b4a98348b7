// What every offscreen backend shares (--headless): ImGui without a platform, a fixed frame
// time, no mouse, no window to close. The context behind it is the system's: OSMesa on
// Linux (render_backend_osmesa.cpp), an invisible window on Windows (render_backend_hidden.cpp).
#pragma once
#include <glad/gl.h>
#include <imgui.h>

#include <cfloat>
#include <string>

#include "viewer/render/render_backend.h"

namespace mocap::viewer {

// "KIND: OpenGL VERSION, RENDERER" of the current context, for logs.
std::string gl_description(const char* kind);

class OffscreenBackend : public RenderBackend {
 public:
  OffscreenBackend(int width, int height) : width_(width), height_(height) {}
  glm::ivec2 framebuffer_size() const override { return {width_, height_}; }
  glm::ivec2 display_size() const override { return {width_, height_}; }
  void imgui_init() override {
    ImGuiIO& io = ImGui::GetIO();
    io.BackendPlatformName = "mocap_offscreen";
    io.IniFilename = nullptr;  // nothing from a previous run may change a screenshot
  }
  void imgui_new_frame(float delta_seconds) override {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = delta_seconds > 0.0f ? delta_seconds : 1.0f / 60.0f;
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  }
  void imgui_shutdown() override {}
  void poll_events() override {}
  bool should_close() const override { return close_; }
  void request_close() override { close_ = true; }
  void present() override { glFinish(); }
  bool interactive() const override { return false; }

 protected:
  int width_, height_;

 private:
  bool close_ = false;
};

// Whether a window can be opened at all; the reason in `error` when not (no $DISPLAY).
bool window_system_available(std::string& error);

}  // namespace mocap::viewer
