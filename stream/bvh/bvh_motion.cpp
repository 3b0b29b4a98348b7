// MOTION parsing: the frame count and time, then the frame loop with its checks (count,
// short and long lines, a cut last line when recovering) and its progress calls, fed the
// text a piece at a time. Offsets are from the start of the whole text, so a message, a
// count check or a progress fraction does not depend on where the pieces were cut.
#include "stream/bvh/bvh_motion.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <vector>

#include "stream/platform/process.h"

namespace mocap::bvh_detail {

namespace {

// Asks for transparent huge pages on a large, not yet touched float array: far fewer
// first-touch page faults for a large clip.
void prefer_huge_pages(std::vector<float>& values) {
  platform::advise_huge_pages(values.data(), values.capacity() * sizeof(float));
}

constexpr std::size_t kCheckEvery = std::size_t{1} << 20;  // bytes between progress calls

}  // namespace

// "Frames:" and "Time:" may be glued to their value ("Frames:12").
Token MotionParser::keyword_value(const Token& keyword, std::string_view word, const char* what) {
  if (keyword.text.size() > word.size()) {
    Token v = keyword;
    v.text.remove_prefix(word.size());
    v.offset += word.size();
    v.column += word.size();
    return v;
  }
  const Token v = lex_.next();
  if (v.eof()) lex_.fail(v, std::string("unexpected end of file: expected ") + what);
  return v;
}

std::uint64_t MotionParser::parse_frame_count(Token& frames_value) {
  const Token frames_kw = lex_.next();
  if (!istarts_with(frames_kw.text, "Frames:"))
    lex_.fail(frames_kw, "expected 'Frames:' after MOTION, found " + quote(frames_kw.text));
  frames_value = keyword_value(frames_kw, "Frames:", "the frame count");
  std::uint64_t declared = 0;
  const WholeNumber parsed = parse_whole_number(frames_value.text, declared);
  if (parsed == WholeNumber::NotANumber)
    lex_.fail(frames_value, "expected a whole number of frames after 'Frames:', found " +
                                quote(frames_value.text));
  if (parsed == WholeNumber::TooLarge)
    lex_.fail(frames_value, "frame count " + quote(frames_value.text) + " is absurdly large");
  return declared;
}

void MotionParser::parse_frame_time() {
  const Token frame_kw = lex_.next();
  if (!iequals(frame_kw.text, "Frame"))
    lex_.fail(frame_kw, "expected 'Frame Time:', found " + quote(frame_kw.text));
  const Token time_kw = lex_.next();
  if (!istarts_with(time_kw.text, "Time:"))
    lex_.fail(time_kw, "expected 'Frame Time:', found 'Frame' then " + quote(time_kw.text));
  const Token time_value = keyword_value(time_kw, "Time:", "the frame time");
  double frame_time = 0.0;
  const char* b = time_value.text.data();
  const char* e = b + time_value.text.size();
  auto [stop, ec] = std::from_chars(b, e, frame_time);
  if (ec != std::errc() || stop != e)
    lex_.fail(time_value,
              "expected a number of seconds after 'Frame Time:', found " + quote(time_value.text));
  if (!std::isfinite(frame_time) || frame_time < 0.0)
    lex_.fail(time_value, "frame time " + quote(time_value.text) + " is not a finite number >= 0");
  clip_.frame_time = frame_time;

  // The rest of the Frame Time line must be empty; motion starts on the next line.
  std::size_t rest_column = 0;
  std::string_view rest = lex_.rest_of_line(rest_column);
  for (std::size_t i = 0; i < rest.size(); ++i)
    if (!is_space(rest[i]))
      lex_.fail(lex_.line(), rest_column + i,
                "unexpected " + quote(rest.substr(i)) +
                    " after the frame time (frames start on the next line)");
  lex_.skip_line();
}

void MotionParser::parse_header(const Token& motion_keyword, std::size_t total) {
  motion_keyword_ = motion_keyword;
  Token frames_value;
  declared_ = parse_frame_count(frames_value);
  frames_text_ = std::string(frames_value.text);
  frames_line_ = frames_value.line;
  frames_column_ = frames_value.column;
  parse_frame_time();
  const std::size_t n = clip_.skeleton.values_per_frame;
  if (n == 0) lex_.fail(motion_keyword_, "the hierarchy declares no channels");
  total_ = total;
  p_.start = p_.offset = lex_.pos();
  remaining_ = total_ - p_.start;
  // A frame takes at least 2n bytes: n one-digit values, n-1 separators, a line end
  // (which the last line may lack). So the declared count is checked against the bytes
  // before anything is reserved from it.
  room_ = (static_cast<std::uint64_t>(remaining_) + 1) / (2 * n);
  absurd_ = declared_ > room_;
  p_.line = lex_.line();
  p_.eof_line = p_.line;
  p_.eof_column = p_.start - lex_.line_start() + 1;
  p_.next_check = p_.start + kCheckEvery;
}

std::size_t MotionParser::initial_reserve(std::string_view piece) const {
  // Beyond the room, reserve only what the bytes can hold; a specific error inside the
  // motion, if any, is reported first, and the count itself at the end.
  std::uint64_t reserve = absurd_ ? room_ : declared_;
  if (options_.recover) {
    // A recording's count may be stale: estimate the frames from the first line's length
    // (`piece` holds that line whole, or runs to the end of the text).
    const void* first_nl = piece.empty() ? nullptr : std::memchr(piece.data(), '\n', piece.size());
    const std::size_t first_line =
        first_nl ? static_cast<std::size_t>(static_cast<const char*>(first_nl) - piece.data()) + 1
                 : remaining_;
    if (first_line > 0) {
      const std::uint64_t estimate = remaining_ / first_line + remaining_ / (first_line * 8) + 16;
      reserve = std::min<std::uint64_t>(room_, std::max(reserve, estimate));
    }
  }
  return static_cast<std::size_t>(reserve);
}

void MotionParser::reserve_frames(std::string_view piece) {
  // Reserved, not filled: pages are touched only as frames are written, so an
  // over-estimate costs address space, not memory.
  p_.capacity = initial_reserve(piece);
  clip_.values.reserve(p_.capacity * clip_.skeleton.values_per_frame);
  prefer_huge_pages(clip_.values);
  p_.reserved = true;
  if (options_.keep_motion_text) {
    // The tokens are never longer than the text left; reserved, so touched only as written.
    clip_.motion_text.reserve(remaining_);
    clip_.motion_line_end.reserve(p_.capacity);
  }
}

std::size_t MotionParser::feed(std::string_view piece, bool last) {
  if (p_.stopped) return piece.size();
  const auto find_nl = [&](std::size_t from) {
    return from == piece.size() ? nullptr
                                : static_cast<const char*>(
                                      std::memchr(piece.data() + from, '\n', piece.size() - from));
  };
  if (!p_.reserved) {
    if (!last && !find_nl(0)) return 0;  // the first line, which the estimate reads, goes on
    reserve_frames(piece);
  }
  std::size_t used = 0;
  while (used < piece.size()) {
    const char* nl = find_nl(used);
    if (!nl && !last) break;  // the line goes on in the next piece
    Line l;
    l.offset = p_.offset + used;
    l.terminated = nl != nullptr;
    l.text = piece.substr(
        used, nl ? static_cast<std::size_t>(nl - (piece.data() + used)) : piece.size() - used);
    used += l.text.size() + (l.terminated ? 1 : 0);
    if (!take_line(l)) {
      p_.stopped = true;  // only an unterminated last line stops it: the rest is used up
      return piece.size();
    }
    after_line(l);
  }
  p_.offset += used;
  return used;
}

// The end-of-text position and the progress call after a line taken.
void MotionParser::after_line(const Line& l) {
  p_.eof_line = l.terminated ? p_.line + 1 : p_.line;
  p_.eof_column = l.terminated ? 1 : l.text.size() + 1;
  ++p_.line;
  const std::size_t offset = l.offset + l.text.size() + (l.terminated ? 1 : 0);
  if (offset >= p_.next_check) {
    p_.next_check = offset + kCheckEvery;
    if (options_.progress &&
        !options_.progress(static_cast<double>(offset) / static_cast<double>(total_)))
      lex_.fail(p_.line, 1, "cancelled");
  }
}

// Appends a frame's value tokens, one space apart, to the clip's motion text.
void MotionParser::keep_text(std::string_view line) {
  std::string& text = clip_.motion_text;
  const std::size_t begin = text.size();
  for (std::size_t i = 0; i < line.size();) {
    while (i < line.size() && is_motion_separator(line[i])) ++i;
    std::size_t end = i;
    while (end < line.size() && !is_motion_separator(line[end])) ++end;
    if (end > i) {
      if (text.size() > begin) text += ' ';
      text.append(line.substr(i, end - i));
    }
    i = end;
  }
  clip_.motion_line_end.push_back(text.size());
}

void MotionParser::finish() {
  check_count();
  // Drops a slot left by a blank or dropped last line.
  clip_.values.resize(p_.frame * clip_.skeleton.values_per_frame);
  clip_.frame_count = p_.frame;
  if (options_.progress) options_.progress(1.0);
}

// Past the declared count only blank lines may follow, unless recovering; below it the
// reservation was capped by the bytes (an absurd count), so grow.
void MotionParser::grow(const Line& l) {
  const MotionLineResult blank = parse_motion_line(l.text, {});
  if (blank.ok()) return;
  if (!options_.recover && p_.frame >= declared_)
    lex_.fail(p_.line, blank.error_column + 1,
              "more frames than the " + std::to_string(declared_) + " declared by 'Frames:'");
  // Grow once by the frames the rest of the text likely holds (at the average line length
  // so far), never past what its bytes can hold.
  const std::size_t n = clip_.skeleton.values_per_frame;
  const std::size_t left = total_ - l.offset;
  const std::size_t room_left = (left + 1) / (2 * n);
  const std::size_t average =
      p_.frame > 0 ? std::max<std::size_t>(1, (l.offset - p_.start) / p_.frame) : 2 * n;
  const std::size_t likely = left / average + left / (average * 8) + 16;
  p_.capacity += std::max<std::size_t>(1, std::min(likely, room_left));
  clip_.values.reserve(p_.capacity * n);
  prefer_huge_pages(clip_.values);
}

bool MotionParser::take_line(const Line& l) {
  Progress& p = p_;
  if (p.frame == p.capacity) grow(l);
  if (p.frame >= p.capacity) return true;  // a blank line past the reservation
  const std::size_t n = clip_.skeleton.values_per_frame;
  const bool cut = options_.recover && !l.terminated;  // a partial last line may be dropped
  std::vector<float>& values = clip_.values;
  values.resize((p.frame + 1) * n);  // within the capacity: no reallocation
  const MotionLineResult r =
      parse_motion_line(l.text, std::span<float>(values.data() + p.frame * n, n));
  if (!r.ok()) {
    if (cut) {
      clip_.warnings.push_back("dropped a partial last line " + std::to_string(p.line) +
                               " (the file ends inside a value)");
      return false;
    }
    fail_value(p.line, l.text, r, p.frame);
  }
  if (r.count == n) {
    if (cut && p.frame >= declared_) {
      clip_.warnings.push_back("dropped the unterminated last line " + std::to_string(p.line) +
                               ": it lies beyond the declared frame count and may be cut");
      return false;
    }
    if (options_.keep_motion_text) keep_text(l.text);
    ++p.frame;
  } else if (r.count != 0) {
    if (cut) {
      clip_.warnings.push_back("dropped a partial last line " + std::to_string(p.line) + " (" +
                               std::to_string(r.count) + " of " + std::to_string(n) + " values)");
      return false;
    }
    std::size_t used = l.text.size();
    while (used > 0 && is_motion_separator(l.text[used - 1])) --used;
    lex_.fail(p.line, used + 1,
              "frame " + std::to_string(p.frame + 1) + " has " + std::to_string(r.count) +
                  " values, expected " + std::to_string(n) + " (a frame is one line)");
  }
  return true;
}

void MotionParser::check_count() {
  const std::size_t n = clip_.skeleton.values_per_frame;
  if (p_.frame < declared_ && absurd_ && !options_.recover) {
    lex_.fail(frames_line_, frames_column_,
              "Frames: " + frames_text_ + " declares more frames than the remaining " +
                  std::to_string(remaining_) + " bytes can hold (at most " + std::to_string(room_) +
                  " frames of " + std::to_string(n) + " values)");
  }
  if (p_.frame < declared_) {
    const std::string what = "the file ends after " + std::to_string(p_.frame) + " of " +
                             std::to_string(declared_) + " declared frames";
    if (!options_.recover) lex_.fail(p_.eof_line, p_.eof_column, what);
    clip_.warnings.push_back(what);
  } else if (p_.frame > declared_) {
    clip_.warnings.push_back("kept " + std::to_string(p_.frame - declared_) +
                             " frames beyond the " + std::to_string(declared_) +
                             " declared by 'Frames:'");
  }
}

void MotionParser::fail_value(std::size_t line, std::string_view line_text,
                              const MotionLineResult& r, std::size_t frame) {
  const std::size_t col = r.error_column;
  std::size_t stop = col;
  while (stop < line_text.size() && !is_motion_separator(line_text[stop])) ++stop;
  const std::string token = quote(line_text.substr(col, stop - col));
  const std::string where = "frame " + std::to_string(frame + 1) + ": ";
  switch (r.status) {
    case MotionLineResult::Status::TooMany:
      lex_.fail(line, col + 1,
                where + "more than " + std::to_string(clip_.skeleton.values_per_frame) +
                    " values (a frame is one line)");
    case MotionLineResult::Status::NonFinite:
      lex_.fail(line, col + 1, where + "value " + token + " is not a finite float");
    default:
      lex_.fail(line, col + 1, where + "expected a number, found " + token);
  }
}

}  // namespace mocap::bvh_detail
