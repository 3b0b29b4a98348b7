// The BVH reader and writer on the shared real recordings: counts, round trip, recognition.
#include <doctest/doctest.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/model/neuron_skeleton.h"
#include "test_support.h"

using namespace mocap;

namespace {

struct Expected {
  const char* file;
  std::size_t joints, end_sites, frames;
  double frame_time;
};
// The table in ../shared/data/README.md.
constexpr Expected kFiles[] = {
    {"pn-180-crlf-2156f.bvh", 59, 13, 2156, 0.008},
    {"pn-354-209f.bvh", 59, 13, 209, 0.017},
    {"pn-354-tpose-1f.bvh", 59, 13, 1, 0},
    {"pn-354-boxing-176f.bvh", 59, 13, 176, 0.017},
    {"pn-354-saluting.bvh", 59, 13, 156, 0.017},
    {"pn-354-sitting-down.bvh", 59, 13, 139, 0.017},
    {"generic-zxy-19j-crlf.bvh", 19, 5, 455, 0.033333},
    {"generic-mixamo-55j-zyx.bvh", 55, 15, 69, 0.0333333},
};

bool same_bits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void check_same_skeleton(const Skeleton& a, const Skeleton& b) {
  REQUIRE(a.joints.size() == b.joints.size());
  REQUIRE(a.end_sites.size() == b.end_sites.size());
  CHECK(a.values_per_frame == b.values_per_frame);
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    CAPTURE(j);
    CHECK(a.joints[j].name == b.joints[j].name);
    CHECK(a.joints[j].parent == b.joints[j].parent);
    CHECK(a.joints[j].channels == b.joints[j].channels);
    CHECK(a.joints[j].first_value == b.joints[j].first_value);
    for (int k = 0; k < 3; ++k) CHECK(same_bits(a.joints[j].offset[k], b.joints[j].offset[k]));
  }
  for (std::size_t e = 0; e < a.end_sites.size(); ++e) {
    CHECK(a.end_sites[e].parent == b.end_sites[e].parent);
    for (int k = 0; k < 3; ++k)
      CHECK(same_bits(a.end_sites[e].offset[k], b.end_sites[e].offset[k]));
  }
}

}  // namespace

TEST_CASE("every shared recording loads with the counts of the data README") {
  if (!test::have_shared_data()) return;
  std::size_t seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::shared_data_dir() / "bvh"))
    if (entry.path().extension() == ".bvh") ++seen;
  CHECK(seen == std::size(kFiles));  // a new file needs a row here
  for (const Expected& e : kFiles) {
    CAPTURE(e.file);
    const Clip clip = read_bvh_file(test::shared_data_dir() / "bvh" / e.file);
    CHECK(clip.skeleton.joints.size() == e.joints);
    CHECK(clip.skeleton.end_sites.size() == e.end_sites);
    CHECK(clip.frame_count == e.frames);
    CHECK(clip.frame_time == e.frame_time);
    CHECK(clip.values.size() == clip.frame_count * clip.skeleton.values_per_frame);
    CHECK(clip.warnings.empty());
  }
}

TEST_CASE("reader -> writer -> reader keeps the skeleton and every value bit for bit") {
  if (!test::have_shared_data()) return;
  for (const Expected& e : kFiles) {
    CAPTURE(e.file);
    const Clip a = read_bvh_file(test::shared_data_dir() / "bvh" / e.file);
    std::ostringstream text;
    write_bvh(a, text);
    const Clip b = read_bvh(text.str(), "round-trip");
    check_same_skeleton(a.skeleton, b.skeleton);
    CHECK(a.frame_count == b.frame_count);
    CHECK(a.frame_time == b.frame_time);
    REQUIRE(a.values.size() == b.values.size());
    std::size_t different = 0;
    for (std::size_t i = 0; i < a.values.size(); ++i)
      if (!same_bits(a.values[i], b.values[i])) ++different;
    CHECK(different == 0);
    // Through a file as well, and the writer is deterministic.
    const auto path = test::output_dir() / (std::string("roundtrip-") + e.file);
    write_bvh_file(b, path);
    const Clip c = read_bvh_file(path);
    std::ostringstream again;
    write_bvh(c, again);
    CHECK(again.str() == text.str());
    std::filesystem::remove(path);
  }
}

