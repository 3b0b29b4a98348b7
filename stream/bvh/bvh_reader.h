// Reads .bvh files (any hierarchy) into a Clip, with file:line:column errors for bad input.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "stream/model/skeleton.h"

namespace mocap {

// A malformed or unreadable file. what() is "file:line:col: message"; line and column are
// 1-based (bytes, a tab counts one). line == 0 means no position in the text applies (the
// file could not be opened or read); what() is then "file: message".
struct BvhError : std::runtime_error {
  BvhError(std::string file, std::size_t line, std::size_t column, std::string message);
  std::string file;
  std::size_t line = 0, column = 0;
  std::string message;
};

struct BvhReadOptions {
  // Accept a motion section cut short (a recording whose process was killed): keep every
  // complete frame, drop a trailing partial line, accept fewer or more frames than
  // "Frames:" declares (a recorder patches the count only now and then), and say so in
  // Clip::warnings. A malformed header or a bad value inside the motion is still an error.
  bool recover = false;
  // Called now and then while reading motion with the fraction of the text done; return
  // false to cancel (read_bvh then throws BvhError "cancelled").
  std::function<bool(double fraction)> progress;
  // Also keep every motion line's value tokens as the file wrote them (Clip::motion_text),
  // for the sender emulator; costs about the motion's bytes of text on top of the floats.
  bool keep_motion_text = false;
  // read_bvh_file refuses a larger file (a clear error instead of exhausting memory on
  // its float data).
  std::uint64_t max_file_bytes = std::uint64_t{8} << 30;
};

// Limits that turn absurd input into clean errors.
inline constexpr std::size_t kBvhMaxDepth = 256;        // nested JOINT blocks
inline constexpr std::size_t kBvhMaxNameLength = 1024;  // bytes of a joint name

// The format read: HIERARCHY, one or more ROOT blocks (OFFSET and CHANNELS in either order,
// then JOINT / End Site children), MOTION, "Frames: N", "Frame Time: T", then one frame a
// line. Keywords are case-insensitive; CRLF, tabs, blank lines and a missing final newline
// are fine; a joint name is the rest of its line, trimmed. A frame must be on one line:
// every real writer does that, and it is what lets an error name the frame that is short.
Clip read_bvh(std::string_view text, std::string_view file_name = "<memory>",
              const BvhReadOptions& options = {});
// Reads the file through one reused buffer, parsing each piece straight into the float
// array, so memory is the floats plus the buffer whatever the file's size. Same clip,
// warnings and errors as read_bvh of the file's bytes. Refused: a pipe, a device, a
// directory, a file over options.max_file_bytes, one that shrinks while it is read.
Clip read_bvh_file(const std::filesystem::path& path, const BvhReadOptions& options = {});

}  // namespace mocap
