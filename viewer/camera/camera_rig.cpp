// CameraRig: presets, framing, the hand close-up's choice of view direction, the damped
// following of the actor, the free camera and follow-hips.
#include "viewer/camera/camera_rig.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <string_view>
#include <vector>

namespace mocap::viewer {
namespace {

// How fast a following view catches up (rad/s of a critically damped spring; it lags a
// target moving at v by 2v/omega). The hand is small on screen and fast in a wave, so its
// close-up follows stiffly; the body views and the turn with the facing are calmer.
constexpr float kHandOmega = 40.0f, kBodyOmega = 8.0f, kYawOmega = 6.0f;
// The view turns with the actor once the facing has moved this far from the one it shows:
// the pelvis' sway in a walk (a few degrees each step) does not rock the camera.
constexpr float kTurnDeg = 25.0f;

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

bool is_hand(CameraPreset p) {
  return p == CameraPreset::LeftHand || p == CameraPreset::RightHand;
}

// The angles of a body preset in the actor's frame (yaw 0: in front of the actor).
void body_angles(CameraPreset p, float& yaw, float& pitch) {
  yaw = p == CameraPreset::Side ? 90.0f : 0.0f;
  pitch = p == CameraPreset::Top ? 89.0f : 8.0f;
}

// `v` turned about the vertical by `deg` (+z turns toward +x, like the camera's yaw).
glm::vec3 yaw_rotate(const glm::vec3& v, float deg) {
  const float c = std::cos(glm::radians(deg)), s = std::sin(glm::radians(deg));
  return {v.x * c + v.z * s, v.y, -v.x * s + v.z * c};
}

// `angle` moved by whole turns to be nearest `reference` (degrees).
float unwrap_near(float angle, float reference) {
  return angle + 360.0f * std::round((reference - angle) / 360.0f);
}

glm::vec3 mean_hips(const Scene& scene) {
  glm::vec3 sum(0.0f);
  int n = 0;
  for (const Avatar& av : scene.avatars) {
    const int hips = hips_joint(av);
    if (hips < 0) continue;
    sum += av.joint_position(static_cast<std::size_t>(hips));
    ++n;
  }
  return n ? sum / static_cast<float>(n) : sum;
}

// A hand and what hangs below it: `below` marks the joints (depth-first order: descendants
// follow their parent; reused, so following a hand every frame allocates nothing), lo/hi
// the box around them and their end sites.
struct HandPart {
  glm::vec3 lo, hi;
};
HandPart hand_part(const Avatar& av, int hand, std::vector<char>& below) {
  const auto& joints = av.skeleton.joints;
  below.assign(joints.size(), 0);
  HandPart part{};
  below[static_cast<std::size_t>(hand)] = 1;
  part.lo = part.hi = av.joint_position(static_cast<std::size_t>(hand));
  for (std::size_t j = static_cast<std::size_t>(hand) + 1; j < joints.size(); ++j) {
    if (joints[j].parent < 0 || !below[static_cast<std::size_t>(joints[j].parent)]) continue;
    below[j] = 1;
    part.lo = glm::min(part.lo, av.joint_position(j));
    part.hi = glm::max(part.hi, av.joint_position(j));
  }
  for (std::size_t e = 0; e < av.skeleton.end_sites.size(); ++e) {
    if (!below[static_cast<std::size_t>(av.skeleton.end_sites[e].parent)]) continue;
    part.lo = glm::min(part.lo, av.pose.end_site_position[e] + av.offset);
    part.hi = glm::max(part.hi, av.pose.end_site_position[e] + av.offset);
  }
  return part;
}

// How much of the rest of the body stands between a camera looking along -d and the hand,
// inside the view cone: every other bone sampled, the samples in front counted.
int occluders(const Avatar& av, const std::vector<char>& below, const HandPart& part, int hand,
              const glm::vec3& d) {
  const auto& joints = av.skeleton.joints;
  const glm::vec3 centre = 0.5f * (part.lo + part.hi);
  const float radius = 0.5f * glm::length(part.hi - part.lo) * 1.15f + 1.0f;
  const float distance = 2.6f * radius;
  const float cone = std::cos(glm::radians(32.0f));
  const glm::vec3 eye = centre + d * distance;
  int count = 0;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const int parent = joints[j].parent;
    if (parent < 0 || below[j] || av.joints[j].hidden || static_cast<int>(j) == hand) continue;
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

float facing_yaw_deg(const Avatar& av, float fallback) {
  const int hips = hips_joint(av);
  if (hips < 0 || static_cast<std::size_t>(hips) >= av.pose.joint_global.size()) return fallback;
  const glm::vec3 forward =
      glm::mat3(av.pose.joint_global[static_cast<std::size_t>(hips)]) * glm::vec3(0, 0, 1);
  // Lying face up or down, the forward axis says little about where the actor faces.
  if (std::hypot(forward.x, forward.z) < 0.25f) return fallback;
  return glm::degrees(std::atan2(forward.x, forward.z));
}

float CameraRig::facing(const Scene& scene) const {
  if (settings_.camera_world || scene.avatars.empty()) return 0.0f;
  return facing_yaw_deg(selected_avatar(scene), last_facing_);
}

void CameraRig::frame_box_all(const Scene& scene) {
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

bool CameraRig::apply_hand(const Scene& scene, Side side) {
  const Avatar& av = selected_avatar(scene);
  const int hand = hand_joint(av, side);
  if (hand < 0) return false;
  const HandPart part = hand_part(av, hand, hand_scratch_);
  // Prefer the back of the hand seen from a little in front: in the T-pose the palm faces
  // down and the thumb points forward, so every finger and the thumb are apart on screen.
  // With the arms down that view can look through the thigh or the torso, so take the first
  // of a few directions whose line of sight no other bone comes near.
  const float yaw = facing(scene);
  const glm::mat3 r(av.pose.joint_global[static_cast<std::size_t>(hand)]);
  const glm::vec3 centre = 0.5f * (part.lo + part.hi);
  const glm::vec3 back = glm::normalize(r * glm::vec3(0.0f, 1.0f, 0.55f));
  glm::vec3 outward = centre - av.joint_position(0);
  outward.y = 0.0f;
  outward = glm::length(outward) > 1e-3f ? glm::normalize(outward) : yaw_rotate({1, 0, 0}, yaw);
  const glm::vec3 front = yaw_rotate({0.0f, 0.0f, 1.0f}, yaw), up(0.0f, 1.0f, 0.0f);
  const glm::vec3 candidates[] = {back, glm::normalize(back + outward),
                                  glm::normalize(outward + 0.6f * front + 0.3f * up),
                                  glm::normalize(front + 0.3f * outward + 0.3f * up),
                                  glm::normalize(outward - 0.6f * front + 0.3f * up)};
  glm::vec3 best = candidates[0];
  int best_count = 1 << 30;
  for (const glm::vec3& d : candidates) {
    const int c = occluders(av, hand_scratch_, part, hand, d);
    if (c < best_count) best = d, best_count = c;
    if (c == 0) break;
  }
  camera_.look_along(-best);
  camera_.frame_box(part.lo, part.hi, layout_.view_aspect(), 1.15f);
  // Followed from now on: the direction turns with the actor, the distance stays.
  hand_direction_ = yaw_rotate(-best, -yaw);
  base_distance_ = camera_.distance;
  return true;
}

void CameraRig::apply_preset(CameraPreset preset, const Scene& scene) {
  settings_.orbit.reset();  // the user's choice replaces the command line's --orbit
  place_preset(preset, scene);
}

void CameraRig::apply_orbit(const OrbitView& o) {
  camera_.set_angles(o.yaw_deg, o.pitch_deg);
  camera_.distance = o.distance;
  if (o.target) camera_.target = *o.target;
  free_ = true;
  follow_active_ = false;
}

void CameraRig::place_preset(CameraPreset preset, const Scene& scene) {
  settings_.camera = preset;
  free_ = false;
  zoom_ = 1.0f;
  follow_active_ = false;  // re-anchor the follow offset to the new view
  target_velocity_ = glm::vec3(0.0f);
  yaw_velocity_ = distance_velocity_ = 0.0f;
  if (scene.avatars.empty()) return;
  last_facing_ = facing(scene);
  if (is_hand(preset) &&
      apply_hand(scene, preset == CameraPreset::LeftHand ? Side::Left : Side::Right))
    return;
  float yaw = 0.0f, pitch = 0.0f;
  body_angles(is_hand(preset) ? CameraPreset::Front : preset, yaw, pitch);
  camera_.set_angles(yaw + last_facing_, pitch);
  frame_box_all(scene);
  anchor_offset_ = camera_.target - mean_hips(scene);
  base_distance_ = camera_.distance;
}

void CameraRig::frame_all(const Scene& scene) {
  settings_.orbit.reset();
  if (!free_ && !is_hand(settings_.camera)) {
    apply_preset(settings_.camera, scene);
    return;
  }
  frame_box_all(scene);
  free_ = true;
  follow_active_ = false;
}

bool CameraRig::aim(const Scene& scene, Aim& out) {
  if (scene.avatars.empty()) return false;
  const float now = facing(scene);
  if (std::abs(std::remainder(now - last_facing_, 360.0f)) > kTurnDeg) last_facing_ = now;
  out.distance = base_distance_ * zoom_;
  if (is_hand(settings_.camera)) {
    const Avatar& av = selected_avatar(scene);
    const int hand =
        hand_joint(av, settings_.camera == CameraPreset::LeftHand ? Side::Left : Side::Right);
    if (hand < 0) return false;
    const HandPart part = hand_part(av, hand, hand_scratch_);
    out.target = 0.5f * (part.lo + part.hi);
    const glm::vec3 to_eye = -yaw_rotate(hand_direction_, last_facing_);
    out.yaw = glm::degrees(std::atan2(to_eye.x, to_eye.z));
    out.pitch = glm::degrees(std::asin(std::clamp(to_eye.y, -1.0f, 1.0f)));
    return true;
  }
  body_angles(settings_.camera, out.yaw, out.pitch);
  out.yaw += last_facing_;
  out.target = mean_hips(scene) + anchor_offset_;
  return true;
}

bool CameraRig::scene_changed(const Scene& scene) {
  bool changed = seen_skeletons_.size() != scene.avatars.size();
  for (std::size_t a = 0; a < scene.avatars.size() && !changed; ++a)
    changed = seen_skeletons_[a] != scene.avatars[a].skeleton_version;
  if (!changed) return false;
  seen_skeletons_.resize(scene.avatars.size());  // grows only with new avatars
  for (std::size_t a = 0; a < scene.avatars.size(); ++a)
    seen_skeletons_[a] = scene.avatars[a].skeleton_version;
  return true;
}

void CameraRig::update(const Scene& scene, float dt) {
  if (scene.avatars.empty()) return;
  const bool changed = scene_changed(scene);
  if (pending_ || changed) {
    pending_ = false;
    place_preset(settings_.camera, scene);
    if (settings_.orbit) apply_orbit(*settings_.orbit);
    return;
  }
  Aim a;
  if (free_ || !aim(scene, a)) {
    update_follow_hips(scene);
    return;
  }
  dt = std::clamp(dt, 0.0f, 0.5f);
  const float omega = is_hand(settings_.camera) ? kHandOmega : kBodyOmega;
  damp_toward(camera_.target, target_velocity_, a.target, omega, dt);
  float yaw = camera_.yaw_deg;
  damp_toward(yaw, yaw_velocity_, unwrap_near(a.yaw, yaw), kYawOmega, dt);
  camera_.set_angles(std::remainder(yaw, 360.0f), a.pitch);
  damp_toward(camera_.distance, distance_velocity_, a.distance, omega, dt);
}

void CameraRig::orbit(float dx_px, float dy_px) {
  settings_.orbit.reset();
  camera_.rotate(dx_px, dy_px);
  free_ = true;
  follow_active_ = false;
}

void CameraRig::pan(float dx_px, float dy_px) {
  settings_.orbit.reset();
  camera_.pan(dx_px, dy_px, layout_.view_rect().w);
  free_ = true;
  follow_active_ = false;
}

void CameraRig::zoom(float wheel_steps) {
  settings_.orbit.reset();
  camera_.zoom(wheel_steps);
  if (!free_) zoom_ = std::clamp(zoom_ * std::pow(0.88f, wheel_steps), 0.01f, 100.0f);
}

std::optional<OrbitView> CameraRig::free_view() const {
  if (!free_) return std::nullopt;
  return OrbitView{camera_.yaw_deg, camera_.pitch_deg, camera_.distance, camera_.target};
}

std::string_view CameraRig::mode_name() const {
  if (free_) return settings_.follow_hips ? "free, follow hips" : "free";
  const bool world = settings_.camera_world;
  switch (settings_.camera) {
    case CameraPreset::Front:
      return world ? "front (world)" : "front";
    case CameraPreset::Side:
      return world ? "side (world)" : "side";
    case CameraPreset::Top:
      return world ? "top (world)" : "top";
    case CameraPreset::LeftHand:
      return world ? "left hand (world)" : "left hand";
    case CameraPreset::RightHand:
      return world ? "right hand (world)" : "right hand";
  }
  return "?";
}

void CameraRig::update_follow_hips(const Scene& scene) {
  if (!settings_.follow_hips) {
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
