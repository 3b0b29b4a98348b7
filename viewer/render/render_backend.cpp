// The two RenderBackends: OSMesa (offscreen, --headless) and GLFW (window).
#include "viewer/render/render_backend.h"

#include "viewer/input/input_queue.h"

// glad must come before any other GL header (osmesa.h pulls in GL/gl.h).
#include <glad/gl.h>
// clang-format off
#include <GL/osmesa.h>
#include <GLFW/glfw3.h>
// clang-format on
#include <imgui.h>
#include <imgui_impl_glfw.h>

#include <cfloat>
#include <cstdlib>
#include <vector>

namespace mocap::viewer {
namespace {

std::string gl_description(const char* kind) {
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string(kind) + ": OpenGL " + (version ? version : "?") + ", " +
         (renderer ? renderer : "?");
}

class OffscreenBackend final : public RenderBackend {
 public:
  OffscreenBackend(OSMesaContext context, int width, int height)
      : context_(context),
        width_(width),
        height_(height),
        pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {}
  ~OffscreenBackend() override { OSMesaDestroyContext(context_); }

  bool make_current() {
    return OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, width_, height_) != 0;
  }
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
  std::string description() const override { return gl_description("OSMesa"); }

 private:
  OSMesaContext context_;
  int width_, height_;
  std::vector<unsigned char> pixels_;  // OSMesa's colour buffer; we read through glReadPixels
  bool close_ = false;
};

class WindowBackend;
WindowBackend* g_window_backend = nullptr;  // GLFW's drop callback has no context pointer we own

class WindowBackend final : public RenderBackend {
 public:
  explicit WindowBackend(GLFWwindow* window) : window_(window) {
    g_window_backend = this;
    glfwSetDropCallback(window_, [](GLFWwindow*, int count, const char** paths) {
      if (!g_window_backend) return;
      for (int i = 0; i < count; ++i) g_window_backend->dropped_.emplace_back(paths[i]);
    });
  }
  // Input goes through the queue (viewer/input/input_queue.h), not ImGui's own callbacks.
  void install_input_callbacks() {
    glfwSetKeyCallback(window_, [](GLFWwindow*, int key, int, int action, int) {
      if (g_window_backend) g_window_backend->input_.push_key(key, action);
    });
    glfwSetCharCallback(window_, [](GLFWwindow*, unsigned int c) {
      if (g_window_backend) g_window_backend->input_.push_char(c);
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow*, int button, int action, int) {
      if (g_window_backend) g_window_backend->input_.push_button(button, action);
    });
    glfwSetScrollCallback(window_, [](GLFWwindow*, double dx, double dy) {
      if (g_window_backend) g_window_backend->input_.push_scroll(dx, dy);
    });
    glfwSetWindowFocusCallback(window_, ImGui_ImplGlfw_WindowFocusCallback);
    glfwSetCursorEnterCallback(window_, ImGui_ImplGlfw_CursorEnterCallback);
  }
  ~WindowBackend() override {
    g_window_backend = nullptr;
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  glm::ivec2 framebuffer_size() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {w, h};
  }
  glm::ivec2 display_size() const override {
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    return {w, h};
  }
  void imgui_init() override {
    ImGui_ImplGlfw_InitForOpenGL(window_, false);
    install_input_callbacks();
  }
  void imgui_new_frame(float) override {
    ImGui_ImplGlfw_NewFrame();
    input_.replay(ImGui::GetIO());
  }
  void imgui_shutdown() override { ImGui_ImplGlfw_Shutdown(); }
  void poll_events() override { glfwPollEvents(); }
  bool should_close() const override { return glfwWindowShouldClose(window_) != 0; }
  void request_close() override { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
  void cancel_close() override { glfwSetWindowShouldClose(window_, GLFW_FALSE); }
  void present() override { glfwSwapBuffers(window_); }
  bool interactive() const override { return true; }
  bool focused() const override { return glfwGetWindowAttrib(window_, GLFW_FOCUSED) != 0; }
  std::string description() const override { return gl_description("GLFW window"); }
  bool take_dropped_path(std::string& path) override {
    if (dropped_.empty()) return false;
    path = std::move(dropped_.front());
    dropped_.erase(dropped_.begin());
    return true;
  }

 private:
  GLFWwindow* window_;
  std::vector<std::string> dropped_;
  InputQueue input_;
};

}  // namespace

std::unique_ptr<RenderBackend> make_offscreen_backend(int width, int height, std::string& error) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!context) {
    error = "OSMesaCreateContextAttribs failed (no OpenGL 3.3 core profile from OSMesa)";
    return nullptr;
  }
  auto backend = std::make_unique<OffscreenBackend>(context, width, height);
  if (!backend->make_current()) {
    error = "OSMesaMakeCurrent failed";
    return nullptr;
  }
  if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress))) {
    error = "could not load OpenGL functions through OSMesa";
    return nullptr;
  }
  return backend;
}

std::unique_ptr<RenderBackend> make_window_backend(int width, int height, const char* title,
                                                   std::string& error) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    error = "no display ($DISPLAY is not set)";
    return nullptr;
  }
  if (!glfwInit()) {
    error = "glfwInit failed (no usable display)";
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  GLFWwindow* window = glfwCreateWindow(width, height, title, nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    error = "could not create an OpenGL 3.3 core window";
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  auto backend = std::make_unique<WindowBackend>(window);
  if (!gladLoadGL(glfwGetProcAddress)) {
    error = "could not load OpenGL functions through GLFW";
    return nullptr;
  }
  return backend;
}

}  // namespace mocap::viewer
