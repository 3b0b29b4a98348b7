// mocap-viewer's run_viewer: the interactive window, or --headless --screenshot through
// OSMesa. Maps settings.ini and the command line onto ViewerSettings, loads FILE (or the
// Neuron T-pose), runs the frame loop (playback, background opens) and acts on the viewer's
// requests; saves the settings when the window closes.
#include "app/viewer_options.h"

#ifndef MOCAP_HAVE_VIEWER
#include <cstdio>
namespace mocap::app {
int run_viewer(const ViewerOptions&) {
  std::fputs("mocap-viewer: built without the viewer (MOCAP_BUILD_VIEWER=OFF)\n", stderr);
  return 2;
}
}  // namespace mocap::app
#else
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "app/playback_source.h"
#include "app/session_settings.h"
#include "stream/bvh_reader.h"
#include "stream/neuron_skeleton.h"
#include "stream/settings.h"
#include "viewer/render_backend.h"
#include "viewer/viewer.h"

namespace mocap::app {
namespace {

using viewer::CameraPreset;
using viewer::OverlayMode;

bool settings_from_options(const ViewerOptions& o, viewer::ViewerSettings& s, std::string& error) {
  if (auto order = parse_euler_order(o.order)) {
    s.order = *order;
  } else {
    error = "--order " + o.order + ": expected one of XYZ XZY YXZ YZX ZXY ZYX";
    return false;
  }
  s.variant = o.variant == "axis-studio" ? NeuronVariant::AxisStudio : NeuronVariant::AxisNeuron;
  s.units = o.units == "m" ? viewer::Units::Metres : viewer::Units::Centimetres;
  s.overlay = o.overlay == "sensor" ? OverlayMode::Sensor
              : o.overlay == "id"   ? OverlayMode::Id
              : o.overlay == "name" ? OverlayMode::Name
                                    : OverlayMode::None;
  s.overlay_body = o.overlay_parts != "hands";
  s.overlay_hands = o.overlay_parts != "body";
  s.camera = o.camera == "side"         ? CameraPreset::Side
             : o.camera == "top"        ? CameraPreset::Top
             : o.camera == "left-hand"  ? CameraPreset::LeftHand
             : o.camera == "right-hand" ? CameraPreset::RightHand
                                        : CameraPreset::Front;
  s.follow_hips = o.camera == "follow";
  // Default panels: none in a screenshot (a clean image), everything but help in a window.
  const bool screenshot = !o.screenshot.empty();
  const std::string panels = !o.panels.empty() ? o.panels
                             : screenshot      ? std::string("none")
                                               : std::string(
                                                     "connection,settings,bones,status,"
                                                          "timeline,menu");
  if (!viewer::parse_panels(panels, s.panels, error)) {
    error = "--panels: " + error;
    return false;
  }
  s.deterministic = screenshot;
  return true;
}

// A bone by name (exact, then case-insensitive) or by stream index (Neuron row) / joint index.
int find_bone(const viewer::Avatar& av, const std::string& text) {
  int number = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), number);
  if (ec == std::errc() && end == text.data() + text.size()) {
    if (number < 0 || static_cast<std::size_t>(number) >= av.row_count()) return -1;
    return av.joint_of_row(static_cast<std::size_t>(number));
  }
  if (const int j = av.skeleton.find(text); j >= 0) return j;
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  };
  const std::string wanted = lower(text);
  for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j)
    if (lower(av.skeleton.joints[j].name) == wanted || lower(av.joints[j].short_name) == wanted)
      return static_cast<int>(j);
  return -1;
}

}  // namespace

