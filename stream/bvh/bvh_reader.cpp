// The BVH reader: an iterative hierarchy parser (no recursion, so nesting depth cannot
// overflow the stack) and a motion loop that hands each line to parse_motion_line, writing
// straight into the clip's float array (reserved from the declared count only after checking
// it against the bytes left).
#include "stream/bvh/bvh_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <vector>

#include "stream/bvh/motion_line.h"

namespace mocap {

BvhError::BvhError(std::string file_, std::size_t line_, std::size_t column_, std::string message_)
    : std::runtime_error(line_ == 0 ? file_ + ": " + message_
                                    : file_ + ":" + std::to_string(line_) + ":" +
                                          std::to_string(column_) + ": " + message_),
      file(std::move(file_)),
      line(line_),
      column(column_),
      message(std::move(message_)) {}

namespace {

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

// A token as it may appear in a message: quoted, control bytes escaped, long ones cut.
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

struct Token {
  std::string_view text;  // empty at end of file
  std::size_t offset = 0, line = 1, column = 1;
  bool eof() const { return text.empty(); }
};

// Whitespace-separated tokens with line and column tracking.
class Lexer {
 public:
  Lexer(std::string_view text, std::string_view file) : text_(text), file_(file) {
    // A UTF-8 byte order mark (some Windows editors add one) is not part of the text.
    if (text_.starts_with("\xEF\xBB\xBF")) pos_ = line_start_ = 3;
  }

  Token next() {
    skip_space();
    Token t;
    t.offset = pos_;
    t.line = line_;
    t.column = pos_ - line_start_ + 1;
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    t.text = text_.substr(begin, pos_ - begin);
    return t;
  }
  Token peek() {
    const State saved = state();
    Token t = next();
    restore(saved);
    return t;
  }
  // The rest of the current line (without its line end), consumed up to the line end.
  std::string_view rest_of_line(std::size_t& column) {
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    column = begin - line_start_ + 1;
    return text_.substr(begin, pos_ - begin);
  }
  // Moves past the end of the current line; false at end of file.
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
      line_start_ = pos_;
    }
  }

  [[noreturn]] void fail(std::size_t line, std::size_t column, std::string message) const {
    throw BvhError(std::string(file_), line, column, std::move(message));
  }
  [[noreturn]] void fail(const Token& t, std::string message) const {
    fail(t.line, t.column, std::move(message));
  }
  // Column just after `t`.
  std::size_t end_column(const Token& t) const { return t.column + t.text.size(); }

  std::size_t pos() const { return pos_; }
  std::size_t line() const { return line_; }
  std::size_t line_start() const { return line_start_; }
  std::string_view text() const { return text_; }
  std::string_view file() const { return file_; }

 private:
  struct State {
    std::size_t pos, line, line_start;
  };
  State state() const { return {pos_, line_, line_start_}; }
  void restore(const State& s) {
    pos_ = s.pos;
    line_ = s.line;
    line_start_ = s.line_start;
  }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') {
        ++line_;
        line_start_ = pos_ + 1;
      }
      ++pos_;
    }
  }

  std::string_view text_, file_;
  std::size_t pos_ = 0, line_ = 1, line_start_ = 0;
};

// One number token through the shared motion-line parser (same syntax as motion values).
float parse_float_token(Lexer& lex, const Token& t, std::string_view what) {
  if (t.eof()) lex.fail(t, "unexpected end of file: expected " + std::string(what));
  float v = 0.0f;
  const MotionLineResult r = parse_motion_line(t.text, std::span<float>(&v, 1));
  if (r.status == MotionLineResult::Status::NonFinite)
    lex.fail(t, std::string(what) + " " + quote(t.text) + " is not a finite float");
  // The motion parser takes NUL as a separator; inside a header token it is junk.
  if (!r.ok() || r.count != 1 || t.text.find('\0') != std::string_view::npos)
    lex.fail(t, "expected " + std::string(what) + ", found " + quote(t.text));
  return v;
}

enum class WholeNumber { Ok, NotANumber, TooLarge };

WholeNumber parse_whole_number(std::string_view s, std::uint64_t& out) {
  if (s.empty() || s[0] < '0' || s[0] > '9') return WholeNumber::NotANumber;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (end != s.data() + s.size()) return WholeNumber::NotANumber;
  return ec == std::errc() ? WholeNumber::Ok : WholeNumber::TooLarge;
}

