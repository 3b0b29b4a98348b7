// One decoded live frame: a fixed-size value, so it can live in a TripleBuffer.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace mocap {

enum class WireFormat : unsigned char { Unknown, Text, BinaryCurrent, BinaryOld };
std::string_view to_string(WireFormat f);

struct Frame {
  // Enough for every Neuron layout and for a loaded generic header of up to ~340 joints.
  static constexpr std::size_t kMaxValues = 1024;
  static constexpr std::size_t kMaxName = 32;

  std::uint32_t avatar_index = 0;
  std::array<char, kMaxName + 1> avatar_name{};  // NUL-terminated
  // Binary frames carry the sender's frame index (current header); text frames and the
  // old header do not, and get a per-avatar counter from the decoder instead.
  std::uint32_t frame_index = 0;
  bool sender_frame_index = false;
  WireFormat format = WireFormat::Unknown;
  bool with_displacement = false;  // binary header flags (text: derived from the count)
  bool with_reference = false;
  std::uint64_t sequence = 0;        // per-decoder running count of good frames (1 = first)
  std::int64_t receive_time_ns = 0;  // steady clock, set by whoever received the bytes
  std::uint32_t value_count = 0;
  std::array<float, kMaxValues> values{};
  // A text frame's value tokens as the sender wrote them (the recorder keeps its decimals).
  // Points into the decoder's bytes: valid only during FrameSink::on_frame, and empty in
  // every copy the client publishes.
  std::string_view text_values;

  std::span<const float> view() const { return {values.data(), value_count}; }
  std::string_view name() const { return {avatar_name.data()}; }
};

}  // namespace mocap
