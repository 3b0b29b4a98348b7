// libFuzzer target: the decoder on arbitrary bytes, fed whole and in chunks chosen by the input.
//
// Input: byte 0 picks options (expected count, a small line bound), the rest is the stream.
// Checks: every frame has an accepted count, finite values and a NUL-terminated name;
// stats agree with the sink; and any chunking gives exactly the frames and errors of one feed.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>

#include "stream/net/frame_decoder.h"

namespace {

using mocap::DecodeError;
using mocap::Frame;
using mocap::FrameDecoder;

void require(bool ok) {
  if (!ok) std::abort();
}

struct CheckingSink : mocap::FrameSink {
  std::size_t expected_values = 0;
  std::uint64_t stream_size = 0;
  std::uint64_t frames = 0, errors = 0, hash = 1469598103934665603ull;

  void mix(std::uint64_t v) { hash = (hash ^ v) * 1099511628211ull; }
  void on_frame(const Frame& f) override {
    const std::size_t n = f.value_count;
    if (expected_values)
      require(n == expected_values);
    else
      require(n == 180 || n == 186 || n == 354 || n == 360);
    require(f.format != mocap::WireFormat::Unknown);
    require(std::memchr(f.avatar_name.data(), 0, f.avatar_name.size()) != nullptr);
    require(f.sequence == ++frames);
    mix(f.avatar_index);
    mix(f.frame_index);
    mix(static_cast<std::uint64_t>(f.format));
    mix(n);
    for (char c : f.name()) mix(static_cast<unsigned char>(c));
    for (std::size_t i = 0; i < n; ++i) {
      require(std::isfinite(f.values[i]));
      std::uint32_t bits;
      std::memcpy(&bits, &f.values[i], 4);
      mix(bits);
    }
  }
  void on_error(DecodeError e, std::uint64_t offset) override {
    require(e < DecodeError::kCount);
    require(offset <= stream_size);
    ++errors;
    mix(1000 + static_cast<std::uint64_t>(e));
    mix(offset);
  }
};

FrameDecoder::Options options_from(std::uint8_t b) {
  FrameDecoder::Options o;
  if (b & 1) o.expected_values = (b & 2) ? 177 : 354;
  if (b & 4) o.max_line_bytes = 64 + (b >> 3) * 16;  // 64..560: long lines are reachable
  return o;
}

void check_stats(const FrameDecoder& d, const CheckingSink& s, std::size_t size) {
  require(d.stats().frames == s.frames);
  require(d.stats().errors_total() == s.errors);
  require(d.stats().bytes == size);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto options = options_from(data[0]);
  const std::span<const std::uint8_t> stream(data + 1, size - 1);

  FrameDecoder whole(options);
  CheckingSink a;
  a.expected_values = options.expected_values;
  a.stream_size = stream.size();
  whole.feed(stream, a);
  whole.finish(a);
  check_stats(whole, a, stream.size());

  // Chunk sizes come from the stream itself: 1..64 bytes mostly, sometimes 1..4096.
  FrameDecoder chunked(options);
  CheckingSink b;
  b.expected_values = options.expected_values;
  b.stream_size = stream.size();
  std::size_t at = 0, k = 0;
  while (at < stream.size()) {
    const std::uint8_t s = stream[(k++ * 7919) % stream.size()];
    std::size_t n = s >= 0xF0 ? 1 + (s * 257u) % 4096 : 1 + s % 64;
    n = std::min(n, stream.size() - at);
    chunked.feed(stream.subspan(at, n), b);
    at += n;
  }
  chunked.feed({}, b);  // an empty read changes nothing
  chunked.finish(b);
  check_stats(chunked, b, stream.size());

  require(a.frames == b.frames && a.errors == b.errors && a.hash == b.hash);
  return 0;
}
