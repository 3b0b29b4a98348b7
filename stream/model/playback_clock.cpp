// Playback clock arithmetic: the position is kept in frames, so frame seeks are exact.
#include "stream/model/playback_clock.h"

#include <algorithm>
#include <cmath>

namespace mocap {

void PlaybackClock::set_clip(std::size_t frame_count, double frame_time) {
  frame_count_ = frame_count;
  frame_time_ = frame_time > 0.0 && std::isfinite(frame_time) ? frame_time : 1.0 / 60.0;
  in_ = 0;
  out_ = frame_count == 0 ? 0 : frame_count - 1;
  position_ = 0.0;
  playing_ = false;
}

void PlaybackClock::play() {
  if (frame_count_ == 0) return;
  // Play at a stopped end starts again from the in frame, as every player does.
  if (!loop_ && position_ >= static_cast<double>(out_) && out_ > in_) position_ = in_;
  playing_ = true;
}

void PlaybackClock::set_speed(double speed) {
  if (!std::isfinite(speed)) return;
  speed_ = std::clamp(speed, kMinSpeed, kMaxSpeed);
}

void PlaybackClock::set_range(std::size_t in_frame, std::size_t out_frame) {
  const std::size_t last = frame_count_ == 0 ? 0 : frame_count_ - 1;
  in_frame = std::min(in_frame, last);
  out_frame = std::min(out_frame, last);
  if (in_frame > out_frame) std::swap(in_frame, out_frame);
  in_ = in_frame;
  out_ = out_frame;
  place(std::clamp(position_, static_cast<double>(in_), static_cast<double>(out_)));
}

void PlaybackClock::place(double position) {
  const double in = static_cast<double>(in_), out = static_cast<double>(out_);
  if (loop_) {
    // One loop lasts (out - in + 1) frames: the out frame is held, then blends back to in.
    const double span = out - in + 1.0;
    double p = std::fmod(position - in, span);
    if (p < 0.0) p += span;
    position_ = in + p;
    if (position_ >= out + 1.0) position_ = in;  // fmod rounding
  } else {
    position_ = std::clamp(position, in, out);
  }
}

void PlaybackClock::step(int frames) {
  playing_ = false;
  if (frame_count_ == 0) return;
  const double target = std::floor(position_) + frames;
  if (loop_) {
    place(target);
  } else {
    position_ = std::clamp(target, static_cast<double>(in_), static_cast<double>(out_));
  }
}

void PlaybackClock::seek_frame(std::size_t frame) {
  position_ =
      std::clamp(static_cast<double>(frame), static_cast<double>(in_), static_cast<double>(out_));
}

void PlaybackClock::seek_time(double seconds) {
  if (!std::isfinite(seconds)) return;
  // A small epsilon so that seek_time(k * frame_time) lands on frame k, not k - 1.
  const double p = seconds / frame_time_ + 1e-9;
  position_ = std::clamp(p, static_cast<double>(in_), static_cast<double>(out_));
}

void PlaybackClock::advance(double dt) {
  if (!playing_ || frame_count_ == 0 || !(dt > 0.0) || !std::isfinite(dt)) return;
  const double target = position_ + dt * speed_ / frame_time_;
  if (loop_) {
    place(target);
  } else if (target >= static_cast<double>(out_)) {
    position_ = static_cast<double>(out_);
    playing_ = false;
  } else {
    position_ = target;
  }
}

std::size_t PlaybackClock::next_frame() const {
  const std::size_t f = frame();
  if (f < out_) return f + 1;
  return loop_ ? in_ : f;
}

}  // namespace mocap
