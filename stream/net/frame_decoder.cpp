// The incremental wire decoder: text lines and the two binary headers, told apart per frame.
//
// Bytes are decoded straight out of the caller's chunk; only the one unfinished frame at a
// chunk's end is copied into a fixed buffer, and only the bytes that can finish it are
// appended to it, so splitting the stream differently never changes the result.
#include "stream/net/frame_decoder.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include "stream/bvh/motion_line.h"
#include "stream/model/neuron_skeleton.h"

namespace mocap {
namespace {

constexpr std::size_t kHeaderBytes = 64;
constexpr std::uint8_t kToken1[2] = {0xFF, 0xDD};
constexpr std::uint8_t kToken2[2] = {0xFF, 0xEE};
constexpr std::size_t kMaxBinaryFrame = kHeaderBytes + 4 * Frame::kMaxValues;

std::uint16_t read_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
std::uint32_t read_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

bool is_separator(std::uint8_t c) {
  return is_motion_separator(static_cast<char>(c));
}
bool is_digit(std::uint8_t c) {
  return c >= '0' && c <= '9';
}
bool is_printable(std::uint8_t c) {
  return c > 0x20 && c < 0x7F;
}
// A line a text sender could have written: printable ASCII and separators only.
bool is_textual(const std::uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!is_printable(p[i]) && !is_separator(p[i])) return false;
  return true;
}

// The start of a text frame a sender could have written: "<digits><space><printable>", all
// of it text. Lines found inside binary data rarely pass, so they count as garbage.
bool looks_like_text_frame(const std::uint8_t* p, std::size_t n) {
  std::size_t i = 0;
  while (i < n && is_digit(p[i])) ++i;
  if (i == 0 || i + 1 >= n || !is_separator(p[i])) return false;
  while (i < n && is_separator(p[i])) ++i;
  return i < n && is_printable(p[i]) && is_textual(p, n);
}

std::size_t neuron_count(bool displacement, bool reference) {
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

}  // namespace

std::string_view to_string(WireFormat f) {
  switch (f) {
    case WireFormat::Text:
      return "text";
    case WireFormat::BinaryCurrent:
      return "binary";
    case WireFormat::BinaryOld:
      return "binary (old header)";
    case WireFormat::Unknown:
      break;
  }
  return "unknown";
}

std::string_view to_string(DecodeError e) {
  switch (e) {
    case DecodeError::Garbage:
      return "garbage bytes";
    case DecodeError::NotANumber:
      return "value is not a number";
    case DecodeError::NonFinite:
      return "NaN or Inf value";
    case DecodeError::WrongCount:
      return "wrong value count";
    case DecodeError::LineTooLong:
      return "line too long";
    case DecodeError::BadHeader:
      return "bad binary header";
    case DecodeError::BadDataCount:
      return "bad DataCount";
    case DecodeError::Truncated:
      return "truncated frame";
    case DecodeError::kCount:
      break;
  }
  return "unknown error";
}

std::uint64_t DecoderStats::errors_total() const {
  std::uint64_t total = 0;
  for (auto n : errors) total += n;
  return total;
}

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

FrameDecoder::FrameDecoder() : FrameDecoder(Options{}) {}

FrameDecoder::FrameDecoder(Options options) : options_(options) {
  options_.max_line_bytes = std::clamp<std::size_t>(options_.max_line_bytes, 64, 64 << 20);
  capacity_ = std::max(options_.max_line_bytes + 16, kMaxBinaryFrame + 16);
  buffer_ = std::make_unique<std::uint8_t[]>(capacity_);
}

void FrameDecoder::reset() {
  buffered_ = 0;
  need_ = 0;
  text_scanned_ = 0;
  discarding_ = false;
  in_bad_run_ = false;
}

bool FrameDecoder::is_accepted(std::size_t count) const {
  if (options_.expected_values != 0) return count == options_.expected_values;
  return count == 180 || count == 186 || count == 354 || count == 360;
}

std::uint32_t FrameDecoder::next_counter(std::uint32_t avatar) {
  for (auto& c : counters_)
    if (c.used && c.avatar == avatar) return c.next++;
  for (auto& c : counters_)
    if (!c.used) {
      c = {avatar, 1, true};
      return 0;
    }
  // More avatars than slots: reuse one in turn (a counter restarts; memory stays bounded).
  counters_[counter_victim_] = {avatar, 1, true};
  counter_victim_ = (counter_victim_ + 1) % counters_.size();
  return 0;
}

void FrameDecoder::emit(FrameSink& sink) {
  frame_.sequence = ++stats_.frames;
  stats_.last_format = frame_.format;
  stats_.last_value_count = frame_.value_count;
  in_bad_run_ = false;
  sink.on_frame(frame_);
}

void FrameDecoder::fail(DecodeError error, std::uint64_t offset, FrameSink& sink) {
  ++stats_.errors[static_cast<std::size_t>(error)];
  in_bad_run_ = false;
  sink.on_error(error, offset);
}

// Garbage and failed header candidates come in runs (every byte of a false header is
// skipped singly): a run is counted once, until something recognisable comes.
void FrameDecoder::fail_unrecognized(DecodeError error, std::uint64_t offset, FrameSink& sink) {
  if (in_bad_run_) return;
  fail(error, offset, sink);
  in_bad_run_ = true;
}

// An error in a text line that may be no text frame at all (bytes of binary data after a
// false header): counted as its kind only when the line looks like a frame.
void FrameDecoder::fail_text(bool frame_like, DecodeError error, std::uint64_t offset,
                             FrameSink& sink) {
  if (frame_like)
    fail(error, offset, sink);
  else
    fail_unrecognized(DecodeError::Garbage, offset, sink);
}

namespace {

int score_reading(std::uint32_t count, std::uint32_t disp, std::uint32_t ref, bool accepted) {
  if (disp > 1 || ref > 1 || count == 0 || count > Frame::kMaxValues) return 0;
  return 1 + (accepted ? 2 : 0) + (count == neuron_count(disp, ref) ? 1 : 0);
}

}  // namespace

// Decodes text line [line, line+size) that ended with "||".
void FrameDecoder::decode_text(const std::uint8_t* line, std::size_t size, std::uint64_t offset,
                               FrameSink& sink) {
  std::size_t i = 0;
  std::uint64_t avatar = 0;
  while (i < size && is_digit(line[i]) && i < 10) avatar = avatar * 10 + (line[i++] - '0');
  if (i == size || !is_separator(line[i]) || avatar > 0xFFFFFFFFu) {
    fail_text(looks_like_text_frame(line, size), DecodeError::NotANumber, offset, sink);
    return;
  }
  while (i < size && is_separator(line[i])) ++i;
  const std::size_t name_begin = i;
  while (i < size && !is_separator(line[i])) {
    // A name is printable ASCII or UTF-8 (an avatar may be named in any language).
    if (!is_printable(line[i]) && (line[i] < 0x80 || line[i] == 0xFF)) {
      fail_unrecognized(DecodeError::Garbage, offset, sink);
      return;
    }
    ++i;
  }
  const std::size_t name_size = std::min(i - name_begin, Frame::kMaxName);

  const std::string_view values(reinterpret_cast<const char*>(line) + i, size - i);
  const MotionLineResult r = parse_motion_line(values, frame_.values);
  switch (r.status) {
    case MotionLineResult::Status::Ok:
      break;
    case MotionLineResult::Status::NotANumber: {
      const std::size_t at = i + r.error_column;
      std::size_t end = at;
      while (end < size && !is_separator(line[end])) ++end;
      // This frame's own name among its values: the sender cut the frame short and began
      // the next one ("... 1.5 2<cut>0 Avatar00 ...").
      const std::size_t name_length = i - name_begin;
      if (end - at == name_length && std::memcmp(line + at, line + name_begin, name_length) == 0) {
        fail(DecodeError::Truncated, offset, sink);
        return;
      }
      fail_text(is_textual(line + at, end - at), DecodeError::NotANumber, offset + at, sink);
      return;
    }
    case MotionLineResult::Status::NonFinite:
      fail(DecodeError::NonFinite, offset + i + r.error_column, sink);
      return;
    case MotionLineResult::Status::TooMany:
      fail(DecodeError::WrongCount, offset, sink);
      return;
  }
  if (!is_accepted(r.count)) {
    fail(DecodeError::WrongCount, offset, sink);
    return;
  }
  frame_.avatar_index = static_cast<std::uint32_t>(avatar);
  std::memcpy(frame_.avatar_name.data(), line + name_begin, name_size);
  frame_.avatar_name[name_size] = '\0';
  frame_.format = WireFormat::Text;
  frame_.value_count = static_cast<std::uint32_t>(r.count);
  const auto layout = layout_for_value_count(r.count);
  frame_.with_displacement = layout && layout->displacement;
  frame_.with_reference = layout && layout->reference;
  frame_.frame_index = next_counter(frame_.avatar_index);
  frame_.sender_frame_index = false;
  emit(sink);
}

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

std::size_t FrameDecoder::consume(const std::uint8_t* d, std::size_t n, std::uint64_t base,
                                  std::size_t scanned, FrameSink& sink) {
  const auto accepted = [this](std::size_t count) { return is_accepted(count); };
  SpecialScanner scan(d, n);
  const std::size_t max_line = options_.max_line_bytes;
  std::size_t p = 0;
  while (true) {
    if (discarding_) {
      // Skip to the next line terminator ('\n' or '|') or the start of a binary frame.
      std::size_t from = p;
      while (true) {
        const std::size_t e = scan.next(from);
        if (e == n) return n;
        if (d[e] == 0xFF) {
          if (e + 1 == n) {  // FF DD may be split: keep the FF
            need_ = 2;
            text_scanned_ = 0;
            return e;
          }
          if (d[e + 1] != 0xDD) {
            from = e + 1;
            continue;
          }
          p = e;
        } else {
          p = e + 1;
        }
        break;
      }
      discarding_ = false;
    }

    // A frame starts here: white space, NULs and the bars of a split "||" go first.
    while (p < n && (is_separator(d[p]) || d[p] == '|')) ++p;
    if (p == n) return n;

    if (d[p] == 0xFF) {
      if (n - p < 2) {
        need_ = 2;
        text_scanned_ = 0;
        return p;
      }
      if (d[p + 1] != kToken1[1]) {
        fail_unrecognized(DecodeError::Garbage, base + p, sink);
        discarding_ = true;
        ++p;
        continue;
      }
      if (n - p < kHeaderBytes) {
        need_ = kHeaderBytes;
        text_scanned_ = 0;
        return p;
      }
      const std::uint8_t* h = d + p;
      BinaryHeader header;
      if (h[62] == kToken2[0] && h[63] == kToken2[1])
        header = read_header<BinaryHeader>(h, last_binary_, accepted);
      if (header.score == 0) {
        // A false candidate (FF DD inside other data, or a damaged header): skip one byte.
        const bool tokens = h[62] == kToken2[0] && h[63] == kToken2[1];
        fail_unrecognized(tokens ? header_error(h) : DecodeError::BadHeader, base + p, sink);
        discarding_ = true;
        ++p;
        continue;
      }
      const std::size_t size = kHeaderBytes + 4 * std::size_t{header.count};
      if (n - p < size) {
        need_ = size;
        text_scanned_ = 0;
        return p;
      }
      // A header inside this frame's values means the sender cut this frame short.
      std::size_t cut = 0;
      for (std::size_t q = kHeaderBytes; q + 1 < size && cut == 0; ++q) {
        const void* hit = std::memchr(h + q, 0xFF, size - 1 - q);
        if (!hit) break;
        q = static_cast<std::size_t>(static_cast<const std::uint8_t*>(hit) - h);
        if (h[q + 1] != kToken1[1]) continue;
        const std::uint8_t* e = h + q;
        const std::size_t left = size - q;
        if (left >= kHeaderBytes) {
          if (e[62] == kToken2[0] && e[63] == kToken2[1] &&
              read_header<BinaryHeader>(e, last_binary_, accepted).score > 0)
            cut = q;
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
            cut = q;
        }
      }
      if (cut != 0) {
        fail(DecodeError::Truncated, base + p, sink);
        p += cut;
        continue;
      }
      if (header.score < 3) {  // a plausible header of a count we do not take
        fail(DecodeError::WrongCount, base + p, sink);
        p += size;
        continue;
      }
      // Values: float32 little-endian; any NaN/Inf rejects the frame.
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
        fail(DecodeError::NonFinite, base + p, sink);
        p += size;
        continue;
      }
      last_binary_ = header.format;
      frame_.avatar_index = header.avatar;
      std::size_t name_size = 0;
      while (name_size < Frame::kMaxName && header.name[name_size] != 0) ++name_size;
      std::memcpy(frame_.avatar_name.data(), header.name, name_size);
      frame_.avatar_name[name_size] = '\0';
      frame_.format = header.format;
      frame_.with_displacement = header.displacement;
      frame_.with_reference = header.reference;
      frame_.value_count = header.count;
      frame_.sender_frame_index = header.format == WireFormat::BinaryCurrent;
      frame_.frame_index =
          frame_.sender_frame_index ? header.frame_index : next_counter(header.avatar);
      emit(sink);
      p += size;
      continue;
    }

    if (!is_digit(d[p])) {  // a text frame starts with its avatar index
      fail_unrecognized(DecodeError::Garbage, base + p, sink);
      discarding_ = true;
      continue;
    }

    // A text line: up to "||", or cut short by '\n' or a binary frame's FF DD.
    enum class End { Bars, Bar, LineFeed, Binary, None } end = End::None;
    const std::size_t limit = std::min(n, p + max_line + 1);
    std::size_t from = p == 0 ? std::max(scanned, p) : p;
    std::size_t e = n;
    while (true) {
      e = scan.next(from);
      if (e >= limit) break;
      if (d[e] == '\n') {
        end = End::LineFeed;
        break;
      }
      if (e + 1 == n) {  // "||" or FF DD split after its first byte
        need_ = 0;
        text_scanned_ = e - p;
        return p;
      }
      if (d[e] == '|') {
        end = d[e + 1] == '|' ? End::Bars : End::Bar;
        break;
      }
      if (d[e + 1] == kToken1[1]) {
        end = End::Binary;
        break;
      }
      from = e + 1;  // a lone 0xFF: not text, the line will fail
    }
    if (end == End::None) {
      if (n - p > max_line) {
        fail(DecodeError::LineTooLong, base + p, sink);
        discarding_ = true;
        p += max_line + 1;
        continue;
      }
      need_ = 0;
      text_scanned_ = n - p;
      return p;
    }
    switch (end) {
      case End::Bars:
        decode_text(d + p, e - p, base + p, sink);
        p = e + 2;
        break;
      case End::Bar:  // a single '|' is no terminator: drop the line up to the next one
        fail_text(looks_like_text_frame(d + p, e - p), DecodeError::NotANumber, base + e, sink);
        discarding_ = true;
        p = e + 1;
        break;
      case End::LineFeed:
      case End::Binary:
        fail_text(looks_like_text_frame(d + p, e - p), DecodeError::Truncated, base + p, sink);
        p = end == End::Binary ? e : e + 1;
        break;
      case End::None:
        break;
    }
  }
}

