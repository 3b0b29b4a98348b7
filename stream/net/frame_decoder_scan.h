// Internal to the frame decoder's three files: wire constants, byte classes, and the
// scanner that finds the next '\n', '|' and 0xFF without rescanning.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "stream/bvh/motion_line.h"
#include "stream/model/frame.h"

namespace mocap::decoder_detail {

inline constexpr std::size_t kHeaderBytes = 64;
inline constexpr std::uint8_t kToken1[2] = {0xFF, 0xDD};
inline constexpr std::uint8_t kToken2[2] = {0xFF, 0xEE};
inline constexpr std::size_t kMaxBinaryFrame = kHeaderBytes + 4 * Frame::kMaxValues;

inline std::uint16_t read_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::uint32_t read_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

inline bool is_separator(std::uint8_t c) {
  return is_motion_separator(static_cast<char>(c));
}
inline bool is_digit(std::uint8_t c) {
  return c >= '0' && c <= '9';
}
inline bool is_printable(std::uint8_t c) {
  return c > 0x20 && c < 0x7F;
}
// A line a text sender could have written: printable ASCII and separators only.
inline bool is_textual(const std::uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!is_printable(p[i]) && !is_separator(p[i])) return false;
  return true;
}

// The start of a text frame a sender could have written: "<digits><space><printable>", all
// of it text. Lines found inside binary data rarely pass, so they count as garbage.
inline bool looks_like_text_frame(const std::uint8_t* p, std::size_t n) {
  std::size_t i = 0;
  while (i < n && is_digit(p[i])) ++i;
  if (i == 0 || i + 1 >= n || !is_separator(p[i])) return false;
  while (i < n && is_separator(p[i])) ++i;
  return i < n && is_printable(p[i]) && is_textual(p, n);
}

inline std::size_t neuron_count(bool displacement, bool reference) {
  return (displacement ? 354 : 180) + (reference ? 6 : 0);
}

// Finds the next '\n', '|' and 0xFF in one region with memchr, remembering each answer so
// that lines ending at one of them do not rescan for the others (no quadratic scans).
class SpecialScanner {
 public:
  SpecialScanner(const std::uint8_t* data, std::size_t n) : data_(data), n_(n) {}
  std::size_t next(std::size_t from) {
    return std::min({find(0, '\n', from), find(1, '|', from), find(2, 0xFF, from)});
  }

 private:
  std::size_t find(int i, std::uint8_t c, std::size_t from) {
    if (from < low_[i] || from > at_[i]) {
      const void* hit = std::memchr(data_ + from, c, n_ - from);
      at_[i] = hit ? static_cast<std::size_t>(static_cast<const std::uint8_t*>(hit) - data_) : n_;
      low_[i] = from;
    }
    return at_[i];
  }
  const std::uint8_t* data_;
  std::size_t n_;
  std::size_t at_[3] = {0, 0, 0};
  std::size_t low_[3] = {1, 1, 1};  // low > at: nothing cached yet
};

}  // namespace mocap::decoder_detail