// Asks for transparent huge pages on a large, not yet touched float array: first-touch
// page faults are then 512 times fewer, which matters when a clip is hundreds of MB.
void prefer_huge_pages(std::vector<float>& values) {
#ifdef MADV_HUGEPAGE
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  const std::size_t bytes = values.capacity() * sizeof(float);
  if (bytes < 4 * kHuge) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(values.data());
  const std::uintptr_t first = (begin + kHuge - 1) / kHuge * kHuge;
  const std::uintptr_t last = (begin + bytes) / kHuge * kHuge;
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)values;
#endif
}

// A read-only private mapping of a whole file (pages already parsed can be dropped), or the
// file read into memory when it cannot be mapped.
class MappedFile {
 public:
  MappedFile(const std::filesystem::path& path) : name_(path.string()) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) fail("cannot open: " + std::string(std::strerror(errno)));
    struct stat st {};
    if (::fstat(fd_, &st) != 0) fail("cannot stat: " + std::string(std::strerror(errno)));
    if (S_ISDIR(st.st_mode)) fail("is a directory");
    if (S_ISREG(st.st_mode)) {
      size_ = static_cast<std::size_t>(st.st_size);
      if (size_ == 0) return;
      void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd_, 0);
      if (m != MAP_FAILED) {
        data_ = static_cast<const char*>(m);
        ::madvise(m, size_, MADV_SEQUENTIAL);
        return;
      }
    }
    // Not mappable (a pipe, a special file): read it once into memory.
    char buffer[1 << 16];
    while (true) {
      const ssize_t got = ::read(fd_, buffer, sizeof buffer);
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) fail("cannot read: " + std::string(std::strerror(errno)));
      if (got == 0) break;
      fallback_.append(buffer, static_cast<std::size_t>(got));
    }
    size_ = fallback_.size();
  }
  ~MappedFile() {
    if (data_) ::munmap(const_cast<char*>(data_), size_);
    if (fd_ >= 0) ::close(fd_);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view text() const {
    return data_ ? std::string_view(data_, size_) : std::string_view(fallback_);
  }
  // Drops the mapped pages before `offset` from memory; they are not read again.
  void release(std::size_t offset) {
    if (!data_) return;
    const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    const std::size_t end = offset / page * page;
    if (end > released_) {
      ::madvise(const_cast<char*>(data_) + released_, end - released_, MADV_DONTNEED);
      released_ = end;
    }
  }
  const std::string& name() const { return name_; }
  // The descriptor to pread() the mapped file from, or -1 (text read into memory).
  int fd() const { return data_ ? fd_ : -1; }

 private:
  [[noreturn]] void fail(std::string message) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw BvhError(name_, 0, 0, std::move(message));
  }

  std::string name_;
  int fd_ = -1;
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t released_ = 0;
  std::string fallback_;
};

// Hands out the motion section line by line: straight from an in-memory text, or for a
// mapped file through pread() into a small buffer, which is several times cheaper than
// faulting the mapped pages in (and keeps them out of memory). A line longer than the
// buffer is taken from the mapping instead.
class MotionLines {
 public:
  MotionLines(std::string_view text, std::size_t start, MappedFile* file)
      : text_(text), offset_(start), file_(file) {
    if (file_ && file_->fd() >= 0) {
      buffer_.resize(kBuffer);
      file_->release(start);  // the header's pages
    }
  }

  // The next line without its '\n'; false at the end of the text.
  bool next(std::string_view& line, bool& terminated) {
    if (offset_ >= text_.size()) return false;
    if (buffer_.empty()) return from_text(line, terminated);
    std::size_t rel = offset_ - buffer_start_;
    if (offset_ < buffer_start_ || rel >= buffer_length_) {
      refill();
      rel = 0;
    }
    const char* begin = buffer_.data() + rel;
    const char* nl = static_cast<const char*>(std::memchr(begin, '\n', buffer_length_ - rel));
    if (!nl && rel > 0 && buffer_start_ + buffer_length_ < text_.size()) {
      refill();  // the line continues past the buffer: read again from its start
      begin = buffer_.data();
      nl = static_cast<const char*>(std::memchr(begin, '\n', buffer_length_));
    }
    if (nl) {
      line = std::string_view(begin, static_cast<std::size_t>(nl - begin));
      offset_ += line.size() + 1;
      terminated = true;
      return true;
    }
    if (buffer_start_ + buffer_length_ >= text_.size()) {  // the unterminated last line
      line = std::string_view(begin, buffer_length_ - (offset_ - buffer_start_));
      offset_ = text_.size();
      terminated = false;
      return true;
    }
    return from_text(line, terminated);  // longer than the buffer
  }
  // Absolute offset of the next line.
  std::size_t offset() const { return offset_; }
  // Parsing has reached offset(): mapped pages before it may go.
  void release() {
    if (file_) file_->release(offset_);
  }

