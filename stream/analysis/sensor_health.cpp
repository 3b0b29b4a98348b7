// Frozen and jumping sensors, per bone, from consecutive live frames.
#include "stream/analysis/sensor_health.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mocap {
std::string_view to_string(BoneHealth health) {
  switch (health) {
    case BoneHealth::Ok:
      return "ok";
    case BoneHealth::Frozen:
      return "frozen";
    case BoneHealth::Jump:
      return "jump";
  }
  return "?";
}

SensorHealth::SensorHealth(const StreamLayout& layout, const SensorHealthOptions& options)
    : layout_(layout), options_(options) {
  const Skeleton skeleton = neuron_skeleton(layout);
  const std::size_t first = layout.reference ? 1 : 0;
  for (std::size_t b = 0; b < kNeuronBoneCount; ++b) {
    const Joint& joint = skeleton.joints[first + b];
    std::size_t k = 0;
    while (k < joint.channels.size() && !is_rotation(joint.channels[k])) ++k;
    rotation_value_[b] = joint.first_value + k;  // the three rotation channels follow
    for (std::size_t i = 0; i < 3; ++i) rotation_channels_[b][i] = joint.channels[k + i];
    const NeuronBone& bone = neuron_bones()[b];
    if (has_sensor(bone)) {
      char text[8];
      std::snprintf(text, sizeof text, "0x%02X", static_cast<unsigned>(bone.sensor_id));
      labels_[b] = text;
    } else {
      labels_[b] = std::string(neuron_bone_name(layout.variant, b));
    }
  }
  reset();
}

void SensorHealth::reset() {
  bones_.fill(Bone{});
  flagged_count_ = 0;
  have_previous_ = false;
  previous_time_ = 0.0;
  time_count_ = 0;
  time_next_ = 0;
}

double SensorHealth::frame_interval(double now, bool& judge_jumps) {
  // Frames often arrive in bursts (TCP, Nagle, Wi-Fi): the mean interval of the last
  // frames stands in for a near-zero one; a real gap (a pause) counts as it is.
  double dt = 0.0;
  judge_jumps = false;
  if (have_previous_) {
    const std::size_t known = std::min(time_count_, kTimes);
    const double oldest = times_[(time_next_ + kTimes - known) % kTimes];
    const double mean = (now - oldest) / static_cast<double>(known);
    dt = std::max({now - previous_time_, mean, 1e-4});
    judge_jumps = known >= kMinIntervals;
  }
  times_[time_next_] = now;
  time_next_ = (time_next_ + 1) % kTimes;
  ++time_count_;
  return dt;
}

void SensorHealth::track(Bone& bone, const float* a, const glm::quat& q, double now, double dt,
                         bool judge_jumps) const {
  if (!have_previous_) {
    bone.reference = {a[0], a[1], a[2]};
    bone.last_change = now;
    bone.since = now;
  } else {
    bool changed = false;
    for (int k = 0; k < 3; ++k)
      changed = changed || std::abs(a[k] - bone.reference[k]) > options_.freeze_epsilon_deg;
    if (changed) {
      bone.reference = {a[0], a[1], a[2]};
      bone.last_change = now;
      bone.ever_changed = true;
    }
    // The angle of the relative rotation, whichever way round the quaternions are.
    const float d = std::min(1.0f, std::abs(glm::dot(bone.previous, q)));
    bone.speed = static_cast<float>(glm::degrees(2.0f * std::acos(d)) / dt);
    if (judge_jumps && bone.speed > options_.jump_deg_per_second) bone.last_jump = now;
  }
  bone.previous = q;
}

void SensorHealth::judge(double now) {
  // Which sensor bones moved within the freeze window ("the rest of the body moves").
  int moving = 0, sensors = 0;
  for (std::size_t b = 0; b < kNeuronBoneCount; ++b) {
    if (!has_sensor(neuron_bones()[b])) continue;
    ++sensors;
    if (bones_[b].ever_changed && now - bones_[b].last_change < options_.freeze_seconds) ++moving;
  }

  flagged_count_ = 0;
  for (std::size_t b = 0; b < kNeuronBoneCount; ++b) {
    Bone& bone = bones_[b];
    const bool sensor = has_sensor(neuron_bones()[b]);
    const bool recently_moved =
        bone.ever_changed && now - bone.last_change < options_.freeze_seconds;
    const int others_moving = moving - (sensor && recently_moved ? 1 : 0);
    const bool body_moves = static_cast<float>(others_moving) >=
                            options_.min_moving_fraction * static_cast<float>(sensors - 1);
    BoneHealth next = BoneHealth::Ok;
    if (now - bone.last_jump <= options_.jump_hold_seconds) {
      next = BoneHealth::Jump;
    } else if (sensor && others_moving > 0 && body_moves &&
               now - bone.last_change >= options_.freeze_seconds) {
      next = BoneHealth::Frozen;
    }
    if (next != bone.state) {
      bone.since = next == BoneHealth::Frozen ? bone.last_change : now;
      bone.state = next;
    }
    if (next != BoneHealth::Ok) flagged_[flagged_count_++] = b;
  }
}

bool SensorHealth::feed(std::span<const float> values, double now) {
  if (values.size() != layout_.value_count() || !std::isfinite(now)) return false;
  if (have_previous_ && now < previous_time_) {
    reset();  // the clock went backward: start over rather than misjudge
  }
  bool judge_jumps = false;
  const double dt = frame_interval(now, judge_jumps);
  for (std::size_t b = 0; b < kNeuronBoneCount; ++b) {
    const float* angles = values.data() + rotation_value_[b];
    track(bones_[b], angles, compose_rotation_channels<glm::quat>(rotation_channels_[b], angles),
          now, dt, judge_jumps);
  }
  judge(now);
  have_previous_ = true;
  previous_time_ = now;
  return true;
}

}  // namespace mocap