std::size_t FrameDecoder::bytes_wanted(std::span<const std::uint8_t> bytes) const {
  if (need_ > buffered_) return need_ - buffered_;  // a binary frame: exactly its rest
  // A text line: its end is unknown, so append a few KiB (one Neuron line is about 3 KiB)
  // and let consume() scan only the new bytes. At most this much is copied per feed.
  return std::min<std::size_t>(bytes.size(), 4096);
}

void FrameDecoder::feed(std::span<const std::uint8_t> bytes, FrameSink& sink) {
  const std::uint8_t* in = bytes.data();
  std::size_t n = bytes.size();
  std::uint64_t offset = stats_.bytes;
  stats_.bytes += n;
  while (n > 0) {
    if (buffered_ == 0) {
      const std::size_t used = consume(in, n, offset, 0, sink);
      buffered_ = n - used;  // the unfinished frame: < capacity_ by construction
      std::memcpy(buffer_.get(), in + used, buffered_);
      buffer_offset_ = offset + used;
      return;
    }
    const std::size_t k = std::min({bytes_wanted({in, n}), n, capacity_ - buffered_});
    std::memcpy(buffer_.get() + buffered_, in, k);
    const std::size_t before = buffered_;
    buffered_ += k;
    const std::size_t used = consume(buffer_.get(), buffered_, buffer_offset_, text_scanned_, sink);
    if (used >= before) {
      // The buffered frame is done; what followed it is still in `in`: decode it there.
      const std::size_t from_input = used - before;
      buffered_ = 0;
      in += from_input;
      n -= from_input;
      offset += from_input;
    } else {
      std::memmove(buffer_.get(), buffer_.get() + used, buffered_ - used);
      buffered_ -= used;
      buffer_offset_ += used;
      in += k;
      n -= k;
      offset += k;
    }
  }
}

void FrameDecoder::finish(FrameSink& sink) {
  if (buffered_ > 0) {
    if (discarding_) {
      // a lone 0xFF kept at the end of a discarded run: part of that run
    } else if (need_ != 0) {
      fail(DecodeError::Truncated, buffer_offset_, sink);
    } else {
      fail_text(looks_like_text_frame(buffer_.get(), buffered_), DecodeError::Truncated,
                buffer_offset_, sink);
    }
  }
  reset();
}

}  // namespace mocap
