// CameraRig: presets, framing, the hand close-up's choice of view direction, follow.
#include "viewer/camera_rig.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <string_view>
#include <vector>

namespace mocap::viewer {
namespace {

bool contains_ci(std::string_view text, std::string_view lower_word) {
  for (std::size_t i = 0; i + lower_word.size() <= text.size(); ++i) {
    bool same = true;
    for (std::size_t k = 0; k < lower_word.size() && same; ++k)
      same = std::tolower(static_cast<unsigned char>(text[i + k])) == lower_word[k];
    if (same) return true;
  }
  return false;
}

const Avatar& selected_avatar(const Scene& scene) {
  const int a = std::clamp(scene.selected_avatar, 0, static_cast<int>(scene.avatars.size()) - 1);
  return scene.avatars[static_cast<std::size_t>(a)];
}

// A hand and what hangs below it: the joints (depth-first order: descendants follow their
// parent) and the box around them and their end sites.
struct HandPart {
  std::vector<char> below;
  glm::vec3 lo, hi;
};
HandPart hand_part(const Avatar& av, int hand) {
  const auto& joints = av.skeleton.joints;
  HandPart part{std::vector<char>(joints.size(), 0), {}, {}};
  part.below[static_cast<std::size_t>(hand)] = 1;
  part.lo = part.hi = av.joint_position(static_cast<std::size_t>(hand));
  for (std::size_t j = static_cast<std::size_t>(hand) + 1; j < joints.size(); ++j) {
    if (joints[j].parent < 0 || !part.below[static_cast<std::size_t>(joints[j].parent)]) continue;
    part.below[j] = 1;
    part.lo = glm::min(part.lo, av.joint_position(j));
    part.hi = glm::max(part.hi, av.joint_position(j));
  }
  for (std::size_t e = 0; e < av.skeleton.end_sites.size(); ++e) {
    if (!part.below[static_cast<std::size_t>(av.skeleton.end_sites[e].parent)]) continue;
    part.lo = glm::min(part.lo, av.pose.end_site_position[e] + av.offset);
    part.hi = glm::max(part.hi, av.pose.end_site_position[e] + av.offset);
  }
  return part;
}

// How much of the rest of the body stands between a camera looking along -d and the hand,
// inside the view cone: every other bone sampled, the samples in front counted.
int occluders(const Avatar& av, const HandPart& part, int hand, const glm::vec3& d) {
  const auto& joints = av.skeleton.joints;
  const glm::vec3 centre = 0.5f * (part.lo + part.hi);
  const float radius = 0.5f * glm::length(part.hi - part.lo) * 1.15f + 1.0f;
  const float distance = 2.6f * radius;
  const float cone = std::cos(glm::radians(32.0f));
  const glm::vec3 eye = centre + d * distance;
  int count = 0;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const int parent = joints[j].parent;
    if (parent < 0 || part.below[j] || av.joints[j].hidden || static_cast<int>(j) == hand) continue;
    const glm::vec3 a = av.joint_position(static_cast<std::size_t>(parent)),
                    b = av.joint_position(j);
    for (int k = 0; k <= 8; ++k) {
      const glm::vec3 to = glm::mix(a, b, static_cast<float>(k) / 8.0f) - eye;
      const float depth = glm::dot(to, -d);
      if (depth > 0.0f && depth < distance - 0.3f * radius && depth > cone * glm::length(to))
        ++count;
    }
  }
  return count;
}

}  // namespace

int hand_joint(const Avatar& av, Side side) {
  if (av.neuron) return av.neuron->joint_of_bone[side == Side::Left ? 39 : 16];
  for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j) {
    const std::string& name = av.skeleton.joints[j].name;
    if (av.joints[j].side == side && !av.joints[j].finger && contains_ci(name, "hand") &&
        !contains_ci(name, "end"))
      return static_cast<int>(j);
  }
  for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j)  // "LeftWrist" style
    if (av.joints[j].side == side && contains_ci(av.skeleton.joints[j].name, "wrist"))
      return static_cast<int>(j);
  return -1;
}

int hips_joint(const Avatar& av) {
  if (av.neuron) return av.neuron->joint_of_bone[0];
  return av.skeleton.joints.empty() ? -1 : 0;
}

