// The BVH tokenizer: positions are 1-based lines and byte columns, a UTF-8 BOM is skipped.
#include "stream/bvh/bvh_lexer.h"

#include <charconv>

#include "stream/bvh/bvh_reader.h"

namespace mocap::bvh_detail {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

bool istarts_with(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && iequals(s.substr(0, prefix.size()), prefix);
}

std::string quote(std::string_view token) {
  if (token.empty()) return "end of file";
  constexpr std::size_t kMax = 40;
  std::string s = "'";
  for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c < 0x20 || c >= 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      s += "\\x";
      s += kHex[c >> 4];
      s += kHex[c & 15];
    } else {
      s += static_cast<char>(c);
    }
  }
  if (token.size() > kMax) s += "...";
  return s + "'";
}

WholeNumber parse_whole_number(std::string_view s, std::uint64_t& out) {
  if (s.empty() || s[0] < '0' || s[0] > '9') return WholeNumber::NotANumber;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (end != s.data() + s.size()) return WholeNumber::NotANumber;
  return ec == std::errc() ? WholeNumber::Ok : WholeNumber::TooLarge;
}

Lexer::Lexer(std::string_view text, std::string_view file, bool more_follows)
    : text_(text), file_(file), more_follows_(more_follows) {
  // Too short a start to tell a byte order mark from its first bytes.
  if (more_follows_ && text_.size() < 3) throw TextCut{};
  // A UTF-8 byte order mark (some Windows editors add one) is not part of the text.
  if (text_.starts_with("\xEF\xBB\xBF")) pos_ = line_start_ = 3;
}

Token Lexer::next() {
  skip_space();
  Token t;
  t.offset = pos_;
  t.line = line_;
  t.column = pos_ - line_start_ + 1;
  const std::size_t begin = pos_;
  while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
  check_cut();  // the token may go on past the end of this part
  t.text = text_.substr(begin, pos_ - begin);
  return t;
}

Token Lexer::peek() {
  const std::size_t pos = pos_, line = line_, line_start = line_start_;
  Token t = next();
  pos_ = pos;
  line_ = line;
  line_start_ = line_start;
  return t;
}

std::string_view Lexer::rest_of_line(std::size_t& column) {
  const std::size_t begin = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  check_cut();
  column = begin - line_start_ + 1;
  return text_.substr(begin, pos_ - begin);
}

void Lexer::skip_line() {
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  check_cut();
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
    line_start_ = pos_;
  }
}

void Lexer::fail(std::size_t line, std::size_t column, std::string message) const {
  throw BvhError(std::string(file_), line, column, std::move(message));
}

void Lexer::fail(const Token& t, std::string message) const {
  fail(t.line, t.column, std::move(message));
}

void Lexer::skip_space() {
  while (pos_ < text_.size() && is_space(text_[pos_])) {
    if (text_[pos_] == '\n') {
      ++line_;
      line_start_ = pos_ + 1;
    }
    ++pos_;
  }
  check_cut();
}

}  // namespace mocap::bvh_detail
