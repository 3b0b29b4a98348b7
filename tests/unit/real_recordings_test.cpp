// The real recordings of ../shared/data/ (an extra layer over the generated takes of
// generated_takes_test.cpp, which cover the same behaviours without it): the counts of the
// data README, the round trip, recognition, FK and the CSV tables, the live text decoder on
// their motion lines, interpolation and their recorded sensor glitches. One test case, so a
// clone without ../shared/ reports one skip here, by name, with the reason.
#include <doctest/doctest.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bvh_text_reader.h"
#include "csv_fields.h"
#include "stream/analysis/sensor_health.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/bvh/csv_export.h"
#include "stream/model/interpolation.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/model/pose.h"
#include "stream/net/frame_decoder.h"
#include "test_support.h"
#include "wire_test_support.h"

using namespace mocap;
using namespace mocap::test;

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

Clip shared(const char* name) {
  return read_bvh_file(shared_data_dir() / "bvh" / name);
}

// The motion lines after "Frame Time:" (line ends stripped), as the file has them.
std::vector<std::string> motion_lines(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> lines;
  std::string line;
  bool motion = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (motion && !line.empty()) lines.push_back(line);
    if (line.rfind("Frame Time:", 0) == 0) motion = true;
  }
  return lines;
}

}  // namespace

