// Bad input is normal input: every fault kind is counted, and the next good frame decodes.
#include <doctest/doctest.h>

#include <random>
#include <string>

#include "stream/net/frame_decoder.h"
#include "stream/net/frame_encoder.h"
#include "wire_test_support.h"

using namespace mocap;
using namespace mocap::test;

namespace {

EncodeOptions text_options(std::uint32_t avatar = 0) {
  EncodeOptions o;
  o.avatar_index = avatar;
  return o;
}
EncodeOptions binary_options(std::size_t count, WireFormat format = WireFormat::BinaryCurrent,
                             std::uint32_t frame_index = 0) {
  EncodeOptions o;
  o.format = format;
  o.with_displacement = count >= 354;
  o.with_reference = count == 186 || count == 360;
  o.frame_index = frame_index;
  return o;
}

std::string text_frame(const std::vector<float>& v, std::string_view terminator = " ||\r\n") {
  std::vector<std::uint8_t> out;
  encode_frame(v, text_options(), out);
  std::string s(out.begin(), out.end() - 5);  // without " ||\r\n"
  return s + std::string(terminator);
}

// Decodes `bytes` whole and in 1-byte and random chunks; all must agree. Returns the whole.
CollectingSink decode_all_ways(const std::vector<std::uint8_t>& bytes,
                               FrameDecoder::Options options = {}) {
  const auto whole = decode_whole(bytes, options);
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const auto chunked = decode_chunked(bytes, seed, seed == 1 ? 1 : 97 * seed, options);
    CHECK(chunked.errors == whole.errors);
    REQUIRE(chunked.frames.size() == whole.frames.size());
    for (std::size_t i = 0; i < whole.frames.size(); ++i)
      CHECK(chunked.frames[i] == whole.frames[i]);
  }
  return whole;
}

void check_values(const CollectingSink::Kept& f, const std::vector<float>& v) {
  REQUIRE(f.values.size() == v.size());
  CHECK(std::memcmp(f.values.data(), v.data(), v.size() * 4) == 0);
}

std::size_t total(const CollectingSink& s) {
  return s.errors.size();
}

}  // namespace

TEST_CASE("all four terminators, '||' without a line break, and the NUL-glued emulator form") {
  const auto v = motion_values(354, 5);
  std::vector<std::uint8_t> bytes;
  append(bytes, text_frame(v, " ||\n"));
  append(bytes, text_frame(v, " ||\r\n"));
  append(bytes, text_frame(v, "||\n"));
  append(bytes, text_frame(v, "  ||\r\n"));
  append(bytes, text_frame(v, " ||"));  // no line break: the next frame follows at once
  append(bytes, text_frame(v, "||"));
  // "0 Avatarname \0<values> ||\r\n\0" [Cyx69/bvhsend]
  std::string glued = text_frame(v, " ||\r\n");
  glued.insert(glued.find("Avatar00 ") + 9, 1, '\0');
  glued.replace(glued.find("Avatar00"), 8, "Avatarname");
  append(bytes, glued);
  bytes.push_back(0);
  append(bytes, text_frame(v));
  const auto sink = decode_all_ways(bytes);
  CHECK(sink.errors.empty());
  REQUIRE(sink.frames.size() == 8);
  for (const auto& f : sink.frames) check_values(f, v);
  CHECK(sink.frames[6].name == "Avatarname");
  CHECK(sink.frames[6].values[0] == v[0]);  // Hips X survives the glued NUL
  CHECK(sink.frames[7].frame_index == 7);
}

TEST_CASE("a stream that changes format is followed, and text cut by a binary frame is truncated") {
  const auto v = motion_values(180, 8);
  std::vector<std::uint8_t> bytes;
  append(bytes, text_frame(v));
  encode_frame(v, binary_options(180), bytes);
  append(bytes, text_frame(v));
  encode_frame(v, binary_options(180, WireFormat::BinaryOld), bytes);
  append(bytes, "0 Avatar00 1.5 2.5");  // cut short by the next binary frame
  encode_frame(v, binary_options(180, WireFormat::BinaryCurrent, 77), bytes);
  append(bytes, text_frame(v));
  const auto sink = decode_all_ways(bytes);
  REQUIRE(sink.frames.size() == 6);
  const WireFormat formats[] = {WireFormat::Text,      WireFormat::BinaryCurrent, WireFormat::Text,
                                WireFormat::BinaryOld, WireFormat::BinaryCurrent, WireFormat::Text};
  for (std::size_t i = 0; i < 6; ++i) {
    CHECK(sink.frames[i].format == formats[i]);
    check_values(sink.frames[i], v);
  }
  CHECK(sink.frames[4].frame_index == 77);
  REQUIRE(total(sink) == 1);
  CHECK(sink.errors[0].error == DecodeError::Truncated);
}

