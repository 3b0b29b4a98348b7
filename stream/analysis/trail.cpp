// Trail ring: oldest points fall off by age or when the ring is full.
#include "stream/analysis/trail.h"

#include <algorithm>

namespace mocap {

Trail::Trail(std::size_t capacity, double length_seconds)
    : ring_(std::max<std::size_t>(capacity, 1)), length_(std::max(0.0, length_seconds)) {}

void Trail::set_length(double seconds) {
  length_ = std::max(0.0, seconds);
  trim();
}

void Trail::push(double time, const glm::vec3& position) {
  if (size_ > 0 && time < newest().time) clear();
  if (size_ == ring_.size()) {
    head_ = (head_ + 1) % ring_.size();
    --size_;
  }
  ring_[(head_ + size_) % ring_.size()] = {time, position};
  ++size_;
  trim();
}

void Trail::trim() {
  if (size_ == 0) return;
  const double oldest_kept = newest().time - length_;
  while (size_ > 1 && (*this)[0].time < oldest_kept) {
    head_ = (head_ + 1) % ring_.size();
    --size_;
  }
}

float Trail::age_fraction(std::size_t i) const {
  if (length_ <= 0.0) return 1.0f;
  const double age = newest().time - (*this)[i].time;
  return static_cast<float>(std::clamp(1.0 - age / length_, 0.0, 1.0));
}

}  // namespace mocap
