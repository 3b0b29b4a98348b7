// BvhReadOptions::keep_motion_text: each frame's tokens exactly as the file writes them,
// whole or read in pieces, and what the encoder puts on the wire from them.
#include <doctest/doctest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "generated_takes.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/motion_line.h"
#include "stream/net/frame_encoder.h"

using namespace mocap;

namespace {

// The file's motion lines, separators collapsed to one space (the text kept is that).
std::vector<std::string> token_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t at = text.find('\n', text.find("Time:", text.find("MOTION"))) + 1;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string line;
    for (std::size_t i = at; i < end;) {
      while (i < end && is_motion_separator(text[i])) ++i;
      const std::size_t begin = i;
      while (i < end && !is_motion_separator(text[i])) ++i;
      if (i == begin) continue;
      if (!line.empty()) line += ' ';
      line.append(text, begin, i - begin);
    }
    if (!line.empty()) lines.push_back(line);
    at = end + 1;
  }
  return lines;
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("keep_motion_text keeps every frame's tokens as written, whole and in pieces") {
  BvhReadOptions keep;
  keep.keep_motion_text = true;
  // The big one crosses the file reader's 1 MB buffer inside lines; the others have CRLF
  // and tabs.
  for (const char* name : {"neuron-354-big", "neuron-180", "studio-360", "generic-zxy-19j-crlf"}) {
    CAPTURE(name);
    const auto& take = mocap::test::generated_take(name);
    const std::string text = file_text(take.path);
    const std::vector<std::string> expected = token_lines(text);
    for (const Clip& clip : {read_bvh_file(take.path, keep), read_bvh(text, name, keep)}) {
      REQUIRE(clip.has_motion_text());
      REQUIRE(clip.frame_count == expected.size());
      std::size_t same = 0;
      for (std::size_t f = 0; f < clip.frame_count; ++f)
        same += clip.motion_line(f) == expected[f] ? 1 : 0;
      CHECK(same == clip.frame_count);
      CHECK(clip.motion_text.size() <= text.size());
    }
    CHECK_FALSE(read_bvh_file(take.path).has_motion_text());  // only when asked
  }
}

TEST_CASE("keep_motion_text drops the text of a dropped partial last line with its frame") {
  BvhReadOptions keep;
  keep.keep_motion_text = true;
  keep.recover = true;
  const std::string text =
      "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation "
      "Yrotation\n End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: 3\n"
      "Frame Time: 0.01\n1.500000\t-20.000000  3\r\n4 5 6\n7 8";
  const Clip clip = read_bvh(text, "cut.bvh", keep);
  REQUIRE(clip.frame_count == 2);
  REQUIRE(clip.has_motion_text());
  CHECK(clip.motion_line(0) == "1.500000 -20.000000 3");
  CHECK(clip.motion_line(1) == "4 5 6");
}

TEST_CASE("a text frame's text_values go on the wire as they are, after the float values") {
  std::vector<std::uint8_t> out;
  EncodeOptions e;
  e.text_values = "-55.588741 -20.000000 1e-05";
  const float reference[] = {0, 0};
  encode_frame(reference, e, out);
  CHECK(std::string(out.begin(), out.end()) == "0 Avatar00 0 0 -55.588741 -20.000000 1e-05 ||\r\n");
  out.clear();
  encode_frame({}, e, out);
  CHECK(std::string(out.begin(), out.end()) == "0 Avatar00 -55.588741 -20.000000 1e-05 ||\r\n");
}
