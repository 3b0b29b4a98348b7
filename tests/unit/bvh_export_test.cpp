// FK and the CSV tables on real files: positions that make physical sense, angles exactly
// as in the file, and the writer's formatting.
#include <doctest/doctest.h>

#include <charconv>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/bvh/csv_export.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/model/pose.h"
#include "test_support.h"

using namespace mocap;

namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t p = line.find(sep, start);
    out.push_back(line.substr(start, p == std::string::npos ? std::string::npos : p - start));
    if (p == std::string::npos) return out;
    start = p + 1;
  }
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out = split(text, '\n');
  if (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

float to_float(const std::string& s) {
  float v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  REQUIRE(ec == std::errc());
  REQUIRE(end == s.data() + s.size());
  return v;
}

Clip shared(const char* name) {
  return read_bvh_file(test::shared_data_dir() / "bvh" / name);
}

}  // namespace

TEST_CASE("FK of the T-pose file: the head's end site stands above the hips") {
  if (!test::have_shared_data()) return;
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

TEST_CASE("hips height of the 180-value file's first frame is its Yposition value") {
  if (!test::have_shared_data()) return;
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
  REQUIRE(header.size() == 2 + 3 * (clip.skeleton.joints.size() + clip.skeleton.end_sites.size()));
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

TEST_CASE("the angle table holds every channel value exactly as in the file") {
  if (!test::have_shared_data()) return;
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

TEST_CASE("single-frame exports: header plus the one row") {
  const Skeleton s = neuron_skeleton({});
  std::vector<float> values(s.values_per_frame, 0.0f);
  values[1] = 100.5f;
  std::ostringstream angles, positions;
  write_angles_csv_frame(s, 7, 0.25, values, angles);
  write_positions_csv_frame(s, 7, 0.25, values, positions);
  const auto a = lines_of(angles.str()), p = lines_of(positions.str());
  REQUIRE(a.size() == 2);
  REQUIRE(p.size() == 2);
  CHECK(a[1].starts_with("7,0.25,0,100.5,0,"));
  CHECK(p[1].starts_with("7,0.25,0,100.5,0,"));
  CHECK_THROWS_AS(write_angles_csv_frame(s, 0, 0, std::span<const float>(values).first(3), angles),
                  std::invalid_argument);
}

TEST_CASE("CSV fields with commas or quotes are quoted") {
  CHECK(csv_field("mixamorig:Hips.x") == "mixamorig:Hips.x");
  CHECK(csv_field("a,b") == "\"a,b\"");
  CHECK(csv_field("say \"hi\"") == "\"say \"\"hi\"\"\"");
}

TEST_CASE("writer formatting: tabs, shortest floats, one line per frame") {
  Clip clip;
  clip.skeleton = neuron_skeleton({});
  clip.frame_time = 1.0 / 60.0;
  clip.frame_count = 2;
  clip.values.assign(2 * clip.skeleton.values_per_frame, 0.0f);
  clip.values[0] = 0.1f;
  clip.values[1] = -1.5e-7f;
  clip.values[2] = 123456.79f;
  std::ostringstream out;
  write_bvh(clip, out);
  const std::string text = out.str();
  CHECK(
      text.starts_with("HIERARCHY\nROOT Hips\n{\n\tOFFSET\t0\t104.19426\t0\n\tCHANNELS 6 "
                       "Xposition Yposition Zposition Yrotation Xrotation Zrotation\n\tJOINT "
                       "RightUpLeg\n\t{\n\t\tOFFSET\t-11.5\t0\t0\n"));
  CHECK(
      text.find(
          "\t\t\t\tEnd Site\n\t\t\t\t{\n\t\t\t\t\tOFFSET\t0\t-1.806452\t18.064516\n\t\t\t\t}\n") !=
      std::string::npos);
  CHECK(
      text.find("MOTION\nFrames: 2\nFrame Time: 0.016666666666666666\n0.1 -1.5e-07 123456.79 0 ") !=
      std::string::npos);
  CHECK(bvh_header_text(clip.skeleton) == text.substr(0, text.find("Frames:")));
  std::string line;
  append_motion_line(std::vector<float>{1.0f, -0.0f, 3.25f}, line);
  CHECK(line == "1 -0 3.25\n");
  const Clip back = read_bvh(text);
  CHECK(back.values == clip.values);
  CHECK(recognize_neuron(back.skeleton).has_value());
}

TEST_CASE("writer: every Neuron layout and a skeleton with several roots read back the same") {
  for (std::size_t count : {180u, 186u, 354u, 360u}) {
    const Skeleton s = neuron_skeleton(*layout_for_value_count(count));
    const Clip back = read_bvh(bvh_header_text(s) + "Frames: 0\nFrame Time: 0.01\n");
    CHECK(back.skeleton.values_per_frame == count);
    CHECK(recognize_neuron(back.skeleton)->layout == *layout_for_value_count(count));
    CHECK(bvh_header_text(back.skeleton) == bvh_header_text(s));
  }
  Skeleton two;
  two.add_joint("A", -1, {1, 2, 3}, {Channel::Xrotation});
  two.add_joint("A child", 0, {0, 1, 0}, {Channel::Yrotation});
  two.add_joint("B", -1, {4, 5, 6}, {});
  two.end_sites.push_back({1, {0, 0.5f, 0}});
  two.end_sites.push_back({2, {0, 0, 1}});
  const Clip back = read_bvh(bvh_header_text(two) + "Frames: 1\nFrame Time: 0.01\n1 2\n");
  CHECK(bvh_header_text(back.skeleton) == bvh_header_text(two));
  CHECK(back.skeleton.joints[2].parent == -1);
  // Not depth-first: a child after another root's subtree.
  Skeleton bad;
  bad.add_joint("A", -1, {}, {});
  bad.add_joint("B", -1, {}, {});
  bad.add_joint("A1", 0, {}, {});
  CHECK_THROWS_AS(bvh_header_text(bad), std::invalid_argument);
}