TEST_CASE("garbage between frames is counted once per run and resynchronised") {
  const auto v = motion_values(354, 9);
  std::vector<std::uint8_t> bytes;
  append(bytes, text_frame(v));
  const std::size_t garbage_at = bytes.size();
  append(bytes, "#@! this is not a frame at all\r\nnor is this line\n");
  append(bytes, text_frame(v));
  encode_frame(v, binary_options(354), bytes);
  const std::size_t binary_garbage_at = bytes.size();
  for (int i = 0; i < 300; ++i) bytes.push_back(static_cast<std::uint8_t>(0x80 + i % 100));
  encode_frame(v, binary_options(354), bytes);
  append(bytes, "xyz||");  // garbage glued before a frame on a stream without line breaks
  append(bytes, text_frame(v, "||"));
  const auto sink = decode_all_ways(bytes);
  REQUIRE(sink.frames.size() == 5);
  for (const auto& f : sink.frames) check_values(f, v);
  REQUIRE(sink.count(DecodeError::Garbage) == 3);
  CHECK(total(sink) == 3);
  CHECK(sink.errors[0].offset == garbage_at);
  CHECK(sink.errors[1].offset == binary_garbage_at);
}

TEST_CASE("a truncated text frame followed by a good one") {
  const auto v = motion_values(186, 10);
  const std::string good = text_frame(v);
  SUBCASE("cut, then a line break") {
    std::vector<std::uint8_t> bytes;
    append(bytes, good.substr(0, 700) + "\r\n");
    append(bytes, good);
    const auto sink = decode_all_ways(bytes);
    REQUIRE(sink.frames.size() == 1);
    check_values(sink.frames[0], v);
    CHECK(sink.count(DecodeError::Truncated) == 1);
    CHECK(total(sink) == 1);
  }
  SUBCASE("cut and glued to the next frame: that line is lost, the one after is not") {
    std::vector<std::uint8_t> bytes;
    append(bytes, good.substr(0, 700));
    append(bytes, good);
    append(bytes, good);
    const auto sink = decode_all_ways(bytes);
    REQUIRE(sink.frames.size() == 1);
    check_values(sink.frames[0], v);
    CHECK(total(sink) == 1);
    CHECK(sink.count(DecodeError::Truncated) == 1);  // its own name among its values
  }
  SUBCASE("the connection ends inside a frame") {
    std::vector<std::uint8_t> bytes;
    append(bytes, good);
    append(bytes, good.substr(0, 900));
    const auto sink = decode_all_ways(bytes);
    REQUIRE(sink.frames.size() == 1);
    REQUIRE(total(sink) == 1);
    CHECK(sink.errors[0].error == DecodeError::Truncated);
    CHECK(sink.errors[0].offset == good.size());
  }
}

