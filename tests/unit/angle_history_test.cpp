// Angle history ring (capacity, time window, unwrap, restart) and clip curve extraction.
#include <doctest/doctest.h>

#include <vector>

#include "stream/analysis/angle_history.h"
#include "stream/model/demo_clip.h"

using namespace mocap;

TEST_CASE("the ring keeps the last seconds, oldest first, within its capacity") {
  AngleHistory h(100, 1.0);
  CHECK(h.empty());
  CHECK(h.range() == std::array<float, 2>{0.0f, 0.0f});
  for (int i = 0; i < 300; ++i) h.push(i / 120.0, {float(i), float(-i), 0.5f});
  // 1 s at 120 Hz would be 121 samples, but the capacity is 100: the newest 100.
  CHECK(h.size() == 100);
  CHECK(h[0].angles[0] == 200.0f);
  CHECK(h.newest().angles[0] == 299.0f);
  h.set_window(0.25);  // now the window is the tighter bound: samples >= newest - 0.25 s
  CHECK(h.size() == 31);
  CHECK(h[0].time >= h.newest().time - 0.25);
  std::vector<float> out(10);
  CHECK(h.copy_channel(1, out) == 10);  // the newest ten
  CHECK(out[9] == -299.0f);
  CHECK(out[0] == -290.0f);
  const auto r = h.range();
  CHECK(r[0] == -299.0f);
  CHECK(r[1] == 299.0f);
}

TEST_CASE("unwrap keeps a curve continuous through 180 - time going back restarts") {
  AngleHistory h(64, 10.0);
  h.push(0.0, {170, 0, 0});
  h.push(0.1, {179, 0, 0});
  h.push(0.2, {-172, 0, 0});  // really 188
  CHECK(h.newest().angles[0] == doctest::Approx(188.0f));
  h.push(0.3, {-172, 0, 0}, false);  // raw values on request
  CHECK(h.newest().angles[0] == doctest::Approx(-172.0f));
  h.push(0.05, {1, 2, 3});
  CHECK(h.size() == 1);
  CHECK(h[0].angles[2] == 3.0f);
}

TEST_CASE("a clip's rotation curves come out per frame in the joint's channel order") {
  const Clip clip = make_demo_clip(1.0, 30.0);
  const std::size_t forearm = 15;  // RightForeArm: 6 channels, rotations after positions
  const auto curves = extract_rotation_curves(clip, forearm);
  REQUIRE(curves.has_value());
  CHECK(curves->channel_count == 3);
  CHECK(curves->channels[0] == Channel::Yrotation);
  CHECK(curves->channels[2] == Channel::Zrotation);
  REQUIRE(curves->angles.size() == clip.frame_count);
  const std::size_t first = clip.skeleton.joints[forearm].first_value + 3;
  for (std::size_t f = 0; f < clip.frame_count; ++f)
    for (int k = 0; k < 3; ++k) CHECK(curves->angles[f][k] == clip.frame(f)[first + k]);
  CHECK(curves->frame_time == doctest::Approx(1.0 / 30.0));
  CHECK_FALSE(extract_rotation_curves(clip, 999).has_value());

  // A joint whose angles cross 180 between frames is unwrapped on request.
  Clip spin;
  spin.skeleton.add_joint("Root", -1, {0, 0, 0}, {Channel::Zrotation});
  spin.frame_count = 3;
  spin.frame_time = 0.1;
  spin.values = {175, -175, -165};
  const auto raw = extract_rotation_curves(spin, 0);
  CHECK(raw->channel_count == 1);
  CHECK(raw->angles[1][0] == -175.0f);
  const auto smooth = extract_rotation_curves(spin, 0, true);
  CHECK(smooth->angles[1][0] == 185.0f);
  CHECK(smooth->angles[2][0] == 195.0f);
}

TEST_CASE("joint_rotation_angles picks a joint's rotation channels out of a frame") {
  Skeleton s;
  s.add_joint("Root", -1, {0, 0, 0},
              {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation,
               Channel::Xrotation, Channel::Yrotation});
  s.add_joint("Hinge", 0, {1, 0, 0}, {Channel::Xrotation});
  const std::vector<float> values = {1, 2, 3, 10, 20, 30, 45};
  CHECK(joint_rotation_angles(s.joints[0], values) == std::array<float, 3>{10, 20, 30});
  CHECK(joint_rotation_angles(s.joints[1], values) == std::array<float, 3>{45, 0, 0});
}
