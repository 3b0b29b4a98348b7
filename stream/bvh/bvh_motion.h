// The BVH reader's MOTION section: "Frames:", "Frame Time:" and one frame a line, each
// line through parse_motion_line straight into the clip's float array (reserved from the
// declared count only after checking it against the bytes left). The lines come in pieces
// of the text (the file reader's buffer) or as one piece (a text in memory): one frame
// loop for both. Internal to stream/bvh/.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "stream/bvh/bvh_lexer.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/motion_line.h"

namespace mocap::bvh_detail {

class MotionParser {
 public:
  MotionParser(Lexer& lex, const BvhReadOptions& options, Clip& clip)
      : lex_(lex), options_(options), clip_(clip) {}
  // Reads from just after the MOTION keyword to the start of the first motion line (the
  // lexer's position). `total` is the size of the whole text, of which the lexer may hold
  // only the start; the count checks, the progress fraction and the messages use it.
  void parse_header(const Token& motion_keyword, std::size_t total);
  // Parses the lines at the front of `piece`, the text from where the last call stopped
  // (the first call: from the lexer's position). Without `last`, a line not ended by '\n'
  // in `piece` is left for the next call; with it, the piece runs to the end of the text.
  // Returns the bytes used. The lexer's text is not read again: the file reader reuses
  // its buffer for the pieces.
  std::size_t feed(std::string_view piece, bool last);
  // After the last piece: the count checks, the final size, the last progress call.
  void finish();

 private:
  // Where the frame loop is; `capacity` frames are reserved in clip_.values.
  struct Progress {
    std::size_t start = 0;       // offset of the first motion line
    std::size_t offset = 0;      // offset of the next piece
    std::size_t next_check = 0;  // offset after which progress is called next
    std::size_t capacity = 0;
    std::size_t frame = 0;
    std::size_t line = 0;
    std::size_t eof_line = 0, eof_column = 0;  // where the text ends, for "the file ends..."
    bool reserved = false, stopped = false;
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
  void reserve_frames(std::string_view piece);
  std::size_t initial_reserve(std::string_view piece) const;
  // False when the loop must stop (a partial last line dropped while recovering).
  bool take_line(const Line& l);
  void after_line(const Line& l);
  void keep_text(std::string_view line);
  void grow(const Line& l);
  void check_count();
  [[noreturn]] void fail_value(std::size_t line, std::string_view line_text,
                               const MotionLineResult& r, std::size_t frame);

  Lexer& lex_;  // for its file name and failures once the header is read
  const BvhReadOptions& options_;
  Clip& clip_;
  Token motion_keyword_;
  // The declared count and where it was written, kept past the buffer holding its text.
  std::uint64_t declared_ = 0;
  std::string frames_text_;
  std::size_t frames_line_ = 0, frames_column_ = 0;
  std::size_t total_ = 0, remaining_ = 0;  // bytes of the text, and from the first line
  std::uint64_t room_ = 0;                 // frames the remaining bytes can hold at most
  bool absurd_ = false;                    // declared_ > room_
  Progress p_;
};

}  // namespace mocap::bvh_detail
