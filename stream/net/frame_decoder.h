// Incremental decoder of a Perception Neuron BVH stream (text or binary frames).
//
// Rules (../shared/spec/protocol.md): a frame starting FF DD is binary (64-byte header, current
// or old layout, whichever reading is self-consistent; token2 FF EE at +62 is required), any
// other frame is a text line "<index> <name> v1 ... vN ||" ended by "||" (a line break after
// it is optional). A line whose first token is a name ("mock_ID mock_name v1 ... vN||", as
// AIam's simulator sends) is accepted too, its avatar told by name. White space, NUL bytes and
// stray bars between frames are skipped. Errors: Garbage and failed header candidates are counted
// once per run of bad bytes; every other error once per frame. A binary candidate that fails skips
// one byte; a bad text line skips to the next '\n', '|' or FF DD. A binary frame holding the start
// of another header is Truncated and decoding restarts at that header.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include "stream/model/frame.h"

namespace mocap {

namespace decoder_detail {
class SpecialScanner;
}

// What went wrong with a piece of the stream. Every kind is counted; the decoder
// resynchronises on the next good frame and the last good frame stays current.
enum class DecodeError : unsigned char {
  Garbage,       // bytes that start neither a text nor a binary frame
  NotANumber,    // a text value that is no number
  NonFinite,     // NaN or Inf, text or binary
  WrongCount,    // a frame whose value count is not an accepted one
  LineTooLong,   // a text line over the bound with no terminator
  BadHeader,     // binary: token1 found but token2 or the flags wrong
  BadDataCount,  // binary: DataCount out of range
  Truncated,     // a frame cut short (stream ended or a new frame began inside it)
  kCount
};
inline constexpr std::size_t kDecodeErrorKinds = static_cast<std::size_t>(DecodeError::kCount);
std::string_view to_string(DecodeError e);

struct DecoderStats {
  std::uint64_t frames = 0;  // good frames emitted (Frame::sequence of the last one)
  std::uint64_t bytes = 0;   // bytes fed
  std::array<std::uint64_t, kDecodeErrorKinds> errors{};
  WireFormat last_format = WireFormat::Unknown;
  std::uint32_t last_value_count = 0;
  // Bytes that were part of no good frame (garbage, rejected frames, a partial frame
  // dropped at a reconnect); separators between frames do not count. errors[] counts
  // pieces (a run of garbage once), this counts their bytes.
  std::uint64_t discarded_bytes = 0;
  // Good text frames whose first token was a name, not an avatar number (AIam's simulator).
  std::uint64_t named_frames = 0;
  std::uint64_t errors_total() const;
};

// Receives decoded frames; the Frame reference is valid only during the call.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void on_frame(const Frame& frame) = 0;
  // `offset` is the byte offset in the whole stream fed so far where the error was found.
  virtual void on_error(DecodeError /*error*/, std::uint64_t /*offset*/) {}
};

class FrameDecoder {
 public:
  struct Options {
    std::size_t max_line_bytes = 64 * 1024;
    // 0: accept 180, 186, 354 and 360 values. Otherwise only this count (e.g. the
    // values per frame of a loaded BVH header).
    std::size_t expected_values = 0;
  };

  FrameDecoder();
  explicit FrameDecoder(Options options);

  // Feeds the next chunk of the byte stream (any size, 1 byte to megabytes). Calls the
  // sink for every complete frame and every error, in stream order. No allocation after
  // construction; memory is bounded by max_line_bytes.
  void feed(std::span<const std::uint8_t> bytes, FrameSink& sink);
  // The connection ended: a partial frame left in the buffer counts as Truncated.
  void finish(FrameSink& sink);
  // Forget any partial frame (a new connection); stats are kept.
  void reset();

  const DecoderStats& stats() const { return stats_; }
  const Options& options() const { return options_; }

 private:
  // A binary header read one of the two ways; see read_header() in frame_decoder.cpp.
  struct BinaryHeader;
  struct AvatarCounter {
    std::uint32_t avatar = 0;
    std::uint32_t next = 0;
    bool used = false;
  };
  static constexpr std::size_t kAvatarCounters = 64;

