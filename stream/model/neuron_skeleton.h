// The Perception Neuron 59-bone skeleton and the stream layouts as BVH channel layouts.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "stream/model/skeleton.h"

namespace mocap {

inline constexpr std::size_t kNeuronBoneCount = 59;

// Two name sets exist. Axis Neuron (legacy): ... Spine, Spine1, Spine2, Spine3, Neck, Head,
// shoulders under Spine3. Axis Studio: ... Spine, Spine1, Spine2, Neck, Neck1, Head,
// shoulders under Spine2. Stream indices, bone IDs and sensors are the same in both.
enum class NeuronVariant : unsigned char { AxisNeuron, AxisStudio };
std::string_view to_string(NeuronVariant v);  // "Axis Neuron" / "Axis Studio"

struct NeuronBone {
  int index;                  // position in the stream and in the hierarchy
  int bone_id;                // the vendor's Bone ID
  std::string_view name;      // Axis Neuron name
  std::string_view short_name;
  int parent;                 // stream index of the parent (Axis Neuron), -1 for Hips
  std::uint8_t sensor_id;     // hex ID of the sensor on this bone; 0 = no sensor
  glm::vec3 offset;           // T-pose OFFSET in cm (Axis Neuron hierarchy)
  bool has_end_site;
  glm::vec3 end_offset;
};

const std::array<NeuronBone, kNeuronBoneCount>& neuron_bones();
std::string_view neuron_bone_name(NeuronVariant v, std::size_t index);
int neuron_parent(NeuronVariant v, std::size_t index);
glm::vec3 neuron_offset(NeuronVariant v, std::size_t index);
inline bool has_sensor(const NeuronBone& b) { return b.sensor_id != 0; }
// Bones 13..35 are the right arm and hand, 36..58 the left; the fingers are 17..35 and 40..58.
inline bool is_finger_bone(std::size_t index) { return (index >= 17 && index <= 35) || index >= 40; }
inline bool is_left_bone(std::size_t index) { return (index >= 4 && index <= 6) || index >= 36; }

// What a sender streams: with or without per-bone displacement, with or without the six
// reference values in front, and the rotation order of every bone.
struct StreamLayout {
  NeuronVariant variant = NeuronVariant::AxisNeuron;
  bool displacement = false;
  bool reference = false;
  EulerOrder order = EulerOrder::YXZ;

  std::size_t value_count() const { return (displacement ? 354 : 180) + (reference ? 6 : 0); }
  bool operator==(const StreamLayout&) const = default;
};

// The layout for 180 / 186 / 354 / 360 values; nullopt for any other count.
std::optional<StreamLayout> layout_for_value_count(std::size_t count,
                                                   NeuronVariant variant = NeuronVariant::AxisNeuron,
                                                   EulerOrder order = EulerOrder::YXZ);
// "354 values: displacement, no reference" style description for panels and --info.
std::string describe(const StreamLayout& layout);

// The BVH header a stream layout stands for: a live frame of that layout is exactly one
// motion line of this skeleton. With reference, a root joint "Reference" (6 channels)
// is the parent of Hips. Without displacement, Hips has 6 channels and every other bone
// 3 rotation channels; with displacement every bone has 6.
Skeleton neuron_skeleton(const StreamLayout& layout);

// A skeleton recognised as a Neuron one: which variant and layout, and for every Neuron
// bone (stream index) the joint index in the skeleton.
struct NeuronMatch {
  StreamLayout layout;
  std::array<int, kNeuronBoneCount> joint_of_bone{};
  int reference_joint = -1;
};
// Recognises a skeleton whose 59 joint names and parents match a variant, in stream order
// (optionally under one extra root). The layout is read from its channels.
std::optional<NeuronMatch> recognize_neuron(const Skeleton& skeleton);

}  // namespace mocap
