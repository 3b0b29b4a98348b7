// The BVH reader's entry points: a text in memory, or a file read through the platform
// layer a bounded piece at a time (a file that shrinks while it is read is an error, not
// a SIGBUS as with a mapping, and a pipe or a device is refused), then the HIERARCHY and
// MOTION parsers. Both feed the same frame loop: the text in memory is one piece.
#include "stream/bvh/bvh_reader.h"

#include <memory>
#include <optional>

#include "stream/bvh/bvh_hierarchy.h"
#include "stream/bvh/bvh_lexer.h"
#include "stream/bvh/bvh_motion.h"
#include "stream/bvh/bvh_pieces.h"
#include "stream/platform/file_io.h"

namespace mocap {

BvhError::BvhError(std::string file_, std::size_t line_, std::size_t column_, std::string message_)
    : std::runtime_error(line_ == 0 ? file_ + ": " + message_
                                    : file_ + ":" + std::to_string(line_) + ":" +
                                          std::to_string(column_) + ": " + message_),
      file(std::move(file_)),
      line(line_),
      column(column_),
      message(std::move(message_)) {}

namespace bvh_detail {
namespace {

// One read of one text: the lexer over (the start of) it, the clip, the motion parser.
struct Reading {
  Reading(std::string_view text, std::string_view file, bool more_follows,
          const BvhReadOptions& options)
      : lex(text, file, more_follows), motion(lex, options, clip) {}
  // HIERARCHY to the end of the "Frame Time:" line; `total` is the size of the whole text.
  void parse_header(std::size_t total) {
    motion.parse_header(HierarchyParser(lex, clip.skeleton).parse(), total);
  }
  Lexer lex;
  Clip clip;
  MotionParser motion;
};

// The one buffer of read_bvh_pieces: bytes [0, filled) hold the text that follows what
// was used, as read from the source.
class PieceBuffer {
 public:
  PieceBuffer(ByteSource& source, std::size_t capacity)
      : source_(source), capacity_(std::max<std::size_t>(1, std::min(capacity, source.size()))) {
    data_.reset(new char[capacity_]);  // not zero-filled: the reads fill it
    fill();
  }
  std::string_view text() const { return {data_.get(), filled_}; }
  bool complete() const { return read_ == source_.size(); }  // the text ends in the buffer
  // Drops the first `used` bytes, moves the rest to the front and reads on. A buffer that
  // is still full (used == 0: the header or one line is longer than it) first doubles, as
  // far as the bytes left in the source.
  void advance(std::size_t used) {
    filled_ -= used;
    std::memmove(data_.get(), data_.get() + used, filled_);
    if (filled_ == capacity_) {
      const std::size_t capacity = capacity_ + std::min(capacity_, source_.size() - read_);
      std::unique_ptr<char[]> bigger(new char[capacity]);
      std::memcpy(bigger.get(), data_.get(), filled_);
      data_ = std::move(bigger);
      capacity_ = capacity;
    }
    fill();
  }

 private:
  void fill() {
    const std::size_t got = source_.read(data_.get() + filled_, capacity_ - filled_);
    filled_ += got;
    read_ += got;
  }

  ByteSource& source_;
  std::size_t capacity_;
  std::unique_ptr<char[]> data_;
  std::size_t filled_ = 0, read_ = 0;
};

// A file through the platform layer; its failures as BvhError without a position.
class FileSource final : public ByteSource {
 public:
  FileSource(const std::filesystem::path& path, std::uint64_t max_bytes)
      : name_(platform::utf8_string(path)) {
    std::string error;
    if (!reader_.open(path, max_bytes, error)) throw BvhError(name_, 0, 0, error);
  }
  const std::string& name() const { return name_; }
  std::size_t size() const override { return static_cast<std::size_t>(reader_.size()); }
  std::size_t read(char* into, std::size_t max) override {
    std::size_t got = 0;
    std::string error;
    if (!reader_.read(into, max, got, error)) throw BvhError(name_, 0, 0, error);
    return got;
  }

 private:
  std::string name_;
  platform::FileReader reader_;
};

}  // namespace

Clip read_bvh_pieces(ByteSource& source, std::string_view file_name, const BvhReadOptions& options,
                     std::size_t buffer_bytes) {
  PieceBuffer buffer(source, buffer_bytes);
  std::optional<Reading> r;
  while (true) {
    try {
      r.emplace(buffer.text(), file_name, !buffer.complete(), options);
      r->parse_header(source.size());
      break;
    } catch (const TextCut&) {
      buffer.advance(0);  // the header goes on past the buffer: parse it again from more
    }
  }
  // The motion lines: what the header left in the buffer, then a buffer-full at a time.
  std::size_t from = r->lex.pos();
  while (true) {
    const bool last = buffer.complete();
    const std::size_t used = r->motion.feed(buffer.text().substr(from), last);
    if (last) break;
    buffer.advance(from + used);
    from = 0;
  }
  r->motion.finish();
  return std::move(r->clip);
}

}  // namespace bvh_detail

Clip read_bvh(std::string_view text, std::string_view file_name, const BvhReadOptions& options) {
  bvh_detail::Reading r(text, file_name, false, options);
  r.parse_header(text.size());
  r.motion.feed(text.substr(r.lex.pos()), true);
  r.motion.finish();
  return std::move(r.clip);
}

Clip read_bvh_file(const std::filesystem::path& path, const BvhReadOptions& options) {
  bvh_detail::FileSource file(path, options.max_file_bytes);
  return bvh_detail::read_bvh_pieces(file, file.name(), options);
}

}  // namespace mocap
