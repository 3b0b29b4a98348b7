// Rotation orders and forward kinematics, checked against an independent construction:
// quaternions from axis-angle, composed by hand.
#include <doctest/doctest.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <stdexcept>

#include "stream/model/euler.h"
#include "stream/model/pose.h"

using namespace mocap;

namespace {
glm::quat axis_angle(char axis, float deg) {
  const glm::vec3 a = axis == 'X' ? glm::vec3(1, 0, 0) : axis == 'Y' ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
  return glm::angleAxis(glm::radians(deg), a);
}
void check_close(const glm::mat3& a, const glm::mat3& b) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) CHECK(a[c][r] == doctest::Approx(b[c][r]).epsilon(1e-5));
}
}  // namespace

TEST_CASE("every Euler order composes its channels intrinsically in listed order") {
  const float angles[3] = {37.0f, -81.0f, 122.0f};
  for (EulerOrder order : kAllEulerOrders) {
    CAPTURE(to_string(order));
    const std::string_view name = to_string(order);
    const glm::quat q = axis_angle(name[0], angles[0]) * axis_angle(name[1], angles[1]) *
                        axis_angle(name[2], angles[2]);
    check_close(euler_to_matrix(order, angles[0], angles[1], angles[2]), glm::mat3_cast(q));
  }
}

TEST_CASE("single-axis rotations are right-handed") {
  // +90 degrees about Z takes +X to +Y; about X takes +Y to +Z; about Y takes +Z to +X.
  auto apply = [](Axis a, glm::vec3 v) { return axis_rotation(a, 90.0f) * v; };
  const glm::vec3 zx = apply(Axis::Z, {1, 0, 0}), xy = apply(Axis::X, {0, 1, 0}),
                  yz = apply(Axis::Y, {0, 0, 1});
  CHECK(zx.y == doctest::Approx(1.0f));
  CHECK(xy.z == doctest::Approx(1.0f));
  CHECK(yz.x == doctest::Approx(1.0f));
}

TEST_CASE("euler order names parse case-insensitively and reject the rest") {
  CHECK(parse_euler_order("yxz") == EulerOrder::YXZ);
  CHECK(parse_euler_order("ZYX") == EulerOrder::ZYX);
  CHECK_FALSE(parse_euler_order("XXY").has_value());
  CHECK_FALSE(parse_euler_order("XY").has_value());
  CHECK(order_of(Axis::Z, Axis::X, Axis::Y) == EulerOrder::ZXY);
}

TEST_CASE("position channels replace the OFFSET, rotations follow") {
  Skeleton s;
  s.add_joint("Root", -1, {0, 100, 0},
              {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Yrotation,
               Channel::Xrotation, Channel::Zrotation});
  s.add_joint("Child", 0, {10, 0, 0}, {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
  s.end_sites.push_back({1, {0, 5, 0}});
  const float values[] = {1, 2, 3, 90, 0, 0, 0, 0, 0};
  Pose pose(s);
  evaluate_pose(s, values, pose);
  // Root at exactly (1,2,3): the OFFSET (0,100,0) is replaced, not added to.
  CHECK(pose.joint_position(0).x == doctest::Approx(1));
  CHECK(pose.joint_position(0).y == doctest::Approx(2));
  CHECK(pose.joint_position(0).z == doctest::Approx(3));
  // The root's 90 degrees about Y takes the child's +X offset to -Z.
  CHECK(pose.joint_position(1).x == doctest::Approx(1));
  CHECK(pose.joint_position(1).z == doctest::Approx(3 - 10));
  CHECK(pose.end_site_position[0].y == doctest::Approx(2 + 5));
}

TEST_CASE("evaluate_pose refuses values or a pose that do not fit the skeleton") {
  Skeleton s;
  s.add_joint("Root", -1, {0, 0, 0}, {Channel::Xposition, Channel::Yposition, Channel::Zposition});
  s.add_joint("Child", 0, {1, 0, 0}, {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
  Pose pose(s);
  const float six[] = {0, 0, 0, 0, 0, 0};
  CHECK_NOTHROW(evaluate_pose(s, six, pose));
  CHECK_NOTHROW(evaluate_pose(s, {}, pose));  // the rest pose
  CHECK_THROWS_AS(evaluate_pose(s, std::span<const float>(six, 5), pose), std::invalid_argument);
  const float seven[] = {0, 0, 0, 0, 0, 0, 0};
  CHECK_THROWS_AS(evaluate_pose(s, seven, pose), std::invalid_argument);
  Pose other;  // sized for no skeleton
  CHECK_THROWS_AS(evaluate_pose(s, six, other), std::invalid_argument);
}
