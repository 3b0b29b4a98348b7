// Real recordings as a live text stream: every motion line of a shared .bvh file, sent as
// "0 Avatar00 <line> ||\r\n", decodes to exactly the values parse_motion_line reads from it.
#include <doctest/doctest.h>

#include <fstream>
#include <string>
#include <vector>

#include "stream/net/frame_decoder.h"
#include "stream/bvh/motion_line.h"
#include "test_support.h"
#include "wire_test_support.h"

using namespace mocap;
using namespace mocap::test;

namespace {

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

TEST_CASE("motion lines of real recordings decode as live text frames, 1-byte reads too") {
  if (!have_shared_data()) return;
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
    std::vector<float> expected(Frame::kMaxValues);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const auto r = parse_motion_line(lines[i], expected);
      REQUIRE(r.ok());
      const auto& f = whole.frames[i];
      REQUIRE(f.values.size() == r.count);
      CHECK(std::memcmp(f.values.data(), expected.data(), r.count * 4) == 0);
      CHECK(f.avatar_index == i % 2);
      CHECK(f.frame_index == i / 2);
      CHECK(bytewise.frames[i] == f);
    }
  }
}

TEST_CASE("the raw motion values of a real text stream decode, 354 at a time") {
  if (!have_shared_data()) return;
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
