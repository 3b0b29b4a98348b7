// Benchmark: FrameDecoder on ~32 MB of text and of binary frames (354 values), fed in 64 KiB
// reads like a socket's, against same-run baselines over the same bytes: a plain
// std::from_chars loop (text) and memcpy (binary). Prints best-of-N figures and ratios.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <random>
#include <vector>

#include "stream/net/frame_decoder.h"
#include "stream/net/frame_encoder.h"
#include "support/allocation_counter.h"

// Every operator new in this program is counted (tests/support/counting_new.cpp): feeding
// the decoder must allocate nothing.
using mocap::test::allocations;

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kValues = 354;
constexpr std::size_t kTargetBytes = 32u << 20;
constexpr std::size_t kChunk = 64u << 10;
constexpr int kRuns = 7;

// Text as Axis Neuron writes it: values with 2 to 6 decimals, like
// ../shared/data/pn-354-raw-motion-lines.txt.
std::vector<std::uint8_t> make_text(std::size_t& frames) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> value(-180.0, 180.0);
  std::uniform_int_distribution<int> decimals(2, 6);
  std::vector<std::uint8_t> out;
  out.reserve(kTargetBytes + 8192);
  char line[kValues * 24 + 64];
  frames = 0;
  while (out.size() < kTargetBytes) {
    char* p = line;
    char* const end = line + sizeof line;
    std::memcpy(p, "0 Avatar00", 10);
    p += 10;
    for (std::size_t i = 0; i < kValues; ++i) {
      *p++ = ' ';
      p = std::to_chars(p, end, value(rng), std::chars_format::fixed, decimals(rng)).ptr;
    }
    std::memcpy(p, " ||\r\n", 5);
    p += 5;
    out.insert(out.end(), line, p);
    ++frames;
  }
  return out;
}

std::vector<std::uint8_t> make_binary(std::size_t& frames) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> value(-180.0f, 180.0f);
  std::vector<float> v(kValues);
  std::vector<std::uint8_t> out;
  out.reserve(kTargetBytes + 8192);
  mocap::EncodeOptions o;
  o.format = mocap::WireFormat::BinaryCurrent;
  o.with_displacement = true;
  frames = 0;
  while (out.size() < kTargetBytes) {
    for (auto& x : v) x = value(rng);
    o.frame_index = static_cast<std::uint32_t>(frames++);
    mocap::encode_frame(v, o, out);
  }
  return out;
}

struct CountingSink : mocap::FrameSink {
  std::uint64_t frames = 0, errors = 0;
  double checksum = 0;
  void on_frame(const mocap::Frame& f) override {
    ++frames;
    checksum += f.values[0] + f.values[f.value_count - 1];
  }
  void on_error(mocap::DecodeError, std::uint64_t) override { ++errors; }
};

template <class F>
double seconds(F&& run) {
  const auto t0 = Clock::now();
  run();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double decode_seconds(const std::vector<std::uint8_t>& bytes, std::size_t frames, double& checksum,
                      std::size_t chunk = kChunk) {
  return seconds([&] {
    mocap::FrameDecoder decoder;
    CountingSink sink;
    for (std::size_t at = 0; at < bytes.size(); at += chunk)
      decoder.feed({bytes.data() + at, std::min(chunk, bytes.size() - at)}, sink);
    decoder.finish(sink);
    if (sink.frames != frames || sink.errors != 0) {
      std::fprintf(stderr, "decoder lost frames: %llu of %zu, %llu errors\n",
                   static_cast<unsigned long long>(sink.frames), frames,
                   static_cast<unsigned long long>(sink.errors));
      std::exit(1);
    }
    checksum = sink.checksum;
  });
}

// Baseline: every number in the same bytes through std::from_chars, other tokens skipped.
double from_chars_seconds(const std::vector<std::uint8_t>& bytes, std::size_t& numbers,
                          double& checksum) {
  return seconds([&] {
    const char* p = reinterpret_cast<const char*>(bytes.data());
    const char* const end = p + bytes.size();
    double sum = 0;
    std::size_t n = 0;
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\r' || *p == '\n')) ++p;
      if (p == end) break;
      float f;
      auto [q, ec] = std::from_chars(p, end, f);
      if (ec == std::errc()) {
        sum += f;
        ++n;
        p = q;
      } else {
        while (p < end && *p != ' ' && *p != '\n') ++p;
      }
    }
    numbers = n;
    checksum = sum;
  });
}

