// Parses one line of BVH motion values. A live text frame and a .bvh file's motion line
// are the same thing, so FrameDecoder and BvhReader both use this one parser.
#pragma once
#include <cstddef>
#include <span>
#include <string_view>

namespace mocap {

struct MotionLineResult {
  enum class Status : unsigned char { Ok, NotANumber, NonFinite, TooMany };
  Status status = Status::Ok;
  std::size_t count = 0;         // values parsed into `out`
  std::size_t error_column = 0;  // 0-based offset in the line of the offending token
  bool ok() const { return status == Status::Ok; }
};

// Separators: space, tab, CR, LF, NUL (one emulator glues NUL bytes to its values).
constexpr bool is_motion_separator(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\0' || c == '\v' || c == '\f';
}

// Decimal floats, optional sign, exponents. "nan"/"inf" (and MSVC's "1.#INF", "-1.#IND")
// are NonFinite; more values than
// out.size() is TooMany (nothing is written past the end). Allocation-free.
MotionLineResult parse_motion_line(std::string_view line, std::span<float> out);

}  // namespace mocap
