// FK and the CSV tables on real files: positions that make physical sense, angles exactly
// as in the file, and the writer's formatting.
#include <doctest/doctest.h>

#include <charconv>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "csv_fields.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/bvh/csv_export.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/model/pose.h"
#include "test_support.h"

using namespace mocap;
using mocap::test::lines_of;
using mocap::test::split;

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
