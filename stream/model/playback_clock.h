// The playback clock of a loaded clip: play/pause, stepping, seeking, speed, loop and an
// in/out range, advanced by the render loop's real elapsed time. Pure arithmetic, no
// allocation, no real clock inside, so it is deterministic under test.
#pragma once
#include <cstddef>

namespace mocap {

class PlaybackClock {
 public:
  static constexpr double kMinSpeed = 0.1, kMaxSpeed = 4.0;

  PlaybackClock() = default;
  // A clip of `frame_count` frames `frame_time` seconds apart (a frame time <= 0, as a
  // one-frame T-pose file has, counts as 1/60 s). Resets position to 0, the range to the
  // whole clip, and pauses; speed and loop are kept.
  PlaybackClock(std::size_t frame_count, double frame_time) { set_clip(frame_count, frame_time); }
  void set_clip(std::size_t frame_count, double frame_time);

  void play();
  void pause() { playing_ = false; }
  void toggle() { playing_ ? pause() : play(); }
  bool playing() const { return playing_; }

  // Moves by whole frames and pauses. At the range ends: wraps when looping, else stops there.
  void step(int frames);
  // Seeks, clamped to the in/out range. Does not change play/pause.
  void seek_frame(std::size_t frame);
  void seek_time(double seconds);

  void set_speed(double speed);  // clamped to [kMinSpeed, kMaxSpeed]
  double speed() const { return speed_; }
  void set_loop(bool loop) { loop_ = loop; }
  bool loop() const { return loop_; }

  // In/out frames, inclusive, clamped to the clip and ordered; the position is clamped into it.
  void set_range(std::size_t in_frame, std::size_t out_frame);
  void clear_range() { set_range(0, frame_count_ == 0 ? 0 : frame_count_ - 1); }
  std::size_t in_frame() const { return in_; }
  std::size_t out_frame() const { return out_; }

  // Real seconds since the last call (the render loop's dt). When playing, the position
  // moves by dt * speed. Past the out frame: looping wraps to the in frame (the out frame is
  // shown for a whole frame time first, and the fraction runs from out toward in); not
  // looping stops on the out frame and pauses. Negative or non-finite dt is ignored.
  void advance(double dt_seconds);

  std::size_t frame_count() const { return frame_count_; }
  double frame_time() const { return frame_time_; }
  double duration() const { return static_cast<double>(frame_count_) * frame_time_; }
  // Seconds from frame 0 to the current position.
  double time() const { return position_ * frame_time_; }
  // The frame shown (the one at or before the position) and the next one to blend toward
  // (the in frame after the out frame when looping; the same frame at a stopped end).
  std::size_t frame() const { return static_cast<std::size_t>(position_); }
  std::size_t next_frame() const;
  // Position between frame() and next_frame(), in [0, 1).
  double fraction() const { return position_ - static_cast<double>(frame()); }
  // The position in frames (frame() + fraction()).
  double position() const { return position_; }

 private:
  void place(double position);  // clamps or wraps into the range

  std::size_t frame_count_ = 0;
  double frame_time_ = 1.0 / 60.0;
  std::size_t in_ = 0, out_ = 0;
  double position_ = 0.0;
  double speed_ = 1.0;
  bool loop_ = true;
  bool playing_ = false;
};

}  // namespace mocap
