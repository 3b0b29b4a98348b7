// mocap-viewer's run_viewer: the interactive window, or --headless --screenshot through
// OSMesa. Maps the command line onto ViewerSettings, loads FILE (or the Neuron T-pose),
// runs the frame loop and acts on the viewer's requests.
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

#include "stream/neuron_skeleton.h"
#include "viewer/render_backend.h"
#include "viewer/viewer.h"

#if __has_include("stream/bvh_reader.h")
#include "stream/bvh_reader.h"
#define MOCAP_HAVE_BVH_READER 1
#endif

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
                                               : std::string("connection,settings,bones,status");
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

struct Playback {
  bool have_clip = false;
  Clip clip;
  std::size_t frame = 0;
  double accumulated = 0.0;
};

}  // namespace

int run_viewer(const ViewerOptions& o) {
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

  viewer::Scene scene;
  scene.avatars.emplace_back();
  viewer::Avatar& avatar = scene.avatars.back();
  Playback playback;
  if (!o.file.empty()) {
#ifdef MOCAP_HAVE_BVH_READER
    try {
      playback.clip = read_bvh_file(o.file, BvhReadOptions{});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mocap-viewer: %s\n", e.what());
      return 1;
    }
    playback.have_clip = true;
    if (o.frame < 0 || (playback.clip.frame_count > 0 &&
                        static_cast<std::size_t>(o.frame) >= playback.clip.frame_count)) {
      std::fprintf(stderr, "mocap-viewer: --frame %d: %s has %zu frames (0..%zu)\n", o.frame,
                   o.file.c_str(), playback.clip.frame_count,
                   playback.clip.frame_count ? playback.clip.frame_count - 1 : 0);
      return 2;
    }
    playback.frame = static_cast<std::size_t>(o.frame);
    avatar.name = std::filesystem::path(o.file).stem().string();
    avatar.set_skeleton(playback.clip.skeleton);
    if (playback.clip.frame_count > 0) avatar.set_values(playback.clip.frame(playback.frame));
    scene.source = "file " + std::filesystem::path(o.file).filename().string();
    scene.frame_count = playback.clip.frame_count;
    scene.frame_index = playback.frame;
    scene.playing = o.screenshot.empty() && playback.clip.frame_count > 1;
#else
    std::fprintf(stderr, "mocap-viewer: this build has no BVH reader yet; cannot open %s\n",
                 o.file.c_str());
    return 1;
#endif
  } else {
    avatar.name = "T-pose";
    avatar.set_skeleton(
        neuron_skeleton(StreamLayout{settings.variant, false, false, settings.order}));
    scene.source = "T-pose (" + std::string(to_string(settings.variant)) + ", no data)";
  }
  if (!o.select.empty()) {
    scene.selected_joint = find_bone(avatar, o.select);
    if (scene.selected_joint < 0) {
      std::fprintf(stderr, "mocap-viewer: --select %s: no such bone (name or stream index)\n",
                   o.select.c_str());
      return 2;
    }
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

  if (!o.screenshot.empty()) {
    // ImGui tables settle on their second frame: render three, then read the third.
    for (int i = 0; i < 3; ++i) view.frame(scene, connection, 1.0f / 60.0f);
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

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = start;
  for (;;) {
    const auto now = Clock::now();
    // --duration S: close the window by itself (smoke tests of the window path).
    if (o.duration > 0 && std::chrono::duration<double>(now - start).count() >= o.duration) break;
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    if (playback.have_clip && scene.playing && playback.clip.frame_count > 1) {
      const double frame_time = playback.clip.frame_time > 0 ? playback.clip.frame_time : 1.0 / 60;
      playback.accumulated += dt;
      while (playback.accumulated >= frame_time) {
        playback.accumulated -= frame_time;
        playback.frame = (playback.frame + 1) % playback.clip.frame_count;
      }
      avatar.set_values(playback.clip.frame(playback.frame));
      scene.frame_index = playback.frame;
    }
    const viewer::UiRequests& req = view.frame(scene, connection, static_cast<float>(dt));
    if (req.quit) break;
    if (req.toggle_pause && playback.have_clip) scene.playing = !scene.playing;
    if (req.step_frames && playback.have_clip && playback.clip.frame_count > 0) {
      scene.playing = false;
      const std::size_t n = playback.clip.frame_count;
      playback.frame = (playback.frame + n + static_cast<std::size_t>(req.step_frames + n)) % n;
      avatar.set_values(playback.clip.frame(playback.frame));
      scene.frame_index = playback.frame;
    }
    if ((req.order || req.variant) && !playback.have_clip) {
      // The T-pose stands for the live layout: rebuild it with the new names / order.
      const auto& s = view.settings();
      avatar.set_skeleton(neuron_skeleton(StreamLayout{s.variant, false, false, s.order}));
      scene.source = "T-pose (" + std::string(to_string(s.variant)) + ", no data)";
      scene.selected_joint = -1;
    }
  }
  return 0;
}

}  // namespace mocap::app
#endif  // MOCAP_HAVE_VIEWER
