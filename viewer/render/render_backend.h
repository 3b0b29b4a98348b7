// Where the renderer draws: a GLFW window or an offscreen context, chosen at run time.
// Everything above this interface (renderer, ImGui panels, camera) is the same for both.
#pragma once
#include <glm/vec2.hpp>
#include <memory>
#include <string>

namespace mocap::viewer {

class RenderBackend {
 public:
  virtual ~RenderBackend() = default;
  // Pixels of the default framebuffer, and the logical size ImGui and the mouse use.
  virtual glm::ivec2 framebuffer_size() const = 0;
  virtual glm::ivec2 display_size() const = 0;
  // Platform half of ImGui (the OpenGL3 renderer half is shared and set up by the Viewer).
  virtual void imgui_init() = 0;
  virtual void imgui_new_frame(float delta_seconds) = 0;
  virtual void imgui_shutdown() = 0;
  virtual void poll_events() = 0;
  virtual bool should_close() const = 0;
  virtual void request_close() = 0;
  virtual void cancel_close() {}  // the close box was pressed, but the program goes on
  // Ends a frame: swaps the window's buffers, or finishes rendering into the offscreen buffer.
  virtual void present() = 0;
  virtual bool interactive() const = 0;
  virtual std::string description() const = 0;  // "OSMesa 3.3 core: llvmpipe ..." for logs
  // The window has the keyboard (an offscreen buffer always has).
  virtual bool focused() const { return true; }
  // A path dropped onto the window since the last call (oldest first); false when none.
  virtual bool take_dropped_path(std::string& path) {
    (void)path;
    return false;
  }
};

// An offscreen 3.3 core context: OSMesa rendering into memory on Linux (no X server needed),
// an invisible window on Windows (no OSMesa there).
// Returns nullptr and sets `error` on failure.
std::unique_ptr<RenderBackend> make_offscreen_backend(int width, int height, std::string& error);
// A GLFW window with a 3.3 core context. nullptr and `error` when there is no display.
std::unique_ptr<RenderBackend> make_window_backend(int width, int height, const char* title,
                                                   std::string& error);

}  // namespace mocap::viewer
