// The one Euler composition against an independent one: for every order, thousands of angle
// triples (fixed seed, plus every mix of 0, +-90 and +-180) composed here as a product of
// glm::angleAxis quaternions in double precision; FK, interpolation and sensor health fed
// the same angles must agree with it.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <random>
#include <string_view>
#include <vector>

#include "stream/analysis/sensor_health.h"
#include "stream/model/euler.h"
#include "stream/model/interpolation.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/model/pose.h"

using namespace mocap;

namespace {

using Triple = glm::dvec3;

// Intrinsic, in listed order: the product of one angleAxis quaternion per channel.
glm::dquat reference_rotation(EulerOrder order, const Triple& degrees) {
  const std::string_view name = to_string(order);
  glm::dquat q(1.0, 0.0, 0.0, 0.0);
  for (int k = 0; k < 3; ++k) {
    glm::dvec3 axis(0.0);
    axis[name[k] - 'X'] = 1.0;
    q = q * glm::angleAxis(glm::radians(degrees[k]), axis);
  }
  return q;
}

double max_difference(const glm::mat3& m, const glm::dmat3& reference) {
  double d = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(double(m[c][r]) - reference[c][r]));
  return d;
}

glm::mat3 rotation_part(const glm::mat4& m) {
  return glm::mat3(m);
}

// Thousands of uniform triples in [-180, 180], then every triple of the special angles.
std::vector<Triple> test_triples() {
  std::mt19937 rng(20261221);
  std::uniform_real_distribution<float> angle(-180.0f, 180.0f);
  std::vector<Triple> all;
  for (int i = 0; i < 4000; ++i) all.emplace_back(angle(rng), angle(rng), angle(rng));
  const double special[] = {0.0, 90.0, -90.0, 180.0, -180.0};
  for (double a : special)
    for (double b : special)
      for (double c : special) all.emplace_back(a, b, c);
  // Near gimbal lock, not on it.
  for (int i = 0; i < 200; ++i)
    all.emplace_back(angle(rng), (i % 2 ? 90.0 : -90.0) + angle(rng) * 1e-3, angle(rng));
  return all;
}

std::vector<Channel> rotation_channels(EulerOrder order) {
  Axis axes[3];
  axes_of(order, axes);
  return {rotation_channel(axes[0]), rotation_channel(axes[1]), rotation_channel(axes[2])};
}

}  // namespace

TEST_CASE("compose_rotation_channels, FK and joint_rotation match an angleAxis product") {
  const std::vector<Triple> triples = test_triples();
  for (EulerOrder order : kAllEulerOrders) {
    CAPTURE(to_string(order));
    // A root with positions before its rotations, and a child with rotations only.
    std::vector<Channel> root_channels{Channel::Xposition, Channel::Yposition, Channel::Zposition};
    for (Channel c : rotation_channels(order)) root_channels.push_back(c);
    Skeleton s;
    s.add_joint("Root", -1, {0, 0, 0}, root_channels);
    s.add_joint("Child", 0, {0, 10, 0}, rotation_channels(order));
    Pose pose(s);
    double worst_matrix = 0, worst_quat = 0, worst_fk = 0, worst_child = 0;
    Triple worst_at{};
    for (std::size_t i = 0; i < triples.size(); ++i) {
      const Triple& t = triples[i];
      const Triple& u = triples[(i * 7 + 3) % triples.size()];
      const glm::dmat3 expected = glm::mat3_cast(reference_rotation(order, t));
      const float angles[3] = {float(t[0]), float(t[1]), float(t[2])};
      const std::vector<Channel> channels = rotation_channels(order);
      const double m =
          max_difference(compose_rotation_channels<glm::mat3>(channels, angles), expected);
      const double q = max_difference(
          glm::mat3_cast(compose_rotation_channels<glm::quat>(channels, angles)), expected);
      const float values[9] = {1,         2,           3,           angles[0],  angles[1],
                               angles[2], float(u[0]), float(u[1]), float(u[2])};
      evaluate_pose(s, values, pose);
      const double fk = max_difference(rotation_part(pose.joint_global[0]), expected);
      const glm::dmat3 child = expected * glm::mat3_cast(reference_rotation(order, u));
      const double fk_child = max_difference(rotation_part(pose.joint_global[1]), child);
      if (std::max({m, q, fk}) > std::max({worst_matrix, worst_quat, worst_fk})) worst_at = t;
      worst_matrix = std::max(worst_matrix, m);
      worst_quat = std::max(worst_quat, q);
      worst_fk = std::max(worst_fk, fk);
      worst_child = std::max(worst_child, fk_child);
      // joint_rotation is what interpolation and sensor health call.
      CHECK(joint_rotation<glm::mat3>(s.joints[0], values) ==
            compose_rotation_channels<glm::mat3>(channels, angles));
    }
    CAPTURE(worst_at.x);
    CAPTURE(worst_at.y);
    CAPTURE(worst_at.z);
    CHECK(worst_matrix < 2e-6);
    CHECK(worst_quat < 2e-6);
    CHECK(worst_fk < 2e-6);
    CHECK(worst_child < 5e-6);
    CHECK(euler_to_matrix(order, 37.0f, -81.0f, 122.0f) ==
          compose_rotation_channels<glm::mat3>(rotation_channels(order),
                                               std::array{37.0f, -81.0f, 122.0f}.data()));
  }
}

