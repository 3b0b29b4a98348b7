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

#include "app/frame_export.h"
#include "app/live_source.h"
#include "app/playback_source.h"
#include "app/session_settings.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/model/neuron_skeleton.h"
#include "app/settings.h"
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
  // Default panels: none in a screenshot (a clean image); in a window, see below.
  const bool screenshot = o.renders_to_file();
  // In a window narrower than 1600 px the bone table would leave the 3D view too little
  // room beside the left column: it starts closed there (B, or View > Bones, opens it).
  const std::string window_panels =
      std::string("connection,settings,status,timeline,menu") + (o.width >= 1600 ? ",bones" : "");
  const std::string panels = !o.panels.empty() ? o.panels
                             : screenshot      ? std::string("none")
                                               : window_panels;
  if (!viewer::parse_panels(panels, s.panels, error)) {
    error = "--panels: " + error;
    return false;
  }
  s.deterministic = screenshot;
  s.avatars_side_by_side = o.avatars != "in-place";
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

// The live source of this run: --connect / --demo connect at once; a window always has
// one (its Connection panel connects on request); a plain screenshot has none.
std::unique_ptr<LiveSource> make_live_source(const ViewerOptions& o, std::string& error) {
  if (!o.demo && o.connect.empty() && o.renders_to_file()) return nullptr;
  LiveOptions options;
  if (o.udp) options.config.transport = Transport::Udp;
  if (!o.connect.empty()) {
    const auto parsed = parse_endpoint(o.connect, options.config);
    if (!parsed) {
      error = "--connect expects HOST:PORT, got '" + o.connect + "'";
      return nullptr;
    }
    options.config = *parsed;
  }
  options.connect_on_start = o.demo || !o.connect.empty();
  options.demo_avatars = o.demo ? o.demo_avatars : 0;
  options.health.freeze_seconds = o.health_frozen_s;
  options.health.jump_deg_per_second = static_cast<float>(o.health_jump_dps);
  try {
    return std::make_unique<LiveSource>(options);
  } catch (const std::exception& e) {
    error = std::string("cannot start the demo sender: ") + e.what();
    return nullptr;
  }
}

}  // namespace

int run_viewer(const ViewerOptions& command_line) {
  // settings.ini gives the defaults of a window session; the command line wins where given.
  ViewerOptions o = command_line;
  apply_frame_export_defaults(o);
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
  if (o.headless && !o.renders_to_file()) {
    std::fprintf(stderr,
                 "mocap-viewer: --headless renders offscreen and needs --screenshot OUT.png, "
                 "--video OUT.mp4 or --contact-sheet OUT.png (or --connect/--demo with "
                 "--record)\n");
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
    if (!apply_start_options(playback, o, !o.renders_to_file(), error)) {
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
  viewer::ConnectionView connection;  // without a live source: shows "disconnected"
  std::unique_ptr<LiveSource> live = make_live_source(o, error);
  if (!live && !error.empty()) {
    std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
    return 2;
  }
  if (live && !o.record.empty()) {  // --record OUT.bvh in a window: record from the start
    viewer::UiRequests record;
    record.record_start = true;
    record.record_path = o.record;
    live->handle(record, view.settings());
  }
  apply_settings_to_connection(user, connection);

  // One frame of file playback: the clock, avatar 0's pose, the timeline and the trail.
  auto step_playback = [&](double dt) {
    if (!playback.has_clip() || (live && live->drives_scene())) return;
    playback.advance(dt);
    playback.update_avatar(scene.avatars[0]);
    playback.describe(scene);
    scene.record_live_samples(playback.clock().time());
  };

  if (wants_frame_export(o))
    return run_frame_export(o, {view, scene, playback, live.get(), connection});
  if (!o.screenshot.empty()) {
    if (live) {
      // The first live frames (and --duration S more of the stream), then the picture.
      const double timeout = 5.0 + std::max(0.0, o.duration);
      if (!live->wait_for_frames(scene, view.settings(), connection, std::max(0.0, o.duration),
                                 timeout)) {
        const ClientStatus& s = live->client().status();
        std::fprintf(stderr, "mocap-viewer: no live frames from %s within %.0f s (%s%s%s)\n",
                     live->source_text().c_str(), timeout, std::string(to_string(s.state)).c_str(),
                     s.reason[0] ? ": " : "", s.reason.data());
        return 1;
      }
    }
    // ImGui tables settle on their second frame: render three, then read the third.
    for (int i = 0; i < 3; ++i) {
      if (live) live->update(scene, view.settings(), connection);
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
  std::size_t framed_avatars = scene.avatars.size();
  bool framed_side_by_side = view.settings().avatars_side_by_side;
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
        if (live) live->release_scene();  // the file now drives the scene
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
    if (live) {
      // New live frames: the curves and the trail follow them (at their receive time).
      if (live->update(scene, view.settings(), connection) > 0)
        scene.record_live_samples(static_cast<double>(steady_now_ns()) * 1e-9);
      // More avatars (or another arrangement): frame them all again.
      if (scene.avatars.size() != framed_avatars ||
          view.settings().avatars_side_by_side != framed_side_by_side) {
        framed_avatars = scene.avatars.size();
        framed_side_by_side = view.settings().avatars_side_by_side;
        if (framed_avatars > 1) view.apply_camera_preset(view.settings().camera, scene);
      }
    }
    const viewer::UiRequests& req = view.frame(scene, connection, static_cast<float>(dt));
    if (req.quit) break;
    if (live) live->handle(req, view.settings());
    // "Open take" (the recording just stopped) opens like File > Open.
    const std::optional<std::string>& open_path = req.open_take ? req.open_take : req.open_path;
    if (playback.apply(req)) {
      playback.update_avatar(scene.avatars[0]);
      playback.describe(scene);
      if (scene.trail.joint >= 0) playback.prime_trail(scene);
    }
    if (open_path) {
      loader.start(*open_path);
      scene.file.loading = true;
      scene.file.loading_path = *open_path;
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
    if ((req.order || req.variant) && !playback.has_clip() && !(live && live->drives_scene())) {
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
