// Loopback with bytes the project did not make: a sender written here, byte by byte from
// ../shared/spec/protocol.md (text frames from printf, binary headers poked at their
// documented offsets), not by encode_frame. The client must decode exactly those values.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "net_test_support.h"

using namespace mocap;
using namespace mocap::test;

namespace {

// Known values: frame f, value i -> a number with a few decimals (exact in text).
float known_value(std::size_t f, std::size_t i) {
  return static_cast<float>(static_cast<double>((f * 7919 + i * 104729) % 36000) / 100.0 - 180.0);
}

// "<avatar> <name> v1 ... vN ||\r\n", values printed by printf("%.9g"), not by the encoder.
std::string hand_text_frame(std::size_t f, std::size_t count, unsigned avatar) {
  char head[32];
  std::snprintf(head, sizeof head, "%u Avatar%02u", avatar, avatar);
  std::string s = head;
  char v[32];
  for (std::size_t i = 0; i < count; ++i) {
    std::snprintf(v, sizeof v, " %.9g", static_cast<double>(known_value(f, i)));
    s += v;
  }
  return s + " ||\r\n";
}

void put_u16(std::vector<std::uint8_t>& b, std::size_t at, unsigned v) {
  b[at] = static_cast<std::uint8_t>(v & 0xFF);
  b[at + 1] = static_cast<std::uint8_t>((v >> 8) & 0xFF);
}
void put_u32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k)
    b[at + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(v >> (8 * k));
}

// A binary frame per protocol.md: the current header (b15-b18) or the old one (b11/b12).
std::vector<std::uint8_t> hand_binary_frame(std::size_t f, std::size_t count, bool old_header) {
  std::vector<std::uint8_t> b(64 + 4 * count, 0);
  b[0] = 0xFF;
  b[1] = 0xDD;
  const bool disp = count == 354 || count == 360, ref = count == 186 || count == 360;
  if (old_header) {
    put_u32(b, 6, static_cast<std::uint32_t>(count));
    put_u32(b, 10, disp);
    put_u32(b, 14, ref);
    put_u32(b, 18, 0);  // AvatarIndex
    std::memcpy(&b[22], "Hand", 4);
  } else {
    b[2] = 0;
    b[3] = 0;
    b[4] = 1;
    b[5] = 1;  // data version 1.1.0.0
    put_u16(b, 6, static_cast<unsigned>(count));
    b[8] = disp;
    b[9] = ref;
    put_u32(b, 10, 0);
    std::memcpy(&b[14], "Hand", 4);
    put_u32(b, 46, static_cast<std::uint32_t>(f));
  }
  b[62] = 0xFF;
  b[63] = 0xEE;
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t bits = 0;
    const float v = known_value(f, i);
    std::memcpy(&bits, &v, 4);
    put_u32(b, 64 + 4 * i, bits);  // little-endian whatever the host
  }
  return b;
}

// Writes `bytes` in pieces of 1..97 bytes, so frames arrive split anywhere.
void write_in_pieces(asio::ip::tcp::socket& s, const std::vector<std::uint8_t>& bytes) {
  std::size_t at = 0, piece = 1;
  while (at < bytes.size()) {
    const std::size_t n = std::min(piece, bytes.size() - at);
    write_bytes(s, bytes.data() + at, n);
    at += n;
    piece = piece % 97 + 13;
  }
}

}  // namespace

TEST_CASE("a hand-written sender: text, current and old binary, every layout, split anywhere") {
  constexpr std::size_t kFrames = 40;
  for (const std::size_t count : {180u, 186u, 354u, 360u}) {
    for (const int kind : {0, 1, 2}) {  // text, binary current, binary old
      CAPTURE(count);
      CAPTURE(kind);
      std::vector<std::uint8_t> stream;
      for (std::size_t f = 0; f < kFrames; ++f) {
        if (kind == 0) {
          const std::string t = hand_text_frame(f, count, 0);
          stream.insert(stream.end(), t.begin(), t.end());
        } else {
          const auto b = hand_binary_frame(f, count, kind == 2);
          stream.insert(stream.end(), b.begin(), b.end());
        }
      }
      RawServer server([&](asio::ip::tcp::socket& s, int) { write_in_pieces(s, stream); });
      FrameCollector frames;
      StreamClient client(client_options(server.port(), &frames));
      REQUIRE(wait_until([&] { return frames.size() >= kFrames; }, 20.0));
      const auto items = frames.items();
      REQUIRE(items.size() == kFrames);
      for (std::size_t f = 0; f < kFrames; ++f) {
        REQUIRE(items[f].values.size() == count);
        std::size_t wrong = 0;
        for (std::size_t i = 0; i < count; ++i) wrong += items[f].values[i] != known_value(f, i);
        CHECK_MESSAGE(wrong == 0, "frame " << f);
        CHECK(items[f].format == (kind == 0   ? WireFormat::Text
                                  : kind == 1 ? WireFormat::BinaryCurrent
                                              : WireFormat::BinaryOld));
        if (kind == 1) CHECK(items[f].frame_index == f);
      }
      CHECK(client.status().decoder.errors_total() == 0);
    }
  }
}
