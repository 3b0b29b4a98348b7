// Takes the project makes itself, so that core tests need nothing outside the tree: the
// demo motion (stream/model/demo_clip) in all four Neuron layouts (180/186/354/360 values)
// and both name variants, two generic skeletons (mixamo-style punctuated names in ZYX; a
// 19-joint ZXY one), re-spelt as recorders spell them (CRLF line ends, tabs) and one big
// take. Each comes with what it must read back as, known from how it was made.
#pragma once
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "stream/bvh/bvh_writer.h"
#include "stream/model/demo_clip.h"
#include "stream/model/neuron_skeleton.h"
#include "test_support.h"

namespace mocap::test {

struct GeneratedTake {
  std::string name;
  std::filesystem::path path;
  Clip made;                           // the clip written (expected skeleton and values)
  std::optional<StreamLayout> layout;  // a Neuron take's layout; nullopt: generic
};

// A generic skeleton: a root with 6 channels, then chains of 3 rotation channels, every
// joint in `order`, names `prefix` + name; end sites at the chain tips.
inline Skeleton generic_skeleton(const std::string& prefix, const char* order_channels,
                                 const std::vector<std::pair<const char*, int>>& joints) {
  std::vector<Channel> rot;
  for (const char* c = order_channels; *c; ++c)
    rot.push_back(*c == 'X'   ? Channel::Xrotation
                  : *c == 'Y' ? Channel::Yrotation
                              : Channel::Zrotation);
  Skeleton s;
  std::vector<bool> has_child(joints.size(), false);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    std::vector<Channel> ch = rot;
    if (j == 0) ch.insert(ch.begin(), {Channel::Xposition, Channel::Yposition, Channel::Zposition});
    const int parent = joints[j].second;
    if (parent >= 0) has_child[static_cast<std::size_t>(parent)] = true;
    s.add_joint(prefix + joints[j].first, parent,
                j == 0 ? glm::vec3(0.0f, 95.0f, 0.0f) : glm::vec3(1.5f * float(j % 3), 9.25f, 0.5f),
                ch);
  }
  // End sites after their parent's subtree (the writer puts a joint's End Sites last).
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (!has_child[j]) s.end_sites.push_back({static_cast<int>(j), glm::vec3(0.0f, 4.0f, 0.0f)});
  return s;
}

// Smooth values with all their float digits: angles within +-60 degrees, root positions
// around the hips' height.
inline void fill_motion(Clip& clip, std::size_t frames, double frame_time) {
  const std::size_t n = clip.skeleton.values_per_frame;
  clip.frame_time = frame_time;
  clip.frame_count = frames;
  clip.values.resize(n * frames);
  for (std::size_t f = 0; f < frames; ++f)
    for (std::size_t v = 0; v < n; ++v)
      clip.values[f * n + v] = static_cast<float>(
          (v < 3 ? 5.0 : 60.0) * std::sin(0.05 * static_cast<double>(f) + 0.37 * double(v)) +
          (v == 1 ? 95.0 : 0.0));
}

// The text of `clip` as the project's writer makes it, then re-spelt: CRLF line ends, and
// tabs instead of the spaces between motion values.
inline std::string respelt(const Clip& clip, bool crlf, bool tabs) {
  std::ostringstream out;
  write_bvh(clip, out);
  std::string text = out.str(), result;
  const std::size_t motion = text.find("Frame Time:");
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' && crlf) result += '\r';
    result += tabs && c == ' ' && i > motion ? '\t' : c;
  }
  return result;
}

