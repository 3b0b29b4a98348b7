// A motion trail for one joint: a fixed ring of world positions with their times, trimmed
// to the last `length_seconds`. The renderer draws it as a fading line. Allocation-free
// after construction.
#pragma once
#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

namespace mocap {

struct TrailPoint {
  double time = 0.0;
  glm::vec3 position{0.0f};
};

class Trail {
 public:
  explicit Trail(std::size_t capacity = 1024, double length_seconds = 2.0);

  // Appends a point. A time earlier than the newest one (a seek, a loop wrap, a new clip)
  // starts a new trail, so the line never jumps back across the scene.
  void push(double time, const glm::vec3& position);
  void clear() { size_ = 0; }
  void set_length(double seconds);
  double length() const { return length_; }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return ring_.size(); }
  bool empty() const { return size_ == 0; }
  // i = 0 is the oldest point kept.
  const TrailPoint& operator[](std::size_t i) const { return ring_[(head_ + i) % ring_.size()]; }
  const TrailPoint& newest() const { return (*this)[size_ - 1]; }
  // 0 for a point `length` old, 1 for the newest: the renderer's fade.
  float age_fraction(std::size_t i) const;

 private:
  void trim();

  std::vector<TrailPoint> ring_;
  std::size_t head_ = 0, size_ = 0;
  double length_;
};

}  // namespace mocap
