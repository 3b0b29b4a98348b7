// Windows: there is no OSMesa, so the offscreen backend is an invisible GLFW window whose
// context renders the frames glReadPixels reads; a window can always be opened.
#include "viewer/render/offscreen_backend.h"
// clang-format off
#include <GLFW/glfw3.h>
// clang-format on

namespace mocap::viewer {
namespace {

class HiddenWindowBackend final : public OffscreenBackend {
 public:
  HiddenWindowBackend(GLFWwindow* window, int width, int height)
      : OffscreenBackend(width, height), window_(window) {}
  ~HiddenWindowBackend() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  std::string description() const override { return gl_description("invisible window"); }

 private:
  GLFWwindow* window_;
};

}  // namespace

bool window_system_available(std::string&) {
  return true;
}

std::unique_ptr<RenderBackend> make_offscreen_backend(int width, int height, std::string& error) {
  if (!glfwInit()) {
    error = "glfwInit failed (no window system for the offscreen context)";
    return nullptr;
  }
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  GLFWwindow* window = glfwCreateWindow(width, height, "mocap-viewer offscreen", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    error = "could not create an invisible window with an OpenGL 3.3 core context";
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  auto backend = std::make_unique<HiddenWindowBackend>(window, width, height);
  if (!gladLoadGL(glfwGetProcAddress)) {
    error = "could not load OpenGL functions through GLFW";
    return nullptr;
  }
  // The pixels read back are the window's own: a window the system made smaller than asked
  // would give a cut image, so that is an error.
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  if (w < width || h < height) {
    error = "the invisible window is " + std::to_string(w) + "x" + std::to_string(h) +
            ", smaller than the " + std::to_string(width) + "x" + std::to_string(height) +
            " asked for";
    return nullptr;
  }
  return backend;
}

}  // namespace mocap::viewer