// Writes every generated take into the test output folder (once per process) and returns
// them.
inline const std::vector<GeneratedTake>& generated_takes() {
  static const std::vector<GeneratedTake> takes = [] {
    std::vector<GeneratedTake> all;
    const auto dir = output_dir() / "generated-takes";
    std::filesystem::create_directories(dir);
    auto add = [&](std::string name, Clip clip, std::optional<StreamLayout> layout, bool crlf,
                   bool tabs) {
      // CTest runs test cases in parallel processes, and each makes the same bytes: a file
      // already there with those bytes is kept; otherwise the text is written under a name of
      // this process and renamed. On Windows a rename onto a file another process has open
      // fails; that file is then checked to hold the same bytes.
      const auto path = dir / (name + ".bvh");
      const std::string bytes = respelt(clip, crlf, tabs);
      auto holds_bytes = [&] {
        std::ifstream in(path, std::ios::binary);
        return in && std::string(std::istreambuf_iterator<char>(in), {}) == bytes;
      };
      if (!holds_bytes()) {
        const auto part = dir / (name + ".bvh." + std::to_string(std::random_device{}()));
        std::ofstream(part, std::ios::binary) << bytes;
        std::error_code error;
        std::filesystem::rename(part, path, error);
        if (error) {
          std::filesystem::remove(part);
          if (!holds_bytes())
            throw std::runtime_error("generated take " + path.string() + ": " + error.message());
        }
      }
      all.push_back({std::move(name), path, std::move(clip), layout});
    };
    for (NeuronVariant variant : {NeuronVariant::AxisNeuron, NeuronVariant::AxisStudio})
      for (bool displacement : {false, true})
        for (bool reference : {false, true}) {
          const StreamLayout layout{variant, displacement, reference, EulerOrder::YXZ};
          const std::string name =
              std::string(variant == NeuronVariant::AxisNeuron ? "neuron-" : "studio-") +
              std::to_string(layout.value_count());
          // 2 s at 60 Hz; CRLF on the 180-value ones, tabs on the reference ones.
          add(name, make_demo_clip(2.0, 60.0, layout), layout, !displacement, reference);
        }
    Clip mixamo;
    mixamo.skeleton = generic_skeleton("mixamorig:", "ZYX",
                                       {{"Hips", -1},
                                        {"Spine", 0},
                                        {"Neck", 1},
                                        {"Head", 2},
                                        {"LeftArm", 1},
                                        {"LeftHand", 4},
                                        {"LeftHandPinky1", 5},
                                        {"LeftHandPinky2", 6},
                                        {"LeftHandPinky3", 7},
                                        {"RightArm", 1},
                                        {"RightHand", 9},
                                        {"LeftUpLeg", 0},
                                        {"LeftFoot", 11},
                                        {"RightUpLeg", 0},
                                        {"RightFoot", 13}});
    fill_motion(mixamo, 69, 1.0 / 30.0);
    add("generic-mixamo-zyx", std::move(mixamo), std::nullopt, false, false);
    Clip zxy;
    std::vector<std::pair<const char*, int>> chain{{"root", -1}};
    static const char* names[] = {"pelvis", "spine", "chest", "neck",  "head", "lclav",
                                  "lhum",   "lrad",  "lhand", "rclav", "rhum", "rrad",
                                  "rhand",  "lfem",  "ltib",  "lfoot", "rfem", "rtib"};
    const int parents[] = {0, 1, 2, 3, 4, 3, 6, 7, 8, 3, 10, 11, 12, 1, 14, 15, 1, 17};
    for (int k = 0; k < 18; ++k) chain.push_back({names[k], parents[k]});
    zxy.skeleton = generic_skeleton("", "ZXY", chain);
    fill_motion(zxy, 455, 0.033333);
    add("generic-zxy-19j-crlf", std::move(zxy), std::nullopt, true, true);
    // Big: 4 000 frames of 354 values, about 8 MB: its lines cross the file reader's 1 MB
    // buffer at odd places.
    Clip big = make_demo_clip(1.0, 60.0);
    Clip large = big;
    large.frame_count = 4000;
    large.values.resize(large.frame_count * big.skeleton.values_per_frame);
    for (std::size_t f = 0; f < large.frame_count; ++f)
      std::copy(big.frame(f % big.frame_count).begin(), big.frame(f % big.frame_count).end(),
                large.frame(f).begin());
    add("neuron-354-big", std::move(large), kDemoLayout, false, false);
    return all;
  }();
  return takes;
}

// The generated take called `name` (a test fails if there is none).
inline const GeneratedTake& generated_take(const std::string& name) {
  for (const auto& t : generated_takes())
    if (t.name == name) return t;
  FAIL("no generated take " << name);
  throw std::logic_error(name);
}

}  // namespace mocap::test
