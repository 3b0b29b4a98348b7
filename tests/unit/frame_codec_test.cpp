// Round trips encode -> decode for every wire form, and chunking that must not matter.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "stream/net/frame_decoder.h"
#include "stream/net/frame_encoder.h"
#include "wire_test_support.h"

using namespace mocap;
using namespace mocap::test;

namespace {

constexpr std::size_t kCounts[] = {180, 186, 354, 360};
constexpr WireFormat kFormats[] = {WireFormat::Text, WireFormat::BinaryCurrent,
                                   WireFormat::BinaryOld};

EncodeOptions options_for(WireFormat format, std::size_t count, std::uint32_t avatar,
                          std::uint32_t frame_index) {
  EncodeOptions o;
  o.format = format;
  o.avatar_index = avatar;
  o.avatar_name = avatar == 0 ? "Avatar00" : avatar == 1 ? "Avatar01" : "Performer_2";
  o.with_displacement = count >= 354;
  o.with_reference = count == 186 || count == 360;
  o.frame_index = frame_index;
  return o;
}

// A mixed stream of `frames` frames: formats, counts and avatars vary frame by frame.
struct MixedStream {
  std::vector<std::uint8_t> bytes;
  std::vector<std::vector<float>> values;
  std::vector<EncodeOptions> options;
};
MixedStream mixed_stream(std::size_t frames, std::uint32_t seed) {
  MixedStream s;
  std::mt19937 rng(seed);
  std::uint32_t sender_index[3] = {100, 5000, 7};
  for (std::size_t i = 0; i < frames; ++i) {
    const WireFormat format = kFormats[rng() % 3];
    const std::size_t count = kCounts[rng() % 4];
    const std::uint32_t avatar = rng() % 3;
    auto o = options_for(format, count, avatar, sender_index[avatar]++);
    auto v =
        format == WireFormat::Text ? motion_values(count, rng()) : random_bit_values(count, rng());
    encode_frame(v, o, s.bytes);
    s.values.push_back(std::move(v));
    s.options.push_back(o);
  }
  return s;
}

}  // namespace

TEST_CASE("text frames are encoded exactly as Axis Neuron sends them") {
  std::vector<std::uint8_t> out;
  const float values[] = {1.5f, -0.25f, 0.0f, 108.673515f, 1e-7f};
  EncodeOptions o;
  encode_frame(values, o, out);
  CHECK(std::string(out.begin(), out.end()) == "0 Avatar00 1.5 -0.25 0 108.673515 1e-07 ||\r\n");
}

TEST_CASE("binary headers are little-endian at the documented offsets") {
  std::vector<float> v(354, 1.0f);
  std::vector<std::uint8_t> cur, old;
  EncodeOptions o = options_for(WireFormat::BinaryCurrent, 354, 3, 0x01020304);
  o.avatar_name = "Bob";
  encode_frame(v, o, cur);
  REQUIRE(cur.size() == 64 + 4 * 354);
  CHECK(cur[0] == 0xFF);
  CHECK(cur[1] == 0xDD);
  CHECK(cur[6] == (354 & 0xFF));
  CHECK(cur[7] == (354 >> 8));
  CHECK(cur[8] == 1);
  CHECK(cur[9] == 0);
  CHECK(cur[10] == 3);
  CHECK(cur[14] == 'B');
  CHECK(cur[17] == 0);
  CHECK(cur[46] == 0x04);
  CHECK(cur[49] == 0x01);
  CHECK(cur[62] == 0xFF);
  CHECK(cur[63] == 0xEE);
  CHECK(cur[64 + 3] == 0x3F);  // 1.0f = 0x3F800000, little-endian
  CHECK(cur[64 + 2] == 0x80);

  o.format = WireFormat::BinaryOld;
  encode_frame(v, o, old);
  REQUIRE(old.size() == cur.size());
  CHECK(old[6] == (354 & 0xFF));
  CHECK(old[8] == 0);
  CHECK(old[10] == 1);  // WithDisp i32
  CHECK(old[14] == 0);  // WithReference i32
  CHECK(old[18] == 3);  // AvatarIndex
  CHECK(old[22] == 'B');
  CHECK(old[62] == 0xFF);
  CHECK(old[63] == 0xEE);
}

TEST_CASE("every format and count round-trips bit-exactly") {
  for (WireFormat format : kFormats) {
    for (std::size_t count : kCounts) {
      CAPTURE(to_string(format));
      CAPTURE(count);
      const auto v =
          format == WireFormat::Text ? motion_values(count, 7) : random_bit_values(count, 7);
      std::vector<std::uint8_t> bytes;
      const auto o = options_for(format, count, 1, 42);
      encode_frame(v, o, bytes);
      encode_frame(v, o, bytes);
      const auto sink = decode_whole(bytes);
      CHECK(sink.errors.empty());
      REQUIRE(sink.frames.size() == 2);
      const auto& f = sink.frames[0];
      CHECK(f.format == format);
      CHECK(f.avatar_index == 1);
      CHECK(f.name == "Avatar01");
      CHECK(f.with_displacement == (count >= 354));
      CHECK(f.with_reference == (count == 186 || count == 360));
      CHECK(f.sequence == 1);
      CHECK(sink.frames[1].sequence == 2);
      REQUIRE(f.values.size() == count);
      CHECK(std::memcmp(f.values.data(), v.data(), count * 4) == 0);
      if (format == WireFormat::BinaryCurrent) {
        CHECK(f.sender_frame_index);
        CHECK(f.frame_index == 42);
      } else {
        CHECK_FALSE(f.sender_frame_index);
        CHECK(f.frame_index == 0);
        CHECK(sink.frames[1].frame_index == 1);
      }
    }
  }
}