 private:
  static constexpr std::size_t kBuffer = std::size_t{1} << 20;

  bool from_text(std::string_view& line, bool& terminated) {
    const char* begin = text_.data() + offset_;
    const std::size_t left = text_.size() - offset_;
    const char* nl = static_cast<const char*>(std::memchr(begin, '\n', left));
    terminated = nl != nullptr;
    line = std::string_view(begin, nl ? static_cast<std::size_t>(nl - begin) : left);
    offset_ += line.size() + (terminated ? 1 : 0);
    return true;
  }
  void refill() {
    buffer_start_ = offset_;
    buffer_length_ = 0;
    errno = 0;
    const std::size_t want = std::min(buffer_.size(), text_.size() - offset_);
    while (buffer_length_ < want) {
      const ssize_t got =
          ::pread(file_->fd(), buffer_.data() + buffer_length_, want - buffer_length_,
                  static_cast<off_t>(offset_ + buffer_length_));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) break;
      buffer_length_ += static_cast<std::size_t>(got);
    }
    if (buffer_length_ < want)  // an I/O error, or the file shrank while being read
      throw BvhError(file_->name(), 0, 0,
                     "cannot read at byte " + std::to_string(offset_ + buffer_length_) + ": " +
                         (errno ? std::strerror(errno) : "the file became shorter"));
  }

  std::string_view text_;
  std::size_t offset_;
  MappedFile* file_;
  std::vector<char> buffer_;
  std::size_t buffer_start_ = 0, buffer_length_ = 0;
};

// A joint's bookkeeping while its block is open.
struct OpenBlock {
  int joint = -1;  // for an End Site: the parent joint
  bool end_site = false;
  bool has_offset = false;
  bool has_channels = false;
  bool has_children = false;
  std::size_t end_site_index = 0;
  Token open;  // the keyword that started the block, for "not closed" messages
};

std::string block_name(const Skeleton& s, const OpenBlock& b) {
  const std::string& name = s.joints[static_cast<std::size_t>(b.joint)].name;
  return b.end_site ? "End Site of joint '" + name + "'" : "joint '" + name + "'";
}

class Parser {
 public:
  Parser(std::string_view text, std::string_view file, const BvhReadOptions& options,
         MappedFile* mapped)
      : lex_(text, file), options_(options), mapped_(mapped) {}

  Clip run() {
    parse_hierarchy();
    parse_motion();
    return std::move(clip_);
  }

 private:
  Skeleton& skeleton() { return clip_.skeleton; }

  void parse_hierarchy() {
    const Token first = lex_.next();
    if (first.text.starts_with("\xFF\xFE") || first.text.starts_with("\xFE\xFF"))
      lex_.fail(first, "the file is UTF-16 text; a BVH file is ASCII (or UTF-8)");
    if (!iequals(first.text, "HIERARCHY"))
      lex_.fail(first, "expected HIERARCHY, found " + quote(first.text));
    while (true) {
      const Token t = lex_.next();
      if (iequals(t.text, "ROOT")) {
        parse_root(t);
      } else if (iequals(t.text, "MOTION")) {
        if (skeleton().joints.empty()) lex_.fail(t, "HIERARCHY has no ROOT before MOTION");
        motion_keyword_ = t;
        return;
      } else if (t.eof()) {
        lex_.fail(t, skeleton().joints.empty() ? "unexpected end of file: expected ROOT"
                                               : "unexpected end of file: expected ROOT or MOTION");
      } else if (t.text == "}") {
        lex_.fail(t, "unbalanced '}': no joint is open");
      } else {
        lex_.fail(t, std::string(skeleton().joints.empty() ? "expected ROOT"
                                                           : "expected ROOT or MOTION") +
                         ", found " + quote(t.text));
      }
    }
  }

