// The shared motion-value parser: std::from_chars, which g++ 12 makes both exact and fast.
#include "stream/bvh/motion_line.h"

#include <array>
#include <charconv>
#include <cmath>

namespace mocap {
namespace {

using Status = MotionLineResult::Status;

// is_motion_separator as a table: one load instead of seven compares on the hot path.
constexpr std::array<bool, 256> kSeparator = [] {
  std::array<bool, 256> t{};
  for (int c = 0; c < 256; ++c)
    t[static_cast<std::size_t>(c)] = is_motion_separator(static_cast<char>(c));
  return t;
}();
inline bool separator(char c) {
  return kSeparator[static_cast<unsigned char>(c)];
}

// Parses one token at p; on success stores the value and returns where it ends.
Status parse_token(const char* p, const char* end, float& v, const char*& next) {
  if (*p == '+' && p + 1 != end && *(p + 1) != '-') ++p;  // from_chars takes no '+'
  auto [stop, ec] = std::from_chars(p, end, v);
  if (ec == std::errc::result_out_of_range) {
    // Overflow is no float; underflow (1e-50) is a tiny number: read it as a double.
    double d;
    auto [dstop, dec] = std::from_chars(p, end, d);
    if (dec != std::errc() || !std::isfinite(d) || std::fabs(d) >= 1.0) return Status::NonFinite;
    v = static_cast<float>(d);
    stop = dstop;
  } else if (ec != std::errc()) {
    return Status::NotANumber;
  }
  // MSVC prints non-finite values as 1.#INF, -1.#IND, 1.#QNAN, 1.#SNAN (Axis Neuron is a
  // Windows program): a '#' right after the digits is a NaN/Inf, not a typo.
  if (stop != end && *stop == '#') return Status::NonFinite;
  if (stop != end && !separator(*stop)) return Status::NotANumber;
  if (!std::isfinite(v)) return Status::NonFinite;
  next = stop;
  return Status::Ok;
}

}  // namespace

MotionLineResult parse_motion_line(std::string_view line, std::span<float> out) {
  MotionLineResult r;
  const char* p = line.data();
  const char* const end = p + line.size();
  while (true) {
    while (p != end && separator(*p)) ++p;
    if (p == end) return r;
    float v;
    const char* next = p;
    r.status = r.count == out.size() ? Status::TooMany : parse_token(p, end, v, next);
    if (r.status != Status::Ok) {
      r.error_column = static_cast<std::size_t>(p - line.data());
      return r;
    }
    out[r.count++] = v;
    p = next;
  }
}

}  // namespace mocap