int run_viewer(const ViewerOptions& command_line) {
  // settings.ini gives the defaults of a window session; the command line wins where given.
  ViewerOptions o = command_line;
  const std::optional<std::filesystem::path> settings_path = settings_path_for(o);
  Settings user;
  if (settings_path) {
    user = load_session_settings(*settings_path);
    apply_settings_to_options(user, o);
  }
  viewer::ViewerSettings settings;
  std::string error;
  if (!settings_from_options(o, settings, error)) {
    std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
    return 2;
  }
  if (o.headless && o.screenshot.empty()) {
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

  viewer::Scene scene;
  scene.avatars.emplace_back();
  viewer::Avatar& avatar = scene.avatars.back();
  PlaybackSource playback;
  if (!o.file.empty()) {
    Clip clip;
    try {
      clip = read_bvh_file(o.file, BvhReadOptions{});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mocap-viewer: %s\n", e.what());
      return 1;
    }
    install_clip(scene, playback, std::move(clip), o.file);
    if (!apply_start_options(playback, o, o.screenshot.empty(), error)) {
      std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
      return 2;
    }
    playback.update_avatar(scene.avatars[0]);
    playback.describe(scene);
    if (settings_path) add_recent_file(user, std::filesystem::absolute(o.file).string());
  } else {
    avatar.name = "T-pose";
    avatar.set_skeleton(
        neuron_skeleton(StreamLayout{settings.variant, false, false, settings.order}));
    scene.source = "T-pose (" + std::string(to_string(settings.variant)) + ", no data)";
  }
  settings.recent_files = user.recent_files;
  if (!o.select.empty()) {
    scene.selected_joint = find_bone(scene.avatars[0], o.select);
    if (scene.selected_joint < 0) {
      std::fprintf(stderr, "mocap-viewer: --select %s: no such bone (name or stream index)\n",
                   o.select.c_str());
      return 2;
    }
  }
  scene.trail.trail.set_length(o.trail_seconds);
  if (!o.trail.empty()) {
    scene.trail.joint = find_bone(scene.avatars[0], o.trail);
    if (scene.trail.joint < 0) {
      std::fprintf(stderr, "mocap-viewer: --trail %s: no such joint (name or stream index)\n",
                   o.trail.c_str());
      return 2;
    }
    playback.prime_trail(scene);
  }

  std::unique_ptr<viewer::RenderBackend> backend;
  if (o.headless) {
    backend = viewer::make_offscreen_backend(o.width, o.height, error);
    if (!backend) {
      std::fprintf(stderr, "mocap-viewer: offscreen rendering failed: %s\n", error.c_str());
      return 1;
    }
  } else {
    backend = viewer::make_window_backend(o.width, o.height, "mocap-viewer", error);
    if (!backend) {
      std::fprintf(stderr,
                   "mocap-viewer: cannot open a window: %s; use --headless --screenshot OUT.png "
                   "to render offscreen\n",
                   error.c_str());
      return 1;
    }
  }
  viewer::Viewer view(*backend, settings);
  if (!view.init(error)) {
    std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
    return 1;
  }
  if (scene.selected_joint >= 0) view.select(scene, 0, scene.selected_joint);
  viewer::ConnectionView connection;  // no live client wired here: shows "disconnected"
  apply_settings_to_connection(user, connection);

  // One frame of file playback: the clock, avatar 0's pose, the timeline and the trail.
  auto step_playback = [&](double dt) {
    if (!playback.has_clip()) return;
    playback.advance(dt);
    playback.update_avatar(scene.avatars[0]);
    playback.describe(scene);
    scene.record_live_samples(playback.clock().time());
  };

  if (!o.screenshot.empty()) {
    // ImGui tables settle on their second frame: render three, then read the third.
    for (int i = 0; i < 3; ++i) {
      if (i) step_playback(1.0 / 60.0);  // --play: the fixed clock moves it
      view.frame(scene, connection, 1.0f / 60.0f);
    }
    std::vector<unsigned char> rgba;
    glm::ivec2 size;
    view.read_pixels(rgba, size);
    if (!viewer::write_png(o.screenshot, rgba, size, error)) {
      std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
      return 1;
    }
    std::printf("wrote %s (%dx%d)\n", o.screenshot.c_str(), size.x, size.y);
    return 0;
  }

  BackgroundLoad loader;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = start;
  for (;;) {
    const auto now = Clock::now();
    // --duration S: close the window by itself (smoke tests of the window path).
    if (o.duration > 0 && std::chrono::duration<double>(now - start).count() >= o.duration) break;
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    // A file opening in the background: progress now, the clip when it is done.
    scene.file.loading = loader.active();
    scene.file.progress = static_cast<float>(loader.progress());
    std::optional<Clip> loaded;
    if (std::string load_error; loader.poll(loaded, load_error)) {
      scene.file.loading = false;
      const std::string path = loader.path().string();
      if (loaded) {
        for (const std::string& w : loaded->warnings)
          std::fprintf(stderr, "mocap-viewer: %s: %s\n", path.c_str(), w.c_str());
        install_clip(scene, playback, std::move(*loaded), path);
        playback.clock().play();
        add_recent_file(user, std::filesystem::absolute(path).string());
        view.settings().recent_files = user.recent_files;
        scene.file.message = "opened " + path;
        if (scene.trail.joint >= 0) playback.prime_trail(scene);
      } else if (load_error == "cancelled") {
        scene.file.message = "cancelled opening " + path;
      } else {
        scene.file.error = load_error;
        ++scene.file.error_serial;
        std::fprintf(stderr, "mocap-viewer: %s\n", load_error.c_str());
      }
    }
    step_playback(dt);
    const viewer::UiRequests& req = view.frame(scene, connection, static_cast<float>(dt));
    if (req.quit) break;
    if (playback.apply(req)) {
      playback.update_avatar(scene.avatars[0]);
      playback.describe(scene);
      if (scene.trail.joint >= 0) playback.prime_trail(scene);
    }
    if (req.open_path) {
      loader.start(*req.open_path);
      scene.file.loading = true;
      scene.file.loading_path = *req.open_path;
      scene.file.progress = 0.0f;
    }
    if (req.cancel_load) loader.cancel();
    if (req.export_csv) export_csv(scene, playback, *req.export_csv, scene.file.message);
    if (req.trail_joint) {
      scene.trail.avatar = scene.selected_avatar;
      scene.trail.joint = *req.trail_joint;
      playback.prime_trail(scene);
    }
    if (req.trail_seconds) scene.trail.trail.set_length(*req.trail_seconds);
    if (req.host) connection.host = *req.host;
    if (req.port) connection.port = *req.port;
    if (req.udp) connection.udp = *req.udp;
    if ((req.order || req.variant) && !playback.has_clip()) {
      // The T-pose stands for the live layout: rebuild it with the new names / order.
      const auto& s = view.settings();
      scene.avatars[0].set_skeleton(
          neuron_skeleton(StreamLayout{s.variant, false, false, s.order}));
      scene.source = "T-pose (" + std::string(to_string(s.variant)) + ", no data)";
      scene.selected_joint = -1;
    }
  }
  if (settings_path) {
    const Settings saved = settings_from_session(user, view.settings(), playback, connection);
    if (std::string save_error; !save_settings(saved, *settings_path, &save_error))
      std::fprintf(stderr, "mocap-viewer: %s\n", save_error.c_str());
  }
  return 0;
}

}  // namespace mocap::app
#endif  // MOCAP_HAVE_VIEWER