TEST_CASE("a truncated binary frame followed by good ones") {
  const auto v = motion_values(354, 11);
  std::vector<std::uint8_t> good;
  encode_frame(v, binary_options(354, WireFormat::BinaryCurrent, 5), good);
  for (WireFormat format : {WireFormat::BinaryCurrent, WireFormat::BinaryOld}) {
    for (std::size_t cut : {12, 20, 40, 63, 64, 100, 700, 4 * 354 - 4, 4 * 354, 4 * 354 + 30}) {
      CAPTURE(cut);
      CAPTURE(to_string(format));
      std::vector<std::uint8_t> frame;
      encode_frame(v, binary_options(354, format, 5), frame);
      good.clear();
      encode_frame(v, binary_options(354, format, 5), good);
      std::vector<std::uint8_t> bytes(frame.begin(), frame.end() - cut);
      bytes.insert(bytes.end(), good.begin(), good.end());
      bytes.insert(bytes.end(), good.begin(), good.end());
      const auto sink = decode_all_ways(bytes);
      // Both good frames survive when the cut frame holds the next header's flags
      // (cut >= 10); the last one always does.
      REQUIRE(sink.frames.size() >= 1);
      CHECK(sink.frames.size() == 2);
      for (const auto& f : sink.frames) check_values(f, v);
      // A cut into the header leaves a header without token2.
      CHECK(sink.count(cut > 4 * 354 ? DecodeError::BadHeader : DecodeError::Truncated) == 1);
      CHECK(total(sink) == 1);
    }
  }
  SUBCASE("the connection ends inside a binary frame") {
    std::vector<std::uint8_t> bytes = good;
    bytes.insert(bytes.end(), good.begin(), good.begin() + 500);
    const auto sink = decode_all_ways(bytes);
    CHECK(sink.frames.size() == 1);
    CHECK(sink.count(DecodeError::Truncated) == 1);
  }
}

TEST_CASE("a wrong value count, text and binary") {
  const auto v = motion_values(360, 12);
  const std::vector<float> v181(v.begin(), v.begin() + 181);
  std::vector<std::uint8_t> bytes;
  append(bytes, text_frame(v181));
  append(bytes, text_frame(v));
  append(bytes, "0 Avatar00 ||\r\n");              // no values at all
  encode_frame(v181, binary_options(180), bytes);  // flags say 180, DataCount says 181
  encode_frame(v, binary_options(360), bytes);
  std::vector<float> v1100(1100, 1.0f);
  append(bytes, text_frame(v1100));  // more than a Frame holds
  append(bytes, text_frame(v));
  const auto sink = decode_all_ways(bytes);
  REQUIRE(sink.frames.size() == 3);
  for (const auto& f : sink.frames) check_values(f, v);
  CHECK(sink.count(DecodeError::WrongCount) == 4);
  CHECK(total(sink) == 4);
}

TEST_CASE("an endless line is counted once, memory stays bounded, the next frame decodes") {
  const auto v = motion_values(180, 13);
  for (char first : {'1', 'x'}) {
    CAPTURE(first);
    std::vector<std::uint8_t> bytes;
    append(bytes, text_frame(v));
    bytes.push_back(static_cast<std::uint8_t>(first));
    for (std::size_t i = 0; i < (1 << 20); ++i) bytes.push_back(i % 7 ? '7' : ' ');
    append(bytes, "\n");
    append(bytes, text_frame(v));
    const auto sink = decode_all_ways(bytes);
    REQUIRE(sink.frames.size() == 2);
    for (const auto& f : sink.frames) check_values(f, v);
    CHECK(total(sink) == 1);
    CHECK(sink.count(first == '1' ? DecodeError::LineTooLong : DecodeError::Garbage) == 1);
  }
  SUBCASE("a line that never ends is counted once, not again at the end of the stream") {
    std::vector<std::uint8_t> bytes;
    append(bytes, text_frame(v));
    const std::size_t at = bytes.size();
    for (std::size_t i = 0; i < (1 << 20); ++i) bytes.push_back(i % 5 ? '3' : ' ');
    const auto sink = decode_all_ways(bytes);
    CHECK(sink.frames.size() == 1);
    REQUIRE(total(sink) == 1);
    CHECK(sink.errors[0] == DecodedError{DecodeError::LineTooLong, at + 1});  // after the space
  }
  SUBCASE("and a line just under the bound is still a frame") {
    FrameDecoder::Options o;
    o.max_line_bytes = text_frame(v, " ").size();
    std::vector<std::uint8_t> bytes;
    append(bytes, text_frame(v));          // the line before "||" is exactly the bound
    append(bytes, text_frame(v, "  ||"));  // one byte over
    append(bytes, text_frame(v, "||"));
    const auto sink = decode_all_ways(bytes, o);
    CHECK(sink.frames.size() == 2);
    CHECK(sink.count(DecodeError::LineTooLong) == 1);
  }
}