TEST_CASE("real recordings (../shared/data): counts, round trip, FK, CSV, decoder, health") {
  if (!have_shared_data()) return;
  SUBCASE("names with punctuation and the rotation orders of the generic files") {
    const Clip mixamo = read_bvh_file(shared_data_dir() / "bvh" / "generic-mixamo-55j-zyx.bvh");
    CHECK(mixamo.skeleton.joints[0].name == "mixamorig:Hips");
    CHECK(mixamo.skeleton.find("mixamorig:LeftHandPinky3") > 0);
    CHECK(mixamo.skeleton.rotation_orders() == std::vector<EulerOrder>{EulerOrder::ZYX});
    const Clip zxy = read_bvh_file(shared_data_dir() / "bvh" / "generic-zxy-19j-crlf.bvh");
    CHECK(zxy.skeleton.rotation_orders() == std::vector<EulerOrder>{EulerOrder::ZXY});
    CHECK(zxy.frame(0)[0] == -44.0003f);
    CHECK(zxy.frame(0)[1] == 93.5663f);
  }

  SUBCASE("the Neuron recordings are recognised as Axis Neuron, the generic ones are not") {
    for (const Expected& e : kFiles) {
      CAPTURE(e.file);
      const Clip clip = read_bvh_file(shared_data_dir() / "bvh" / e.file);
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

  SUBCASE("reader -> writer -> reader keeps the skeleton and every value bit for bit") {
    for (const Expected& e : kFiles) {
      CAPTURE(e.file);
      const Clip a = read_bvh_file(shared_data_dir() / "bvh" / e.file);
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

  SUBCASE("every shared recording loads with the counts of the data README") {
    std::size_t seen = 0;
    for (const auto& entry : std::filesystem::directory_iterator(shared_data_dir() / "bvh"))
      if (entry.path().extension() == ".bvh") ++seen;
    CHECK(seen == std::size(kFiles));  // a new file needs a row here
    for (const Expected& e : kFiles) {
      CAPTURE(e.file);
      const Clip clip = read_bvh_file(shared_data_dir() / "bvh" / e.file);
      CHECK(clip.skeleton.joints.size() == e.joints);
      CHECK(clip.skeleton.end_sites.size() == e.end_sites);
      CHECK(clip.frame_count == e.frames);
      CHECK(clip.frame_time == e.frame_time);
      CHECK(clip.values.size() == clip.frame_count * clip.skeleton.values_per_frame);
      CHECK(clip.warnings.empty());
    }
  }

  SUBCASE("the angle table holds every channel value exactly as in the file") {
    for (const char* name : {"pn-354-209f.bvh", "generic-mixamo-55j-zyx.bvh"}) {
      CAPTURE(name);
      const Clip clip = shared(name);
      std::ostringstream csv;
      write_angles_csv(clip, csv);
      const auto rows = lines_of(csv.str());
      REQUIRE(rows.size() == clip.frame_count + 1);
      const auto header = split(rows[0], ',');
      REQUIRE(header.size() == 2 + clip.skeleton.values_per_frame);
      CHECK(header[0] == "frame");
      CHECK(header[2] == clip.skeleton.joints[0].name + ".Xposition");
      std::size_t different = 0;
      for (std::size_t f = 0; f < clip.frame_count; ++f) {
        const auto row = split(rows[f + 1], ',');
        REQUIRE(row.size() == header.size());
        CHECK(row[0] == std::to_string(f));
        for (std::size_t v = 0; v < clip.skeleton.values_per_frame; ++v) {
          const float a = to_float(row[v + 2]), b = clip.frame(f)[v];
          if (std::memcmp(&a, &b, sizeof a) != 0) ++different;
        }
      }
      CHECK(different == 0);
    }
  }

  SUBCASE("hips height of the 180-value file's first frame is its Yposition value") {
    const Clip clip = shared("pn-180-crlf-2156f.bvh");
    REQUIRE(clip.skeleton.joints[0].channels[1] == Channel::Yposition);
    const float y = clip.frame(0)[1];
    CHECK(y == 93.019646f);
    CHECK(clip.skeleton.joints[0].offset.y == 93.02f);  // replaced, not added
    std::ostringstream csv;
    write_positions_csv(clip, csv);
    const auto rows = lines_of(csv.str());
    REQUIRE(rows.size() == clip.frame_count + 1);
    const auto header = split(rows[0], ',');
    const auto first = split(rows[1], ',');
    REQUIRE(header.size() ==
            2 + 3 * (clip.skeleton.joints.size() + clip.skeleton.end_sites.size()));
    CHECK(header[3] == "Hips.y");
    CHECK(header.back() == "LeftHandPinky3.end.z");
    CHECK(first.size() == header.size());
    CHECK(to_float(first[3]) == y);
    // Every frame: feet below the hips and the head end above them, the figure upright.
    std::size_t head_end_column = 0, right_foot_column = 0;
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == "Head.end.y") head_end_column = c;
      if (header[c] == "RightFoot.y") right_foot_column = c;
    }
    REQUIRE(head_end_column > 0);
    for (std::size_t r = 1; r < rows.size(); r += 97) {
      const auto row = split(rows[r], ',');
      CAPTURE(r);
      CHECK(to_float(row[head_end_column]) > to_float(row[3]) + 40.0f);
      CHECK(to_float(row[right_foot_column]) < to_float(row[3]) - 40.0f);
    }
    // Time column: frame * frame time.
    CHECK(split(rows[101], ',')[1] == "0.8");
  }

  SUBCASE("FK of the T-pose file: the head's end site stands above the hips") {
    const Clip clip = shared("pn-354-tpose-1f.bvh");
    Pose pose(clip.skeleton);
    evaluate_pose(clip.skeleton, clip.frame(0), pose);
    const int head = clip.skeleton.find("Head");
    REQUIRE(head > 0);
    std::size_t head_end = clip.skeleton.end_sites.size();
    for (std::size_t e = 0; e < clip.skeleton.end_sites.size(); ++e)
      if (clip.skeleton.end_sites[e].parent == head) head_end = e;
    REQUIRE(head_end < clip.skeleton.end_sites.size());
    CHECK(clip.skeleton.end_site_name(head_end) == "Head.end");
    const glm::vec3 hips = pose.joint_position(0);
    const glm::vec3 top = pose.end_site_position[head_end];
    // All-zero frame with displacement: every position channel is 0, so each joint sits at
    // its parent's origin and the whole figure collapses onto the root at the origin.
    CHECK(hips.y == 0.0f);
    CHECK(top.y > hips.y);  // by the head's End Site offset, the only length left
    // The rest pose (no values) is the T-pose: head end 50-90 cm above the hips, centred.
    evaluate_pose(clip.skeleton, {}, pose);
    CHECK(pose.end_site_position[head_end].y - pose.joint_position(0).y > 50.0f);
    CHECK(pose.end_site_position[head_end].y - pose.joint_position(0).y < 90.0f);
    CHECK(std::abs(pose.end_site_position[head_end].x) < 1e-4f);
    const int left_hand = clip.skeleton.find("LeftHand");
    const int right_hand = clip.skeleton.find("RightHand");
    CHECK(pose.joint_position(left_hand).x > 50.0f);
    CHECK(pose.joint_position(right_hand).x < -50.0f);
  }

  SUBCASE("the raw motion values of a real text stream decode, 354 at a time") {
    // The file holds 708 values on one line: two consecutive 354-value frames, no framing.
    std::ifstream in(shared_data_dir() / "pn-354-raw-motion-lines.txt", std::ios::binary);
    std::vector<std::string> tokens;
    for (std::string t; in >> t;) tokens.push_back(t);
    REQUIRE(tokens.size() % 354 == 0);
    std::string all, stream;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      if (i % 354 == 0) stream += "0 Avatar00";
      stream += " " + tokens[i];
      all += " " + tokens[i];
      if (i % 354 == 353) stream += " ||\r\n";
    }
    stream += "0 Avatar00" + all + " ||\r\n";  // as one frame it has the wrong count
    const auto sink = decode_whole(bytes_of(stream));
    REQUIRE(sink.frames.size() == tokens.size() / 354);
    CHECK(sink.frames[0].values.size() == 354);
    CHECK(sink.frames[0].values[1] == doctest::Approx(108.673515));
    CHECK(sink.frames[1].values[1] == doctest::Approx(118.671524));
    CHECK(sink.frames[0].with_displacement);
    REQUIRE(sink.errors.size() == 1);
    CHECK(sink.errors[0].error == DecodeError::WrongCount);
  }

  SUBCASE("motion lines of real recordings decode as live text frames, 1-byte reads too") {
    for (const char* name : {"pn-180-crlf-2156f.bvh", "pn-354-209f.bvh", "pn-354-boxing-176f.bvh",
                             "pn-354-tpose-1f.bvh"}) {
      CAPTURE(name);
      const auto lines = motion_lines(shared_data_dir() / "bvh" / name);
      REQUIRE(!lines.empty());
      std::vector<std::uint8_t> stream;
      for (std::size_t i = 0; i < lines.size(); ++i)
        append(stream, std::to_string(i % 2) + " Avatar0" + std::to_string(i % 2) + " " + lines[i] +
                           (i % 3 ? " ||\r\n" : "||\n"));
      const auto whole = decode_whole(stream);
      const auto bytewise = decode_chunked(stream, 5, 1);
      CHECK(whole.errors.empty());
      REQUIRE(whole.frames.size() == lines.size());
      REQUIRE(bytewise.frames.size() == lines.size());
      for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::vector<float> expected = floats_of(lines[i]);
        const auto& f = whole.frames[i];
        REQUIRE(f.values.size() == expected.size());
        CHECK(std::memcmp(f.values.data(), expected.data(), expected.size() * 4) == 0);
        CHECK(f.avatar_index == i % 2);
        CHECK(f.frame_index == i / 2);
        CHECK(bytewise.frames[i] == f);
      }
    }
  }

  SUBCASE("on a real 60 Hz recording, slerping frames f and f+2 predicts frame f+1") {
    const Clip clip = read_bvh_file(shared_data_dir() / "bvh" / "pn-354-sitting-down.bvh");
    const Skeleton& s = clip.skeleton;
    Pose truth(s), guess(s), nearest(s);
    std::vector<float> scratch(s.values_per_frame);
    double linear_error = 0, nearest_error = 0, worst = 0;
    std::size_t samples = 0;
    for (std::size_t f = 0; f + 2 < clip.frame_count; ++f) {
      evaluate_pose(s, clip.frame(f + 1), truth);
      interpolate_pose(s, clip.frame(f), clip.frame(f + 2), 0.5f, InterpolationMode::Linear, false,
                       scratch, guess);
      interpolate_pose(s, clip.frame(f), clip.frame(f + 2), 0.5f, InterpolationMode::Nearest, false,
                       scratch, nearest);
      for (std::size_t j = 0; j < s.joints.size(); ++j) {
        const double e = glm::length(guess.joint_position(j) - truth.joint_position(j));
        linear_error += e;
        worst = std::max(worst, e);
        nearest_error += glm::length(nearest.joint_position(j) - truth.joint_position(j));
        ++samples;
      }
    }
    linear_error /= samples;
    nearest_error /= samples;
    MESSAGE("mean joint error: linear " << linear_error << " cm, nearest " << nearest_error
                                        << " cm; worst linear " << worst << " cm");
    CHECK(linear_error < 0.2);
    CHECK(linear_error < 0.5 * nearest_error);
  }

  SUBCASE("real recordings: exactly their recorded glitches are flagged, nothing freezes") {
    // The discontinuities found by looking at the values (e.g. pn-354-saluting frame 35:
    // RightHandIndex1 Zrotation 91.8 -> 14.1 in one frame). Smooth fast moves stay under
    // 1500 deg/s in all of them.
    struct Expected {
      const char* name;
      std::vector<std::size_t> jumping;
    };
    const Expected files[] = {
        {"pn-354-209f.bvh", {2, 3, 41}},       {"pn-354-boxing-176f.bvh", {15, 38, 39}},
        {"pn-354-saluting.bvh", {21, 22, 23}}, {"pn-354-sitting-down.bvh", {}},
        {"pn-180-crlf-2156f.bvh", {}},
    };
    for (const Expected& file : files) {
      CAPTURE(file.name);
      const Clip clip = read_bvh_file(shared_data_dir() / "bvh" / file.name);
      const auto match = recognize_neuron(clip.skeleton);
      REQUIRE(match.has_value());
      SensorHealth health(match->layout);
      std::vector<std::size_t> jumped;
      std::size_t frozen = 0;
      for (std::size_t f = 0; f < clip.frame_count; ++f) {
        REQUIRE(health.feed(clip.frame(f), static_cast<double>(f) * clip.frame_time));
        for (std::size_t b : health.flagged()) {
          if (health.state(b) == BoneHealth::Frozen) ++frozen;
          if (health.state(b) == BoneHealth::Jump &&
              std::find(jumped.begin(), jumped.end(), b) == jumped.end())
            jumped.push_back(b);
        }
      }
      std::sort(jumped.begin(), jumped.end());
      CHECK(jumped == file.jumping);
      CHECK(frozen == 0);
    }
  }
}
