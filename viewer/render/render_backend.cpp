// The window RenderBackend (GLFW), the same on every system; the offscreen one is the
// system's (offscreen_backend.h).
#include "viewer/input/input_queue.h"
#include "viewer/render/offscreen_backend.h"

// clang-format off
#include <GLFW/glfw3.h>
// clang-format on
#include <imgui_impl_glfw.h>

#include <vector>

namespace mocap::viewer {

std::string gl_description(const char* kind) {
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string(kind) + ": OpenGL " + (version ? version : "?") + ", " +
         (renderer ? renderer : "?");
}

namespace {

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

std::unique_ptr<RenderBackend> make_window_backend(int width, int height, const char* title,
                                                   std::string& error) {
  if (!window_system_available(error)) return nullptr;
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
