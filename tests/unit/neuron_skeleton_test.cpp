// The Neuron skeleton table, its stream layouts as BVH headers, and recognition.
#include <doctest/doctest.h>

#include "stream/model/neuron_skeleton.h"
#include "stream/model/pose.h"

using namespace mocap;

TEST_CASE("the table has 59 bones in stream order with 17 body and 20 hand sensors") {
  const auto& bones = neuron_bones();
  int body = 0, hand = 0;
  for (std::size_t i = 0; i < bones.size(); ++i) {
    CHECK(bones[i].index == static_cast<int>(i));
    CHECK(bones[i].parent < static_cast<int>(i));
    if (has_sensor(bones[i])) (is_finger_bone(i) ? hand : body)++;
  }
  CHECK(body == 17);
  CHECK(hand == 20);
  CHECK(bones[9].sensor_id == 0x11);
  CHECK(bones[21].name == "RightHandIndex1");
  CHECK(bones[21].bone_id == 39);
  CHECK(bones[58].short_name == "LHP3");
}

TEST_CASE("the four stream layouts are BVH channel layouts of the right size") {
  for (std::size_t count : {180u, 186u, 354u, 360u}) {
    CAPTURE(count);
    const auto layout = layout_for_value_count(count);
    REQUIRE(layout.has_value());
    const Skeleton s = neuron_skeleton(*layout);
    CHECK(s.values_per_frame == count);
    CHECK(s.joints.size() == kNeuronBoneCount + (layout->reference ? 1 : 0));
    CHECK(s.end_sites.size() == 13);
    const auto match = recognize_neuron(s);
    REQUIRE(match.has_value());
    CHECK(match->layout == *layout);
  }
  CHECK_FALSE(layout_for_value_count(181).has_value());
}

TEST_CASE("the rotation order of a layout labels every bone's rotation channels") {
  StreamLayout layout{NeuronVariant::AxisNeuron, false, false, EulerOrder::ZXY};
  const Skeleton s = neuron_skeleton(layout);
  for (std::size_t j = 0; j < s.joints.size(); ++j) CHECK(s.rotation_order(j) == EulerOrder::ZXY);
  CHECK(s.joints[0].channels.size() == 6);
  CHECK(s.joints[1].channels.size() == 3);
}

TEST_CASE("both name variants are recognised and stand identically in the rest pose") {
  const Skeleton legacy = neuron_skeleton({NeuronVariant::AxisNeuron, true, false, EulerOrder::YXZ});
  const Skeleton studio = neuron_skeleton({NeuronVariant::AxisStudio, true, false, EulerOrder::YXZ});
  CHECK(studio.joints[10].name == "Neck");
  CHECK(studio.joints[11].name == "Neck1");
  CHECK(studio.joints[13].parent == 9);
  CHECK(recognize_neuron(studio)->layout.variant == NeuronVariant::AxisStudio);
  CHECK(recognize_neuron(legacy)->layout.variant == NeuronVariant::AxisNeuron);
  Pose a(legacy), b(studio);
  evaluate_pose(legacy, {}, a);
  evaluate_pose(studio, {}, b);
  for (std::size_t j = 0; j < kNeuronBoneCount; ++j) {
    CAPTURE(j);
    CHECK(a.joint_position(j).y == doctest::Approx(b.joint_position(j).y));
  }
}

TEST_CASE("FK of the default T-pose: head end site at the summed height, left hand at +X") {
  const Skeleton s = neuron_skeleton({});
  Pose pose(s);
  evaluate_pose(s, {}, pose);
  float head_top = 0;
  for (int j : {0, 7, 8, 9, 10, 11, 12}) head_top += neuron_bones()[j].offset.y;
  head_top += 18.0f;  // Head's end site
  bool found = false;
  for (std::size_t e = 0; e < s.end_sites.size(); ++e)
    if (s.end_sites[e].parent == 12) {
      CHECK(pose.end_site_position[e].y == doctest::Approx(head_top));
      CHECK(pose.end_site_position[e].x == doctest::Approx(0));
      found = true;
    }
  CHECK(found);
  CHECK(pose.joint_position(39).x == doctest::Approx(3.5 + 17.5 + 29 + 28));
  CHECK(pose.joint_position(16).x == doctest::Approx(-(3.5 + 17.5 + 29 + 28)));
}
