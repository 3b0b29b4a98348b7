// Joint descriptions (side, fingers, sensor labels) and the avatar's per-frame update.
#include "viewer/scene.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace mocap::viewer {
namespace {

std::string_view strip_namespace(std::string_view name) {
  const auto colon = name.rfind(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

bool contains_ci(std::string_view text, std::string_view word) {
  if (word.size() > text.size()) return false;
  for (std::size_t i = 0; i + word.size() <= text.size(); ++i) {
    bool same = true;
    for (std::size_t k = 0; k < word.size() && same; ++k)
      same = std::tolower(static_cast<unsigned char>(text[i + k])) == word[k];
    if (same) return true;
  }
  return false;
}

}  // namespace

Side side_from_name(std::string_view full) {
  const std::string_view name = strip_namespace(full);
  if (contains_ci(name, "left")) return Side::Left;
  if (contains_ci(name, "right")) return Side::Right;
  if (name.size() >= 2) {
    // "LThigh", "L_Hip", "l_hip", "L.Arm": a one-letter prefix then a word boundary.
    const char c0 = name[0], c1 = name[1];
    const bool boundary = std::isupper(static_cast<unsigned char>(c1)) || c1 == '_' || c1 == '.' ||
                          c1 == ' ' || c1 == '-';
    if (boundary && (c0 == 'L' || c0 == 'l')) return Side::Left;
    if (boundary && (c0 == 'R' || c0 == 'r')) return Side::Right;
    // "hip_l", "hand.R": a one-letter suffix.
    const char e0 = name[name.size() - 2], e1 = name[name.size() - 1];
    if (e0 == '_' || e0 == '.' || e0 == '-') {
      if (e1 == 'L' || e1 == 'l') return Side::Left;
      if (e1 == 'R' || e1 == 'r') return Side::Right;
    }
  }
  return Side::Centre;
}

bool finger_from_name(std::string_view full) {
  const std::string_view name = strip_namespace(full);
  for (std::string_view w : {"thumb", "index", "middle", "ring", "pinky", "finger", "little"})
    if (contains_ci(name, w)) return true;
  return false;
}

std::vector<JointInfo> describe_joints(const Skeleton& skeleton,
                                       const std::optional<NeuronMatch>& match) {
  std::vector<JointInfo> info(skeleton.joints.size());
  char buf[16];
  for (std::size_t j = 0; j < info.size(); ++j) {
    JointInfo& ji = info[j];
    ji.side = side_from_name(skeleton.joints[j].name);
    ji.finger = finger_from_name(skeleton.joints[j].name);
    ji.bone_id = static_cast<int>(j);
    ji.short_name = std::string(strip_namespace(skeleton.joints[j].name));
  }
  if (match) {
    const auto& bones = neuron_bones();
    for (std::size_t b = 0; b < kNeuronBoneCount; ++b) {
      const int j = match->joint_of_bone[b];
      if (j < 0) continue;
      JointInfo& ji = info[static_cast<std::size_t>(j)];
      ji.neuron_index = static_cast<int>(b);
      ji.bone_id = bones[b].bone_id;
      ji.sensor_id = bones[b].sensor_id;
      ji.short_name = std::string(bones[b].short_name);
      ji.finger = is_finger_bone(b);
      const bool right = (b >= 1 && b <= 3) || (b >= 13 && b <= 35);
      ji.side = is_left_bone(b) ? Side::Left : right ? Side::Right : Side::Centre;
    }
  }
  if (match && match->reference_joint >= 0)
    info[static_cast<std::size_t>(match->reference_joint)].hidden = true;
  for (JointInfo& ji : info) {
    if (ji.sensor_id) {
      const int n = std::snprintf(buf, sizeof buf, "%02X", static_cast<unsigned>(ji.sensor_id));
      ji.sensor_label.assign(buf, static_cast<std::size_t>(std::clamp(n, 0, 15)));
    } else {
      ji.sensor_label.assign(1, '-');
    }
    ji.id_label = std::to_string(ji.bone_id);
  }
  return info;
}

void Avatar::set_skeleton(Skeleton s) {
  skeleton = std::move(s);
  ++skeleton_version;
  neuron = recognize_neuron(skeleton);
  joints = describe_joints(skeleton, neuron);
  pose.resize(skeleton);
  alerts.assign(skeleton.joints.size(), JointAlert::None);
  values.clear();
  values.reserve(skeleton.values_per_frame);
  if (neuron) unit_scale = 1.0f;  // a Neuron skeleton is in centimetres
  size_from_rest_pose();
}

void Avatar::set_unit_scale(float centimetres_per_unit) {
  if (neuron) centimetres_per_unit = 1.0f;  // whatever the setting for generic files says
  if (!(centimetres_per_unit > 0.0f) || centimetres_per_unit == unit_scale) return;
  unit_scale = centimetres_per_unit;
  size_from_rest_pose();
  evaluate(values);
}

// Uniform scale commutes with every rotation, so scaling each global translation is the
// same as scaling every OFFSET and position channel before the forward kinematics.
void Avatar::evaluate(std::span<const float> frame) {
  evaluate_pose(skeleton, frame, pose);
  if (unit_scale == 1.0f) return;
  for (glm::mat4& m : pose.joint_global) m[3] = glm::vec4(glm::vec3(m[3]) * unit_scale, 1.0f);
  for (glm::vec3& p : pose.end_site_position) p *= unit_scale;
}

void Avatar::size_from_rest_pose() {
  evaluate({});
  // Size from the rest pose: its largest extent, then joint spheres a little thicker than the
  // thinnest bone that meets them, so finger joints stay finger-sized next to a thick forearm.
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    if (joints[j].hidden) continue;
    lo = glm::min(lo, pose.joint_position(j));
    hi = glm::max(hi, pose.joint_position(j));
  }
  for (const glm::vec3& p : pose.end_site_position) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::vec3 extent = hi - lo;
  scale = skeleton.joints.empty() ? 170.0f : std::max({extent.x, extent.y, extent.z, 1e-3f});
  std::vector<float> thinnest(skeleton.joints.size(), 1e30f);
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const int p = skeleton.joints[j].parent;
    if (p < 0 || joints[j].hidden || joints[static_cast<std::size_t>(p)].hidden) continue;
    const float len = glm::length(skeleton.joints[j].offset) * unit_scale;
    if (len < scale * 1e-4f) continue;
    const float r = bone_radius(len);
    thinnest[j] = std::min(thinnest[j], r);
    thinnest[static_cast<std::size_t>(p)] = std::min(thinnest[static_cast<std::size_t>(p)], r);
  }
  joint_radius.assign(skeleton.joints.size(), 0.0f);
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    joint_radius[j] = 1.3f * (thinnest[j] < 1e29f ? thinnest[j] : bone_radius(0.0f));
    // ...but never thinner than the tapered end of the bone arriving here (the mesh ends at
    // 0.32 of its radius), so the wrist sphere shows and wins a pick over the forearm.
    const int p = skeleton.joints[j].parent;
    if (p >= 0 && !joints[static_cast<std::size_t>(p)].hidden)
      joint_radius[j] =
          std::max(joint_radius[j],
                   0.36f * bone_radius(glm::length(skeleton.joints[j].offset) * unit_scale));
  }
}