double memcpy_seconds(const std::vector<std::uint8_t>& bytes, std::uint64_t& checksum) {
  static std::uint8_t sink_buffer[kChunk];
  return seconds([&] {
    std::uint64_t sum = 0;
    for (std::size_t at = 0; at < bytes.size(); at += kChunk) {
      const std::size_t n = std::min(kChunk, bytes.size() - at);
      std::memcpy(sink_buffer, bytes.data() + at, n);
      asm volatile("" : : "r"(sink_buffer) : "memory");  // keep the copy
      sum += sink_buffer[n - 1];
    }
    checksum = sum;
  });
}

}  // namespace

int main() {
  std::size_t text_frames = 0, binary_frames = 0;
  const auto text = make_text(text_frames);
  const auto binary = make_binary(binary_frames);
  const double mb_text = text.size() / 1e6, mb_binary = binary.size() / 1e6;

  double c1 = 0, c2 = 0;
  std::size_t numbers = 0;
  std::uint64_t c3 = 0;
  // Rounds interleave every measurement, so that a load change on the shared machine hits
  // the decoder and its baseline alike; the best of each is kept.
  double t_decode = 1e9, t_from_chars = 1e9, b_decode = 1e9, b_memcpy = 1e9;
  double t_small = 1e9, b_small = 1e9;
  for (int round = 0; round < kRuns; ++round) {
    t_decode = std::min(t_decode, decode_seconds(text, text_frames, c1));
    t_from_chars = std::min(t_from_chars, from_chars_seconds(text, numbers, c2));
    b_decode = std::min(b_decode, decode_seconds(binary, binary_frames, c1));
    b_memcpy = std::min(b_memcpy, memcpy_seconds(binary, c3));
    // One TCP segment (1448 bytes) per read: nearly every frame straddles reads.
    t_small = std::min(t_small, decode_seconds(text, text_frames, c1, 1448));
    b_small = std::min(b_small, decode_seconds(binary, binary_frames, c1, 1448));
  }

  std::printf("bench_frame_decoder: %zu values a frame, %zu KiB reads, best of %d rounds\n",
              kValues, kChunk >> 10, kRuns);
  std::printf("text   %6.1f MB, %6zu frames\n", mb_text, text_frames);
  std::printf("  FrameDecoder        %8.1f MB/s %10.0f frames/s\n", mb_text / t_decode,
              text_frames / t_decode);
  std::printf("  baseline from_chars %8.1f MB/s %10.0f frames/s (%zu numbers)\n",
              mb_text / t_from_chars, text_frames / t_from_chars, numbers);
  std::printf("  ratio decoder/baseline %.2f (target >= 0.70)\n", t_from_chars / t_decode);
  std::printf("  FrameDecoder, 1448-byte reads %8.1f MB/s (ratio to baseline %.2f)\n",
              mb_text / t_small, t_from_chars / t_small);
  std::printf("binary %6.1f MB, %6zu frames\n", mb_binary, binary_frames);
  std::printf("  FrameDecoder        %8.1f MB/s %10.0f frames/s (target >= 1000000)\n",
              mb_binary / b_decode, binary_frames / b_decode);
  std::printf("  baseline memcpy     %8.1f MB/s %10.0f frames/s\n", mb_binary / b_memcpy,
              binary_frames / b_memcpy);
  std::printf("  ratio decoder/memcpy %.3f\n", b_memcpy / b_decode);
  std::printf("  FrameDecoder, 1448-byte reads %8.1f MB/s %10.0f frames/s\n", mb_binary / b_small,
              binary_frames / b_small);
  // Allocations while feeding text, binary and damaged bytes (1448-byte reads) to a decoder.
  std::vector<std::uint8_t> damaged_bytes = text;  // a byte in ~1000 overwritten
  for (std::size_t i = 0; i < damaged_bytes.size(); i += 997)
    damaged_bytes[i] = static_cast<std::uint8_t>(i);
  const auto& damaged = damaged_bytes;
  mocap::FrameDecoder decoder;
  CountingSink sink;
  const std::uint64_t allocations_before = allocations();
  for (const std::vector<std::uint8_t>* bytes : {&text, &binary, &damaged})
    for (std::size_t at = 0; at < bytes->size(); at += 1448)
      decoder.feed({bytes->data() + at, std::min<std::size_t>(1448, bytes->size() - at)}, sink);
  decoder.finish(sink);
  std::printf("allocations while decoding %.0f MB (%llu frames, %llu errors): %zu (program: %zu)\n",
              (text.size() + binary.size() + damaged.size()) / 1e6,
              static_cast<unsigned long long>(sink.frames),
              static_cast<unsigned long long>(sink.errors),
              static_cast<std::size_t>(allocations() - allocations_before),
              static_cast<std::size_t>(allocations()));
  std::printf("(checksums %.3f %.3f %llu)\n", c1, c2, static_cast<unsigned long long>(c3));
  return 0;
}