TEST_CASE("the Neuron recordings are recognised as Axis Neuron, the generic ones are not") {
  if (!test::have_shared_data()) return;
  for (const Expected& e : kFiles) {
    CAPTURE(e.file);
    const Clip clip = read_bvh_file(test::shared_data_dir() / "bvh" / e.file);
    const auto match = recognize_neuron(clip.skeleton);
    if (std::string_view(e.file).starts_with("pn-")) {
      REQUIRE(match.has_value());
      CHECK(match->layout.variant == NeuronVariant::AxisNeuron);
      CHECK(match->layout.displacement == (clip.skeleton.values_per_frame == 354));
      CHECK_FALSE(match->layout.reference);
      CHECK(match->layout.order == EulerOrder::YXZ);
      CHECK(match->layout.value_count() == clip.skeleton.values_per_frame);
    } else {
      CHECK_FALSE(match.has_value());
    }
  }
}

TEST_CASE("names with punctuation and the rotation orders of the generic files") {
  if (!test::have_shared_data()) return;
  const Clip mixamo = read_bvh_file(test::shared_data_dir() / "bvh" / "generic-mixamo-55j-zyx.bvh");
  CHECK(mixamo.skeleton.joints[0].name == "mixamorig:Hips");
  CHECK(mixamo.skeleton.find("mixamorig:LeftHandPinky3") > 0);
  CHECK(mixamo.skeleton.rotation_orders() == std::vector<EulerOrder>{EulerOrder::ZYX});
  const Clip zxy = read_bvh_file(test::shared_data_dir() / "bvh" / "generic-zxy-19j-crlf.bvh");
  CHECK(zxy.skeleton.rotation_orders() == std::vector<EulerOrder>{EulerOrder::ZXY});
  CHECK(zxy.frame(0)[0] == -44.0003f);
  CHECK(zxy.frame(0)[1] == 93.5663f);
}

TEST_CASE("read_bvh_file equals read_bvh of the same text across buffer refills and long lines") {
  // Lines cross the file reader's 1 MB buffer at odd places; one valid line (leading
  // zeros) is longer than the buffer; the last line has no newline.
  std::string text =
      "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yrotation Zrotation\n}\n"
      "MOTION\nFrames: 40002\nFrame Time: 0.01\n";
  for (int f = 0; f < 20000; ++f)
    text += std::to_string(f) + ".125 -" + std::to_string(f % 360) + ".5 1e-" +
            std::to_string(f % 30) + "\r\n";
  text += std::string(1500000, '0') + "1.5 2 3\n";
  for (int f = 0; f < 20000; ++f) text += "7 " + std::to_string(f) + " 9\n";
  text += "4 5 6";
  const auto path = test::output_dir() / "buffered.bvh";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
  }
  const Clip from_file = read_bvh_file(path);
  const Clip from_text = read_bvh(text);
  CHECK(from_file.frame_count == 40002);
  CHECK(from_file.values == from_text.values);
  CHECK(from_file.frame(20000)[0] == 1.5f);
  CHECK(from_file.frame(40001)[2] == 6.0f);
  // Cut inside the long line: strict names the line, recover keeps the 20000 before it.
  const std::size_t long_line = text.find(std::string(1000, '0'));
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text.substr(0, long_line + 1200000);
  }
  BvhReadOptions recover;
  recover.recover = true;
  const Clip kept = read_bvh_file(path, recover);
  CHECK(kept.frame_count == 20000);
  CHECK(kept.warnings.size() == 2);
  try {
    read_bvh_file(path);
    FAIL("no error");
  } catch (const BvhError& e) {
    CHECK(e.line == 20010);
    CHECK(e.message == "frame 20001 has 1 values, expected 3 (a frame is one line)");
  }
  std::filesystem::remove(path);
}