  // Reads the name after ROOT/JOINT (the rest of the line, trimmed) and the opening brace,
  // which may end that same line. Returns the new joint.
  int open_joint(const Token& keyword, int parent) {
    std::size_t column = 0;
    std::string_view rest = lex_.rest_of_line(column);
    std::size_t lead = 0;
    while (lead < rest.size() && is_space(rest[lead])) ++lead;
    rest.remove_prefix(lead);
    column += lead;
    while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
    bool brace = false;
    if (!rest.empty() && rest.back() == '{') {
      rest.remove_suffix(1);
      while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
      brace = true;
    }
    const std::string kw(keyword.text);
    if (rest.empty()) lex_.fail(keyword.line, column, "expected a joint name after " + kw);
    if (rest.size() > kBvhMaxNameLength)
      lex_.fail(keyword.line, column,
                "joint name longer than " + std::to_string(kBvhMaxNameLength) + " bytes");
    for (std::size_t i = 0; i < rest.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(rest[i]);
      if ((c < 0x20 && c != '\t') || c == 0x7f)
        lex_.fail(keyword.line, column + i,
                  "control byte " + quote(rest.substr(i, 1)) + " in joint name");
    }
    if (!brace) {
      const Token b = lex_.next();
      if (b.text != "{")
        lex_.fail(
            b, "expected '{' after " + kw + " " + std::string(rest) + ", found " + quote(b.text));
    }
    Joint j;
    j.name = std::string(rest);
    j.parent = parent;
    skeleton().joints.push_back(std::move(j));
    return static_cast<int>(skeleton().joints.size()) - 1;
  }

  void parse_offset(glm::vec3& offset) {
    for (int k = 0; k < 3; ++k) {
      static constexpr const char* kWhat[] = {"OFFSET x", "OFFSET y", "OFFSET z"};
      offset[k] = parse_float_token(lex_, lex_.next(), kWhat[k]);
    }
  }

  void parse_channels(const Token& keyword, Joint& joint) {
    const Token count_token = lex_.next();
    std::uint64_t count = 0;
    const WholeNumber parsed = parse_whole_number(count_token.text, count);
    if (parsed == WholeNumber::NotANumber)
      lex_.fail(count_token,
                "expected a channel count after CHANNELS, found " + quote(count_token.text));
    if (parsed == WholeNumber::TooLarge || count > 6)
      lex_.fail(count_token,
                "CHANNELS count " + std::string(count_token.text) + " is out of range (0 to 6)");
    joint.channels.clear();
    for (std::uint64_t i = 0; i < count; ++i) {
      const Token t = lex_.peek();
      const std::optional<Channel> c = parse_channel(t.text);
      if (!c) {
        if (t.eof() || t.line != keyword.line)
          lex_.fail(keyword.line, lex_.end_column(count_token),
                    "CHANNELS " + std::to_string(count) + " lists only " + std::to_string(i) +
                        " channel names");
        lex_.fail(t, "unknown channel " + quote(t.text) +
                         " (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or "
                         "Zrotation)");
      }
      lex_.next();
      if (std::find(joint.channels.begin(), joint.channels.end(), *c) != joint.channels.end())
        lex_.fail(t, "duplicate channel " + quote(t.text) + " in joint '" + joint.name + "'");
      joint.channels.push_back(*c);
    }
    const Token extra = lex_.peek();
    if (!extra.eof() && extra.line == keyword.line && parse_channel(extra.text))
      lex_.fail(extra, "more channel names than CHANNELS " + std::to_string(count) + " declares");
    joint.first_value = skeleton().values_per_frame;
    skeleton().values_per_frame += joint.channels.size();
  }