float Avatar::bone_radius(float length) const {
  // 170 cm actor: floor 0.3 cm (phalanges), cap 3.4 cm (thighs).
  return std::clamp(0.1f * length, scale * 0.0018f, scale * 0.02f);
}

void Avatar::set_values(std::span<const float> frame) {
  if (frame.size() != skeleton.values_per_frame) {
    set_rest_pose();
    return;
  }
  values.assign(frame.begin(), frame.end());  // capacity reserved in set_skeleton
  evaluate(values);
}

void Avatar::set_values(std::span<const float> frame, std::span<const float> posed) {
  if (frame.size() != skeleton.values_per_frame || posed.size() != frame.size()) {
    set_rest_pose();
    return;
  }
  values.assign(frame.begin(), frame.end());
  evaluate(posed);
}

void Avatar::set_rest_pose() {
  values.clear();
  evaluate({});
}

std::size_t Avatar::row_count() const {
  return neuron ? kNeuronBoneCount : skeleton.joints.size();
}

int Avatar::joint_of_row(std::size_t row) const {
  return neuron ? neuron->joint_of_bone[row] : static_cast<int>(row);
}

void Scene::update_curve_bone() {
  if (selected_joint >= 0) {
    curve_avatar = selected_avatar;
    curve_joint = selected_joint;
  }
  auto valid = [&](int avatar, int joint) {
    return avatar >= 0 && static_cast<std::size_t>(avatar) < avatars.size() &&
           joint <
               static_cast<int>(avatars[static_cast<std::size_t>(avatar)].skeleton.joints.size());
  };
  if (!valid(curve_avatar, curve_joint)) curve_joint = -1;  // its avatar or skeleton went away
  std::erase_if(pinned_curves, [&](const PinnedCurve& p) { return !valid(p.avatar, p.joint); });
}

bool Scene::curve_pinned(int avatar, int joint) const {
  return std::any_of(pinned_curves.begin(), pinned_curves.end(),
                     [&](const PinnedCurve& p) { return p.avatar == avatar && p.joint == joint; });
}

bool Scene::pin_curve(int avatar, int joint) {
  if (joint < 0 || curve_pinned(avatar, joint) || pinned_curves.size() >= kMaxPinnedCurves)
    return false;
  pinned_curves.emplace_back();
  PinnedCurve& p = pinned_curves.back();
  p.avatar = avatar;
  p.joint = joint;
  if (history_avatar == avatar && history_joint == joint) p.history = angle_history;
  return true;
}

void Scene::unpin_curve(int avatar, int joint) {
  std::erase_if(pinned_curves,
                [&](const PinnedCurve& p) { return p.avatar == avatar && p.joint == joint; });
}

namespace {
void push_angles(AngleHistory& h, const Avatar& av, int joint, double time) {
  if (av.values.size() == av.skeleton.values_per_frame)
    h.push(time,
           joint_rotation_angles(av.skeleton.joints[static_cast<std::size_t>(joint)], av.values));
}
}  // namespace

void Scene::record_live_samples(double time) {
  update_curve_bone();
  if (curve_joint >= 0) {
    const Avatar& av = avatars[static_cast<std::size_t>(curve_avatar)];
    if (curve_avatar != history_avatar || curve_joint != history_joint) {
      angle_history.clear();  // a new bone: its curve starts now
      history_avatar = curve_avatar;
      history_joint = curve_joint;
    }
    push_angles(angle_history, av, curve_joint, time);
  }
  for (PinnedCurve& p : pinned_curves)
    push_angles(p.history, avatars[static_cast<std::size_t>(p.avatar)], p.joint, time);
  if (trail.joint >= 0 && trail.avatar >= 0 &&
      static_cast<std::size_t>(trail.avatar) < avatars.size()) {
    const Avatar& av = avatars[static_cast<std::size_t>(trail.avatar)];
    if (static_cast<std::size_t>(trail.joint) < av.skeleton.joints.size() &&
        (trail.trail.empty() || trail.trail.newest().time != time))
      trail.trail.push(time, av.joint_position(static_cast<std::size_t>(trail.joint)));
  }
}

}  // namespace mocap::viewer
