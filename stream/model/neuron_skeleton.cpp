// The 59-bone table transcribed from ../shared/spec/skeleton.md, and the stream layouts.
#include "stream/model/neuron_skeleton.h"

#include <string>

namespace mocap {
namespace {

// clang-format off
constexpr std::array<NeuronBone, kNeuronBoneCount> kBones = {{
    { 0,  0, "Hips", "Hip", -1, 0x01, {0, 104.194260, 0}, false, {0, 0, 0}},
    { 1,  1, "RightUpLeg", "RUL",  0, 0x02, {-11.5, 0, 0}, false, {0, 0, 0}},
    { 2,  2, "RightLeg", "RL",  1, 0x03, {0, -48, 0}, false, {0, 0, 0}},
    { 3,  3, "RightFoot", "RF",  2, 0x04, {0, -48, 0}, true, {0, -1.806452, 18.064516}},
    { 4,  4, "LeftUpLeg", "LUL",  0, 0x05, {11.5, 0, 0}, false, {0, 0, 0}},
    { 5,  5, "LeftLeg", "LL",  4, 0x06, {0, -48, 0}, false, {0, 0, 0}},
    { 6,  6, "LeftFoot", "LF",  5, 0x07, {0, -48, 0}, true, {0, -1.806452, 18.064516}},
    { 7, 20, "Spine", "S0",  0, 0x00, {0, 13.878078, 0}, false, {0, 0, 0}},
    { 8, 19, "Spine1", "S1",  7, 0x00, {0, 11.312473, 0}, false, {0, 0, 0}},
    { 9, 18, "Spine2", "S2",  8, 0x11, {0, 11.779724, 0}, false, {0, 0, 0}},
    {10, 17, "Spine3", "S3",  9, 0x00, {0, 11.312473, 0}, false, {0, 0, 0}},
    {11, 16, "Neck", "N", 10, 0x00, {0, 12.091224, 0}, false, {0, 0, 0}},
    {12, 15, "Head", "H", 11, 0x10, {0, 9, 0}, true, {0, 18, 0}},
    {13,  7, "RightShoulder", "RS", 10, 0x08, {-3.5, 8.060816, 0}, false, {0, 0, 0}},
    {14,  8, "RightArm", "RA", 13, 0x09, {-17.5, 0, 0}, false, {0, 0, 0}},
    {15,  9, "RightForeArm", "RFA", 14, 0x0A, {-29, 0, 0}, false, {0, 0, 0}},
    {16, 10, "RightHand", "RH", 15, 0x0B, {-28, 0, 0}, false, {0, 0, 0}},
    {17, 35, "RightHandThumb1", "RHT1", 16, 0x00, {-2.702960, 0.206400, 3.388480}, false, {0, 0, 0}},
    {18, 36, "RightHandThumb2", "RHT2", 17, 0x24, {-2.746160, -0.644800, 2.834744}, false, {0, 0, 0}},
    {19, 37, "RightHandThumb3", "RHT3", 18, 0x25, {-2.126080, -0.808800, 1.594552}, true, {-1.8, -0.9, 1.8}},
    {20, 38, "RightInHandIndex", "RIHI", 16, 0x00, {-3.500240, 0.552000, 2.148272}, false, {0, 0, 0}},
    {21, 39, "RightHandIndex1", "RHI1", 20, 0x27, {-5.669520, -0.099200, 1.085176}, false, {0, 0, 0}},
    {22, 40, "RightHandIndex2", "RHI2", 21, 0x28, {-3.919920, -0.191200, 0.199320}, false, {0, 0, 0}},
    {23, 41, "RightHandIndex3", "RHI3", 22, 0x00, {-2.222000, -0.138400, -0.082208}, true, {-2.28, 0, 0}},
    {24, 42, "RightInHandMiddle", "RIHM", 16, 0x00, {-3.673840, 0.561600, 0.822346}, false, {0, 0, 0}},
    {25, 43, "RightHandMiddle1", "RHM1", 24, 0x2B, {-5.618239, -0.091200, 0.341108}, false, {0, 0, 0}},
    {26, 44, "RightHandMiddle2", "RHM2", 25, 0x2C, {-4.273920, -0.291200, -0.200651}, false, {0, 0, 0}},
    {27, 45, "RightHandMiddle3", "RHM3", 26, 0x00, {-2.668640, -0.207200, -0.240782}, true, {-2.28, 0, 0}},
    {28, 46, "RightInHandRing", "RIHR", 16, 0x00, {-3.653760, 0.588000, -0.140000}, false, {0, 0, 0}},
    {29, 47, "RightHandRing1", "RHR1", 28, 0x2F, {-5.000000, -0.024000, -0.521600}, false, {0, 0, 0}},
    {30, 48, "RightHandRing2", "RHR2", 29, 0x30, {-3.652000, -0.285600, -0.742400}, false, {0, 0, 0}},
    {31, 49, "RightHandRing3", "RHR3", 30, 0x00, {-2.548000, -0.186400, -0.441600}, true, {-2.16, 0, 0}},
    {32, 50, "RightInHandPinky", "RIHP", 16, 0x00, {-3.432800, 0.509600, -1.304800}, false, {0, 0, 0}},
    {33, 51, "RightHandPinky1", "RHP1", 32, 0x33, {-4.494400, -0.024000, -1.176000}, false, {0, 0, 0}},
    {34, 52, "RightHandPinky2", "RHP2", 33, 0x34, {-2.848800, -0.164000, -0.904000}, false, {0, 0, 0}},
    {35, 53, "RightHandPinky3", "RHP3", 34, 0x00, {-1.765600, -0.142400, -0.662400}, true, {-1.68, 0, 0}},
    {36, 11, "LeftShoulder", "LS", 10, 0x0C, {3.5, 8.060816, 0}, false, {0, 0, 0}},
    {37, 12, "LeftArm", "LA", 36, 0x0D, {17.5, 0, 0}, false, {0, 0, 0}},
    {38, 13, "LeftForeArm", "LFA", 37, 0x0E, {29, 0, 0}, false, {0, 0, 0}},
    {39, 14, "LeftHand", "LH", 38, 0x0F, {28, 0, 0}, false, {0, 0, 0}},
    {40, 67, "LeftHandThumb1", "LHT1", 39, 0x00, {2.702960, 0.206400, 3.388480}, false, {0, 0, 0}},
    {41, 68, "LeftHandThumb2", "LHT2", 40, 0x44, {2.746160, -0.644800, 2.834744}, false, {0, 0, 0}},
    {42, 69, "LeftHandThumb3", "LHT3", 41, 0x45, {2.126080, -0.808800, 1.594552}, true, {1.8, -0.9, 1.8}},
    {43, 70, "LeftInHandIndex", "LIHI", 39, 0x00, {3.500000, 0.552000, 2.148000}, false, {0, 0, 0}},
    {44, 71, "LeftHandIndex1", "LHI1", 43, 0x47, {5.668800, -0.099200, 1.084800}, false, {0, 0, 0}},
    {45, 72, "LeftHandIndex2", "LHI2", 44, 0x48, {3.920000, -0.191200, 0.199200}, false, {0, 0, 0}},
    {46, 73, "LeftHandIndex3", "LHI3", 45, 0x00, {2.221600, -0.138400, -0.082400}, true, {2.28, 0, 0}},
    {47, 74, "LeftInHandMiddle", "LIHM", 39, 0x00, {3.673600, 0.561600, 0.822320}, false, {0, 0, 0}},
    {48, 75, "LeftHandMiddle1", "LHM1", 47, 0x4B, {5.617840, -0.091200, 0.340800}, false, {0, 0, 0}},
    {49, 76, "LeftHandMiddle2", "LHM2", 48, 0x4C, {4.273600, -0.291200, -0.200800}, false, {0, 0, 0}},
    {50, 77, "LeftHandMiddle3", "LHM3", 49, 0x00, {2.668800, -0.207200, -0.240800}, true, {2.28, 0, 0}},
    {51, 78, "LeftInHandRing", "LIHR", 39, 0x00, {3.653760, 0.588000, -0.140000}, false, {0, 0, 0}},
    {52, 79, "LeftHandRing1", "LHR1", 51, 0x4F, {5.000000, -0.024000, -0.521600}, false, {0, 0, 0}},
    {53, 80, "LeftHandRing2", "LHR2", 52, 0x50, {3.652000, -0.285600, -0.742400}, false, {0, 0, 0}},
    {54, 81, "LeftHandRing3", "LHR3", 53, 0x00, {2.548000, -0.186400, -0.441600}, true, {2.16, 0, 0}},
    {55, 82, "LeftInHandPinky", "LIHP", 39, 0x00, {3.432800, 0.509600, -1.304800}, false, {0, 0, 0}},
    {56, 83, "LeftHandPinky1", "LHP1", 55, 0x53, {4.494400, -0.024000, -1.176000}, false, {0, 0, 0}},
    {57, 84, "LeftHandPinky2", "LHP2", 56, 0x54, {2.848800, -0.164000, -0.904000}, false, {0, 0, 0}},
    {58, 85, "LeftHandPinky3", "LHP3", 57, 0x00, {1.765600, -0.142400, -0.662400}, true, {1.68, 0, 0}},
}};
// clang-format on

constexpr int kSpine2 = 9, kSpine3 = 10, kNeck = 11;

}  // namespace

std::string_view to_string(NeuronVariant v) {
  return v == NeuronVariant::AxisNeuron ? "Axis Neuron" : "Axis Studio";
}

const std::array<NeuronBone, kNeuronBoneCount>& neuron_bones() { return kBones; }

std::string_view neuron_bone_name(NeuronVariant v, std::size_t index) {
  if (v == NeuronVariant::AxisStudio) {
    if (index == kSpine3) return "Neck";
    if (index == kNeck) return "Neck1";
  }
  return kBones[index].name;
}

int neuron_parent(NeuronVariant v, std::size_t index) {
  const int parent = kBones[index].parent;
  // Axis Studio hangs the shoulders on Spine2 (its Neck is the legacy Spine3).
  if (v == NeuronVariant::AxisStudio && parent == kSpine3 && index != kNeck) return kSpine2;
  return parent;
}

glm::vec3 neuron_offset(NeuronVariant v, std::size_t index) {
  glm::vec3 offset = kBones[index].offset;
  // Keep the rest pose identical in world space when the shoulders move up one parent.
  if (neuron_parent(v, index) != kBones[index].parent) offset += kBones[kSpine3].offset;
  return offset;
}

std::optional<StreamLayout> layout_for_value_count(std::size_t count, NeuronVariant variant,
                                                   EulerOrder order) {
  StreamLayout layout{variant, false, false, order};
  switch (count) {
    case 180: break;
    case 186: layout.reference = true; break;
    case 354: layout.displacement = true; break;
    case 360: layout.displacement = layout.reference = true; break;
    default: return std::nullopt;
  }
  return layout;
}

std::string describe(const StreamLayout& layout) {
  std::string s = std::to_string(layout.value_count()) + " values: ";
  s += layout.displacement ? "displacement" : "no displacement";
  s += layout.reference ? ", reference" : ", no reference";
  return s;
}

Skeleton neuron_skeleton(const StreamLayout& layout) {
  Axis axes[3];
  axes_of(layout.order, axes);
  const std::vector<Channel> rotation = {static_cast<Channel>(3 + static_cast<int>(axes[0])),
                                         static_cast<Channel>(3 + static_cast<int>(axes[1])),
                                         static_cast<Channel>(3 + static_cast<int>(axes[2]))};
  std::vector<Channel> six = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
  six.insert(six.end(), rotation.begin(), rotation.end());

  Skeleton s;
  int base = -1;
  if (layout.reference) base = s.add_joint("Reference", -1, glm::vec3(0.0f), six);
  const int first = static_cast<int>(s.joints.size());
  for (std::size_t i = 0; i < kNeuronBoneCount; ++i) {
    const int parent = neuron_parent(layout.variant, i);
    const bool positions = i == 0 || layout.displacement;
    s.add_joint(std::string(neuron_bone_name(layout.variant, i)), parent < 0 ? base : first + parent,
                neuron_offset(layout.variant, i), positions ? six : rotation);
    if (kBones[i].has_end_site)
      s.end_sites.push_back({first + static_cast<int>(i), kBones[i].end_offset});
  }
  return s;
}

std::optional<NeuronMatch> recognize_neuron(const Skeleton& skeleton) {
  const std::size_t n = skeleton.joints.size();
  if (n != kNeuronBoneCount && n != kNeuronBoneCount + 1) return std::nullopt;
  const int first = static_cast<int>(n - kNeuronBoneCount);
  for (NeuronVariant v : {NeuronVariant::AxisNeuron, NeuronVariant::AxisStudio}) {
    NeuronMatch m;
    m.layout.variant = v;
    m.reference_joint = first == 1 ? 0 : -1;
    bool ok = first == 0 || skeleton.joints[0].parent == -1;
    for (std::size_t i = 0; ok && i < kNeuronBoneCount; ++i) {
      const Joint& j = skeleton.joints[first + i];
      const int parent = neuron_parent(v, i);
      ok = j.name == neuron_bone_name(v, i) &&
           j.parent == (parent < 0 ? (first == 1 ? 0 : -1) : first + parent);
      m.joint_of_bone[i] = first + static_cast<int>(i);
    }
    if (!ok) continue;
    m.layout.reference = first == 1;
    // Displacement: a bone other than Hips carries position channels.
    for (std::size_t i = 1; i < kNeuronBoneCount; ++i)
      for (Channel c : skeleton.joints[first + i].channels)
        if (!is_rotation(c)) m.layout.displacement = true;
    if (auto order = skeleton.rotation_order(first)) m.layout.order = *order;
    return m;
  }
  return std::nullopt;
}

}  // namespace mocap
