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
