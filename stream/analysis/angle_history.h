// Data behind the angle curves panel: for live streams a fixed-capacity ring of the
// selected bone's three rotation angles over the last N seconds; for a loaded clip the
// bone's rotation channels over every frame. Push, trim and read allocate nothing.
#pragma once
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "stream/model/skeleton.h"

namespace mocap {

struct AngleSample {
  double time = 0.0;              // seconds (receive time, or clip time)
  std::array<float, 3> angles{};  // degrees, in the bone's channel order
};

class AngleHistory {
 public:
  // At most `capacity` samples, none older than `window_seconds` before the newest.
  explicit AngleHistory(std::size_t capacity = 4096, double window_seconds = 10.0);

  // Appends a sample. A time earlier than the newest one (a seek, a new stream) restarts
  // the history with this sample. With `unwrap`, each angle is moved by whole turns to
  // be nearest the previous sample's, so a curve through +-180 stays continuous.
  void push(double time, const std::array<float, 3>& angles, bool unwrap = true);
  void clear() { size_ = 0; }
  void set_window(double seconds) {
    window_ = seconds;
    trim();
  }
  double window() const { return window_; }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return ring_.size(); }
  bool empty() const { return size_ == 0; }
  // i = 0 is the oldest sample kept.
  const AngleSample& operator[](std::size_t i) const { return ring_[(head_ + i) % ring_.size()]; }
  const AngleSample& newest() const { return (*this)[size_ - 1]; }
  // Copies one angle (0..2) of every sample, oldest first, into `out` (for ImGui's
  // PlotLines); returns how many were written (at most out.size(), the newest ones).
  std::size_t copy_channel(int channel, std::span<float> out) const;
  // Smallest and largest angle over all channels, for the plot's scale; {0, 0} when empty.
  std::array<float, 2> range() const;

 private:
  void trim();

  std::vector<AngleSample> ring_;
  std::size_t head_ = 0, size_ = 0;
  double window_;
};

// A joint's rotation channel values (up to three, in its channel order; the rest 0) from one
// frame's values: what a live curve pushes each frame for the selected bone.
std::array<float, 3> joint_rotation_angles(const Joint& joint, std::span<const float> values);

// A bone's rotation channels over a whole clip: `angles[f]` in the joint's channel order
// (a joint with fewer than three rotation channels leaves the rest 0), and their labels
// ("Yrotation", ...). With `unwrap`, each curve is made continuous across +-180.
struct ClipCurves {
  std::vector<std::array<float, 3>> angles;
  std::array<Channel, 3> channels{Channel::Xrotation, Channel::Yrotation, Channel::Zrotation};
  int channel_count = 0;  // rotation channels the joint has (0..3)
  double frame_time = 0.0;
};
// nullopt when `joint` is out of range.
std::optional<ClipCurves> extract_rotation_curves(const Clip& clip, std::size_t joint,
                                                  bool unwrap = false);

}  // namespace mocap
