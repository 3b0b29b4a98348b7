// The viewer: one frame = input -> camera -> ImGui panels and labels -> GL -> present.
// It holds the layout, the camera rig, the avatars' structure and one object per panel.
// Runs the same over any RenderBackend (window or OSMesa). The app fills the Scene and the
// ConnectionView every frame and acts on the UiRequests that come back.
#pragma once
#include <algorithm>
#include <filesystem>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <imgui.h>

#include "stream/analysis/angle_history.h"
#include "viewer/render/avatar_layer.h"
#include "viewer/camera/camera_rig.h"
#include "viewer/layout.h"
#include "viewer/dialogs/file_menu.h"
#include "viewer/dialogs/quit_dialog.h"
#include "viewer/panels/bone_table.h"
#include "viewer/panels/connection_panel.h"
#include "viewer/panels/curves_panel.h"
#include "viewer/panels/settings_panel.h"
#include "viewer/panels/timeline_panel.h"
#include "viewer/render/render_backend.h"
#include "viewer/scene.h"
#include "viewer/render/scene_renderer.h"
#include "viewer/viewer_types.h"

namespace mocap::viewer {

// CPU time of the render thread per frame, in milliseconds.
struct FrameTimings {
  double scene_ms = 0;    // camera, instance lists (build)
  double ui_ms = 0;       // ImGui NewFrame .. Render: panels, table, labels
  double gl_ms = 0;       // GL submission: SceneRenderer::draw + ImGui_ImplOpenGL3_RenderDrawData
  double present_ms = 0;  // swap / glFinish: waiting for the GPU (llvmpipe)
  double total_ms = 0;
  double own_cpu_ms() const { return scene_ms + ui_ms; }  // ours, outside the GL driver
};

class Viewer {
 public:
  Viewer(RenderBackend& backend, ViewerSettings settings);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  bool init(std::string& error);
  // Draws one frame. `delta_seconds` is the time since the previous frame (the status line
  // shows it; deterministic settings ignore it and show a fixed clock).
  const UiRequests& frame(Scene& scene, const ConnectionView& connection, float delta_seconds);
  // Only the clear + present, for a baseline in benchmarks.
  void empty_frame();

  // The default framebuffer as RGBA rows, top row first.
  void read_pixels(std::vector<unsigned char>& rgba, glm::ivec2& size) const;

  ViewerSettings& settings() { return settings_; }
  OrbitCamera& camera() { return rig_.camera(); }
  CameraRig& camera_rig() { return rig_; }
  const FrameTimings& timings() const { return timings_; }
  const SceneRenderer& renderer() const { return avatars_.renderer(); }
  SceneRenderer& renderer() { return avatars_.renderer(); }
  // The overlay labels and no-sensor rings of the last frame (AvatarLayer).
  std::span<const ImVec4> label_rects() const { return avatars_.label_rects(); }
  std::span<const ImVec4> ring_rects() const { return avatars_.ring_rects(); }
  void apply_camera_preset(CameraPreset preset, const Scene& scene) {
    rig_.apply_preset(preset, scene);
  }
  void frame_all(const Scene& scene) { rig_.frame_all(scene); }
  // The 3D view's rectangle (display coordinates: x, y, w, h) and its view-projection.
  const glm::vec4& view_rect() const { return layout_.view_rect(); }
  // The docked layout; its sizes() are what the splitters set (and imgui.ini keeps).
  ScreenLayout& layout() { return layout_; }
  glm::mat4 view_projection() const;
  // Where a display point falls on screen, and what solid is under it (the last frame's).
  glm::vec2 project(const glm::vec3& world) const;
  std::optional<SolidOwner> pick_at(glm::vec2 display_point) const;
  // Selects a joint and scrolls the bone table to it.
  void select(Scene& scene, int avatar, int joint);
  // Writes the next frame (as shown, panels included) to a PNG through write_png, before it
  // is presented (File > Export > Screenshot, F12). The outcome is in last_message().
  void request_screenshot(std::string path) { pending_screenshot_ = std::move(path); }
  // File > Open on `folder` (as Ctrl+O does, from the folder given).
  void open_file_dialog(std::string folder) {
    file_menu_.open_dialog().set_folder(std::move(folder));
    file_menu_.request_open();
  }
  const std::string& last_message() const { return message_; }
  // What an operator would see, in one line, for scripts that drive the window and wait on
  // it instead of sleeping: "focused=1 mouse=X,Y dialog=open typing=1 folder=... highlight=...
  // panels=..." (app/programs/viewer_window.cpp writes it to $MOCAP_TEST_STATE when it changes).
  std::string ui_state() const;

 private:
  // viewer/viewer_input.cpp: mouse to the camera and picking, keys to the view and requests.
  void handle_input(Scene& scene);
  void handle_playback_keys(const Scene& scene);
  void draw_panels(Scene& scene, const ConnectionView& connection);
  void capture_screenshot();

  RenderBackend& backend_;
  ViewerSettings settings_;
  ScreenLayout layout_;
  CameraRig rig_{settings_, layout_};
  AvatarLayer avatars_;
  UiRequests requests_;
  FrameTimings timings_;
  ImGuiContext* imgui_ = nullptr;
  bool initialised_ = false;
  float smoothed_dt_ = 1.0f / 60.0f;
  std::uint64_t frame_number_ = 0;
  std::string pending_screenshot_;
  std::string message_;
  int screenshot_count_ = 0;

  // The panels, drawn in this order.
  ConnectionPanel connection_panel_;
  SettingsPanel settings_panel_;
  BoneTable bone_table_;
  TimelinePanel timeline_;
  CurvesPanel curves_;
  FileMenu file_menu_;
  QuitDialog quit_dialog_;
};

// Writes RGBA rows (top row first) as a PNG. False and `error` on failure.
bool write_png(const std::filesystem::path& path, const std::vector<unsigned char>& rgba,
               glm::ivec2 size, std::string& error);

}  // namespace mocap::viewer
