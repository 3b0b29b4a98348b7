// The demo clip checked through forward kinematics: it is a Neuron clip that stands on the
// ground, keeps its hands out of its torso, moves every finger toward the palm (never
// backward), stays within joint limits and loops without a seam.
#include <doctest/doctest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <glm/glm.hpp>
#include <sstream>
#include <vector>

#include "assets/embedded_assets.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/model/demo_clip.h"
#include "stream/model/interpolation.h"
#include "stream/model/pose.h"

using namespace mocap;

namespace {

struct ClipPoses {
  Clip clip;
  std::vector<Pose> poses;
  explicit ClipPoses(Clip c) : clip(std::move(c)) {
    poses.assign(clip.frame_count, Pose(clip.skeleton));
    for (std::size_t f = 0; f < clip.frame_count; ++f)
      evaluate_pose(clip.skeleton, clip.frame(f), poses[f]);
  }
};

const ClipPoses& demo() {
  static const ClipPoses d(make_demo_clip(8.0, 60.0));
  return d;
}

// End site index of the end site under `joint`.
std::size_t end_site_of(const Skeleton& s, int joint) {
  for (std::size_t e = 0; e < s.end_sites.size(); ++e)
    if (s.end_sites[e].parent == joint) return e;
  FAIL("no end site under joint " << joint);
  return 0;
}

float distance_to_segment(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 ab = b - a;
  const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
  return glm::length(p - (a + t * ab));
}

// Finger tips of a hand: thumb, index, middle, ring, pinky (their last bones).
constexpr int kRightTips[5] = {19, 23, 27, 31, 35};
constexpr int kLeftTips[5] = {42, 46, 50, 54, 58};

}  // namespace

TEST_CASE("the demo clip is a 354-value Axis Neuron YXZ clip of the asked length") {
  const Clip& clip = demo().clip;
  CHECK(clip.frame_count == 480);
  CHECK(clip.frame_time == doctest::Approx(1.0 / 60.0));
  CHECK(clip.skeleton.values_per_frame == 354);
  const auto match = recognize_neuron(clip.skeleton);
  REQUIRE(match.has_value());
  CHECK(match->layout == kDemoLayout);
  const Clip small =
      make_demo_clip(2.0, 30.0, {NeuronVariant::AxisStudio, false, true, EulerOrder::ZXY});
  CHECK(small.frame_count == 60);
  CHECK(small.skeleton.values_per_frame == 186);
  CHECK(recognize_neuron(small.skeleton)->layout.variant == NeuronVariant::AxisStudio);
  CHECK(std::all_of(clip.values.begin(), clip.values.end(),
                    [](float v) { return std::isfinite(v); }));
}

TEST_CASE("no joint sinks below the ground and a foot is always on it") {
  const ClipPoses& d = demo();
  const Skeleton& s = d.clip.skeleton;
  const std::size_t toe_r = end_site_of(s, 3), toe_l = end_site_of(s, 6);
  float lowest = 1e9f, highest_standing = 0.0f, highest_lift = 0.0f;
  for (const Pose& pose : d.poses) {
    for (std::size_t j = 0; j < s.joints.size(); ++j)
      lowest = std::min(lowest, pose.joint_position(j).y);
    for (const glm::vec3& e : pose.end_site_position) lowest = std::min(lowest, e.y);
    const float foot_r = std::min(pose.joint_position(3).y, pose.end_site_position[toe_r].y);
    const float foot_l = std::min(pose.joint_position(6).y, pose.end_site_position[toe_l].y);
    highest_standing = std::max(highest_standing, std::min(foot_r, foot_l));
    highest_lift = std::max(highest_lift, std::max(foot_r, foot_l));
  }
  MESSAGE("lowest point " << lowest << " cm, standing foot at most " << highest_standing
                          << " cm, lifted foot up to " << highest_lift << " cm");
  CHECK(lowest >= -1.0f);
  CHECK(highest_standing < 2.0f);  // one foot stays on the ground (y = 0, as Axis Neuron puts it)
  CHECK(highest_lift > 8.0f);      // and the other one really steps
}

