// The BVH reader's tokens: whitespace-separated words with line and column, the keyword
// comparisons and the quoting of a token in a message. Internal to stream/bvh/.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace mocap::bvh_detail {

bool is_space(char c);
bool iequals(std::string_view a, std::string_view b);  // ASCII case-insensitive
bool istarts_with(std::string_view s, std::string_view prefix);
// A token as it may appear in a message: quoted, control bytes escaped, long ones cut.
std::string quote(std::string_view token);

enum class WholeNumber { Ok, NotANumber, TooLarge };
// Digits only, no sign: a frame or channel count.
WholeNumber parse_whole_number(std::string_view s, std::uint64_t& out);

struct Token {
  std::string_view text;  // empty at end of file
  std::size_t offset = 0, line = 1, column = 1;
  bool eof() const { return text.empty(); }
};

// Thrown by a Lexer over the first part of a longer text when it reaches the end of that
// part: what it was reading may go on past it, so the header is parsed again from a larger
// part. No BvhError: callers of read_bvh never see it.
struct TextCut {};

// Whitespace-separated tokens with line and column tracking. Errors throw BvhError.
// With `more_follows`, `text` is only the start of the text (the file reader's buffer):
// reaching its end throws TextCut instead of reading a token, a line or the end of file
// that may not be there, so whatever the lexer returns is what the whole text holds.
class Lexer {
 public:
  Lexer(std::string_view text, std::string_view file, bool more_follows = false);

  Token next();
  Token peek();
  // The rest of the current line (without its line end), consumed up to the line end.
  std::string_view rest_of_line(std::size_t& column);
  // Moves past the end of the current line.
  void skip_line();

  [[noreturn]] void fail(std::size_t line, std::size_t column, std::string message) const;
  [[noreturn]] void fail(const Token& t, std::string message) const;
  // Column just after `t`.
  std::size_t end_column(const Token& t) const { return t.column + t.text.size(); }

  std::size_t pos() const { return pos_; }
  std::size_t line() const { return line_; }
  std::size_t line_start() const { return line_start_; }
  std::string_view text() const { return text_; }
  std::string_view file() const { return file_; }

 private:
  void skip_space();
  void check_cut() const {
    if (more_follows_ && pos_ == text_.size()) throw TextCut{};
  }

  std::string_view text_, file_;
  std::size_t pos_ = 0, line_ = 1, line_start_ = 0;
  bool more_follows_ = false;
};

}  // namespace mocap::bvh_detail
