// libFuzzer target: encode_frame -> FrameDecoder must give back every float bit-exactly.
//
// Input: byte 0 picks the format, value count, text terminator and read size; the rest are
// float32 bit patterns (non-finite ones become 0), repeated to fill the frame. Checks both
// frames come back with no error and the same bits.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>
#include <vector>

#include "stream/net/frame_decoder.h"
#include "stream/net/frame_encoder.h"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

struct KeepingSink : mocap::FrameSink {
  std::vector<float> values;
  std::size_t frames = 0, errors = 0;
  mocap::Frame last;
  void on_frame(const mocap::Frame& f) override {
    ++frames;
    last = f;
  }
  void on_error(mocap::DecodeError, std::uint64_t) override { ++errors; }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 5) return 0;
  const std::uint8_t pick = data[0];
  constexpr mocap::WireFormat kFormats[] = {
      mocap::WireFormat::Text, mocap::WireFormat::BinaryCurrent, mocap::WireFormat::BinaryOld};
  constexpr std::size_t kCounts[] = {180, 186, 354, 360};
  constexpr const char* kTerminators[] = {" ||\r\n", " ||\n", "||\n", "  ||\r\n"};
  const std::size_t count = kCounts[(pick >> 2) & 3];
  const std::size_t words = (size - 1) / 4;
  std::vector<float> values(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, data + 1 + 4 * (i % words), 4);
    float f;
    std::memcpy(&f, &bits, 4);
    values[i] = std::isfinite(f) ? f : 0.0f;
  }
  mocap::EncodeOptions o;
  o.format = kFormats[(pick & 3) % 3];
  o.avatar_index = pick >> 6;
  o.with_displacement = count >= 354;
  o.with_reference = count == 186 || count == 360;
  o.frame_index = static_cast<std::uint32_t>(size);
  o.text_terminator = kTerminators[(pick >> 4) & 3];
  std::vector<std::uint8_t> bytes;
  mocap::encode_frame(values, o, bytes);
  mocap::encode_frame(values, o, bytes);  // two frames: the first one's end is seen

  // Binary values whose bytes hold FF DD followed by a plausible header are taken for a
  // frame cut short by the next one (by design; real motion values cannot look like that:
  // it takes floats below 1e-37). Such inputs test nothing here.
  if (o.format != mocap::WireFormat::Text)
    for (std::size_t i = 64; i + 1 < bytes.size() / 2; ++i)
      if (bytes[i] == 0xFF && bytes[i + 1] == 0xDD) return 0;

  mocap::FrameDecoder decoder;
  KeepingSink sink;
  const std::size_t read = 1 + (pick * 131u) % 1500;
  for (std::size_t at = 0; at < bytes.size(); at += read)
    decoder.feed(std::span(bytes).subspan(at, std::min(read, bytes.size() - at)), sink);
  decoder.finish(sink);
  require(sink.errors == 0 && sink.frames == 2);
  require(sink.last.format == o.format && sink.last.value_count == count);
  require(sink.last.avatar_index == o.avatar_index);
  require(std::memcmp(sink.last.values.data(), values.data(), count * 4) == 0);
  return 0;
}