TEST_CASE("linear interpolation of every order follows the slerp of the angleAxis products") {
  const std::vector<Triple> triples = test_triples();
  for (EulerOrder order : kAllEulerOrders) {
    CAPTURE(to_string(order));
    Skeleton s;
    s.add_joint("Root", -1, {0, 0, 0}, rotation_channels(order));
    double worst = 0;
    for (std::size_t i = 0; i < triples.size(); ++i) {
      const Triple& a = triples[i];
      const Triple& b = triples[(i * 13 + 5) % triples.size()];
      const float fa[3] = {float(a[0]), float(a[1]), float(a[2])};
      const float fb[3] = {float(b[0]), float(b[1]), float(b[2])};
      const glm::dquat qa = reference_rotation(order, a), qb = reference_rotation(order, b);
      for (float t : {0.0f, 0.25f, 0.5f, 1.0f}) {
        float out[3];
        interpolate_frame(s, fa, fb, t, InterpolationMode::Linear, out);
        const glm::dquat expected = glm::slerp(qa, glm::dot(qa, qb) < 0 ? -qb : qb, double(t));
        const glm::dmat3 got = glm::mat3_cast(reference_rotation(order, {out[0], out[1], out[2]}));
        worst = std::max(worst, max_difference(glm::mat3(got), glm::mat3_cast(expected)));
      }
    }
    // The angles come back through matrix_to_euler, whose asin near +-90 keeps about the
    // square root of float precision; a wrong composition is off by tenths or more.
    CHECK(worst < 3e-3);
  }
}

TEST_CASE("sensor health's angular speed of every order is the angle between the products") {
  const std::vector<Triple> triples = test_triples();
  for (EulerOrder order : kAllEulerOrders) {
    CAPTURE(to_string(order));
    const StreamLayout layout{NeuronVariant::AxisNeuron, true, false, order};
    const Skeleton s = neuron_skeleton(layout);
    SensorHealth health(layout);
    std::vector<float> a(layout.value_count()), b(layout.value_count());
    double worst = 0;
    std::size_t checked = 0;
    for (std::size_t first = 0; first < triples.size(); first += kNeuronBoneCount) {
      std::vector<double> expected(kNeuronBoneCount);
      for (std::size_t bone = 0; bone < kNeuronBoneCount; ++bone) {
        const Triple& ta = triples[(first + bone) % triples.size()];
        const Triple& tb = triples[(first + bone) * 11 % triples.size()];
        const Joint& joint = s.joints[bone];
        std::size_t k = 0;
        while (!is_rotation(joint.channels[k])) ++k;
        for (int i = 0; i < 3; ++i) {
          a[joint.first_value + k + i] = float(ta[i]);
          b[joint.first_value + k + i] = float(tb[i]);
        }
        // From the angles as the floats fed, so float rounding of the input is no error.
        const Triple fa(a[joint.first_value + k], a[joint.first_value + k + 1],
                        a[joint.first_value + k + 2]);
        const Triple fb(b[joint.first_value + k], b[joint.first_value + k + 1],
                        b[joint.first_value + k + 2]);
        const double d = std::min(
            1.0, std::abs(glm::dot(reference_rotation(order, fa), reference_rotation(order, fb))));
        expected[bone] = glm::degrees(2.0 * std::acos(d));
      }
      health.reset();
      REQUIRE(health.feed(a, 0.0));
      REQUIRE(health.feed(b, 1.0));  // one second apart: the speed is the angle
      for (std::size_t bone = 0; bone < kNeuronBoneCount; ++bone) {
        worst = std::max(worst, std::abs(double(health.angular_speed(bone)) - expected[bone]));
        ++checked;
      }
    }
    CHECK(checked >= triples.size());
    // acos near 1 turns a float rounding of the quaternions into a few hundredths of a degree.
    CHECK(worst < 0.1);
  }
}
