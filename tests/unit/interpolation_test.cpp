// matrix_to_euler round trips, slerped in-between frames, nearest mode, root in place.
#include <doctest/doctest.h>

#include <algorithm>
#include <glm/gtc/quaternion.hpp>
#include <random>
#include <vector>

#include "stream/bvh/bvh_reader.h"
#include "stream/model/euler.h"
#include "stream/model/interpolation.h"
#include "stream/model/neuron_skeleton.h"
#include "test_support.h"

using namespace mocap;

namespace {
float max_diff(const glm::mat3& a, const glm::mat3& b) {
  float d = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}
}  // namespace

TEST_CASE("matrix_to_euler round-trips euler_to_matrix for all six orders") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> outer(-179.0f, 179.0f), middle(-89.0f, 89.0f);
  for (EulerOrder order : kAllEulerOrders) {
    CAPTURE(to_string(order));
    for (int n = 0; n < 500; ++n) {
      const float a = outer(rng), b = middle(rng), c = outer(rng);
      const glm::vec3 e = matrix_to_euler(order, euler_to_matrix(order, a, b, c));
      CHECK(e[0] == doctest::Approx(a).epsilon(1e-3));
      CHECK(e[1] == doctest::Approx(b).epsilon(1e-3));
      CHECK(e[2] == doctest::Approx(c).epsilon(1e-3));
    }
    // At gimbal lock the angles are not unique, but the matrix must come back.
    for (float b : {90.0f, -90.0f}) {
      const glm::mat3 m = euler_to_matrix(order, 30.0f, b, -50.0f);
      const glm::vec3 e = matrix_to_euler(order, m);
      CHECK(max_diff(euler_to_matrix(order, e[0], e[1], e[2]), m) < 1e-4f);
    }
  }
}

TEST_CASE("linear interpolation slerps each joint - a wrap from 179 to -179 stays short") {
  Skeleton s;
  s.add_joint("Root", -1, {0, 0, 0},
              {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Yrotation,
               Channel::Xrotation, Channel::Zrotation});
  s.add_joint("Arm", 0, {10, 0, 0}, {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
  s.end_sites.push_back({1, {10, 0, 0}});
  const std::vector<float> a = {0, 100, 0, 179, 0, 0, 0, 0, 0};
  const std::vector<float> b = {10, 110, -4, -179, 0, 0, 90, 0, 0};
  std::vector<float> out(9);
  interpolate_frame(s, a, b, 0.5f, InterpolationMode::Linear, out);
  CHECK(out[0] == doctest::Approx(5));
  CHECK(out[1] == doctest::Approx(105));
  CHECK(out[2] == doctest::Approx(-2));
  // Yaw halfway along the 2-degree short arc through 180, not 0 through the long way.
  CHECK(std::abs(std::abs(out[3]) - 180.0f) < 1e-3f);
  CHECK(out[6] == doctest::Approx(45));  // Zrotation 0 -> 90 halfway
  CHECK(std::abs(out[7]) < 1e-3f);

  // Slerp of a two-axis rotation is not the lerp of its angles: check against glm directly.
  const std::vector<float> c = {0, 0, 0, 0, 0, 0, 80, 70, 10};
  interpolate_frame(s, a, c, 0.3f, InterpolationMode::Linear, out);
  const glm::quat qa = joint_rotation(s.joints[1], a), qc = joint_rotation(s.joints[1], c);
  const glm::quat expected = glm::slerp(qa, qc, 0.3f);
  CHECK(max_diff(glm::mat3_cast(joint_rotation(s.joints[1], out)), glm::mat3_cast(expected)) <
        1e-4f);

  interpolate_frame(s, a, b, 0.49f, InterpolationMode::Nearest, out);
  CHECK(out == a);
  interpolate_frame(s, a, b, 0.5f, InterpolationMode::Nearest, out);
  CHECK(out == b);
  interpolate_frame(s, a, b, 0.0f, InterpolationMode::Linear, out);
  for (std::size_t i = 0; i < out.size(); ++i) CHECK(out[i] == doctest::Approx(a[i]).epsilon(1e-4));
  CHECK(parse_interpolation_mode("linear") == InterpolationMode::Linear);
  CHECK_FALSE(parse_interpolation_mode("cubic").has_value());
}

TEST_CASE("interpolated angles keep the file's winding beyond 180 degrees") {
  Skeleton s;
  s.add_joint("Root", -1, {0, 0, 0}, {Channel::Yrotation, Channel::Xrotation, Channel::Zrotation});
  const std::vector<float> a = {350, 0, 0}, b = {370, 0, 0};
  std::vector<float> out(3);
  interpolate_frame(s, a, b, 0.5f, InterpolationMode::Linear, out);
  CHECK(out[0] == doctest::Approx(360));
  CHECK(std::abs(out[1]) < 1e-3f);
}

TEST_CASE("root in place zeroes the root's X and Z, keeps its height - the pose follows") {
  const Skeleton s = neuron_skeleton({NeuronVariant::AxisNeuron, true, false, EulerOrder::YXZ});
  std::vector<float> a(s.values_per_frame, 0.0f), b(s.values_per_frame, 0.0f);
  for (std::size_t j = 1; j < s.joints.size(); ++j)
    for (int k = 0; k < 3; ++k)
      a[s.joints[j].first_value + k] = b[s.joints[j].first_value + k] = s.joints[j].offset[k];
  a[0] = 40;
  a[1] = 100;
  a[2] = 150;
  b[0] = 42;
  b[1] = 102;
  b[2] = 152;
  std::vector<float> scratch(s.values_per_frame);
  Pose pose(s);
  interpolate_pose(s, a, b, 0.5f, InterpolationMode::Linear, false, scratch, pose);
  CHECK(pose.joint_position(0).x == doctest::Approx(41));
  CHECK(pose.joint_position(0).z == doctest::Approx(151));
  interpolate_pose(s, a, b, 0.5f, InterpolationMode::Linear, true, scratch, pose);
  CHECK(pose.joint_position(0).x == doctest::Approx(0));
  CHECK(pose.joint_position(0).y == doctest::Approx(101));
  CHECK(pose.joint_position(0).z == doctest::Approx(0));
  CHECK(pose.joint_position(2).y == doctest::Approx(101 - 48));  // the leg follows
}

TEST_CASE("clip_pose_at follows the clock, blending the last frame back to the first") {
  Skeleton s;
  s.add_joint("Root", -1, {0, 0, 0}, {Channel::Xposition, Channel::Yposition, Channel::Zposition});
  Clip clip;
  clip.skeleton = s;
  clip.frame_count = 4;
  clip.frame_time = 0.1;
  clip.values = {0, 0, 0, 10, 0, 0, 20, 0, 0, 30, 0, 0};
  PlaybackClock clock(clip.frame_count, clip.frame_time);
  std::vector<float> scratch(3);
  Pose pose(s);
  clock.seek_time(0.15);
  clip_pose_at(clip, clock, InterpolationMode::Linear, false, scratch, pose);
  CHECK(pose.joint_position(0).x == doctest::Approx(15));
  clock.seek_frame(3);
  clock.play();
  clock.advance(0.05);  // half way from the last frame back to the first (looping)
  clip_pose_at(clip, clock, InterpolationMode::Linear, false, scratch, pose);
  CHECK(pose.joint_position(0).x == doctest::Approx(15));
  clip_pose_at(clip, clock, InterpolationMode::Nearest, false, scratch, pose);
  CHECK(pose.joint_position(0).x == doctest::Approx(0));
}
