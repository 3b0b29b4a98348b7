// How the viewer writes numbers and names into narrow places: fixed-point values with a
// chosen number of decimals (the bone table, the curves' labels) and names shortened in the
// middle to fit a width. Pure functions, no ImGui, no allocation: tested directly.
#pragma once
#include <cstddef>
#include <string_view>

namespace mocap::viewer {

inline constexpr int kMaxDecimals = 6;
// Enough for any float in fixed point: 39 integer digits, a sign, a point, kMaxDecimals.
inline constexpr std::size_t kFixedTextSize = 64;

// `value` in fixed point with `decimals` digits (clamped to 0..kMaxDecimals), rounding its
// shortest round-trip text half away from zero, so "2.675" shows "2.68": what the file says,
// not the float's binary noise. Never scientific, never "-0"; NaN and infinities are "nan",
// "inf", "-inf". Written into `buffer` (NUL-terminated) and returned.
std::string_view format_fixed(float value, int decimals, char (&buffer)[kFixedTextSize]);

// `text` shortened in the middle ("mixamorig:Left...Middle1") so that `width_of` of the
// result is at most `max_width`; the text itself when it fits. The start and the end are
// kept (both say which bone it is); "..." marks the cut. At least one character of each
// side is kept, so the result may still be wider than a very small `max_width`. Writes into
// `buffer` (NUL-terminated, text cut to its size) and returns a view of it or of `text`.
template <class WidthOf>
std::string_view elide_middle(std::string_view text, float max_width, WidthOf&& width_of,
                              char* buffer, std::size_t buffer_size);

// Implementation of elide_middle: the widest split that fits, by bisection on the number
// of characters kept (the width grows with it).
std::string_view join_elided(std::string_view text, std::size_t keep, char* buffer,
                             std::size_t buffer_size);
template <class WidthOf>
std::string_view elide_middle(std::string_view text, float max_width, WidthOf&& width_of,
                              char* buffer, std::size_t buffer_size) {
  if (text.size() <= 2 || width_of(text) <= max_width) return text;
  std::size_t lo = 2, hi = text.size() - 1;  // keep `lo` always; find the most that fits
  while (lo < hi) {
    const std::size_t mid = (lo + hi + 1) / 2;
    if (width_of(join_elided(text, mid, buffer, buffer_size)) <= max_width)
      lo = mid;
    else
      hi = mid - 1;
  }
  return join_elided(text, lo, buffer, buffer_size);
}

}  // namespace mocap::viewer
