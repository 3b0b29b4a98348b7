// The binary scanner: a 64-byte header read both ways (current and old layout, whichever
// is self-consistent), a frame cut short by the next header, float32 values bit-exact.
#include <bit>
#include <cstring>

#include "stream/net/frame_decoder.h"
#include "stream/net/frame_decoder_scan.h"

namespace mocap {

using namespace decoder_detail;

// One reading of a 64-byte header (current or old layout).
struct FrameDecoder::BinaryHeader {
  WireFormat format = WireFormat::Unknown;
  std::uint32_t count = 0;
  bool displacement = false;
  bool reference = false;
  std::uint32_t avatar = 0;
  const std::uint8_t* name = nullptr;  // 32 bytes, NUL-padded
  std::uint32_t frame_index = 0;
  int score = 0;  // 0: implausible; higher: more self-consistent
};

namespace {

int score_reading(std::uint32_t count, std::uint32_t disp, std::uint32_t ref, bool accepted) {
  if (disp > 1 || ref > 1 || count == 0 || count > Frame::kMaxValues) return 0;
  return 1 + (accepted ? 2 : 0) + (count == neuron_count(disp, ref) ? 1 : 0);
}

}  // namespace

namespace {

// Both readings of a header at h (64 bytes). Returns the better plausible one (score 0: none).
template <class Header, class Accept>
Header read_header(const std::uint8_t* h, WireFormat preferred, Accept accepted) {
  Header cur;
  cur.format = WireFormat::BinaryCurrent;
  cur.count = read_u16(h + 6);
  cur.displacement = h[8] == 1;
  cur.reference = h[9] == 1;
  cur.avatar = read_u32(h + 10);
  cur.name = h + 14;
  cur.frame_index = read_u32(h + 46);
  cur.score = score_reading(cur.count, h[8], h[9], accepted(cur.count));

  Header old;
  old.format = WireFormat::BinaryOld;
  old.count = read_u32(h + 6);
  const std::uint32_t disp = read_u32(h + 10), ref = read_u32(h + 14);
  old.displacement = disp == 1;
  old.reference = ref == 1;
  old.avatar = read_u32(h + 18);
  old.name = h + 22;
  old.score = score_reading(old.count, disp, ref, accepted(old.count));

  if (cur.score != old.score) return cur.score > old.score ? cur : old;
  // Equally good readings happen only for a current header with an empty name (or an old
  // one whose flags and index are 0 and 0): the non-empty name decides, then the stream.
  if (cur.name[0] == 0 && old.name[0] != 0) return old;
  if (old.name[0] == 0 && cur.name[0] != 0) return cur;
  return preferred == WireFormat::BinaryOld ? old : cur;
}

// Why neither reading of a header with both tokens is plausible.
DecodeError header_error(const std::uint8_t* h) {
  const bool cur_flags = h[8] <= 1 && h[9] <= 1;
  const bool old_flags = read_u32(h + 10) <= 1 && read_u32(h + 14) <= 1;
  return cur_flags || old_flags ? DecodeError::BadDataCount : DecodeError::BadHeader;
}

}  // namespace

// A binary frame at d[p] (d[p] == 0xFF). False when it is unfinished (the caller keeps it
// from p); otherwise p moves past what was decoded or rejected.
bool FrameDecoder::scan_binary(const std::uint8_t* d, std::size_t n, std::size_t& p,
                               std::uint64_t base, FrameSink& sink) {
  if (n - p < 2) {
    need_ = 2;
    text_scanned_ = 0;
    return false;
  }
  if (d[p + 1] != kToken1[1]) {
    fail_unrecognized(DecodeError::Garbage, base + p, sink);
    discarding_ = true;
    ++p;
    return true;
  }
  if (n - p < kHeaderBytes) {
    need_ = kHeaderBytes;
    text_scanned_ = 0;
    return false;
  }
  const std::uint8_t* h = d + p;
  const auto accepted = [this](std::size_t count) { return is_accepted(count); };
  const bool tokens = h[62] == kToken2[0] && h[63] == kToken2[1];
  BinaryHeader header;
  if (tokens) header = read_header<BinaryHeader>(h, last_binary_, accepted);
  if (header.score == 0) {
    // A false candidate (FF DD inside other data, or a damaged header): skip one byte.
    fail_unrecognized(tokens ? header_error(h) : DecodeError::BadHeader, base + p, sink);
    discarding_ = true;
    ++p;
    return true;
  }
  const std::size_t size = kHeaderBytes + 4 * std::size_t{header.count};
  if (n - p < size) {
    need_ = size;
    text_scanned_ = 0;
    return false;
  }
  if (const std::size_t cut = find_cut(h, size); cut != 0) {
    fail(DecodeError::Truncated, base + p, sink);
    p += cut;
    return true;
  }
  if (header.score < 3) {  // a plausible header of a count we do not take
    fail(DecodeError::WrongCount, base + p, sink);
  } else {
    decode_binary(h, header, size, base + p, sink);
  }
  p += size;
  return true;
}

// Where a header inside this frame's values begins (the sender cut this frame short), or 0.
std::size_t FrameDecoder::find_cut(const std::uint8_t* h, std::size_t size) const {
  const auto accepted = [this](std::size_t count) { return is_accepted(count); };
  for (std::size_t q = kHeaderBytes; q + 1 < size; ++q) {
    const void* hit = std::memchr(h + q, 0xFF, size - 1 - q);
    if (!hit) break;
    q = static_cast<std::size_t>(static_cast<const std::uint8_t*>(hit) - h);
    if (h[q + 1] != kToken1[1]) continue;
    const std::uint8_t* e = h + q;
    const std::size_t left = size - q;
    if (left >= kHeaderBytes) {
      if (e[62] == kToken2[0] && e[63] == kToken2[1] &&
          read_header<BinaryHeader>(e, last_binary_, accepted).score > 0)
        return q;
    } else if (left >= 10) {
      // Only the start of the next header is inside: its flags and count must agree.
      const auto agree = [&](std::uint32_t count, std::uint32_t disp, std::uint32_t ref) {
        return disp <= 1 && ref <= 1 &&
               (count == neuron_count(disp, ref) ||
                (options_.expected_values != 0 && count == options_.expected_values));
      };
      // (An old header's u32 DataCount has zero upper bytes where the flags would be.)
      if (agree(read_u16(e + 6), e[8], e[9]) ||
          (e[8] == 0 && e[9] == 0 && is_accepted(read_u16(e + 6))) ||
          (left >= 18 && agree(read_u32(e + 6), read_u32(e + 10), read_u32(e + 14))))
        return q;
    }
  }
  return 0;
}

// Values: float32 little-endian; any NaN/Inf rejects the frame.
void FrameDecoder::decode_binary(const std::uint8_t* h, const BinaryHeader& header,
                                 std::size_t size, std::uint64_t offset, FrameSink& sink) {
  const std::uint8_t* v = h + kHeaderBytes;
  std::uint32_t exponent_all_ones = 0;
  for (std::size_t i = 0; i < header.count; ++i) {
    std::uint32_t bits;
    if constexpr (std::endian::native == std::endian::little)
      std::memcpy(&bits, v + 4 * i, 4);
    else
      bits = read_u32(v + 4 * i);
    exponent_all_ones |= static_cast<std::uint32_t>((bits & 0x7F800000u) == 0x7F800000u);
    frame_.values[i] = std::bit_cast<float>(bits);
  }
  if (exponent_all_ones) {
    fail(DecodeError::NonFinite, offset, sink);
    return;
  }
  last_binary_ = header.format;
  frame_.avatar_index = header.avatar;
  std::size_t name_size = 0;
  while (name_size < Frame::kMaxName && header.name[name_size] != 0) ++name_size;
  std::memcpy(frame_.avatar_name.data(), header.name, name_size);
  frame_.avatar_name[name_size] = '\0';
  frame_.format = header.format;
  frame_.text_values = {};
  frame_.with_displacement = header.displacement;
  frame_.with_reference = header.reference;
  frame_.value_count = header.count;
  frame_.sender_frame_index = header.format == WireFormat::BinaryCurrent;
  frame_.frame_index = frame_.sender_frame_index ? header.frame_index : next_counter(header.avatar);
  emit(sink, size);
}

}  // namespace mocap