  void parse_root(const Token& root_keyword) {
    std::vector<OpenBlock> open;
    OpenBlock root;
    root.joint = open_joint(root_keyword, -1);
    root.open = root_keyword;
    open.push_back(root);
    while (!open.empty()) {
      OpenBlock& top = open.back();
      const Token t = lex_.next();
      if (t.eof())
        lex_.fail(t, "unexpected end of file: " + block_name(skeleton(), top) + " (line " +
                         std::to_string(top.open.line) + ") is not closed (missing '}')");
      if (t.text == "}") {
        if (!top.has_offset) lex_.fail(t, block_name(skeleton(), top) + " has no OFFSET");
        if (!top.end_site && !top.has_channels)
          lex_.fail(t, block_name(skeleton(), top) + " has no CHANNELS");
        open.pop_back();
        continue;
      }
      const bool is_offset = iequals(t.text, "OFFSET");
      if (top.end_site) {
        if (!is_offset || top.has_offset)
          lex_.fail(t, "expected " + std::string(top.has_offset ? "'}'" : "OFFSET") +
                           " in the End Site of joint '" +
                           skeleton().joints[static_cast<std::size_t>(top.joint)].name +
                           "', found " + quote(t.text));
        parse_offset(skeleton().end_sites[top.end_site_index].offset);
        top.has_offset = true;
        continue;
      }
      Joint& joint = skeleton().joints[static_cast<std::size_t>(top.joint)];
      if (is_offset || iequals(t.text, "CHANNELS")) {
        if (top.has_children)
          lex_.fail(t, std::string(t.text) + " of joint '" + joint.name +
                           "' after its first child (it must come before JOINT and End Site)");
        bool& seen = is_offset ? top.has_offset : top.has_channels;
        if (seen) lex_.fail(t, "second " + std::string(t.text) + " in joint '" + joint.name + "'");
        seen = true;
        if (is_offset) {
          parse_offset(joint.offset);
        } else {
          parse_channels(t, joint);
        }
        continue;
      }
      const bool is_joint = iequals(t.text, "JOINT");
      const bool is_end = iequals(t.text, "End");
      if (is_joint || is_end) {
        if (!top.has_offset)
          lex_.fail(t, "joint '" + joint.name + "' has no OFFSET before " + std::string(t.text));
        if (!top.has_channels)
          lex_.fail(t, "joint '" + joint.name + "' has no CHANNELS before " + std::string(t.text));
        if (open.size() >= kBvhMaxDepth)
          lex_.fail(t, "nesting deeper than " + std::to_string(kBvhMaxDepth) + " levels");
        top.has_children = true;
        OpenBlock child;
        child.open = t;
        if (is_joint) {
          child.joint = open_joint(t, top.joint);
        } else {
          const Token site = lex_.next();
          if (!iequals(site.text, "Site"))
            lex_.fail(site, "expected 'Site' after End, found " + quote(site.text));
          // Some exporters name the End Site ("End Site Head_end"): the rest of the line
          // is ignored, except an opening brace at its end.
          std::size_t rest_column = 0;
          std::string_view rest = lex_.rest_of_line(rest_column);
          while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
          if (rest.empty() || rest.back() != '{') {
            const Token b = lex_.next();
            if (b.text != "{") lex_.fail(b, "expected '{' after End Site, found " + quote(b.text));
          }
          child.joint = top.joint;
          child.end_site = true;
          child.end_site_index = skeleton().end_sites.size();
          skeleton().end_sites.push_back({top.joint, glm::vec3(0.0f)});
        }
        open.push_back(child);  // invalidates `top` and `joint`
        continue;
      }
      if (iequals(t.text, "ROOT") || iequals(t.text, "MOTION"))
        lex_.fail(t, "unexpected " + std::string(t.text) + ": " + block_name(skeleton(), top) +
                         " (line " + std::to_string(top.open.line) +
                         ") is not closed (missing '}')");
      lex_.fail(t, "expected OFFSET, CHANNELS, JOINT, End Site or '}' in joint '" + joint.name +
                       "', found " + quote(t.text));
    }
  }

