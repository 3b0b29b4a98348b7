// Encodes frames as Axis Neuron sends them: text lines and both 64-byte binary headers.
// Every multi-byte field is written byte by byte in little-endian order, whatever the host.
#include "stream/net/frame_encoder.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstring>

namespace mocap {
namespace {

void put_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
void put_u32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void encode_text(std::span<const float> values, const EncodeOptions& o,
                 std::vector<std::uint8_t>& out) {
  // Worst case per value: "-1.17549435e-38" is 15 characters, plus a space.
  const std::size_t start = out.size();
  out.resize(start + 16 + o.avatar_name.size() + values.size() * 17 + 1 + o.text_values.size() +
             o.text_terminator.size());
  char* const begin = reinterpret_cast<char*>(out.data() + start);
  char* const end = reinterpret_cast<char*>(out.data() + out.size());
  char* p = std::to_chars(begin, end, o.avatar_index).ptr;
  *p++ = ' ';
  p = std::copy(o.avatar_name.begin(), o.avatar_name.end(), p);
  for (float v : values) {
    *p++ = ' ';
    p = std::to_chars(p, end, v).ptr;  // shortest form that reads back as the same float
  }
  if (!o.text_values.empty()) {
    *p++ = ' ';
    p = std::copy(o.text_values.begin(), o.text_values.end(), p);
  }
  p = std::copy(o.text_terminator.begin(), o.text_terminator.end(), p);
  out.resize(start + static_cast<std::size_t>(p - begin));
}

void encode_binary(std::span<const float> values, const EncodeOptions& o,
                   std::vector<std::uint8_t>& out) {
  const std::size_t start = out.size();
  out.resize(start + 64 + 4 * values.size(), 0);
  std::uint8_t* h = out.data() + start;
  h[0] = 0xFF;  // token1 0xDDFF
  h[1] = 0xDD;
  const std::uint8_t version[4] = {0, 0, 1, 1};  // build, revision, minor, major: 1.1.0.0
  std::memcpy(h + 2, version, 4);
  const std::size_t name_size = std::min<std::size_t>(o.avatar_name.size(), 32);
  if (o.format == WireFormat::BinaryOld) {
    put_u32(h + 6, static_cast<std::uint32_t>(values.size()));
    put_u32(h + 10, o.with_displacement ? 1 : 0);
    put_u32(h + 14, o.with_reference ? 1 : 0);
    put_u32(h + 18, o.avatar_index);
    std::memcpy(h + 22, o.avatar_name.data(), name_size);
  } else {
    put_u16(h + 6, static_cast<std::uint16_t>(values.size()));
    h[8] = o.with_displacement ? 1 : 0;
    h[9] = o.with_reference ? 1 : 0;
    put_u32(h + 10, o.avatar_index);
    std::memcpy(h + 14, o.avatar_name.data(), name_size);
    put_u32(h + 46, o.frame_index);
  }
  h[62] = 0xFF;  // token2 0xEEFF
  h[63] = 0xEE;
  std::uint8_t* v = h + 64;
  for (float f : values) {
    put_u32(v, std::bit_cast<std::uint32_t>(f));
    v += 4;
  }
}

}  // namespace

void encode_frame(std::span<const float> values, const EncodeOptions& options,
                  std::vector<std::uint8_t>& out) {
  if (options.format == WireFormat::BinaryCurrent || options.format == WireFormat::BinaryOld)
    encode_binary(values, options, out);
  else
    encode_text(values, options, out);
}

}  // namespace mocap
