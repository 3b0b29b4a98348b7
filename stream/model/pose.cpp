// Forward kinematics over a depth-first joint list (parents always come before children).
#include "stream/model/pose.h"

#include <stdexcept>
#include <string>

namespace mocap {

Pose::Pose(const Skeleton& skeleton) {
  resize(skeleton);
}

void Pose::resize(const Skeleton& skeleton) {
  joint_global.assign(skeleton.joints.size(), glm::mat4(1.0f));
  end_site_position.assign(skeleton.end_sites.size(), glm::vec3(0.0f));
}

glm::mat4 local_transform(const Joint& joint, std::span<const float> values) {
  glm::vec3 t = joint.offset;
  if (!values.empty()) {
    for (std::size_t k = 0; k < joint.channels.size(); ++k) {
      const Channel c = joint.channels[k];
      const float v = values[joint.first_value + k];
      if (!is_rotation(c)) t[static_cast<int>(axis_of(c))] = v;  // replaces that OFFSET axis
    }
  }
  glm::mat3 r = joint_rotation<glm::mat3>(joint, values);
  glm::mat4 m(r);
  m[3] = glm::vec4(t, 1.0f);
  return m;
}

void evaluate_pose(const Skeleton& skeleton, std::span<const float> values, Pose& pose) {
  // Checked every call (two compares): a short frame would read past its values.
  if ((!values.empty() && values.size() != skeleton.values_per_frame) ||
      pose.joint_global.size() != skeleton.joints.size() ||
      pose.end_site_position.size() != skeleton.end_sites.size())
    throw std::invalid_argument(
        "evaluate_pose: " + std::to_string(values.size()) + " values for a skeleton of " +
        std::to_string(skeleton.values_per_frame) + " (or a pose sized for another skeleton)");
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    const glm::mat4 local = local_transform(joint, values);
    pose.joint_global[j] = joint.parent < 0
                               ? local
                               : pose.joint_global[static_cast<std::size_t>(joint.parent)] * local;
  }
  for (std::size_t e = 0; e < skeleton.end_sites.size(); ++e) {
    const EndSite& site = skeleton.end_sites[e];
    pose.end_site_position[e] = glm::vec3(pose.joint_global[static_cast<std::size_t>(site.parent)] *
                                          glm::vec4(site.offset, 1.0f));
  }
}

}  // namespace mocap
