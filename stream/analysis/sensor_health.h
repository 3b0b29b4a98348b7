// Sensor health of a live Neuron stream: flags a bone whose values froze (a dead or
// disconnected sensor: no change for a while although the rest of the body moves) or
// jumped (an angular speed no body reaches: a glitch or a sensor losing its reference).
// Rotations are compared as quaternions, so a wrap from 179 to -179 degrees is no jump.
// Only bones that carry a sensor can freeze (the others are interpolated by the sender and
// may legitimately stay constant); any bone can jump.
// Fed once per received frame on the render thread; allocation-free per frame.
#pragma once
#include <array>
#include <cstddef>
#include <glm/gtc/quaternion.hpp>
#include <span>
#include <string>
#include <string_view>

#include "stream/model/frame.h"
#include "stream/model/neuron_skeleton.h"

namespace mocap {

struct SensorHealthOptions {
  double freeze_seconds = 1.0;       // no change this long (while others move) = frozen
  float freeze_epsilon_deg = 1e-3f;  // a change smaller than this per channel is no change
  // The rest of the body "moves" when at least this fraction of the other bones that carry
  // a sensor changed within the last freeze_seconds. A paused stream, an operator standing
  // perfectly still or moving one arm only therefore flags nothing.
  float min_moving_fraction = 0.5f;
  float jump_deg_per_second = 1500.0f;  // angular speed above this between two frames = jump
  double jump_hold_seconds = 1.0;       // a jump stays flagged this long after the last one
};

enum class BoneHealth : unsigned char { Ok, Frozen, Jump };
std::string_view to_string(BoneHealth health);  // "ok", "frozen", "jump"

class SensorHealth {
 public:
  explicit SensorHealth(const StreamLayout& layout = {}, const SensorHealthOptions& options = {});
  // Forgets all history (e.g. after a reconnect or a layout change).
  void reset();
  // One received frame: its values (layout.value_count() of them; other counts are ignored
  // and return false) and its receive time in seconds on a steady clock.
  bool feed(std::span<const float> values, double receive_time_seconds);
  // A decoded live frame, at its receive_time_ns.
  bool feed(const Frame& frame) {
    return feed(frame.view(), static_cast<double>(frame.receive_time_ns) * 1e-9);
  }

  BoneHealth state(std::size_t bone) const { return bones_[bone].state; }
  // When the current state began: for Frozen, the time of the last change; for Jump, the
  // first jump of the episode; for Ok, when the bone last became Ok.
  double since(std::size_t bone) const { return bones_[bone].since; }
  // The bones (stream indices 0..58) not Ok, in stream order.
  std::span<const std::size_t> flagged() const { return {flagged_.data(), flagged_count_}; }
  // What a user calls the bone: its sensor ID in hex ("0x24") when it carries a sensor,
  // else its name ("RightHandIndex3").
  std::string_view label(std::size_t bone) const { return labels_[bone]; }
  // The last angular speed measured for a bone (deg/s), for a status panel.
  float angular_speed(std::size_t bone) const { return bones_[bone].speed; }
  const StreamLayout& layout() const { return layout_; }
  const SensorHealthOptions& options() const { return options_; }

 private:
  struct Bone {
    BoneHealth state = BoneHealth::Ok;
    double since = 0.0;
    std::array<float, 3> reference{};  // angles at the last change
    double last_change = 0.0;
    bool ever_changed = false;
    glm::quat previous{1, 0, 0, 0};
    double last_jump = -1e300;
    float speed = 0.0f;
  };
  // feed()'s steps: the frame interval (and whether jumps can be judged yet), one bone's
  // change and angular speed, then every bone's state from the whole body's motion.
  double frame_interval(double now, bool& judge_jumps);
  void track(Bone& bone, const float* angles, const glm::quat& q, double now, double dt,
             bool judge_jumps) const;
  void judge(double now);

  StreamLayout layout_;
  SensorHealthOptions options_;
  // Each bone's joint's three rotation channels and the index of their angles: composed by
  // compose_rotation_channels, as FK composes that joint.
  std::array<std::array<Channel, 3>, kNeuronBoneCount> rotation_channels_{};
  std::array<std::size_t, kNeuronBoneCount> rotation_value_{};
  std::array<Bone, kNeuronBoneCount> bones_{};
  std::array<std::string, kNeuronBoneCount> labels_;
  std::array<std::size_t, kNeuronBoneCount> flagged_{};
  std::size_t flagged_count_ = 0;
  bool have_previous_ = false;
  double previous_time_ = 0.0;
  // Receive times of the last frames: their mean interval stands for the frame interval
  // when frames arrive in bursts. Jumps are judged once kMinIntervals are known.
  static constexpr std::size_t kTimes = 16, kMinIntervals = 8;
  std::array<double, kTimes> times_{};
  std::size_t time_count_ = 0;  // frames seen (saturates at kTimes for the ring)
  std::size_t time_next_ = 0;
};

}  // namespace mocap
