// The BVH reader over a text that arrives in pieces: a file read through one bounded,
// reused buffer, so that peak memory is the float data plus the buffer, not the file.
// Internal to stream/bvh/; the tests and the fuzz target feed it memory in tiny pieces to
// check that it reads every text exactly as read_bvh does.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string_view>

#include "stream/bvh/bvh_reader.h"

namespace mocap::bvh_detail {

// The buffer read_bvh_file reads through: large enough that a read call costs little
// next to parsing it, small enough to stay in the cache.
inline constexpr std::size_t kReadBufferBytes = std::size_t{1} << 20;

// Bytes read front to back.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual std::size_t size() const = 0;  // all the bytes there are to read
  // Reads min(max, bytes left) bytes into `into`; a failure throws BvhError.
  virtual std::size_t read(char* into, std::size_t max) = 0;
};

// A text in memory as a ByteSource (tests, the fuzz target).
class MemorySource final : public ByteSource {
 public:
  explicit MemorySource(std::string_view text) : text_(text) {}
  std::size_t size() const override { return text_.size(); }
  std::size_t read(char* into, std::size_t max) override {
    const std::size_t n = std::min(max, text_.size() - done_);
    if (n > 0) std::memcpy(into, text_.data() + done_, n);
    done_ += n;
    return n;
  }

 private:
  std::string_view text_;
  std::size_t done_ = 0;
};

// read_bvh over the bytes of `source`, through a buffer of `buffer_bytes` that grows only
// while the header (HIERARCHY to the "Frame Time:" line) or one line is longer than it,
// never past the source's size. Same clip, warnings, errors and progress calls as
// read_bvh of the same bytes.
Clip read_bvh_pieces(ByteSource& source, std::string_view file_name, const BvhReadOptions& options,
                     std::size_t buffer_bytes = kReadBufferBytes);

}  // namespace mocap::bvh_detail
