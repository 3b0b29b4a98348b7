// File playback for mocap-viewer: the loaded clip, its PlaybackClock, interpolation and root
// in place, turned into avatar 0's pose each frame and into the timeline's PlaybackView;
// the playback half of the viewer's UiRequests; the start options of the command line;
// opening a .bvh in the background with progress and cancel; CSV export from the UI.
#pragma once
#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/viewer_options.h"
#include "stream/model/playback_clock.h"
#include "stream/model/skeleton.h"
#include "viewer/scene.h"
#include "viewer/viewer_types.h"

namespace mocap::app {

class PlaybackSource {
 public:
  // Takes the clip: the clock is set to it (frame 0, whole range, paused); speed, loop,
  // interpolation and root in place are kept.
  void set_clip(Clip clip, std::string path);
  bool has_clip() const { return has_clip_; }
  const Clip& clip() const { return clip_; }
  const std::string& path() const { return path_; }
  PlaybackClock& clock() { return clock_; }
  const PlaybackClock& clock() const { return clock_; }

  InterpolationMode interpolation = InterpolationMode::Linear;
  bool root_in_place = false;

  // Real seconds since the last frame.
  void advance(double dt_seconds) { clock_.advance(dt_seconds); }
  // The playback requests of one frame: pause, step, seek, speed, loop, range,
  // interpolation, root in place. Returns true when the position jumped (a trail restarts).
  bool apply(const viewer::UiRequests& requests);
  // Avatar 0 at the clock's position: the blended values (interpolate_frame, then root in
  // place) and their pose. Allocation-free after set_clip.
  void update_avatar(viewer::Avatar& avatar);
  // What the status line and the timeline show, and Scene::clip.
  void describe(viewer::Scene& scene) const;
  // Refills the scene's trail from the clip: the joint's positions at every frame of the
  // trail's length up to the current time (after a jump, or in a paused screenshot, the
  // trail is there at once). Evaluates FK into a scratch pose; not for every frame.
  void prime_trail(viewer::Scene& scene);

 private:
  Clip clip_;
  std::string path_;
  bool has_clip_ = false;
  PlaybackClock clock_;
  std::vector<float> scratch_;
  Pose trail_pose_;
};

// The command line's start state: speed, loop, range, interpolation, root in place, start
// frame or time, play/pause (`default_playing` when neither is given). False and `error`
// for a bad --range, or --frame / --time outside the clip.
bool apply_start_options(PlaybackSource& playback, const ViewerOptions& options,
                         bool default_playing, std::string& error);
// "IN:OUT" -> frames; false on anything else.
bool parse_range(const std::string& text, std::size_t& in, std::size_t& out);

// Puts a loaded clip into the scene as avatar 0 (skeleton, name, source line), replacing
// what was there, and into `playback`. Selection and trail joint are kept when they still
// exist, cleared otherwise.
void install_clip(viewer::Scene& scene, PlaybackSource& playback, Clip clip, std::string path);

// A .bvh file read on a worker thread (read_bvh_file with a progress callback and
// recovery of a cut-short motion section). The render loop polls; nothing blocks it.
class BackgroundLoad {
 public:
  BackgroundLoad() = default;
  BackgroundLoad(const BackgroundLoad&) = delete;
  BackgroundLoad& operator=(const BackgroundLoad&) = delete;
  ~BackgroundLoad();  // cancels and joins a running load

  // Starts reading `path`, cancelling (and joining) a load still running.
  void start(std::filesystem::path path);
  void cancel();  // the worker stops at its next progress call; poll() then reports it
  bool active() const { return worker_.joinable(); }
  double progress() const { return progress_.load(std::memory_order_relaxed); }
  const std::filesystem::path& path() const { return path_; }
  // Once the worker is done: true, with either `clip` set or `error` ("file:line:col:
  // message", or "cancelled"); the load is then over. False while running or idle.
  bool poll(std::optional<Clip>& clip, std::string& error);

 private:
  std::filesystem::path path_;
  std::thread worker_;
  std::atomic<double> progress_{0.0};
  std::atomic<bool> cancel_{false}, done_{false};
  std::optional<Clip> result_;  // written by the worker before done_ (release)
  std::string error_;
};

// File > Export > CSV: the angle table or the joint positions of the current frame (avatar
// 0's values as shown) or of the whole clip. Returns false with `message` the error; on
// success `message` says what was written.
bool export_csv(const viewer::Scene& scene, const PlaybackSource& playback,
                const viewer::UiRequests::CsvExport& request, std::string& message);

}  // namespace mocap::app
