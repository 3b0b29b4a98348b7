// Lenient, truthful decoding: AIam's "mock_ID mock_name v1 ... vN||" lines are frames, and
// the counters tell bad runs from discarded bytes.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "stream/net/frame_decoder.h"

using namespace mocap;

namespace {

struct Collect : FrameSink {
  std::vector<Frame> frames;
  void on_frame(const Frame& f) override { frames.push_back(f); }
};

std::string values_text(int n, double base) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    s += ' ';
    s += std::to_string(base + i * 0.5);
  }
  return s;
}

void feed(FrameDecoder& d, const std::string& s, FrameSink& sink) {
  d.feed({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}, sink);
}

}  // namespace

TEST_CASE("AIam's mock_ID mock_name lines are frames, avatars told by name") {
  FrameDecoder d;
  Collect c;
  std::string stream;
  for (int f = 0; f < 100; ++f) {
    stream += "mock_ID mock_name" + values_text(180, f) + "||";
    stream += "mock_ID other_name" + values_text(180, -f) + "||\n";
  }
  feed(d, stream, c);
  REQUIRE(c.frames.size() == 200);
  CHECK(d.stats().errors_total() == 0);
  CHECK(d.stats().named_frames == 200);
  CHECK(d.stats().discarded_bytes == 0);
  CHECK(c.frames[0].avatar_index == 0);
  CHECK(c.frames[0].name() == "mock_name");
  CHECK(c.frames[1].avatar_index == 1);
  CHECK(c.frames[1].name() == "other_name");
  CHECK(c.frames[2].values[1] == doctest::Approx(1.5));
  CHECK(c.frames[0].value_count == 180);
}

TEST_CASE("a run of garbage counts once and all its bytes, numbered frames are unchanged") {
  FrameDecoder d;
  Collect c;
  const std::string good = "0 Avatar00" + values_text(180, 1) + " ||\n";
  std::string garbage(4999, '\x01');
  garbage += '\n';  // a run is discarded up to a line end
  feed(d, good + garbage + good, c);
  CHECK(c.frames.size() == 2);
  CHECK(d.stats().errors[static_cast<std::size_t>(DecodeError::Garbage)] == 1);
  CHECK(d.stats().discarded_bytes == 5000);
  CHECK(d.stats().named_frames == 0);
  // A line starting with a name that is no frame is garbage, as before.
  feed(d, "hello world this is no frame||" + good, c);
  CHECK(c.frames.size() == 3);
  CHECK(d.stats().errors[static_cast<std::size_t>(DecodeError::Garbage)] == 2);
  CHECK(d.stats().discarded_bytes == 5000 + 30);
}
