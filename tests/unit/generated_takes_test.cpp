// The core file behaviours on takes the project makes itself (tests/generated_takes.h), so
// they run on a fresh clone without ../shared/data: counts, the reader -> writer -> reader
// round trip, recognition of both variants in all four layouts, generic skeletons, CRLF and
// tabs, a big file, the live text decoder on the files' motion lines, FK and the CSV tables,
// interpolation and sensor health. Expected values come from how each take was made, or
// from the file's text through the test-side reader (tests/bvh_text_reader.h).
#include <doctest/doctest.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "bvh_text_reader.h"
#include "csv_fields.h"
#include "generated_takes.h"
#include "stream/analysis/sensor_health.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/bvh/csv_export.h"
#include "stream/model/interpolation.h"
#include "stream/model/pose.h"
#include "wire_test_support.h"

using namespace mocap;
using mocap::test::generated_takes;
using mocap::test::lines_of;
using mocap::test::split;
using mocap::test::to_float;

namespace {

bool same_bits(std::span<const float> a, std::span<const float> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

TEST_CASE("generated takes: every layout, variant and spelling reads back as it was made") {
  REQUIRE(generated_takes().size() == 11);
  for (const auto& t : generated_takes()) {
    CAPTURE(t.name);
    const Clip clip = read_bvh_file(t.path);
    const Skeleton& want = t.made.skeleton;
    REQUIRE(clip.skeleton.joints.size() == want.joints.size());
    CHECK(clip.skeleton.end_sites.size() == want.end_sites.size());
    CHECK(clip.skeleton.values_per_frame == want.values_per_frame);
    for (std::size_t j = 0; j < want.joints.size(); ++j) {
      CHECK(clip.skeleton.joints[j].name == want.joints[j].name);
      CHECK(clip.skeleton.joints[j].parent == want.joints[j].parent);
      CHECK(clip.skeleton.joints[j].channels == want.joints[j].channels);
    }
    CHECK(clip.frame_count == t.made.frame_count);
    CHECK(clip.frame_time == doctest::Approx(t.made.frame_time).epsilon(1e-9));
    CHECK(clip.warnings.empty());
    // Every value bit for bit as made (the writer's shortest text reads back exactly).
    CHECK(same_bits(clip.values, t.made.values));
    // And as the file's text says, read by the test's own reader.
    const test::BvhText text = test::read_bvh_text(t.path);
    REQUIRE(text.rows.size() == clip.frame_count);
    for (std::size_t f = 0; f < clip.frame_count; f += 97)
      CHECK(same_bits(clip.frame(f), text.rows[f]));
  }
}

TEST_CASE(
    "generated takes: reader -> writer -> reader keeps every bit, the writer is deterministic") {
  for (const auto& t : generated_takes()) {
    CAPTURE(t.name);
    const Clip a = read_bvh_file(t.path);
    std::ostringstream text;
    write_bvh(a, text);
    const Clip b = read_bvh(text.str(), "round-trip");
    CHECK(b.skeleton.joints.size() == a.skeleton.joints.size());
    CHECK(b.frame_count == a.frame_count);
    CHECK(same_bits(a.values, b.values));
    std::ostringstream again;
    write_bvh(b, again);
    CHECK(again.str() == text.str());
  }
}

TEST_CASE("generated takes: both variants in all four layouts are recognised, generic ones not") {
  std::size_t neuron = 0;
  for (const auto& t : generated_takes()) {
    CAPTURE(t.name);
    const Clip clip = read_bvh_file(t.path);
    const auto match = recognize_neuron(clip.skeleton);
    if (!t.layout) {
      CHECK_FALSE(match.has_value());
      continue;
    }
    ++neuron;
    REQUIRE(match.has_value());
    CHECK(match->layout == *t.layout);
    CHECK(match->layout.value_count() == clip.skeleton.values_per_frame);
    CHECK((match->reference_joint >= 0) == t.layout->reference);
  }
  CHECK(neuron == 9);
}

TEST_CASE("generated takes: punctuated names and the rotation orders of generic skeletons") {
  const Clip mixamo = read_bvh_file(test::generated_take("generic-mixamo-zyx").path);
  CHECK(mixamo.skeleton.joints[0].name == "mixamorig:Hips");
  CHECK(mixamo.skeleton.find("mixamorig:LeftHandPinky3") > 0);
  CHECK(mixamo.skeleton.rotation_orders() == std::vector<EulerOrder>{EulerOrder::ZYX});
  const auto& zxy_take = test::generated_take("generic-zxy-19j-crlf");
  const Clip zxy = read_bvh_file(zxy_take.path);
  CHECK(zxy.skeleton.joints.size() == 19);
  CHECK(zxy.skeleton.rotation_orders() == std::vector<EulerOrder>{EulerOrder::ZXY});
  const test::BvhText text = test::read_bvh_text(zxy_take.path);
  CHECK(zxy.frame(0)[0] == text.rows[0][0]);
  CHECK(zxy.frame(0)[1] == text.rows[0][1]);
}

TEST_CASE("generated takes: motion lines decode as live text frames, 1-byte reads too") {
  for (const char* name : {"neuron-180", "neuron-354", "studio-360", "neuron-186"}) {
    CAPTURE(name);
    const test::BvhText file = test::read_bvh_text(test::generated_take(name).path);
    std::vector<std::uint8_t> stream;
    for (std::size_t i = 0; i < file.row_text.size(); ++i) {
      std::string line = file.row_text[i];
      std::replace(line.begin(), line.end(), '\t', ' ');  // a sender separates by spaces
      test::append(stream, std::to_string(i % 2) + " Avatar0" + std::to_string(i % 2) + " " + line +
                               (i % 3 ? " ||\r\n" : "||\n"));
    }
    const auto whole = test::decode_whole(stream);
    const auto bytewise = test::decode_chunked(stream, 5, 1);
    CHECK(whole.errors.empty());
    REQUIRE(whole.frames.size() == file.rows.size());
    REQUIRE(bytewise.frames.size() == file.rows.size());
    for (std::size_t i = 0; i < file.rows.size(); ++i) {
      const auto& f = whole.frames[i];
      CHECK(same_bits(f.values, file.rows[i]));
      CHECK(f.avatar_index == i % 2);
      CHECK(bytewise.frames[i] == f);
    }
  }
}

TEST_CASE("generated takes: the hips' Yposition replaces the OFFSET, positions and angles CSV") {
  const auto& t = test::generated_take("neuron-180");
  const Clip clip = read_bvh_file(t.path);
  const test::BvhText text = test::read_bvh_text(t.path);
  REQUIRE(clip.skeleton.joints[0].channels[1] == Channel::Yposition);
  CHECK(clip.skeleton.joints[0].offset.y != 0.0f);  // or replacing and adding look the same
  std::ostringstream csv;
  write_positions_csv(clip, csv);
  const auto rows = lines_of(csv.str());
  REQUIRE(rows.size() == clip.frame_count + 1);
  const auto header = split(rows[0], ',');
  CHECK(header[3] == "Hips.y");
  std::size_t head_end = 0, right_foot = 0;
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == "Head.end.y") head_end = c;
    if (header[c] == "RightFoot.y") right_foot = c;
  }
  REQUIRE(head_end > 0);
  REQUIRE(right_foot > 0);
  for (std::size_t r = 1; r < rows.size(); r += 7) {
    CAPTURE(r);
    const auto row = split(rows[r], ',');
    CHECK(to_float(row[3]) == text.rows[r - 1][1]);  // the value, not OFFSET + value
    CHECK(to_float(row[head_end]) > to_float(row[3]) + 40.0f);
    CHECK(to_float(row[right_foot]) < to_float(row[3]) - 40.0f);
  }
  for (const char* name : {"neuron-354", "generic-mixamo-zyx"}) {
    CAPTURE(name);
    const auto& a = test::generated_take(name);
    const Clip c = read_bvh_file(a.path);
    const test::BvhText file = test::read_bvh_text(a.path);
    std::ostringstream angles;
    write_angles_csv(c, angles);
    const auto lines = lines_of(angles.str());
    REQUIRE(lines.size() == c.frame_count + 1);
    std::size_t different = 0;
    for (std::size_t f = 0; f < c.frame_count; ++f) {
      const auto row = split(lines[f + 1], ',');
      REQUIRE(row.size() == 2 + c.skeleton.values_per_frame);
      for (std::size_t v = 0; v < c.skeleton.values_per_frame; ++v)
        if (to_float(row[v + 2]) != file.rows[f][v]) ++different;
    }
    CHECK(different == 0);
  }
}

