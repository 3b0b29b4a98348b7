// Shared by the wire tests: a sink that keeps everything, value generators, stream builders.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "stream/net/frame_decoder.h"
#include "stream/net/frame_encoder.h"

namespace mocap::test {

struct DecodedError {
  DecodeError error;
  std::uint64_t offset;
  bool operator==(const DecodedError&) const = default;
};

// Keeps the frames (the fields that matter, values copied) and errors in stream order.
struct CollectingSink : FrameSink {
  struct Kept {
    std::uint32_t avatar_index;
    std::string name;
    std::uint32_t frame_index;
    bool sender_frame_index;
    WireFormat format;
    bool with_displacement, with_reference;
    std::uint64_t sequence;
    std::vector<float> values;
    bool operator==(const Kept& o) const {
      return avatar_index == o.avatar_index && name == o.name && frame_index == o.frame_index &&
             sender_frame_index == o.sender_frame_index && format == o.format &&
             with_displacement == o.with_displacement && with_reference == o.with_reference &&
             sequence == o.sequence && values.size() == o.values.size() &&
             (values.empty() ||  // memcmp must not get an empty vector's null data()
              std::memcmp(values.data(), o.values.data(), values.size() * sizeof(float)) == 0);
    }
  };
  std::vector<Kept> frames;
  std::vector<DecodedError> errors;

  void on_frame(const Frame& f) override {
    frames.push_back({f.avatar_index, std::string(f.name()), f.frame_index, f.sender_frame_index,
                      f.format, f.with_displacement, f.with_reference, f.sequence,
                      std::vector<float>(f.view().begin(), f.view().end())});
  }
  void on_error(DecodeError e, std::uint64_t offset) override { errors.push_back({e, offset}); }
  std::size_t count(DecodeError e) const {
    std::size_t n = 0;
    for (const auto& x : errors) n += x.error == e;
    return n;
  }
};

// Motion-like values: a few hundred degrees or centimetres with 2 to 6 decimals.
inline std::vector<float> motion_values(std::size_t count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> decimals(2, 6);
  std::uniform_real_distribution<double> value(-180.0, 180.0);
  std::vector<float> v(count);
  for (auto& x : v) {
    const double scale = std::pow(10.0, decimals(rng));
    x = static_cast<float>(std::round(value(rng) * scale) / scale);
  }
  return v;
}

// Any finite float32 bit pattern (denormals, -0, huge and tiny values included).
inline std::vector<float> random_bit_values(std::size_t count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<float> v(count);
  for (auto& x : v) {
    float f;
    do {
      const std::uint32_t bits = rng();
      std::memcpy(&f, &bits, 4);
    } while (!std::isfinite(f));
    x = f;
  }
  return v;
}

inline std::vector<std::uint8_t> bytes_of(std::string_view s) {
  return {s.begin(), s.end()};
}
inline void append(std::vector<std::uint8_t>& out, std::string_view s) {
  out.insert(out.end(), s.begin(), s.end());
}

inline CollectingSink decode_whole(std::span<const std::uint8_t> stream,
                                   FrameDecoder::Options options = {}) {
  FrameDecoder decoder(options);
  CollectingSink sink;
  decoder.feed(stream, sink);
  decoder.finish(sink);
  return sink;
}

// Feeds `stream` in random chunk sizes from 1 to max_chunk.
inline CollectingSink decode_chunked(std::span<const std::uint8_t> stream, std::uint32_t seed,
                                     std::size_t max_chunk, FrameDecoder::Options options = {}) {
  FrameDecoder decoder(options);
  CollectingSink sink;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> size(1, max_chunk);
  std::size_t at = 0;
  while (at < stream.size()) {
    const std::size_t k = std::min(size(rng), stream.size() - at);
    decoder.feed(stream.subspan(at, k), sink);
    at += k;
  }
  decoder.finish(sink);
  return sink;
}

}  // namespace mocap::test