  // "Frames:" and "Time:" may be glued to their value ("Frames:12").
  Token keyword_value(const Token& keyword, std::string_view word, const char* what) {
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

  void parse_motion() {
    const Token frames_kw = lex_.next();
    if (!istarts_with(frames_kw.text, "Frames:"))
      lex_.fail(frames_kw, "expected 'Frames:' after MOTION, found " + quote(frames_kw.text));
    const Token frames_value = keyword_value(frames_kw, "Frames:", "the frame count");
    std::uint64_t declared = 0;
    const WholeNumber parsed = parse_whole_number(frames_value.text, declared);
    if (parsed == WholeNumber::NotANumber)
      lex_.fail(frames_value, "expected a whole number of frames after 'Frames:', found " +
                                  quote(frames_value.text));
    if (parsed == WholeNumber::TooLarge)
      lex_.fail(frames_value, "frame count " + quote(frames_value.text) + " is absurdly large");

    const Token frame_kw = lex_.next();
    if (!iequals(frame_kw.text, "Frame"))
      lex_.fail(frame_kw, "expected 'Frame Time:', found " + quote(frame_kw.text));
    const Token time_kw = lex_.next();
    if (!istarts_with(time_kw.text, "Time:"))
      lex_.fail(time_kw, "expected 'Frame Time:', found 'Frame' then " + quote(time_kw.text));
    const Token time_value = keyword_value(time_kw, "Time:", "the frame time");
    double frame_time = 0.0;
    {
      const char* b = time_value.text.data();
      const char* e = b + time_value.text.size();
      auto [stop, ec] = std::from_chars(b, e, frame_time);
      if (ec != std::errc() || stop != e)
        lex_.fail(time_value, "expected a number of seconds after 'Frame Time:', found " +
                                  quote(time_value.text));
      if (!std::isfinite(frame_time) || frame_time < 0.0)
        lex_.fail(time_value,
                  "frame time " + quote(time_value.text) + " is not a finite number >= 0");
    }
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

    const std::size_t n = skeleton().values_per_frame;
    if (n == 0) lex_.fail(motion_keyword_, "the hierarchy declares no channels");
    read_frames(declared, frames_value);
  }

  void read_frames(std::uint64_t declared, const Token& frames_value) {
    const std::string_view text = lex_.text();
    const std::size_t n = skeleton().values_per_frame;
    const std::size_t start = lex_.pos();
    const std::size_t remaining = text.size() - start;
    // A frame takes at least 2n bytes: n one-digit values, n-1 separators, a line end
    // (which the last line may lack). So the declared count is checked against the bytes
    // before anything is reserved from it.
    const std::uint64_t room = (static_cast<std::uint64_t>(remaining) + 1) / (2 * n);
    // Beyond that, reserve only what the bytes can hold; a specific error inside the
    // motion, if any, is reported first, and the count itself at the end.
    const bool absurd = declared > room;
    std::uint64_t reserve = absurd ? room : declared;
    if (options_.recover) {
      // A recording's count may be stale: estimate the frames from the first line's length.
      const void* first_nl = std::memchr(text.data() + start, '\n', remaining);
      const std::size_t first_line =
          first_nl ? static_cast<std::size_t>(static_cast<const char*>(first_nl) - text.data()) -
                         start + 1
                   : remaining;
      if (first_line > 0) {
        const std::uint64_t estimate = remaining / first_line + remaining / (first_line * 8) + 16;
        reserve = std::min<std::uint64_t>(room, std::max(reserve, estimate));
      }
    }
    // Reserved, not filled: pages are touched only as frames are written, so an
    // over-estimate costs address space, not memory.
    std::vector<float>& values = clip_.values;
    values.reserve(static_cast<std::size_t>(reserve) * n);
    prefer_huge_pages(values);
    std::size_t capacity = static_cast<std::size_t>(reserve);

    constexpr std::size_t kCheckEvery = std::size_t{1} << 20;  // bytes between progress calls
    std::size_t next_check = start + kCheckEvery;
    std::size_t frame = 0;
    std::size_t line = lex_.line();
    // Where the end of the text is, for "the file ends after ..." (no line after the last).
    std::size_t eof_line = line, eof_column = start - lex_.line_start() + 1;
    MotionLines lines(text, start, mapped_);
    std::string_view line_text;
    bool terminated = true;
    while (lines.next(line_text, terminated)) {
      const std::size_t p = lines.offset() - line_text.size() - (terminated ? 1 : 0);
      const bool last_unterminated = !terminated;
      if (frame == capacity) {
        // Past the declared count only blank lines may follow, unless recovering; below it
        // the reservation was capped by the bytes (an absurd count), so grow.
        const MotionLineResult blank = parse_motion_line(line_text, {});
        if (!blank.ok()) {
          if (!options_.recover && frame >= declared)
            lex_.fail(
                line, blank.error_column + 1,
                "more frames than the " + std::to_string(declared) + " declared by 'Frames:'");
          // Grow once by the frames the rest of the text likely holds (at the average
          // line length so far), never past what its bytes can hold.
          const std::size_t left = text.size() - p;
          const std::size_t room_left = (left + 1) / (2 * n);
          const std::size_t average =
              frame > 0 ? std::max<std::size_t>(1, (p - start) / frame) : 2 * n;
          const std::size_t likely = left / average + left / (average * 8) + 16;
          capacity += std::max<std::size_t>(1, std::min(likely, room_left));
          values.reserve(capacity * n);
          prefer_huge_pages(values);
        }
      }
      if (frame < capacity) {
        values.resize((frame + 1) * n);  // within the capacity: no reallocation
        const std::span<float> out(values.data() + frame * n, n);
        const MotionLineResult r = parse_motion_line(line_text, out);
        if (!r.ok()) {
          if (options_.recover && last_unterminated) {
            clip_.warnings.push_back("dropped a partial last line " + std::to_string(line) +
                                     " (the file ends inside a value)");
            break;
          }
          fail_value(line, line_text, r, frame);
        }
        if (r.count == n) {
          if (options_.recover && last_unterminated && frame >= declared) {
            clip_.warnings.push_back("dropped the unterminated last line " + std::to_string(line) +
                                     ": it lies beyond the declared frame count and may be cut");
            break;
          }
          ++frame;
        } else if (r.count != 0) {
          if (options_.recover && last_unterminated) {
            clip_.warnings.push_back("dropped a partial last line " + std::to_string(line) + " (" +
                                     std::to_string(r.count) + " of " + std::to_string(n) +
                                     " values)");
            break;
          }
          std::size_t used = line_text.size();
          while (used > 0 && is_motion_separator(line_text[used - 1])) --used;
          lex_.fail(line, used + 1,
                    "frame " + std::to_string(frame + 1) + " has " + std::to_string(r.count) +
                        " values, expected " + std::to_string(n) + " (a frame is one line)");
        }
      }
      eof_line = terminated ? line + 1 : line;
      eof_column = terminated ? 1 : line_text.size() + 1;
      ++line;
      if (lines.offset() >= next_check) {
        next_check = lines.offset() + kCheckEvery;
        if (options_.progress && !options_.progress(static_cast<double>(lines.offset()) /
                                                    static_cast<double>(text.size())))
          lex_.fail(line, 1, "cancelled");
        lines.release();
      }
    }
    if (frame < declared && absurd && !options_.recover) {
      lex_.fail(frames_value, "Frames: " + std::string(frames_value.text) +
                                  " declares more frames than the remaining " +
                                  std::to_string(remaining) + " bytes can hold (at most " +
                                  std::to_string(room) + " frames of " + std::to_string(n) +
                                  " values)");
    }
    if (frame < declared) {
      const std::string what = "the file ends after " + std::to_string(frame) + " of " +
                               std::to_string(declared) + " declared frames";
      if (!options_.recover) lex_.fail(eof_line, eof_column, what);
      clip_.warnings.push_back(what);
    } else if (frame > declared) {
      clip_.warnings.push_back("kept " + std::to_string(frame - declared) + " frames beyond the " +
                               std::to_string(declared) + " declared by 'Frames:'");
    }
    values.resize(frame * n);  // drops a slot left by a blank or dropped last line
    clip_.frame_count = frame;
    if (options_.progress) options_.progress(1.0);
  }

  [[noreturn]] void fail_value(std::size_t line, std::string_view line_text,
                               const MotionLineResult& r, std::size_t frame) {
    const std::size_t col = r.error_column;
    std::size_t stop = col;
    while (stop < line_text.size() && !is_motion_separator(line_text[stop])) ++stop;
    const std::string token = quote(line_text.substr(col, stop - col));
    const std::string where = "frame " + std::to_string(frame + 1) + ": ";
    switch (r.status) {
      case MotionLineResult::Status::TooMany:
        lex_.fail(line, col + 1,
                  where + "more than " + std::to_string(skeleton().values_per_frame) +
                      " values (a frame is one line)");
      case MotionLineResult::Status::NonFinite:
        lex_.fail(line, col + 1, where + "value " + token + " is not a finite float");
      default:
        lex_.fail(line, col + 1, where + "expected a number, found " + token);
    }
  }

  Lexer lex_;
  const BvhReadOptions& options_;
  MappedFile* mapped_;  // null for an in-memory text
  Clip clip_;
  Token motion_keyword_;
};

}  // namespace

Clip read_bvh(std::string_view text, std::string_view file_name, const BvhReadOptions& options) {
  return Parser(text, file_name, options, nullptr).run();
}

Clip read_bvh_file(const std::filesystem::path& path, const BvhReadOptions& options) {
  MappedFile file(path);
  const std::string name = path.string();
  return Parser(file.text(), name, options, &file).run();
}

}  // namespace mocap
