// Forward kinematics: one frame's values -> global joint and end-site transforms.
#pragma once
#include <glm/mat4x4.hpp>
#include <span>
#include <vector>

#include "stream/model/skeleton.h"

namespace mocap {

// Global transforms of every joint and end site for one frame. Sized once for a skeleton;
// evaluate() then allocates nothing, so it can run on the render loop every frame.
struct Pose {
  std::vector<glm::mat4> joint_global;  // joint -> world (translation = joint position)
  std::vector<glm::vec3> end_site_position;

  explicit Pose(const Skeleton& skeleton = {});
  void resize(const Skeleton& skeleton);
  glm::vec3 joint_position(std::size_t j) const { return glm::vec3(joint_global[j][3]); }
};

// A joint's local transform: T * R, where T is the joint's position channels when it has
// any (they *replace* the OFFSET, as Blender, MotionBuilder and Axis Neuron read them) and
// its OFFSET otherwise, and R composes its rotation channels intrinsically in listed order.
glm::mat4 local_transform(const Joint& joint, std::span<const float> frame_values);

// A joint's local rotation from its rotation channels (listed order, intrinsic, through
// compose_rotation_channels); identity for a joint without rotation channels or when
// `frame_values` is empty (the rest pose). Any number of rotation channels is accepted.
// `Rotation` is glm::quat (interpolation, sensor health) or glm::mat3 (FK).
template <class Rotation = glm::quat>
Rotation joint_rotation(const Joint& joint, std::span<const float> frame_values) {
  if (frame_values.empty()) return glm::identity<Rotation>();
  return compose_rotation_channels<Rotation>(joint.channels,
                                             frame_values.data() + joint.first_value);
}

// Fills `pose` (which must be sized for `skeleton`). `values` may be empty: the rest pose;
// otherwise exactly skeleton.values_per_frame of them. Throws std::invalid_argument else.
void evaluate_pose(const Skeleton& skeleton, std::span<const float> values, Pose& pose);

}  // namespace mocap
