// Procedural demo motion. Every bone's local rotation is built as a quaternion from
// axis-angle terms about the T-pose axes (x: actor's left, y: up, z: forward; no rest
// rotations, so local axes start aligned with these), then written as Euler angles in the
// layout's order. Every term is periodic in the clip length, so the clip loops seamlessly.
#include "stream/model/demo_clip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>

namespace mocap {
namespace {

constexpr float kTwoPi = glm::two_pi<float>();
const glm::vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);
// Both palms face down in the T-pose.
const glm::vec3 kPalmNormal(0, -1, 0);

glm::quat aa(const glm::vec3& axis, float degrees) {
  return glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
}

// A smooth pulse: sin^2 over the positive half of the cycle, 0 over the other (C1).
float half_bump(float cycles) {
  const float s = std::sin(kTwoPi * cycles);
  return s > 0.0f ? s * s : 0.0f;
}

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// 0.5 - 0.5 cos: 0 at phase 0, 1 half a cycle later.
float raised_cos(float cycles) {
  return 0.5f - 0.5f * std::cos(kTwoPi * cycles);
}

// Whole cycles of a motion of about `period_seconds` in a clip of `seconds`: at least 1.
float cycles_in(double seconds, double period_seconds) {
  return static_cast<float>(std::max(1.0, std::round(seconds / period_seconds)));
}

// The direction a bone points in the T-pose: toward its child (or end site).
glm::vec3 bone_direction(std::size_t bone) {
  const auto& bones = neuron_bones();
  if (bones[bone].has_end_site) return glm::normalize(bones[bone].end_offset);
  for (std::size_t c = bone + 1; c < kNeuronBoneCount; ++c)
    if (bones[c].parent == static_cast<int>(bone)) return glm::normalize(bones[c].offset);
  return kY;
}

// Rotating about dir x palm-normal by a positive angle turns the bone toward the palm.
glm::vec3 curl_axis(std::size_t bone) {
  return glm::normalize(glm::cross(bone_direction(bone), kPalmNormal));
}

struct Hand {
  std::size_t hand, thumb1, in_index;  // in_index: first of four 4-bone finger chains
  float side;                          // -1 right (bones along -x), +1 left
};
constexpr Hand kRightHand{16, 17, 20, -1.0f};
constexpr Hand kLeftHand{39, 40, 43, 1.0f};

// The motion at time t: local rotation of every bone and the Hips position.
struct Sample {
  std::array<glm::quat, kNeuronBoneCount> rotation;
  glm::vec3 hips;
};

struct Rhythm {
  float step, breath, look, fingers, wave;  // whole cycles per clip
};

void pose_fingers(const Hand& h, float u, const Rhythm& r, float calm, Sample& s) {
  // A curl wave runs across index, middle, ring, pinky; the thumb opposes on its own phase.
  for (int k = 0; k < 4; ++k) {
    const std::size_t base = h.in_index + 4 * static_cast<std::size_t>(k);
    const float c =
        calm * raised_cos(r.fingers * u - 0.12f * static_cast<float>(k)) + (1.0f - calm) * 0.15f;
    // Fingers fan out when open: index toward the thumb side (+z), pinky away.
    const float spread = (6.0f - 4.0f * static_cast<float>(k)) * (1.0f - c);
    s.rotation[base] = aa(curl_axis(base), (k >= 2 ? 4.0f : 1.0f) * c);  // palm cupping
    s.rotation[base + 1] = aa(kY, -h.side * spread) * aa(curl_axis(base + 1), 8.0f + 62.0f * c);
    s.rotation[base + 2] = aa(curl_axis(base + 2), 10.0f + 70.0f * c);
    s.rotation[base + 3] = aa(curl_axis(base + 3), 6.0f + 45.0f * c);
  }
  const float o = calm * raised_cos(r.fingers * u - 0.4f) + (1.0f - calm) * 0.1f;
  // Opposition: the thumb swings toward the pinky side (-z) and down across the palm.
  s.rotation[h.thumb1] = aa(kY, h.side * 22.0f * o) * aa(curl_axis(h.thumb1), 5.0f + 20.0f * o);
  s.rotation[h.thumb1 + 1] = aa(curl_axis(h.thumb1 + 1), 8.0f + 30.0f * o);
  s.rotation[h.thumb1 + 2] = aa(curl_axis(h.thumb1 + 2), 8.0f + 45.0f * o);
}

Sample sample_at(float u, const Rhythm& r) {
  Sample s;
  s.rotation.fill(glm::quat(1, 0, 0, 0));

  // Walk in place: the right knee rises in the first half of each step cycle, the left in
  // the second; weight shifts over the standing leg.
  const float ps = r.step * u;
  const float sway = std::sin(kTwoPi * ps);  // > 0 while the right leg is up
  const float lift_right = half_bump(ps), lift_left = half_bump(ps + 0.5f);
  const float shift = 2.0f * sway;                     // cm toward the standing (left, +x) leg
  const float yaw = 3.0f * sway, roll = -1.5f * sway;  // pelvis turns and hikes a little
  s.hips = glm::vec3(shift, 97.8f + 0.4f * (lift_right + lift_left), 0.0f);
  s.rotation[0] = aa(kY, yaw) * aa(kZ, roll);
  // Legs: undo the pelvis yaw/roll and keep the standing foot under its hip.
  const float lean = -glm::degrees(std::asin(shift / 96.0f));
  const float legs[2] = {lift_right, lift_left};
  for (int leg = 0; leg < 2; ++leg) {
    const std::size_t up = leg == 0 ? 1 : 4;
    const float lift = legs[leg];
    // Hip flexion is -X (the foot goes forward), the knee bends with +X, and the ankle
    // keeps the foot nearly flat (toes 8 degrees down at the top of the step).
    s.rotation[up] = aa(kZ, lean - roll) * aa(kY, -yaw) * aa(kX, -2.0f - 32.0f * lift);
    // Soft knees: a little flex with the breath, so a standing leg's sensors are never dead
    // still (the viewer's sensor health check flags a constant sensor as frozen).
    const float soft = 0.4f * std::sin(kTwoPi * r.breath * u + 1.3f * static_cast<float>(leg));
    s.rotation[up + 1] = aa(kX, 4.0f + 58.0f * lift + soft);
    s.rotation[up + 2] = aa(kX, -2.0f - 18.0f * lift - 0.5f * soft);
  }

  // Breathing and a counter-turn of the chest against the pelvis.
  const float breath = std::sin(kTwoPi * r.breath * u);
  s.rotation[7] = aa(kX, 2.0f + 0.5f * breath);
  s.rotation[8] = aa(kY, -1.5f * sway) * aa(kX, -0.6f * breath);
  s.rotation[9] = aa(kY, -1.5f * sway) * aa(kX, -0.8f * breath);
  s.rotation[10] = aa(kX, -0.6f * breath);
  // Head: one slow look around per loop, a gentle nod and tilt.
  const float look = std::sin(kTwoPi * r.look * u);
  const float nod = 3.0f + 6.0f * std::sin(kTwoPi * 2.0f * r.look * u + 0.7f);
  const float tilt = 4.0f * std::sin(kTwoPi * 2.0f * r.look * u);
  s.rotation[11] = aa(kY, 10.0f * look) * aa(kX, 0.4f * nod);
  s.rotation[12] = aa(kY, 18.0f * look) * aa(kX, 0.6f * nod) * aa(kZ, tilt);
  // Shoulders rise a little on each breath (the right one rises with -Z, the left with +Z).
  const float shrug = 1.5f * (breath + 1.0f) * 0.5f;
  s.rotation[13] = aa(kZ, -shrug);
  s.rotation[36] = aa(kZ, shrug);

  // Arms hang (80 degrees down from the T-pose) and swing against the legs: the right arm
  // comes forward (-X) while the left leg is up.
  const float forward_right = -12.0f * sway + 4.0f, forward_left = 12.0f * sway + 4.0f;
  const glm::quat arm_right = aa(kX, -forward_right) * aa(kZ, 80.0f);
  const glm::quat arm_left = aa(kX, -forward_left) * aa(kZ, -80.0f);
  // Elbows bend the forearm forward: +Y on the right, -Y on the left.
  const glm::quat fore_right = aa(kY, 20.0f + 0.6f * forward_right);
  const glm::quat fore_left = aa(kY, -(20.0f + 0.6f * forward_left));
  // Wrists flex a little with the swing: a real sensor never holds perfectly still, and a
  // constant one is what the viewer's sensor health check flags as frozen.
  const glm::quat wrist_right = aa(curl_axis(16), 10.0f - 5.0f * sway);
  const glm::quat wrist_left = aa(curl_axis(39), 10.0f + 5.0f * sway);

  // The wave: the right upper arm rolls so the elbow bends upward, rises to the side, and
  // the forearm sways in the frontal plane with the palm facing forward.
  const float w = smoothstep(0.15f, 0.33f, u) * (1.0f - smoothstep(0.67f, 0.85f, u));
  const float wave_phase = kTwoPi * r.wave * u;
  const glm::quat wave_arm =
      aa(kY, 25.0f) * aa(kZ, -15.0f + 3.0f * std::sin(wave_phase)) * aa(kX, -80.0f);
  const glm::quat wave_fore = aa(kY, 95.0f + 20.0f * std::sin(wave_phase));
  const glm::quat wave_wrist = aa(curl_axis(16), -10.0f + 6.0f * std::sin(wave_phase + 1.0f));
  s.rotation[14] = glm::slerp(arm_right, wave_arm, w);
  s.rotation[15] = glm::slerp(fore_right, wave_fore, w);
  s.rotation[16] = glm::slerp(wrist_right, wave_wrist, w);
  s.rotation[37] = arm_left;
  s.rotation[38] = fore_left;
  s.rotation[39] = wrist_left;

  // The waving hand opens: its fingers move less and stay nearly straight.
  pose_fingers(kRightHand, u, r, 1.0f - 0.7f * w, s);
  pose_fingers(kLeftHand, u, r, 1.0f, s);
  return s;
}

float round4(float v) {
  return std::round(v * 10000.0f) / 10000.0f;
}

}  // namespace