TEST_CASE("text values of any finite float round-trip bit-exactly") {
  const auto v = random_bit_values(360, 99);
  std::vector<std::uint8_t> bytes;
  encode_frame(v, options_for(WireFormat::Text, 360, 0, 0), bytes);
  const auto sink = decode_whole(bytes);
  REQUIRE(sink.frames.size() == 1);
  CHECK(std::memcmp(sink.frames[0].values.data(), v.data(), 360 * 4) == 0);
}

TEST_CASE("interleaved avatars keep their own counters") {
  std::vector<std::uint8_t> bytes;
  const auto v = motion_values(180, 1);
  for (int i = 0; i < 10; ++i)
    for (std::uint32_t avatar : {0u, 1u, 2u})
      if (avatar != 2 || i % 2 == 0)
        encode_frame(v,
                     options_for(i % 2 ? WireFormat::Text : WireFormat::BinaryOld, 180, avatar, 0),
                     bytes);
  const auto sink = decode_whole(bytes);
  CHECK(sink.errors.empty());
  REQUIRE(sink.frames.size() == 25);
  std::uint32_t expected[3] = {0, 0, 0};
  for (const auto& f : sink.frames) {
    REQUIRE(f.avatar_index < 3);
    CHECK(f.frame_index == expected[f.avatar_index]++);
  }
  CHECK(expected[0] == 10);
  CHECK(expected[2] == 5);
}

TEST_CASE("a expected_values decoder takes only that count, in text and binary") {
  FrameDecoder::Options options;
  options.expected_values = 177;  // e.g. a loaded 19-joint BVH header
  std::vector<std::uint8_t> bytes;
  const auto v177 = motion_values(177, 3), v180 = motion_values(180, 3);
  encode_frame(v177, options_for(WireFormat::Text, 177, 0, 0), bytes);
  encode_frame(v180, options_for(WireFormat::Text, 180, 0, 0), bytes);
  encode_frame(v177, options_for(WireFormat::BinaryCurrent, 177, 0, 9), bytes);
  encode_frame(v180, options_for(WireFormat::BinaryCurrent, 180, 0, 10), bytes);
  const auto sink = decode_whole(bytes, options);
  REQUIRE(sink.frames.size() == 2);
  CHECK(sink.frames[0].values.size() == 177);
  CHECK(sink.frames[1].values.size() == 177);
  CHECK(sink.frames[1].frame_index == 9);
  CHECK(sink.count(DecodeError::WrongCount) == 2);
}

TEST_CASE("a long mixed stream decodes the same whole and in any chunking") {
  const auto s = mixed_stream(3000, 2024);
  const auto whole = decode_whole(s.bytes);
  CHECK(whole.errors.empty());
  REQUIRE(whole.frames.size() == s.values.size());
  for (std::size_t i = 0; i < s.values.size(); ++i) {
    CAPTURE(i);
    const auto& f = whole.frames[i];
    CHECK(f.format == s.options[i].format);
    CHECK(f.avatar_index == s.options[i].avatar_index);
    REQUIRE(f.values.size() == s.values[i].size());
    CHECK(std::memcmp(f.values.data(), s.values[i].data(), f.values.size() * 4) == 0);
    if (f.format == WireFormat::BinaryCurrent) CHECK(f.frame_index == s.options[i].frame_index);
  }
  // One-byte chunks, then random sizes around a frame, then large socket-like reads.
  for (std::size_t max_chunk :
       {std::size_t{1}, std::size_t{7}, std::size_t{3000}, std::size_t{70000}}) {
    for (std::uint32_t seed = 1; seed <= (max_chunk == 1 ? 1u : 12u); ++seed) {
      CAPTURE(max_chunk);
      CAPTURE(seed);
      const auto chunked = decode_chunked(s.bytes, seed, max_chunk);
      CHECK(chunked.errors == whole.errors);
      REQUIRE(chunked.frames.size() == whole.frames.size());
      bool same = true;
      for (std::size_t i = 0; i < whole.frames.size(); ++i)
        same = same && chunked.frames[i] == whole.frames[i];
      CHECK(same);
    }
  }
}

TEST_CASE("stats count frames, bytes and the last format") {
  std::vector<std::uint8_t> bytes;
  encode_frame(motion_values(354, 1), options_for(WireFormat::Text, 354, 0, 0), bytes);
  encode_frame(motion_values(186, 1), options_for(WireFormat::BinaryCurrent, 186, 0, 0), bytes);
  FrameDecoder decoder;
  CollectingSink sink;
  decoder.feed(bytes, sink);
  CHECK(decoder.stats().frames == 2);
  CHECK(decoder.stats().bytes == bytes.size());
  CHECK(decoder.stats().last_format == WireFormat::BinaryCurrent);
  CHECK(decoder.stats().last_value_count == 186);
  CHECK(decoder.stats().errors_total() == 0);
  CHECK(to_string(WireFormat::BinaryOld) == "binary (old header)");
  CHECK(to_string(DecodeError::LineTooLong) == "line too long");
}

TEST_CASE("the text terminator of other senders can be encoded and is decoded") {
  const auto v = motion_values(180, 4);
  std::vector<std::uint8_t> bytes;
  for (std::string_view t : {" ||\n", "||\n", "  ||\r\n", "||", " ||\r\n"}) {
    EncodeOptions o;
    o.text_terminator = t;
    encode_frame(v, o, bytes);
  }
  CHECK(std::string(bytes.end() - 5, bytes.end()) == " ||\r\n");
  const auto sink = decode_whole(bytes);
  CHECK(sink.errors.empty());
  CHECK(sink.frames.size() == 5);
}
