// The BVH reader's MOTION section: "Frames:", "Frame Time:" and one frame a line, each
// line through parse_motion_line straight into the clip's float array (reserved from the
// declared count only after checking it against the bytes left). Internal to stream/bvh/.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "stream/bvh/bvh_lexer.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/motion_line.h"

namespace mocap::bvh_detail {

class MotionParser {
 public:
  MotionParser(Lexer& lex, const BvhReadOptions& options, Clip& clip)
      : lex_(lex), options_(options), clip_(clip) {}
  // Reads from just after the MOTION keyword to the end of the text.
  void parse(const Token& motion_keyword);

 private:
  // Where the frame loop is; `capacity` frames are reserved in clip_.values.
  struct Progress {
    std::size_t start = 0;  // offset of the first motion line
    std::size_t capacity = 0;
    std::size_t frame = 0;
    std::size_t line = 0;
    std::size_t eof_line = 0, eof_column = 0;  // where the text ends, for "the file ends..."
  };
  // One motion line: its text, its offset, and whether a '\n' ended it.
  struct Line {
    std::string_view text;
    std::size_t offset = 0;
    bool terminated = true;
  };

  Token keyword_value(const Token& keyword, std::string_view word, const char* what);
  std::uint64_t parse_frame_count(Token& frames_value);
  void parse_frame_time();
  void read_frames(std::uint64_t declared, const Token& frames_value);
  std::size_t initial_reserve(std::uint64_t declared, std::uint64_t room, bool absurd) const;
  // False when the loop must stop (a partial last line dropped while recovering).
  bool take_line(const Line& l, std::uint64_t declared, Progress& p);
  void grow(const Line& l, std::uint64_t declared, Progress& p);
  void check_count(std::uint64_t declared, const Token& frames_value, std::size_t remaining,
                   std::uint64_t room, bool absurd, const Progress& p);
  [[noreturn]] void fail_value(std::size_t line, std::string_view line_text,
                               const MotionLineResult& r, std::size_t frame);

  Lexer& lex_;
  const BvhReadOptions& options_;
  Clip& clip_;
  Token motion_keyword_;
};

}  // namespace mocap::bvh_detail