void CameraRig::frame_all(const Scene& scene) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const Avatar& av : scene.avatars) {
    for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j) {
      if (av.joints[j].hidden) continue;
      lo = glm::min(lo, av.joint_position(j));
      hi = glm::max(hi, av.joint_position(j));
    }
    for (const glm::vec3& p : av.pose.end_site_position) {
      lo = glm::min(lo, p + av.offset);
      hi = glm::max(hi, p + av.offset);
    }
  }
  if (lo.x > hi.x) return;
  // Some room so the ground shadow and a raised hand stay in view.
  camera_.frame_box(lo, hi, layout_.view_aspect(), 1.12f);
}

void CameraRig::frame_hand(const Scene& scene, Side side) {
  if (scene.avatars.empty()) return;
  const Avatar& av = selected_avatar(scene);
  const int hand = hand_joint(av, side);
  if (hand < 0) {
    frame_all(scene);
    return;
  }
  const HandPart part = hand_part(av, hand);
  // Prefer the back of the hand seen from a little in front: in the T-pose the palm faces
  // down and the thumb points forward (+z), so every finger and the thumb are apart on
  // screen. With the arms down that view can look through the thigh or the torso, so take
  // the first of a few directions whose line of sight no other bone comes near.
  const glm::mat3 r(av.pose.joint_global[static_cast<std::size_t>(hand)]);
  const glm::vec3 centre = 0.5f * (part.lo + part.hi);
  const glm::vec3 back = glm::normalize(r * glm::vec3(0.0f, 1.0f, 0.55f));
  glm::vec3 outward = centre - av.joint_position(0);
  outward.y = 0.0f;
  outward = glm::length(outward) > 1e-3f ? glm::normalize(outward) : glm::vec3(1, 0, 0);
  const glm::vec3 front(0.0f, 0.0f, 1.0f), up(0.0f, 1.0f, 0.0f);
  const glm::vec3 candidates[] = {back, glm::normalize(back + outward),
                                  glm::normalize(outward + 0.6f * front + 0.3f * up),
                                  glm::normalize(front + 0.3f * outward + 0.3f * up),
                                  glm::normalize(outward - 0.6f * front + 0.3f * up)};
  glm::vec3 best = candidates[0];
  int best_count = 1 << 30;
  for (const glm::vec3& d : candidates) {
    const int c = occluders(av, part, hand, d);
    if (c < best_count) best = d, best_count = c;
    if (c == 0) break;
  }
  camera_.look_along(-best);
  camera_.frame_box(part.lo, part.hi, layout_.view_aspect(), 1.15f);
}

void CameraRig::apply_preset(CameraPreset preset, const Scene& scene) {
  settings_.camera = preset;
  switch (preset) {
    case CameraPreset::Front:
      camera_.set_angles(0.0f, 8.0f);
      frame_all(scene);
      break;
    case CameraPreset::Side:
      camera_.set_angles(90.0f, 8.0f);
      frame_all(scene);
      break;
    case CameraPreset::Top:
      camera_.set_angles(0.0f, 89.0f);
      frame_all(scene);
      break;
    case CameraPreset::LeftHand:
      frame_hand(scene, Side::Left);
      break;
    case CameraPreset::RightHand:
      frame_hand(scene, Side::Right);
      break;
  }
  follow_active_ = false;  // re-anchor the follow offset to the new view
}

void CameraRig::apply_pending(const Scene& scene) {
  if (!pending_ || scene.avatars.empty()) return;
  apply_preset(settings_.camera, scene);
  pending_ = false;
}

void CameraRig::update_follow(const Scene& scene) {
  if (!settings_.follow_hips || scene.avatars.empty()) {
    follow_active_ = false;
    return;
  }
  const Avatar& av = selected_avatar(scene);
  const int hips = hips_joint(av);
  if (hips < 0) return;
  const glm::vec3 p = av.joint_position(static_cast<std::size_t>(hips));
  if (!follow_active_) {
    follow_offset_ = camera_.target - p;
    follow_active_ = true;
  }
  camera_.target = p + follow_offset_;
}

}  // namespace mocap::viewer
