// Session: the start scene, the live source, and the per-frame update and request handling
// of a window session (see session.h).
#include "app/session.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <exception>

#include "stream/bvh/bvh_reader.h"
#include "stream/model/neuron_skeleton.h"

namespace mocap::app {
namespace {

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
// one; a plain screenshot has none. A window started with neither (and no file) restores
// the last real endpoint from settings.ini and connects to it (`restore`).
std::unique_ptr<LiveSource> make_live_source(const ViewerOptions& o, bool restore,
                                             std::string& error) {
  if (!o.demo && o.connect.empty() && o.renders_to_file()) return nullptr;
  LiveOptions options;
  if (o.connect.empty() && !o.demo) {  // the Connection panel's saved fields
    options.config.host = o.host;
    options.config.port = static_cast<std::uint16_t>(o.port);
    options.config.transport = o.protocol;
  }
  if (o.udp) options.config.transport = Transport::Udp;
  if (!o.connect.empty()) {
    const auto parsed = parse_endpoint(o.connect, options.config);
    if (!parsed) {
      error = "--connect expects HOST:PORT, got '" + o.connect + "'";
      return nullptr;
    }
    options.config = *parsed;
  }
  restore = restore && o.connect.empty() && !o.demo && o.file.empty();
  options.connect_on_start = o.demo || !o.connect.empty() || restore;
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

// The T-pose stands for the live layout when there is neither a file nor live data.
void show_tpose(viewer::Scene& scene, const viewer::ViewerSettings& s) {
  scene.avatars[0].set_skeleton(neuron_skeleton(StreamLayout{s.variant, false, false, s.order}));
  scene.source = "T-pose (" + std::string(to_string(s.variant)) + ", no data)";
}

}  // namespace

Session::Session(std::optional<std::filesystem::path> settings_path, ViewerOptions options)
    : settings_path_(std::move(settings_path)), options_(std::move(options)) {
  scene_.avatars.emplace_back();
  std::error_code ec;
  had_settings_file_ = settings_path_ && std::filesystem::exists(*settings_path_, ec);
}

int Session::open_start_scene(const ViewerOptions& o, viewer::ViewerSettings& settings) {
  std::string error;
  if (!o.file.empty()) {
    Clip clip;
    try {
      clip = read_bvh_file(o.file, BvhReadOptions{});
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mocap-viewer: %s\n", e.what());
      return 1;
    }
    install_clip(scene_, playback_, std::move(clip), o.file);
    if (!apply_start_options(playback_, o, !o.renders_to_file(), error)) {
      std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
      return 2;
    }
    playback_.update_avatar(scene_.avatars[0]);
    playback_.describe(scene_);
    if (settings_path_)
      add_recent_file(settings.recent_files, std::filesystem::absolute(o.file).string());
  } else {
    scene_.avatars[0].name = "T-pose";
    show_tpose(scene_, settings);
  }
  if (!o.select.empty()) {
    scene_.selected_joint = find_bone(scene_.avatars[0], o.select);
    if (scene_.selected_joint < 0) {
      std::fprintf(stderr, "mocap-viewer: --select %s: no such bone (name or stream index)\n",
                   o.select.c_str());
      return 2;
    }
  }
  scene_.trail.trail.set_length(o.trail_seconds);
  if (!o.trail.empty()) {
    scene_.trail.joint = find_bone(scene_.avatars[0], o.trail);
    if (scene_.trail.joint < 0) {
      std::fprintf(stderr, "mocap-viewer: --trail %s: no such joint (name or stream index)\n",
                   o.trail.c_str());
      return 2;
    }
    playback_.prime_trail(scene_);
  }
  return 0;
}

int Session::start_live(const ViewerOptions& o, const viewer::ViewerSettings& settings) {
  std::string error;
  live_ = make_live_source(o, had_settings_file_, error);
  if (!live_ && !error.empty()) {
    std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
    return 2;
  }
  if (live_ && !o.record.empty()) {  // --record OUT.bvh in a window: record from the start
    viewer::UiRequests record;
    record.record_start = true;
    record.record_path = o.record;
    live_->handle(record, settings);
  }
  // The Connection panel's fields (settings.ini's host, port, protocol).
  connection_.host = options_.host;
  connection_.port = options_.port;
  connection_.udp = options_.protocol == Transport::Udp;
  framed_source_ = scene_.source;
  framed_avatars_ = scene_.avatars.size();
  framed_side_by_side_ = settings.avatars_side_by_side;
  return 0;
}

int Session::wait_for_live(const ViewerOptions& o, viewer::ViewerSettings& settings) {
  if (!live_) return 0;
  const double timeout = 5.0 + std::max(0.0, o.duration);
  if (live_->wait_for_frames(scene_, settings, connection_, std::max(0.0, o.duration), timeout))
    return 0;
  const ClientStatus& s = live_->client().status();
  std::fprintf(stderr, "mocap-viewer: no live frames from %s within %.0f s (%s%s%s)\n",
               live_->source_text().c_str(), timeout, std::string(to_string(s.state)).c_str(),
               s.reason[0] ? ": " : "", s.reason.data());
  return 1;
}

// One frame of file playback: the clock, avatar 0's pose, the timeline and the trail.
void Session::step_playback(double dt) {
  if (!playback_.has_clip() || (live_ && live_->drives_scene())) return;
  playback_.advance(dt);
  playback_.update_avatar(scene_.avatars[0]);
  playback_.describe(scene_);
  scene_.record_live_samples(playback_.clock().time());
}

void Session::finish_background_load(viewer::ViewerSettings& settings) {
  // A file opening in the background: progress now, the clip when it is done.
  scene_.file.loading = loader_.active();
  scene_.file.progress = static_cast<float>(loader_.progress());
  std::optional<Clip> loaded;
  std::string load_error;
  if (!loader_.poll(loaded, load_error)) return;
  scene_.file.loading = false;
  const std::string path = loader_.path().string();
  if (loaded) {
    for (const std::string& w : loaded->warnings)
      std::fprintf(stderr, "mocap-viewer: %s: %s\n", path.c_str(), w.c_str());
    install_clip(scene_, playback_, std::move(*loaded), path);
    if (live_) live_->release_scene();  // the file now drives the scene
    playback_.clock().play();
    add_recent_file(settings.recent_files, std::filesystem::absolute(path).string());
    scene_.file.message = "opened " + path;
    reframe_ = true;  // a new file: frame its actor in the view
    if (scene_.trail.joint >= 0) playback_.prime_trail(scene_);
  } else if (load_error == "cancelled") {
    scene_.file.message = "cancelled opening " + path;
  } else {
    scene_.file.error = load_error;
    ++scene_.file.error_serial;
    std::fprintf(stderr, "mocap-viewer: %s\n", load_error.c_str());
  }
}

bool Session::update(double dt, viewer::ViewerSettings& settings) {
  finish_background_load(settings);
  step_playback(dt);
  // New live frames: the curves and the trail follow them (at their receive time).
  if (live_ && live_->update(scene_, settings, connection_) > 0)
    scene_.record_live_samples(static_cast<double>(steady_now_ns()) * 1e-9);
  // A new actor (a file, the live stream taking over, avatars coming or going, another
  // arrangement): frame them all again, so none starts off screen.
  const bool changed = reframe_ || scene_.source != framed_source_ ||
                       scene_.avatars.size() != framed_avatars_ ||
                       settings.avatars_side_by_side != framed_side_by_side_;
  if (!changed) return false;
  reframe_ = false;
  framed_source_ = scene_.source;
  framed_avatars_ = scene_.avatars.size();
  framed_side_by_side_ = settings.avatars_side_by_side;
  return true;
}

void Session::start_open(const std::string& path) {
  loader_.start(path);
  scene_.file.loading = true;
  scene_.file.loading_path = path;
  scene_.file.progress = 0.0f;
}

void Session::apply(const viewer::UiRequests& req, viewer::ViewerSettings& settings) {
  if (live_) live_->handle(req, settings);
  // "Open take" (the recording just stopped) opens like File > Open.
  const std::optional<std::string>& open_path = req.open_take ? req.open_take : req.open_path;
  if (playback_.apply(req)) {
    playback_.update_avatar(scene_.avatars[0]);
    playback_.describe(scene_);
    if (scene_.trail.joint >= 0) playback_.prime_trail(scene_);
  }
  if (open_path) start_open(*open_path);
  if (req.cancel_load) loader_.cancel();
  if (req.export_csv) export_csv(scene_, playback_, *req.export_csv, scene_.file.message);
  if (req.trail_joint) {
    scene_.trail.avatar = scene_.curve_avatar;  // the trail is chosen in the Curves panel
    scene_.trail.joint = *req.trail_joint;
    playback_.prime_trail(scene_);
  }
  if (req.trail_seconds) scene_.trail.trail.set_length(*req.trail_seconds);
  if (req.host) connection_.host = *req.host;
  if (req.port) connection_.port = *req.port;
  if (req.udp) connection_.udp = *req.udp;
  if ((req.order || req.variant) && !playback_.has_clip() && !(live_ && live_->drives_scene())) {
    // The T-pose stands for the live layout: rebuild it with the new names / order.
    show_tpose(scene_, settings);
    scene_.selected_joint = -1;
  }
}

void Session::save(const viewer::ViewerSettings& settings) const {
  if (!settings_path_) return;
  // What the session ended with, into the persisted rows of the options.
  ViewerOptions saved = options_;
  saved.view = settings;
  saved.panels = viewer::panels_to_list(settings.panels);
  saved.speed = playback_.clock().speed();
  saved.loop = playback_.clock().loop();
  saved.interp = playback_.interpolation;
  if (saved.view.recent_files.size() > kMaxRecentFiles)
    saved.view.recent_files.resize(kMaxRecentFiles);
  // The endpoint the session ended on, unless it was the demo's own (a random port that
  // means nothing next time): then the saved one stays.
  if (!(live_ && live_->source_text() == "demo")) {
    if (!connection_.host.empty()) saved.host = connection_.host;
    if (connection_.port >= 1 && connection_.port <= 65535) saved.port = connection_.port;
    saved.protocol = connection_.udp ? Transport::Udp : Transport::Tcp;
  }
  if (std::string save_error; !save_settings(saved, *settings_path_, &save_error))
    std::fprintf(stderr, "mocap-viewer: %s\n", save_error.c_str());
}

}  // namespace mocap::app