TEST_CASE("a foot on the ground stays where it is (no skating)") {
  const ClipPoses& d = demo();
  for (int foot : {3, 6}) {
    CAPTURE(foot);
    glm::vec3 lo(1e9f), hi(-1e9f);
    int down = 0;
    for (const Pose& pose : d.poses) {
      const glm::vec3 p = pose.joint_position(foot);
      if (p.y > 2.5f) continue;  // the ankle of a flat foot is 1.8 cm above the toes' floor
      ++down;
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    CHECK(down > 100);
    CHECK(hi.x - lo.x < 2.0f);
    CHECK(hi.z - lo.z < 2.0f);
  }
}

TEST_CASE("hands and fingers never enter the torso") {
  const ClipPoses& d = demo();
  const Skeleton& s = d.clip.skeleton;
  const int torso[] = {0, 7, 8, 9, 10, 11};  // Hips .. Neck
  float closest = 1e9f;
  for (const Pose& pose : d.poses) {
    std::vector<glm::vec3> points;
    for (int j : {16, 39}) points.push_back(pose.joint_position(j));
    for (std::size_t e = 0; e < s.end_sites.size(); ++e) {
      const int p = s.end_sites[e].parent;
      if (p >= 13 && p != 36) points.push_back(pose.end_site_position[e]);  // finger tips
    }
    for (const glm::vec3& p : points)
      for (int k = 0; k + 1 < 6; ++k)
        closest = std::min(closest, distance_to_segment(p, pose.joint_position(torso[k]),
                                                        pose.joint_position(torso[k + 1])));
  }
  MESSAGE("closest hand point to the spine: " << closest << " cm");
  CHECK(closest > 13.0f);
}

TEST_CASE("every finger moves, and every fingertip moves toward its palm, never backward") {
  const ClipPoses& d = demo();
  const Skeleton& s = d.clip.skeleton;
  Pose rest(s);
  evaluate_pose(s, {}, rest);
  for (int side = 0; side < 2; ++side) {
    const int hand = side == 0 ? 16 : 39;
    const int* tips = side == 0 ? kRightTips : kLeftTips;
    for (int f = 0; f < 5; ++f) {
      CAPTURE(hand);
      CAPTURE(tips[f]);
      const std::size_t e = end_site_of(s, tips[f]);
      // In the hand's own frame the palm faces -y for both hands (T-pose palms down).
      const glm::vec3 rest_local = glm::vec3(glm::inverse(rest.joint_global[hand]) *
                                             glm::vec4(rest.end_site_position[e], 1.0f));
      float min_dist = 1e9f, max_dist = 0.0f, most_back = -1e9f, most_palm = 1e9f;
      for (const Pose& pose : d.poses) {
        const glm::vec3 local = glm::vec3(glm::inverse(pose.joint_global[hand]) *
                                          glm::vec4(pose.end_site_position[e], 1.0f));
        const float dist = glm::length(local);
        min_dist = std::min(min_dist, dist);
        max_dist = std::max(max_dist, dist);
        most_back = std::max(most_back, local.y - rest_local.y);
        most_palm = std::min(most_palm, local.y - rest_local.y);
      }
      MESSAGE("tip-to-wrist " << min_dist << ".." << max_dist << " cm, toward palm up to "
                              << -most_palm << " cm, backward at most " << most_back << " cm");
      CHECK(max_dist - min_dist > (f == 0 ? 0.8f : 1.5f));
      CHECK(most_palm < -2.0f);  // curls into the palm
      CHECK(most_back < 0.2f);   // never bends toward the back of the hand
    }
  }
}

TEST_CASE("joint angles stay within anatomical limits and every finger joint moves") {
  const ClipPoses& d = demo();
  const Skeleton& s = d.clip.skeleton;
  // Knees only bend backward (+X), elbows only forward (right +Y, left -Y), little else.
  std::vector<float> lo(s.joints.size(), 1e9f), hi(s.joints.size(), -1e9f);
  for (std::size_t f = 0; f < d.clip.frame_count; ++f) {
    const auto values = d.clip.frame(f);
    for (std::size_t j = 1; j < s.joints.size(); ++j) {
      const glm::quat q = joint_rotation(s.joints[j], values);
      const float angle = glm::degrees(glm::angle(q));
      lo[j] = std::min(lo[j], angle);
      hi[j] = std::max(hi[j], angle);
      CAPTURE(s.joints[j].name);
      if (j == 2 || j == 5) {
        const glm::vec3 e = matrix_to_euler(EulerOrder::XYZ, glm::mat3_cast(q));
        CHECK(e[0] >= 0.0f);
        CHECK(e[0] <= 100.0f);
      }
      if (j == 15 || j == 38) {
        const float flex = values[s.joints[j].first_value + 3];  // Yrotation
        CHECK((j == 15 ? flex : -flex) >= 0.0f);
        CHECK(std::abs(flex) <= 145.0f);
      }
      if (is_finger_bone(j)) CHECK(angle <= 100.0f);
      if (j == 12) CHECK(angle <= 45.0f);
    }
  }
  for (std::size_t j = 0; j < kNeuronBoneCount; ++j) {
    if (!is_finger_bone(j) || !has_sensor(neuron_bones()[j])) continue;
    CAPTURE(s.joints[j].name);
    CHECK(hi[j] - lo[j] > 10.0f);
  }
}

TEST_CASE("the loop has no seam: last frame to first is an ordinary step") {
  const ClipPoses& d = demo();
  const Clip& clip = d.clip;
  const std::size_t n = clip.frame_count, joints = clip.skeleton.joints.size();
  auto pose_step = [&](const Pose& a, const Pose& b) {
    float m = 0;
    for (std::size_t j = 0; j < joints; ++j)
      m = std::max(m, glm::length(a.joint_position(j) - b.joint_position(j)));
    return m;
  };
  auto value_step = [&](std::size_t fa, std::size_t fb) {
    float m = 0;
    for (std::size_t i = 0; i < clip.skeleton.values_per_frame; ++i)
      m = std::max(m, std::abs(clip.frame(fa)[i] - clip.frame(fb)[i]));
    return m;
  };
  float max_pose_step = 0, max_value_step = 0;
  for (std::size_t f = 0; f + 1 < n; ++f) {
    max_pose_step = std::max(max_pose_step, pose_step(d.poses[f], d.poses[f + 1]));
    max_value_step = std::max(max_value_step, value_step(f, f + 1));
  }
  const float seam_pose = pose_step(d.poses[n - 1], d.poses[0]);
  const float seam_value = value_step(n - 1, 0);
  MESSAGE("largest step " << max_pose_step << " cm / " << max_value_step << " (values); seam "
                          << seam_pose << " cm / " << seam_value);
  CHECK(seam_pose <= 1.2f * max_pose_step);
  CHECK(seam_value <= 1.2f * max_value_step);
  CHECK(max_pose_step < 5.0f);  // under 3 m/s: nothing teleports between frames
}

TEST_CASE("assets/demo.bvh is embedded and is exactly what the generator writes") {
  const std::string_view embedded = assets::source("demo.bvh");
  REQUIRE_FALSE(embedded.empty());
  CHECK(assets::source("no-such-file.bvh").empty());
  std::ostringstream regenerated;
  write_bvh(make_demo_clip(8.0, 60.0), regenerated);
  const Clip clip = read_bvh(embedded, "demo.bvh");
  CHECK(clip.frame_count == 480);
#ifndef _WIN32
  // If this fails, the generator changed: run mocap-make-demo-clip assets/demo.bvh.
  CHECK(regenerated.str() == embedded);
  CHECK(clip.values == demo().clip.values);
#else
  // The file was written with glibc's sin/cos/asin; MinGW's differ in the last bits, which
  // turns the written 4th decimal of a few values (the demo sender uses the embedded file on
  // both systems, so the demo is the same). Every value within one unit of that decimal.
  const Clip again = read_bvh(regenerated.str(), "regenerated demo.bvh");
  REQUIRE(again.values.size() == clip.values.size());
  std::size_t differ = 0, beyond = 0;
  float worst = 0.0f;
  for (std::size_t i = 0; i < clip.values.size(); ++i) {
    const float d = std::abs(again.values[i] - clip.values[i]);
    // 1e-4 as two floats near the value hold it (98.1903f - 98.1902f is 1.068e-4f).
    beyond += d > 1e-4f + 2.0f * std::abs(clip.values[i]) * FLT_EPSILON;
    differ += d > 0.0f;
    worst = std::max(worst, d);
  }
  MESSAGE(differ << " of " << clip.values.size() << " values differ, at most by " << worst);
  CHECK(beyond == 0);
#endif
  CHECK(embedded.size() < 1'500'000u);
}

TEST_CASE("the demo in any layout and rotation order is the same motion") {
  const ClipPoses& d = demo();
  for (EulerOrder order : kAllEulerOrders) {
    for (const StreamLayout layout :
         {StreamLayout{NeuronVariant::AxisNeuron, false, false, order},
          StreamLayout{NeuronVariant::AxisNeuron, true, true, order},
          StreamLayout{NeuronVariant::AxisStudio, true, false, order}}) {
      CAPTURE(to_string(order));
      CAPTURE(describe(layout));
      const Clip other = make_demo_clip(8.0, 60.0, layout);
      REQUIRE(other.frame_count == d.clip.frame_count);
      Pose pose(other.skeleton);
      const std::size_t first = layout.reference ? 1 : 0;
      float worst = 0;
      for (std::size_t f = 0; f < other.frame_count; f += 7) {
        evaluate_pose(other.skeleton, other.frame(f), pose);
        for (std::size_t b = 0; b < kNeuronBoneCount; ++b)
          worst = std::max(
              worst, glm::length(pose.joint_position(first + b) - d.poses[f].joint_position(b)));
      }
      // cm: only the 4-decimal rounding differs. Axis Studio hangs the shoulders one spine
      // bone lower, so the breathing of that bone does not reach its arms.
      CHECK(worst < (layout.variant == NeuronVariant::AxisNeuron ? 0.05f : 1.5f));
    }
  }
}
