// PlaybackSource, the start options, background loading and CSV export (see the header).
#include "app/session/playback_source.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/csv_export.h"
#include "stream/model/interpolation.h"

namespace mocap::app {

void PlaybackSource::set_clip(Clip clip, std::string path) {
  clip_ = std::move(clip);
  path_ = std::move(path);
  has_clip_ = true;
  clock_.set_clip(clip_.frame_count, clip_.frame_time);
  scratch_.assign(clip_.skeleton.values_per_frame, 0.0f);
  trail_pose_.resize(clip_.skeleton);
}

bool PlaybackSource::apply(const viewer::UiRequests& r) {
  if (!has_clip_ || clip_.frame_count == 0) return false;
  const std::size_t before = clock_.frame();
  bool jumped = false;
  if (r.toggle_pause) {
    clock_.toggle();
    // Paused, the clip stands on the frame it shows: the pose and the table are that
    // frame's values as in the file, not a blend under its number.
    if (!clock_.playing()) clock_.seek_frame(clock_.frame());
  }
  if (r.step_frames) {
    clock_.step(r.step_frames);
    jumped = true;
  }
  if (r.seek_frame) {
    clock_.seek_frame(static_cast<std::size_t>(std::max(0.0, *r.seek_frame)));
    jumped = true;
  }
  if (r.speed) clock_.set_speed(*r.speed);
  if (r.loop) clock_.set_loop(*r.loop);
  if (r.range) {
    clock_.set_range(r.range->first, r.range->second);
    jumped = clock_.frame() != before;
  }
  if (r.interpolation) interpolation = *r.interpolation;
  if (r.root_in_place && *r.root_in_place != root_in_place) {
    root_in_place = *r.root_in_place;
    jumped = true;  // the trail's positions change meaning
  }
  return jumped;
}

void PlaybackSource::update_avatar(viewer::Avatar& avatar) {
  if (!has_clip_ || clip_.frame_count == 0) return;
  const std::span<const float> a = clip_.frame(clock_.frame());
  const std::span<const float> b = clip_.frame(clock_.next_frame());
  const double t = clock_.fraction();
  if (t == 0.0) {
    // On a frame (paused, stepped, scrubbed): its values exactly as in the file, not a
    // slerp's round trip through quaternions.
    std::copy(a.begin(), a.end(), scratch_.begin());
  } else {
    interpolate_frame(clip_.skeleton, a, b, static_cast<float>(t), interpolation, scratch_);
  }
  if (root_in_place) make_root_in_place(clip_.skeleton, scratch_);
  // The values shown (the bone table, a one-frame export) are the file's frame the clock
  // stands on, the frame the status line names; the pose is drawn between frames.
  avatar.set_values(a, scratch_);
}

void PlaybackSource::describe(viewer::Scene& scene) const {
  viewer::PlaybackView& v = scene.playback;
  if (!has_clip_) {
    v = {};
    scene.clip = nullptr;
    return;
  }
  v.frame = clock_.frame();
  v.frame_count = clock_.frame_count();
  v.in_frame = clock_.in_frame();
  v.out_frame = clock_.out_frame();
  v.position = clock_.position();
  v.time = clock_.time();
  v.duration = clock_.duration();
  v.frame_time = clock_.frame_time();
  v.speed = clock_.speed();
  v.playing = clock_.playing();
  v.loop = clock_.loop();
  v.root_in_place = root_in_place;
  v.interpolation = interpolation;
  scene.clip = &clip_;
  scene.frame_index = v.frame;
  scene.frame_count = v.frame_count;
  scene.playing = v.playing;
}

void PlaybackSource::prime_trail(viewer::Scene& scene) {
  viewer::TrailView& tv = scene.trail;
  tv.trail.clear();
  if (!has_clip_ || clip_.frame_count == 0 || tv.joint < 0 || tv.avatar != 0 ||
      scene.avatars.empty() || static_cast<std::size_t>(tv.joint) >= clip_.skeleton.joints.size())
    return;
  const double now = clock_.time();
  const double ft = clock_.frame_time();
  const double first =
      std::max(static_cast<double>(clock_.in_frame()), std::ceil((now - tv.trail.length()) / ft));
  const glm::vec3 offset = scene.avatars[0].offset;
  const float unit_scale = scene.avatars[0].unit_scale;
  for (std::size_t f = static_cast<std::size_t>(std::max(0.0, first)); f <= clock_.frame(); ++f) {
    std::copy_n(clip_.frame(f).begin(), scratch_.size(), scratch_.begin());
    if (root_in_place) make_root_in_place(clip_.skeleton, scratch_);
    evaluate_pose(clip_.skeleton, scratch_, trail_pose_);
    // The avatar's pose is in centimetres (a generic file's units setting): so is its trail.
    tv.trail.push(
        static_cast<double>(f) * ft,
        trail_pose_.joint_position(static_cast<std::size_t>(tv.joint)) * unit_scale + offset);
  }
}

bool parse_range(const std::string& text, std::size_t& in, std::size_t& out) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) return false;
  auto number = [](std::string_view s, std::size_t& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size() && !s.empty();
  };
  return number(std::string_view(text).substr(0, colon), in) &&
         number(std::string_view(text).substr(colon + 1), out) && in <= out;
}

