// Session: the start scene, the live source, and the per-frame update and request handling
// of a window session (see session.h).
#include "app/session/session.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <exception>

#include "app/export/frame_export.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/platform/file_io.h"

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
  options.config.udp_from = o.udp_from;
  options.takes_dir = takes_folder(o.takes_dir);
  options.overwrite = o.overwrite;
  options.assumed_rate_hz = o.assumed_rate;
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
  scene_.can_export_clips = clips_available();
  std::error_code ec;
  had_settings_file_ = settings_path_ && std::filesystem::exists(*settings_path_, ec);
}

int Session::open_start_scene(const ViewerOptions& o, viewer::ViewerSettings& settings) {
  start_options_ = o;
  scene_.avatars[0].name = "T-pose";
  show_tpose(scene_, settings);
  scene_.trail.trail.set_length(o.trail_seconds);
  std::string problem;
  if (o.file.empty()) {
    problem = apply_start_state(o, false);
  } else {
    // A window reads as File > Open does (a file cut short is offered, not refused); a
    // screenshot is a one-shot command and refuses it (exit 1, file:line:col).
    const bool window = !o.renders_to_file();
    BvhReadOptions read;
    read.recover = window;
    std::optional<Clip> clip;
    std::string error;
    try {
      clip = read_bvh_file(platform::utf8_path(o.file), read);
    } catch (const std::exception& e) {
      error = e.what();
    }
    if (!window && !clip) {
      std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
      return 1;
    }
    // Not installed (an error shown, or a file cut short waiting): the start state waits too.
    if (!receive_file(std::move(clip), error, o.file, true, settings)) return 0;
    problem = apply_start_state(o, true);
  }
  if (problem.empty()) return 0;
  std::fprintf(stderr, "mocap-viewer: %s\n", problem.c_str());
  return 2;
}

std::string Session::apply_start_state(const ViewerOptions& o, bool have_file) {
  std::string error;
  if (have_file) {
    if (!apply_start_options(playback_, o, !o.renders_to_file(), error)) return error;
    playback_.update_avatar(scene_.avatars[0]);
    playback_.describe(scene_);
  }
  if (!o.select.empty()) {
    scene_.selected_joint = find_bone(scene_.avatars[0], o.select);
    if (scene_.selected_joint < 0)
      return "--select " + o.select + ": no such bone (name or stream index)";
  }
  if (!o.trail.empty()) {
    scene_.trail.joint = find_bone(scene_.avatars[0], o.trail);
    if (scene_.trail.joint < 0)
      return "--trail " + o.trail + ": no such joint (name or stream index)";
    playback_.prime_trail(scene_);
  }
  return {};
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
  connection_.takes_dir = options_.takes_dir;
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
  if (receive_file(std::move(loaded), load_error, loader_.path().string(), false, settings))
    playback_.clock().play();
}

bool Session::receive_file(std::optional<Clip> clip, const std::string& error,
                           const std::string& path, bool from_command_line,
                           viewer::ViewerSettings& settings) {
  if (!clip) {
    if (error == "cancelled")
      scene_.file.message = "cancelled opening " + path;
    else
      show_file_error(error);
    return false;
  }
  if (!clip->warnings.empty()) {
    // Cut short: the same words on stderr and in the window, whatever opened it.
    std::string what;
    for (const std::string& w : clip->warnings) {
      std::fprintf(stderr, "mocap-viewer: %s: %s\n", path.c_str(), w.c_str());
      what += path + ": " + w + "\n";
    }
    scene_.file.cut_short = what;
    scene_.file.cut_short_frames = clip->frame_count;
    ++scene_.file.cut_short_serial;
    pending_ = PendingFile{std::move(*clip), path, from_command_line};
    return false;
  }
  install_file(std::move(*clip), path, settings);
  if (!from_command_line) scene_.file.message = "opened " + path;
  return true;
}

void Session::install_file(Clip clip, const std::string& path, viewer::ViewerSettings& settings) {
  install_clip(scene_, playback_, std::move(clip), path);
  apply_file_units(settings);
  if (live_) live_->release_scene();  // the file now drives the scene
  add_recent_file(settings.recent_files, std::filesystem::absolute(path).string());
  reframe_ = true;  // a new file: frame its actor in the view
  if (scene_.trail.joint >= 0) playback_.prime_trail(scene_);
}

void Session::show_file_error(const std::string& error) {
  scene_.file.error = error;
  ++scene_.file.error_serial;
  std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
}

void Session::answer_cut_short(bool open, viewer::ViewerSettings& settings) {
  if (!pending_) return;
  PendingFile file = std::move(*pending_);
  pending_.reset();
  scene_.file.cut_short.clear();
  if (!open) {
    scene_.file.message = "did not open " + file.path;
    return;
  }
  install_file(std::move(file.clip), file.path, settings);
  if (!file.from_command_line) {
    scene_.file.message = "opened " + file.path;
    playback_.clock().play();
    return;
  }
  if (const std::string problem = apply_start_state(start_options_, true); !problem.empty())
    show_file_error(problem);
}

bool Session::apply_file_units(const viewer::ViewerSettings& settings) {
  if (!playback_.has_clip() || scene_.avatars.empty() || (live_ && live_->drives_scene()))
    return false;
  viewer::Avatar& avatar = scene_.avatars[0];
  const float before = avatar.unit_scale;
  avatar.set_unit_scale(viewer::centimetres_per(settings.file_units));
  if (avatar.unit_scale == before) return false;
  if (scene_.trail.joint >= 0) playback_.prime_trail(scene_);
  return true;
}

bool Session::update(double dt, viewer::ViewerSettings& settings) {
  finish_background_load(settings);
  if (export_.running()) {
    std::string done;
    export_.poll(scene_.export_job, done);
    if (!done.empty()) scene_.file.message = done;
  }
  step_playback(dt);
  const bool rescaled = apply_file_units(settings);  // another size: frame it again
  // New live frames: the curves and the trail follow them (at their receive time).
  if (live_ && live_->update(scene_, settings, connection_) > 0)
    scene_.record_live_samples(static_cast<double>(steady_now_ns()) * 1e-9);
  // A new actor (a file, the live stream taking over, avatars coming or going, another
  // arrangement): frame them all again, so none starts off screen.
  const bool changed = rescaled || reframe_ || scene_.source != framed_source_ ||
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
  loader_.start(platform::utf8_path(path));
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
  if (req.open_cut_short) answer_cut_short(*req.open_cut_short, settings);
  if (req.export_csv) export_csv(scene_, playback_, *req.export_csv, scene_.file.message);
  if (req.export_clip && playback_.has_clip())
    export_.start(export_program_,
                  export_arguments(options_, settings, playback_, scene_, *req.export_clip),
                  req.export_clip->path, scene_.export_job);
  if (req.cancel_export) export_.cancel();
  if (req.trail_joint) {
    scene_.trail.avatar = scene_.curve_avatar;  // the trail is chosen in the Curves panel
    scene_.trail.joint = *req.trail_joint;
    playback_.prime_trail(scene_);
  }
  if (req.trail_seconds) scene_.trail.trail.set_length(*req.trail_seconds);
  if (req.takes_dir) {  // kept as typed (saved so), used with ~ expanded
    options_.takes_dir = *req.takes_dir;
    connection_.takes_dir = *req.takes_dir;
    if (live_) live_->set_takes_dir(takes_folder(*req.takes_dir));
  }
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