TEST_CASE("NaN and Inf, text and binary") {
  const auto v = motion_values(180, 14);
  std::vector<std::uint8_t> bytes;
  for (std::string_view bad : {"nan", "-inf", "inf", "1e39", "-NaN", "-1.#IND00", "1.#QNAN0"}) {
    std::string line = text_frame(v);
    const std::size_t at = line.find(' ', line.find("Avatar00") + 9) + 1;  // the 2nd value
    line.replace(at, line.find(' ', at) - at, bad);
    append(bytes, line);
  }
  auto nan_values = v;
  nan_values[100] = std::numeric_limits<float>::quiet_NaN();
  encode_frame(nan_values, binary_options(180), bytes);
  nan_values[100] = -std::numeric_limits<float>::infinity();
  encode_frame(nan_values, binary_options(180, WireFormat::BinaryOld), bytes);
  append(bytes, text_frame(v));
  encode_frame(v, binary_options(180), bytes);
  const auto sink = decode_all_ways(bytes);
  REQUIRE(sink.frames.size() == 2);
  for (const auto& f : sink.frames) check_values(f, v);
  CHECK(sink.count(DecodeError::NonFinite) == 9);
  CHECK(total(sink) == 9);
}

TEST_CASE("a not-a-number value and a single bar") {
  const auto v = motion_values(180, 15);
  std::vector<std::uint8_t> bytes;
  std::string line = text_frame(v);
  line[line.find(' ', 12) + 1] = 'Q';
  append(bytes, line);
  append(bytes, "0 Avatar00 1 2 3 | 4 5\n");
  append(bytes, text_frame(v));
  const auto sink = decode_all_ways(bytes);
  REQUIRE(sink.frames.size() == 1);
  CHECK(sink.count(DecodeError::NotANumber) == 2);
  CHECK(total(sink) == 2);
}

TEST_CASE("a false token2 and an out-of-range DataCount skip one byte and search on") {
  const auto v = motion_values(354, 16);
  std::vector<std::uint8_t> good;
  encode_frame(v, binary_options(354, WireFormat::BinaryCurrent, 1), good);
  for (int kind = 0; kind < 4; ++kind) {
    CAPTURE(kind);
    std::vector<std::uint8_t> bad = good;
    DecodeError expected = DecodeError::BadHeader;
    if (kind == 0) bad[62] = 0x00;  // false token2
    if (kind == 1) bad[9] = 7;      // WithReference neither 0 nor 1 (both readings)
    if (kind == 2) {                // DataCount 0
      bad[6] = bad[7] = 0;
      expected = DecodeError::BadDataCount;
    }
    if (kind == 3) {  // DataCount 5000
      bad[6] = 5000 & 0xFF;
      bad[7] = 5000 >> 8;
      expected = DecodeError::BadDataCount;
    }
    std::vector<std::uint8_t> bytes = good;
    bytes.insert(bytes.end(), bad.begin(), bad.end());
    bytes.insert(bytes.end(), good.begin(), good.end());
    append(bytes, text_frame(v));
    const auto sink = decode_all_ways(bytes);
    REQUIRE(sink.frames.size() == 3);
    for (const auto& f : sink.frames) check_values(f, v);
    REQUIRE(total(sink) == 1);
    CHECK(sink.errors[0].error == expected);
    CHECK(sink.errors[0].offset == good.size());
  }
}