bool apply_start_options(PlaybackSource& p, const ViewerOptions& o, bool default_playing,
                         std::string& error) {
  PlaybackClock& c = p.clock();
  c.set_speed(o.speed);
  c.set_loop(o.loop);
  p.interpolation = o.interp;
  p.root_in_place = o.root_in_place;
  const std::size_t n = p.clip().frame_count;
  const std::size_t last = n ? n - 1 : 0;
  if (!o.range.empty()) {
    std::size_t in = 0, out = 0;
    if (!parse_range(o.range, in, out)) {
      error = "--range " + o.range + ": expected IN:OUT, two frame numbers with IN <= OUT";
      return false;
    }
    if (out > last) {
      error = "--range " + o.range + ": " + p.path() + " has " + std::to_string(n) +
              " frames (0.." + std::to_string(last) + ")";
      return false;
    }
    c.set_range(in, out);
  }
  if (o.frame < 0 || (n > 0 && static_cast<std::size_t>(o.frame) > last)) {
    error = "--frame " + std::to_string(o.frame) + ": " + p.path() + " has " + std::to_string(n) +
            " frames (0.." + std::to_string(last) + ")";
    return false;
  }
  if (o.time >= 0.0) {
    if (o.time > c.duration() + 1e-9) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "--time %g: the clip lasts %g s", o.time, c.duration());
      error = buf;
      return false;
    }
    c.seek_time(o.time);
  } else {
    c.seek_frame(static_cast<std::size_t>(o.frame));
  }
  const bool playing = o.play || (!o.pause && default_playing);
  if (playing && n > 1) {
    c.play();
  } else {
    c.pause();
    c.seek_frame(c.frame());  // --time between two frames: paused on the one it names
  }
  return true;
}

void install_clip(viewer::Scene& scene, PlaybackSource& playback, Clip clip, std::string path) {
  if (scene.avatars.empty()) scene.avatars.emplace_back();
  viewer::Avatar& avatar = scene.avatars[0];
  const std::filesystem::path fs_path(path);
  avatar.name = fs_path.stem().string();
  avatar.set_skeleton(clip.skeleton);
  scene.source = "file " + fs_path.filename().string();
  scene.file.path = path;
  const int joints = static_cast<int>(avatar.skeleton.joints.size());
  if (scene.selected_avatar == 0 && scene.selected_joint >= joints) scene.selected_joint = -1;
  if (scene.trail.avatar == 0 && scene.trail.joint >= joints) scene.trail.joint = -1;
  scene.trail.trail.clear();
  scene.angle_history.clear();
  scene.history_avatar = scene.history_joint = -1;
  playback.set_clip(std::move(clip), std::move(path));
  playback.update_avatar(avatar);
  playback.describe(scene);
}

BackgroundLoad::~BackgroundLoad() {
  cancel();
  if (worker_.joinable()) worker_.join();
}

void BackgroundLoad::start(std::filesystem::path path) {
  cancel();
  if (worker_.joinable()) worker_.join();
  path_ = std::move(path);
  progress_.store(0.0);
  cancel_.store(false);
  done_.store(false);
  result_.reset();
  error_.clear();
  worker_ = std::thread([this] {
    BvhReadOptions options;
    options.recover = true;  // a recording cut short still opens, with a warning
    options.progress = [this](double fraction) {
      progress_.store(fraction, std::memory_order_relaxed);
      return !cancel_.load(std::memory_order_relaxed);
    };
    try {
      result_ = read_bvh_file(path_, options);
      progress_.store(1.0, std::memory_order_relaxed);
    } catch (const std::exception& e) {
      error_ = cancel_.load() ? std::string("cancelled") : std::string(e.what());
    }
    done_.store(true, std::memory_order_release);
  });
}

void BackgroundLoad::cancel() {
  cancel_.store(true, std::memory_order_relaxed);
}

bool BackgroundLoad::poll(std::optional<Clip>& clip, std::string& error) {
  if (!worker_.joinable() || !done_.load(std::memory_order_acquire)) return false;
  worker_.join();
  clip = std::move(result_);
  result_.reset();
  error = std::move(error_);
  error_.clear();
  return true;
}

bool export_csv(const viewer::Scene& scene, const PlaybackSource& playback,
                const viewer::UiRequests::CsvExport& request, std::string& message) {
  if (request.path.empty()) {
    message = "export: no path given";
    return false;
  }
  if (scene.avatars.empty()) {
    message = "export: nothing to export";
    return false;
  }
  std::ofstream out(request.path, std::ios::binary);
  if (!out) {
    message = "cannot write " + request.path;
    return false;
  }
  std::size_t frames = 1;
  if (request.whole_clip) {
    if (!playback.has_clip()) {
      message = "export: the whole clip needs an open file";
      return false;
    }
    if (request.positions)
      write_positions_csv(playback.clip(), out);
    else
      write_angles_csv(playback.clip(), out);
    frames = playback.clip().frame_count;
  } else {
    const viewer::Avatar& av = scene.avatars[0];
    const std::size_t frame = playback.has_clip() ? playback.clock().frame() : scene.frame_index;
    const double time = playback.has_clip() ? playback.clock().time() : 0.0;
    // The values as shown; the rest pose (all zero) when there are none yet.
    std::vector<float> rest;
    std::span<const float> values = av.values;
    if (values.size() != av.skeleton.values_per_frame) {
      rest.assign(av.skeleton.values_per_frame, 0.0f);
      values = rest;
    }
    if (request.positions)
      write_positions_csv_frame(av.skeleton, frame, time, values, out);
    else
      write_angles_csv_frame(av.skeleton, frame, time, values, out);
  }
  out.flush();
  if (!out) {
    message = "cannot write " + request.path + " (disk full?)";
    return false;
  }
  message = "wrote " + std::to_string(frames) + (frames == 1 ? " frame to " : " frames to ") +
            request.path;
  return true;
}

}  // namespace mocap::app