Clip make_demo_clip(double seconds, double fps, const StreamLayout& layout) {
  if (!(fps > 0.0) || !std::isfinite(fps)) fps = 60.0;
  if (!(seconds > 0.0) || !std::isfinite(seconds)) seconds = 10.0;
  Clip clip;
  clip.skeleton = neuron_skeleton(layout);
  clip.frame_time = 1.0 / fps;
  clip.frame_count =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(seconds * fps)));
  clip.values.assign(clip.frame_count * clip.skeleton.values_per_frame, 0.0f);
  const Rhythm rhythm{cycles_in(seconds, 2.0), cycles_in(seconds, 4.0), 1.0f,
                      cycles_in(seconds, 2.5), cycles_in(seconds, 0.7)};
  const int first = layout.reference ? 1 : 0;
  std::array<glm::vec3, kNeuronBoneCount> previous{};  // angles of the previous frame
  for (std::size_t f = 0; f < clip.frame_count; ++f) {
    // Periodic in `seconds`: frame_count frames span exactly one loop.
    const float u =
        static_cast<float>(static_cast<double>(f) / static_cast<double>(clip.frame_count));
    const Sample s = sample_at(u, rhythm);
    const std::span<float> values = clip.frame(f);
    for (std::size_t b = 0; b < kNeuronBoneCount; ++b) {
      const Joint& joint = clip.skeleton.joints[static_cast<std::size_t>(first) + b];
      const glm::vec3 angles =
          matrix_to_euler_near(layout.order, glm::mat3_cast(s.rotation[b]), previous[b]);
      previous[b] = angles;
      const glm::vec3 position = b == 0 ? s.hips : joint.offset;
      int r = 0;
      for (std::size_t k = 0; k < joint.channels.size(); ++k) {
        const Channel c = joint.channels[k];
        values[joint.first_value + k] =
            round4(is_rotation(c) ? angles[r++] : position[static_cast<int>(axis_of(c))]);
      }
    }
  }
  return clip;
}

}  // namespace mocap
