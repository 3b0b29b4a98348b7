// Encodes frames exactly as Axis Neuron puts them on the wire (the sender emulator's half).
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "stream/model/frame.h"

namespace mocap {

struct EncodeOptions {
  WireFormat format = WireFormat::Text;  // Text, BinaryCurrent or BinaryOld
  std::uint32_t avatar_index = 0;
  std::string_view avatar_name = "Avatar00";
  bool with_displacement = false;  // binary header flags
  bool with_reference = false;
  std::uint32_t frame_index = 0;  // current binary header only
  // Text only: what follows the last value. Axis Neuron sends " ||\r\n"; other senders
  // " ||\n", "||\n", "  ||\r\n" or a bare "||".
  std::string_view text_terminator = " ||\r\n";
  // Text only: more values already written as text (tokens one space apart, e.g. a file's
  // own motion line), sent as they are after `values`.
  std::string_view text_values;
};

// Appends one encoded frame of `values` to `out`. Text: "<index> <name> v1 ... vN" then
// text_terminator, values printed shortest-round-trip (they read back as the same floats),
// then options.text_values verbatim;
// binary: the 64-byte header then float32 LE. A decoder takes at most Frame::kMaxValues.
void encode_frame(std::span<const float> values, const EncodeOptions& options,
                  std::vector<std::uint8_t>& out);

}  // namespace mocap