TEST_CASE("generated takes: slerping frames f and f+2 of the demo motion predicts frame f+1") {
  const Clip clip = read_bvh_file(test::generated_take("neuron-354").path);
  const Skeleton& s = clip.skeleton;
  Pose truth(s), guess(s), nearest(s);
  std::vector<float> scratch(s.values_per_frame);
  double linear_error = 0, nearest_error = 0;
  for (std::size_t f = 0; f + 2 < clip.frame_count; ++f) {
    evaluate_pose(s, clip.frame(f + 1), truth);
    interpolate_pose(s, clip.frame(f), clip.frame(f + 2), 0.5f, InterpolationMode::Linear, false,
                     scratch, guess);
    interpolate_pose(s, clip.frame(f), clip.frame(f + 2), 0.5f, InterpolationMode::Nearest, false,
                     scratch, nearest);
    for (std::size_t j = 0; j < s.joints.size(); ++j) {
      linear_error += glm::length(guess.joint_position(j) - truth.joint_position(j));
      nearest_error += glm::length(nearest.joint_position(j) - truth.joint_position(j));
    }
  }
  MESSAGE("summed joint error: linear " << linear_error << " cm, nearest " << nearest_error
                                        << " cm");
  CHECK(nearest_error > 0.0);
  CHECK(linear_error < 0.25 * nearest_error);
}

TEST_CASE("generated takes: the demo motion flags no sensor, one glitch flags exactly its bone") {
  for (const char* name : {"neuron-354", "studio-180"}) {
    CAPTURE(name);
    Clip clip = read_bvh_file(test::generated_take(name).path);
    const auto match = recognize_neuron(clip.skeleton);
    REQUIRE(match.has_value());
    const std::size_t glitch_bone = 38, glitch_frame = 70;
    const int joint = match->joint_of_bone[glitch_bone];
    REQUIRE(joint >= 0);
    const Joint& j = clip.skeleton.joints[static_cast<std::size_t>(joint)];
    for (std::size_t k = 0; k < j.channels.size(); ++k)
      if (is_rotation(j.channels[k])) {
        clip.frame(glitch_frame)[j.first_value + k] += 120.0f;  // 7200 deg/s for one frame
        break;
      }
    SensorHealth health(match->layout);
    std::vector<std::size_t> jumped;
    for (std::size_t f = 0; f < clip.frame_count; ++f) {
      REQUIRE(health.feed(clip.frame(f), static_cast<double>(f) * clip.frame_time));
      for (std::size_t b : health.flagged())
        if (std::find(jumped.begin(), jumped.end(), b) == jumped.end()) jumped.push_back(b);
    }
    CHECK(jumped == std::vector<std::size_t>{glitch_bone});
  }
}