  // Decodes what it can of data[0, n) (stream offset `base`) and returns where the
  // unfinished frame it stopped at begins (n when nothing is left over). `scanned` bytes
  // of a text line at data[0] are already known to hold no terminator.
  std::size_t consume(const std::uint8_t* data, std::size_t n, std::uint64_t base,
                      std::size_t scanned, FrameSink& sink);
  std::size_t skip_discarded(const std::uint8_t* d, std::size_t n, std::size_t p,
                             decoder_detail::SpecialScanner& scan);
  // The two scanners: the frame at d[p]. False when it is unfinished (kept from p).
  bool scan_text(const std::uint8_t* d, std::size_t n, std::size_t& p, std::uint64_t base,
                 std::size_t scanned, decoder_detail::SpecialScanner& scan, FrameSink& sink);
  bool scan_binary(const std::uint8_t* d, std::size_t n, std::size_t& p, std::uint64_t base,
                   FrameSink& sink);
  std::size_t find_cut(const std::uint8_t* h, std::size_t size) const;
  void decode_binary(const std::uint8_t* h, const BinaryHeader& header, std::size_t size,
                     std::uint64_t offset, FrameSink& sink);
  void feed_chunk(std::span<const std::uint8_t> bytes, FrameSink& sink);
  void update_discarded();
  // How many more bytes the buffered partial frame can use, taken from `bytes`.
  std::size_t bytes_wanted(std::span<const std::uint8_t> bytes) const;
  struct TextHead {
    std::uint32_t avatar = 0;
    std::size_t name_begin = 0, name_end = 0;  // the name token; values follow name_end
  };
  void decode_text(const std::uint8_t* line, std::size_t size, std::uint64_t offset,
                   FrameSink& sink);
  void decode_named(const std::uint8_t* line, std::size_t size, std::uint64_t offset,
                    FrameSink& sink);
  static bool skip_name(const std::uint8_t* line, std::size_t size, std::size_t& i);
  void decode_values(const std::uint8_t* line, std::size_t size, std::uint64_t offset,
                     const TextHead& head, FrameSink& sink);
  bool is_accepted(std::size_t count) const;
  std::uint32_t next_counter(std::uint32_t avatar);
  void emit(FrameSink& sink, std::size_t bytes);
  void fail(DecodeError error, std::uint64_t offset, FrameSink& sink);
  void fail_text(bool frame_like, DecodeError error, std::uint64_t offset, FrameSink& sink);
  void fail_unrecognized(DecodeError error, std::uint64_t offset, FrameSink& sink);
  void fail_line(DecodeError error, std::uint64_t offset, FrameSink& sink);

  Options options_;
  DecoderStats stats_;
  std::size_t capacity_ = 0;
  std::unique_ptr<std::uint8_t[]> buffer_;  // the unfinished frame, copied out of a chunk
  std::size_t buffered_ = 0;
  std::uint64_t buffer_offset_ = 0;  // stream offset of buffer_[0]
  std::size_t need_ = 0;             // bytes a buffered binary frame needs; 0: a text line
  std::size_t text_scanned_ = 0;     // bytes of the buffered text line without terminator
  bool discarding_ = false;          // skipping to the next terminator (garbage, long line)
  bool in_bad_run_ = false;          // an unrecognised run is already counted
  WireFormat last_binary_ = WireFormat::BinaryCurrent;
  std::array<AvatarCounter, kAvatarCounters> counters_{};
  std::size_t counter_victim_ = 0;
  std::uint64_t good_bytes_ = 0, separator_bytes_ = 0;            // for stats_.discarded_bytes
  std::array<std::array<char, Frame::kMaxName + 1>, 8> named_{};  // avatars by name
  std::size_t named_count_ = 0;
  bool named_line_ = false;  // decoding a line whose first token is a name
  Frame frame_;              // the frame being decoded, handed to the sink
};

}  // namespace mocap
