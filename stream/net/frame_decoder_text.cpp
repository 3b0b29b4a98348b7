// The text scanner: a frame "<index> <name> v1 ... vN ||" (or AIam's "<id> <name> v1 ...
// vN||") found, bounded by max_line_bytes, and decoded through the shared motion parser.
#include <algorithm>
#include <cstring>

#include "stream/model/neuron_skeleton.h"
#include "stream/net/frame_decoder.h"
#include "stream/net/frame_decoder_scan.h"

namespace mocap {

using namespace decoder_detail;

// Decodes text line [line, line+size) that ended with "||" (`size` + 2 bytes in all).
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
  if (!skip_name(line, size, i)) {
    fail_unrecognized(DecodeError::Garbage, offset, sink);
    return;
  }
  decode_values(line, size, offset, {static_cast<std::uint32_t>(avatar), name_begin, i}, sink);
}

// Past a name at line[i]: printable ASCII or UTF-8 (an avatar may be named in any
// language). False at a byte no name holds.
bool FrameDecoder::skip_name(const std::uint8_t* line, std::size_t size, std::size_t& i) {
  while (i < size && !is_separator(line[i])) {
    if (!is_printable(line[i]) && (line[i] < 0x80 || line[i] == 0xFF)) return false;
    ++i;
  }
  return true;
}

// A text line whose first token is no number (AIam's simulator: "mock_ID mock_name v1 ...
// vN||"): up to two leading names, the last one naming the avatar; the avatar index is
// the order in which the names came (0 for the first). Accepted only as a whole valid
// frame; anything else is garbage, as any line that does not start with a digit.
void FrameDecoder::decode_named(const std::uint8_t* line, std::size_t size, std::uint64_t offset,
                                FrameSink& sink) {
  std::size_t i = 0, name_begin = 0, name_end = 0;
  for (int token = 0; token < 2 && i < size; ++token) {
    if (token == 1 && (is_digit(line[i]) || line[i] == '-' || line[i] == '+' || line[i] == '.'))
      break;  // one name, then the values
    // The name's bounds change only once a whole name was read: a second token that is no
    // name must not move name_begin past the first name's end (found by the fuzzer).
    const std::size_t begin = i;
    if (!skip_name(line, size, i)) break;
    name_begin = begin;
    name_end = i;
    while (i < size && is_separator(line[i])) ++i;
  }
  if (name_end == 0) {
    fail_unrecognized(DecodeError::Garbage, offset, sink);
    return;
  }
  const std::string_view name(reinterpret_cast<const char*>(line) + name_begin,
                              std::min(name_end - name_begin, Frame::kMaxName));
  std::uint32_t avatar = 0;
  while (avatar < named_count_ && name != std::string_view(named_[avatar].data())) ++avatar;
  if (avatar == named_count_ && named_count_ < named_.size()) {
    std::memcpy(named_[avatar].data(), name.data(), name.size());
    named_[avatar][name.size()] = '\0';
    ++named_count_;
  }
  if (avatar == named_.size()) avatar = 0;  // more names than slots: avatar 0
  named_line_ = true;
  decode_values(line, size, offset, {avatar, name_begin, name_end}, sink);
  named_line_ = false;
}

// A rejected numbered line counts as its kind; a line that starts with a name and is no
// valid frame is garbage (it may be no frame at all).
void FrameDecoder::fail_line(DecodeError error, std::uint64_t offset, FrameSink& sink) {
  if (named_line_)
    fail_unrecognized(DecodeError::Garbage, offset, sink);
  else
    fail(error, offset, sink);
}

void FrameDecoder::decode_values(const std::uint8_t* line, std::size_t size, std::uint64_t offset,
                                 const TextHead& head, FrameSink& sink) {
  const std::size_t i = head.name_end, name_begin = head.name_begin;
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
        fail_line(DecodeError::Truncated, offset, sink);
        return;
      }
      fail_text(!named_line_ && is_textual(line + at, end - at), DecodeError::NotANumber,
                offset + at, sink);
      return;
    }
    case MotionLineResult::Status::NonFinite:
      fail_line(DecodeError::NonFinite, offset + i + r.error_column, sink);
      return;
    case MotionLineResult::Status::TooMany:
      fail_line(DecodeError::WrongCount, offset, sink);
      return;
  }
  if (!is_accepted(r.count)) {
    fail_line(DecodeError::WrongCount, offset, sink);
    return;
  }
  if (named_line_) ++stats_.named_frames;
  frame_.avatar_index = head.avatar;
  std::memcpy(frame_.avatar_name.data(), line + name_begin, name_size);
  frame_.avatar_name[name_size] = '\0';
  frame_.format = WireFormat::Text;
  frame_.text_values = values;
  frame_.value_count = static_cast<std::uint32_t>(r.count);
  const auto layout = layout_for_value_count(r.count);
  frame_.with_displacement = layout && layout->displacement;
  frame_.with_reference = layout && layout->reference;
  frame_.frame_index = next_counter(frame_.avatar_index);
  frame_.sender_frame_index = false;
  emit(sink, size + 2);
}

// A text line at d[p]: up to "||", or cut short by '\n' or a binary frame's FF DD. False
// when it is unfinished (the caller keeps it from p); otherwise p moves past it.
bool FrameDecoder::scan_text(const std::uint8_t* d, std::size_t n, std::size_t& p,
                             std::uint64_t base, std::size_t scanned, SpecialScanner& scan,
                             FrameSink& sink) {
  const bool numbered = is_digit(d[p]);
  if (!numbered && !is_printable(d[p])) {  // neither a number nor a name starts a frame
    fail_unrecognized(DecodeError::Garbage, base + p, sink);
    discarding_ = true;
    return true;
  }
  enum class End { Bars, Bar, LineFeed, Binary, None } end = End::None;
  const std::size_t max_line = options_.max_line_bytes;
  const std::size_t limit = std::min(n, p + max_line + 1);
  std::size_t from = std::max(scanned, p);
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
      return false;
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
  switch (end) {
    case End::None:
      if (n - p <= max_line) {
        need_ = 0;
        text_scanned_ = n - p;
        return false;
      }
      if (numbered)
        fail(DecodeError::LineTooLong, base + p, sink);
      else
        fail_unrecognized(DecodeError::Garbage, base + p, sink);
      discarding_ = true;
      p += max_line + 1;
      return true;
    case End::Bars:
      if (numbered)
        decode_text(d + p, e - p, base + p, sink);
      else
        decode_named(d + p, e - p, base + p, sink);
      p = e + 2;
      return true;
    case End::Bar:  // a single '|' is no terminator: drop the line up to the next one
      fail_text(numbered && looks_like_text_frame(d + p, e - p), DecodeError::NotANumber,
                base + (numbered ? e : p), sink);
      discarding_ = numbered;
      p = e + 1;
      return true;
    case End::LineFeed:
    case End::Binary:
      fail_text(numbered && looks_like_text_frame(d + p, e - p), DecodeError::Truncated, base + p,
                sink);
      p = end == End::Binary ? e : e + 1;
      return true;
  }
  return true;
}

}  // namespace mocap
