// Sensor health on synthetic 354-value streams: one frozen bone and one jumping bone are
// flagged with their sensor IDs; a whole-body freeze, a 180-degree wrap, bursty delivery
// and a pause flag nothing.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "stream/analysis/sensor_health.h"
#include "stream/bvh/bvh_reader.h"
#include "test_support.h"

using namespace mocap;

namespace {

constexpr double kRate = 60.0;

// A body in gentle motion: every bone's three angles follow slow sines (< 100 deg/s).
struct SyntheticStream {
  StreamLayout layout{NeuronVariant::AxisNeuron, true, false, EulerOrder::YXZ};
  Skeleton skeleton = neuron_skeleton(layout);
  std::vector<float> values = std::vector<float>(layout.value_count(), 0.0f);

  std::size_t rotation(std::size_t bone) const { return skeleton.joints[bone].first_value + 3; }
  void at(double t) {
    for (std::size_t b = 0; b < kNeuronBoneCount; ++b)
      for (int k = 0; k < 3; ++k)
        values[rotation(b) + k] = static_cast<float>(
            20.0 * std::sin(2.0 * std::numbers::pi * 0.5 * t + 0.3 * b + 1.1 * k));
  }
};

}  // namespace

TEST_CASE("one frozen bone and one jumping bone are flagged, with their sensor IDs") {
  SyntheticStream s;
  SensorHealth health(s.layout);
  const std::size_t frozen = 21;  // RightHandIndex1, sensor 0x27
  const std::size_t jumping = 5;  // LeftLeg, sensor 0x06
  const std::size_t head = 12;    // turns through +-180 continuously: no jump
  std::vector<float> frozen_angles(3);
  for (int i = 0; i <= static_cast<int>(2.5 * kRate); ++i) {
    const double t = i / kRate;
    s.at(t);
    if (t < 0.5) {
      for (int k = 0; k < 3; ++k) frozen_angles[k] = s.values[s.rotation(frozen) + k];
    } else {
      for (int k = 0; k < 3; ++k) s.values[s.rotation(frozen) + k] = frozen_angles[k];
    }
    if (i == static_cast<int>(2.0 * kRate)) s.values[s.rotation(jumping) + 1] += 90.0f;
    // The head yaws at 60 deg/s from 150 degrees, so its value wraps to -180 and on.
    float yaw = static_cast<float>(150.0 + 60.0 * t);
    if (yaw > 180.0f) yaw -= 360.0f;
    s.values[s.rotation(head)] = yaw;
    REQUIRE(health.feed(s.values, 100.0 + t));
    if (i == static_cast<int>(2.0 * kRate)) CHECK(health.angular_speed(jumping) > 1500.0f);
    if (t < 1.4) CHECK(health.flagged().empty());  // not yet frozen for a whole second
  }
  const auto flagged = health.flagged();
  REQUIRE(flagged.size() == 2);
  CHECK(flagged[0] == jumping);
  CHECK(flagged[1] == frozen);
  CHECK(health.state(frozen) == BoneHealth::Frozen);
  CHECK(health.since(frozen) == doctest::Approx(100.0 + 29 / kRate).epsilon(1e-6));  // last change
  CHECK(health.state(jumping) == BoneHealth::Jump);
  CHECK(health.since(jumping) == doctest::Approx(102.0).epsilon(1e-4));
  CHECK(health.label(frozen) == "0x27");
  CHECK(health.label(jumping) == "0x06");
  CHECK(health.label(20) == "RightInHandIndex");  // no sensor: named
  CHECK(health.state(head) == BoneHealth::Ok);
  CHECK(to_string(health.state(frozen)) == "frozen");

  // The jump is held for a second, then clears; the frozen bone recovers when it moves.
  for (int i = 1; i <= 90; ++i) {
    const double t = 2.5 + i / kRate;
    s.at(t);
    health.feed(s.values, 100.0 + t);
  }
  CHECK(health.flagged().empty());
}

TEST_CASE("a whole-body freeze (operator still, stream paused) flags nothing") {
  SyntheticStream s;
  SensorHealth health(s.layout);
  double t = 0;
  for (int i = 0; i < 60; ++i, t += 1 / kRate) {
    s.at(t);
    health.feed(s.values, t);
  }
  // The sender keeps sending the same frame for three seconds.
  for (int i = 0; i < 180; ++i, t += 1 / kRate) {
    health.feed(s.values, t);
    CHECK(health.flagged().empty());
  }
  // Then nothing arrives for 5 s, and the body resumes elsewhere: a pause, not a jump.
  t += 5.0;
  s.at(t);
  for (int i = 0; i < 60; ++i, t += 1 / kRate) {
    s.at(t);
    health.feed(s.values, t);
    CHECK(health.flagged().empty());
  }
}

TEST_CASE("bursty delivery (two frames with one receive time) is no jump") {
  SyntheticStream s;
  SensorHealth health(s.layout);
  for (int i = 0; i < 240; ++i) {
    const double sent = i / kRate;
    const double received = (i / 2) * 2 / kRate + 0.001 * (i % 2);  // pairs, 1 ms apart
    s.at(sent);
    health.feed(s.values, received);
    CHECK(health.flagged().empty());
  }
}

TEST_CASE("wrong value counts and a backward clock are handled") {
  SyntheticStream s;
  SensorHealth health(s.layout);
  std::vector<float> short_frame(180, 0.0f);
  CHECK_FALSE(health.feed(short_frame, 0.0));
  s.at(0);
  CHECK(health.feed(s.values, 10.0));
  s.at(0.5);
  CHECK(health.feed(s.values, 9.0));  // clock went back: history restarts, no false jump
  CHECK(health.flagged().empty());

  // A 180-value layout with ZXY order: the rotation channels are found per layout.
  SensorHealth plain({NeuronVariant::AxisStudio, false, false, EulerOrder::ZXY});
  std::vector<float> v(180, 0.0f);
  for (int i = 0; i < 10; ++i) CHECK(plain.feed(v, i / kRate));  // warm-up: the frame rate
  v[3 + 3 * 13] = 100.0f;  // bone 13: one frame later, +100 deg = 6000 deg/s
  CHECK(plain.feed(v, 10 / kRate));
  REQUIRE(plain.flagged().size() == 1);
  CHECK(plain.flagged()[0] == 13);
  CHECK(plain.label(13) == "0x08");
  CHECK(plain.label(11) == "Neck1");
}

TEST_CASE("a decoded Frame feeds at its receive time") {
  const StreamLayout layout{NeuronVariant::AxisNeuron, false, false, EulerOrder::YXZ};
  SensorHealth health(layout);
  Frame frame;
  frame.value_count = static_cast<std::uint32_t>(layout.value_count());
  for (int i = 0; i < 20; ++i) {
    frame.receive_time_ns = 1'000'000'000LL + i * 16'666'667LL;
    frame.values[3 + 3 * 16] = i < 19 ? 0.0f : 120.0f;  // RightHand: a 120-degree leap
    CHECK(health.feed(frame));
  }
  REQUIRE(health.flagged().size() == 1);
  CHECK(health.label(health.flagged()[0]) == "0x0B");
  CHECK(health.since(16) == doctest::Approx(1.0 + 19 * 0.016666667).epsilon(1e-6));
}