TEST_CASE("FF DD and FF EE bytes inside float data fool neither decoding nor resync") {
  auto v = motion_values(360, 17);
  // Plant the token bytes at every alignment inside the values.
  auto* raw = reinterpret_cast<std::uint8_t*>(v.data());
  const std::uint8_t planted[] = {0xFF, 0xDD, 0xEE, 0xFF, 0xFF, 0xEE, 0xDD, 0xFF};
  for (std::size_t at = 0; at + 8 < 360 * 4; at += 37) std::memcpy(raw + at, planted, 8);
  for (auto& f : v)
    if (!std::isfinite(f)) f = 1.0f;  // an FF exponent byte would be NaN
  std::vector<std::uint8_t> good;
  encode_frame(v, binary_options(360, WireFormat::BinaryCurrent, 3), good);
  std::vector<std::uint8_t> bytes = good;
  // A damaged header (false token2) in front of the same data: the search must skip the
  // planted FF DD without taking any for a header and find the next real frame.
  std::vector<std::uint8_t> bad = good;
  bad[63] = 0x11;
  bytes.insert(bytes.end(), bad.begin(), bad.end());
  bytes.insert(bytes.end(), good.begin(), good.end());
  std::vector<std::uint8_t> old;
  encode_frame(v, binary_options(360, WireFormat::BinaryOld), old);
  bytes.insert(bytes.end(), old.begin(), old.end());
  const auto sink = decode_all_ways(bytes);
  REQUIRE(sink.frames.size() == 3);
  for (const auto& f : sink.frames) check_values(f, v);
  CHECK(sink.frames[2].format == WireFormat::BinaryOld);
  REQUIRE(total(sink) == 1);
  CHECK(sink.errors[0].error == DecodeError::BadHeader);
}

TEST_CASE("a current header with an empty name is not mistaken for an old one") {
  const auto v = motion_values(180, 18);
  EncodeOptions o = binary_options(180, WireFormat::BinaryCurrent, 12345);
  o.avatar_name = "";
  std::vector<std::uint8_t> bytes;
  encode_frame(v, o, bytes);
  const auto sink = decode_all_ways(bytes);
  REQUIRE(sink.frames.size() == 1);
  CHECK(sink.frames[0].format == WireFormat::BinaryCurrent);
  CHECK(sink.frames[0].frame_index == 12345);
}

TEST_CASE("reset forgets a partial frame - the decoder goes on with the next connection") {
  const auto v = motion_values(180, 19);
  const std::string good = text_frame(v);
  FrameDecoder decoder;
  CollectingSink sink;
  decoder.feed(bytes_of(good.substr(0, 300)), sink);
  decoder.reset();
  decoder.feed(bytes_of(good), sink);
  CHECK(sink.frames.size() == 1);
  CHECK(sink.errors.empty());
  CHECK(decoder.stats().bytes == 300 + good.size());
}

TEST_CASE("a long stream with every fault decodes the same in any chunking") {
  std::mt19937 rng(77);
  std::vector<std::uint8_t> bytes;
  std::size_t good_frames = 0;
  for (int i = 0; i < 600; ++i) {
    const std::size_t count = std::array<std::size_t, 4>{180, 186, 354, 360}[rng() % 4];
    const auto v = motion_values(count, rng());
    const WireFormat format =
        std::array{WireFormat::Text, WireFormat::BinaryCurrent, WireFormat::BinaryOld}[rng() % 3];
    std::vector<std::uint8_t> frame;
    EncodeOptions o = binary_options(count, format, static_cast<std::uint32_t>(i));
    o.avatar_index = rng() % 2;
    encode_frame(v, o, frame);
    switch (rng() % 8) {
      case 0:
        frame.resize(frame.size() / 2);
        break;  // truncated
      case 1:
        frame[rng() % frame.size()] = static_cast<std::uint8_t>(rng());
        break;  // flipped
      case 2:
        append(frame, "garbage\n");
        ++good_frames;
        break;
      default:
        ++good_frames;
        break;
    }
    bytes.insert(bytes.end(), frame.begin(), frame.end());
  }
  const auto whole = decode_all_ways(bytes);
  // Flipped bytes may hit nothing that matters; truncations may swallow a neighbour.
  CHECK(whole.frames.size() >= good_frames * 8 / 10);
  CHECK(whole.frames.size() <= good_frames + 80);
  CHECK(total(whole) > 0);
}

TEST_CASE("an avatar named in UTF-8 is a frame - its name is kept") {
  const auto v = motion_values(180, 20);
  std::string line = text_frame(v);
  line.replace(line.find("Avatar00"), 8, "\xE6\xBC\x94\xE5\x91\x98_1");  // "演员_1"
  const auto sink = decode_all_ways(bytes_of(line));
  REQUIRE(sink.frames.size() == 1);
  CHECK(sink.frames[0].name == "\xE6\xBC\x94\xE5\x91\x98_1");
  CHECK(sink.errors.empty());
}
