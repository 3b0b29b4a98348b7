// mocap-viewer's run_viewer: the interactive window, or --headless --screenshot through
// OSMesa. Reads settings.ini under the command line (the options table), makes the Session
// (the scene and its sources) and the Viewer, and runs the flat frame loop: the session
// updates, the viewer draws, the session applies the viewer's requests; saves the settings
// when the window closes.
#include "app/cli/viewer_options.h"

#ifndef MOCAP_HAVE_VIEWER
#include <cstdio>

#include "app/cli/exit_codes.h"
namespace mocap::app {
int run_viewer(const ViewerOptions&) {
  std::fputs(
      "mocap-viewer: this build has no window (MOCAP_BUILD_VIEWER=OFF); it does --info, "
      "--export-positions, --export-angles and --connect HOST:PORT --record OUT.bvh "
      "--headless [--duration S]\n",
      stderr);
  return kExitUsage;
}
}  // namespace mocap::app
#else
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <thread>

#include "app/cli/settings.h"
#include "app/export/frame_export.h"
#include "app/session/session.h"
#include "viewer/render/render_backend.h"
#include "viewer/viewer.h"

namespace mocap::app {
namespace {

// The panels a run starts with: --panels (or settings.ini), else default_panels().
bool start_panels(const ViewerOptions& o, viewer::PanelSet& panels, std::string& error) {
  const std::string list = !o.panels.empty() ? o.panels : default_panels(o);
  if (!viewer::parse_panels(list, panels, error)) {
    error = "--panels: " + error;
    return false;
  }
  return true;
}

// The renderer of this run: OSMesa for --headless, else a window. nullptr after printing
// why not.
std::unique_ptr<viewer::RenderBackend> make_backend(const ViewerOptions& o) {
  std::string error;
  if (o.headless) {
    auto backend = viewer::make_offscreen_backend(o.width, o.height, error);
    if (!backend)
      std::fprintf(stderr, "mocap-viewer: offscreen rendering failed: %s\n", error.c_str());
    return backend;
  }
  auto backend = viewer::make_window_backend(o.width, o.height, "mocap-viewer", error);
  if (!backend)
    std::fprintf(stderr,
                 "mocap-viewer: cannot open a window: %s; use --headless --screenshot OUT.png "
                 "to render offscreen\n",
                 error.c_str());
  return backend;
}

// --headless --screenshot: the first live frames, then three frames (ImGui tables settle
// on their second), the third written as a PNG.
int write_screenshot(Session& session, viewer::Viewer& view, const ViewerOptions& o) {
  if (const int rc = session.wait_for_live(o, view.settings())) return rc;
  for (int i = 0; i < 3; ++i) {
    if (LiveSource* live = session.live())
      live->update(session.scene(), view.settings(), session.connection());
    if (i) session.step_playback(1.0 / 60.0);  // --play: the fixed clock moves it
    view.frame(session.scene(), session.connection(), 1.0f / 60.0f);
  }
  std::vector<unsigned char> rgba;
  glm::ivec2 size;
  view.read_pixels(rgba, size);
  std::string error;
  if (!viewer::write_png(o.screenshot, rgba, size, error)) {
    std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s (%dx%d)\n", o.screenshot.c_str(), size.x, size.y);
  // The 3D view's rectangle (pixels, origin top-left), for scripts that check the framing.
  const glm::vec4& r = view.view_rect();
  std::printf("view: %.0f %.0f %.0f %.0f\n", r.x, r.y, r.z, r.w);
  return 0;
}

// MOCAP_TEST_STATE=FILE: after every frame whose state changed, FILE holds one line of what
// an operator would see (Viewer::ui_state, the file loading, the frames received and
// recorded, the source), replaced whole
// (written aside, renamed), so a script driving the window waits for a state instead of
// sleeping a guessed time (tests/golden/open_dialog_keys_test.sh).
class TestStateFile {
 public:
  TestStateFile() {
    if (const char* p = std::getenv("MOCAP_TEST_STATE"); p && *p) path_ = p;
  }
  void write(const Session& session, const viewer::Viewer& view) {
    if (path_.empty()) return;
    const viewer::Scene& scene = session.scene();
    const viewer::ConnectionView& c = session.connection();
    std::string line = view.ui_state() + " loading=" + (scene.file.loading ? "1" : "0") +
                       " received=" + std::to_string(c.frames_total) +
                       " recorded=" + std::to_string(c.record_frames) + " source=" + scene.source;
    if (line == last_) return;
    last_ = line;
    const std::string aside = path_ + ".part";
    if (std::FILE* f = std::fopen(aside.c_str(), "w")) {
      std::fprintf(f, "%s\n", line.c_str());
      std::fclose(f);
      std::error_code ec;  // std::rename does not replace a file on Windows; this does
      std::filesystem::rename(aside, path_, ec);
    }
  }

 private:
  std::string path_, last_;
};

// The window's frame loop: the session's sources, the viewer's frame, the viewer's
// requests. --duration S closes the window by itself (smoke tests of the window path).
void run_window(Session& session, viewer::Viewer& view, double duration) {
  TestStateFile state;
  // MOCAP_TEST_FRAME_MS: every frame takes at least this long, so tests can drive the real
  // window at a low frame rate (input that must not be lost between two frames).
  const char* slow = std::getenv("MOCAP_TEST_FRAME_MS");
  const auto min_frame = std::chrono::milliseconds(slow ? std::atoi(slow) : 0);
  using Clock = std::chrono::steady_clock;
  auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  const auto start = Clock::now();
  auto last = start;
  for (;;) {
    const auto now = Clock::now();
    if (duration > 0 && seconds(now - start) >= duration) break;
    const double dt = seconds(now - last);
    last = now;
    if (session.update(dt, view.settings()))
      view.apply_camera_preset(view.settings().camera, session.scene());
    const viewer::UiRequests& req =
        view.frame(session.scene(), session.connection(), static_cast<float>(dt));
    if (req.quit) break;
    session.apply(req, view.settings());
    state.write(session, view);
    if (min_frame.count() > 0) std::this_thread::sleep_until(now + min_frame);
  }
}

}  // namespace

int run_viewer(const ViewerOptions& command_line) {
  // settings.ini gives the defaults of a window session; the command line wins where given.
  ViewerOptions o = command_line;
  apply_frame_export_defaults(o);
  const std::optional<std::filesystem::path> settings_path = settings_path_for(o);
  if (settings_path)
    for (const std::string& w : load_settings(*settings_path, o).warnings)
      std::fprintf(stderr, "mocap-viewer: %s\n", w.c_str());
  viewer::ViewerSettings& settings = o.view;
  std::string error;
  if (!start_panels(o, settings.panels, error)) {
    std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
    return 2;
  }
  settings.deterministic = o.renders_to_file();
  if (o.headless && !o.renders_to_file()) {
    std::fprintf(stderr,
                 "mocap-viewer: --headless renders offscreen and needs --screenshot OUT.png "
                 "(or --connect/--demo with --record)\n");
    return 2;
  }
  if (settings_path && !o.headless) {
    // The window layout lives next to the settings file.
    settings.imgui_ini =
        (o.config.empty() ? imgui_ini_path()
                          : std::filesystem::path(o.config).parent_path() / "imgui.ini")
            .string();
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(settings.imgui_ini).parent_path(),
                                        ec);
  }

  Session session(settings_path, o);
  if (const int rc = session.open_start_scene(o, settings)) return rc;
  std::unique_ptr<viewer::RenderBackend> backend = make_backend(o);
  if (!backend) return 1;
  viewer::Viewer view(*backend, settings);
  if (!view.init(error)) {
    std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
    return 1;
  }
  if (session.scene().selected_joint >= 0)
    view.select(session.scene(), 0, session.scene().selected_joint);
  if (const int rc = session.start_live(o, view.settings())) return rc;
  if (wants_frame_export(o))
    return run_frame_export(
        o, {view, session.scene(), session.playback(), session.live(), session.connection()});
  if (!o.screenshot.empty()) return write_screenshot(session, view, o);
  run_window(session, view, o.duration);
  session.save(view.settings());
  return 0;
}

}  // namespace mocap::app
#endif  // MOCAP_HAVE_VIEWER
