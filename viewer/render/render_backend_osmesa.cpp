// Linux and other X11/Wayland systems: the offscreen backend is an OSMesa context rendering
// into memory (no X server needed); a window needs $DISPLAY or $WAYLAND_DISPLAY.
// glad must come before any other GL header (osmesa.h pulls in GL/gl.h).
#include "viewer/render/offscreen_backend.h"
// clang-format off
#include <GL/osmesa.h>
// clang-format on

#include <cstdlib>
#include <vector>

namespace mocap::viewer {
namespace {

class OsmesaBackend final : public OffscreenBackend {
 public:
  OsmesaBackend(OSMesaContext context, int width, int height)
      : OffscreenBackend(width, height),
        context_(context),
        pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {}
  ~OsmesaBackend() override { OSMesaDestroyContext(context_); }

  bool make_current() {
    return OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, width_, height_) != 0;
  }
  std::string description() const override { return gl_description("OSMesa"); }

 private:
  OSMesaContext context_;
  std::vector<unsigned char> pixels_;  // OSMesa's colour buffer; we read through glReadPixels
};

}  // namespace

bool window_system_available(std::string& error) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    error = "no display ($DISPLAY is not set)";
    return false;
  }
  return true;
}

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
  auto backend = std::make_unique<OsmesaBackend>(context, width, height);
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

}  // namespace mocap::viewer
