// Frame interpolation: slerp in quaternion space, written back as Euler angles per joint.
#include "stream/model/interpolation.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace mocap {
std::string_view to_string(InterpolationMode mode) {
  return mode == InterpolationMode::Nearest ? "nearest" : "linear";
}

std::optional<InterpolationMode> parse_interpolation_mode(std::string_view text) {
  if (text == "nearest") return InterpolationMode::Nearest;
  if (text == "linear") return InterpolationMode::Linear;
  return std::nullopt;
}

void interpolate_frame(const Skeleton& skeleton, std::span<const float> a, std::span<const float> b,
                       float t, InterpolationMode mode, std::span<float> out) {
  const std::size_t n = skeleton.values_per_frame;
  if (mode == InterpolationMode::Nearest) {
    const std::span<const float> src = t < 0.5f ? a : b;
    for (std::size_t i = 0; i < n; ++i) out[i] = src[i];
    return;
  }
  for (std::size_t i = 0; i < n; ++i) out[i] = a[i] + (b[i] - a[i]) * t;  // positions, fallback
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    const std::optional<EulerOrder> order = skeleton.rotation_order(j);
    if (!order) continue;  // no or unusual rotation channels: keep the lerped angles
    std::size_t slot[3];
    int found = 0;
    for (std::size_t k = 0; k < joint.channels.size() && found < 3; ++k)
      if (is_rotation(joint.channels[k])) slot[found++] = joint.first_value + k;
    const glm::quat qa = joint_rotation(joint, a), qb = joint_rotation(joint, b);
    const glm::quat q = glm::slerp(qa, glm::dot(qa, qb) < 0.0f ? -qb : qb, t);
    const glm::vec3 lerped(out[slot[0]], out[slot[1]], out[slot[2]]);
    const glm::vec3 best = matrix_to_euler_near(*order, glm::mat3_cast(q), lerped);
    for (int k = 0; k < 3; ++k) out[slot[k]] = best[k];
  }
}

void make_root_in_place(const Skeleton& skeleton, std::span<float> values) {
  for (const Joint& joint : skeleton.joints) {
    if (joint.parent >= 0) continue;
    for (std::size_t k = 0; k < joint.channels.size(); ++k)
      if (joint.channels[k] == Channel::Xposition || joint.channels[k] == Channel::Zposition)
        values[joint.first_value + k] = 0.0f;
  }
}

void interpolate_pose(const Skeleton& skeleton, std::span<const float> a, std::span<const float> b,
                      float t, InterpolationMode mode, bool root_in_place, std::span<float> scratch,
                      Pose& pose) {
  const std::span<float> values = scratch.first(skeleton.values_per_frame);
  interpolate_frame(skeleton, a, b, t, mode, values);
  if (root_in_place) make_root_in_place(skeleton, values);
  evaluate_pose(skeleton, values, pose);
}

void clip_pose_at(const Clip& clip, const PlaybackClock& clock, InterpolationMode mode,
                  bool root_in_place, std::span<float> scratch, Pose& pose) {
  if (clip.frame_count == 0) {
    evaluate_pose(clip.skeleton, {}, pose);
    return;
  }
  const std::size_t last = clip.frame_count - 1;
  const std::size_t a = std::min(clock.frame(), last), b = std::min(clock.next_frame(), last);
  interpolate_pose(clip.skeleton, clip.frame(a), clip.frame(b),
                   static_cast<float>(clock.fraction()), mode, root_in_place, scratch, pose);
}

}  // namespace mocap
