// Writes a Clip as a .bvh file that read_bvh reads back bit-exactly (shortest round-trip
// floats), formatted with tabs like Axis Neuron's exports.
#pragma once
#include <filesystem>
#include <ostream>
#include <span>
#include <string>

#include "stream/model/skeleton.h"

namespace mocap {

// "HIERARCHY ... MOTION\n": everything up to (not including) "Frames:". Joints are written
// in Skeleton order, which must be depth-first with values in channel order (as read_bvh
// and neuron_skeleton make them); a joint's End Sites follow its child joints. Throws
// std::invalid_argument for a skeleton that is not depth-first.
std::string bvh_header_text(const Skeleton& skeleton);

// One motion line: the values in shortest round-trip form (std::to_chars), separated by
// one space, ending with "\n". Appends to `out`; allocation only when `out` must grow.
void append_motion_line(std::span<const float> values, std::string& out);

// Shortest round-trip text of one float / double (what the writer and the CSV use).
void append_float(float value, std::string& out);
void append_double(double value, std::string& out);

// The whole clip: header, "Frames: <count>", "Frame Time: <t>", one line per frame.
void write_bvh(const Clip& clip, std::ostream& out);
// Writes to `path` (throws std::runtime_error naming the file when it cannot be written).
void write_bvh_file(const Clip& clip, const std::filesystem::path& path);

}  // namespace mocap
