// Angle history ring and clip curve extraction.
#include "stream/analysis/angle_history.h"

#include <algorithm>
#include <cmath>

namespace mocap {
namespace {
float unwrap_near(float angle, float reference) {
  return angle + 360.0f * std::round((reference - angle) / 360.0f);
}
}  // namespace

AngleHistory::AngleHistory(std::size_t capacity, double window_seconds)
    : ring_(std::max<std::size_t>(capacity, 1)), window_(window_seconds) {}

void AngleHistory::push(double time, const std::array<float, 3>& angles, bool unwrap) {
  AngleSample sample{time, angles};
  if (size_ > 0) {
    const AngleSample& last = newest();
    if (time < last.time) {
      clear();
    } else if (unwrap) {
      for (int k = 0; k < 3; ++k) sample.angles[k] = unwrap_near(angles[k], last.angles[k]);
    }
  }
  if (size_ == ring_.size()) {  // full: drop the oldest
    head_ = (head_ + 1) % ring_.size();
    --size_;
  }
  ring_[(head_ + size_) % ring_.size()] = sample;
  ++size_;
  trim();
}

void AngleHistory::trim() {
  if (size_ == 0) return;
  const double oldest_kept = newest().time - window_;
  while (size_ > 1 && (*this)[0].time < oldest_kept) {
    head_ = (head_ + 1) % ring_.size();
    --size_;
  }
}

std::size_t AngleHistory::copy_channel(int channel, std::span<float> out) const {
  const std::size_t n = std::min(out.size(), size_);
  const std::size_t skip = size_ - n;
  for (std::size_t i = 0; i < n; ++i) out[i] = (*this)[skip + i].angles[channel];
  return n;
}

std::array<float, 2> AngleHistory::range() const {
  if (size_ == 0) return {0.0f, 0.0f};
  float lo = (*this)[0].angles[0], hi = lo;
  for (std::size_t i = 0; i < size_; ++i)
    for (float a : (*this)[i].angles) {
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
  return {lo, hi};
}

std::array<float, 3> joint_rotation_angles(const Joint& joint, std::span<const float> values) {
  std::array<float, 3> out{};
  int n = 0;
  for (std::size_t k = 0; k < joint.channels.size() && n < 3; ++k)
    if (is_rotation(joint.channels[k])) out[n++] = values[joint.first_value + k];
  return out;
}

std::optional<ClipCurves> extract_rotation_curves(const Clip& clip, std::size_t joint,
                                                  bool unwrap) {
  if (joint >= clip.skeleton.joints.size()) return std::nullopt;
  const Joint& j = clip.skeleton.joints[joint];
  ClipCurves curves;
  curves.frame_time = clip.frame_time;
  std::array<std::size_t, 3> slot{};
  for (std::size_t k = 0; k < j.channels.size() && curves.channel_count < 3; ++k)
    if (is_rotation(j.channels[k])) {
      curves.channels[curves.channel_count] = j.channels[k];
      slot[curves.channel_count++] = j.first_value + k;
    }
  curves.angles.resize(clip.frame_count);
  for (std::size_t f = 0; f < clip.frame_count; ++f) {
    const std::span<const float> values = clip.frame(f);
    for (int k = 0; k < curves.channel_count; ++k) {
      float a = values[slot[k]];
      if (unwrap && f > 0) a = unwrap_near(a, curves.angles[f - 1][k]);
      curves.angles[f][k] = a;
    }
  }
  return curves;
}

}  // namespace mocap
