// Fixed-point text from the shortest decimal form, and middle elision (see the header).
#include "viewer/number_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>

namespace mocap::viewer {
namespace {

std::string_view put(const char* text, char (&buffer)[kFixedTextSize]) {
  const std::size_t n = std::strlen(text);
  std::memcpy(buffer, text, n + 1);
  return {buffer, n};
}

}  // namespace

std::string_view format_fixed(float value, int decimals, char (&buffer)[kFixedTextSize]) {
  if (std::isnan(value)) return put("nan", buffer);
  if (std::isinf(value)) return put(value < 0 ? "-inf" : "inf", buffer);
  decimals = std::clamp(decimals, 0, kMaxDecimals);
  // The shortest fixed-point text that reads back as this float: "-0.0269", "24.000002".
  char shortest[kFixedTextSize];
  const auto [end, ec] =
      std::to_chars(shortest, shortest + sizeof shortest, value, std::chars_format::fixed);
  if (ec != std::errc()) return put("?", buffer);
  const char* p = shortest;
  const bool negative = *p == '-';
  if (negative) ++p;
  const char* point = std::find(p, static_cast<const char*>(end), '.');
  const std::string_view whole(p, static_cast<std::size_t>(point - p));
  const std::string_view fraction =
      point == end ? std::string_view() : std::string_view(point + 1, end - point - 1);

  // Digits kept: the whole part, then `decimals` of the fraction (padded with zeros), with
  // one spare digit in front for a carry ("9.999" -> "10.00").
  char digits[kFixedTextSize];
  std::size_t n = 0;
  digits[n++] = '0';
  for (char c : whole) digits[n++] = c;
  for (int k = 0; k < decimals; ++k)
    digits[n++] = static_cast<std::size_t>(k) < fraction.size() ? fraction[k] : '0';
  const std::size_t whole_digits = whole.size() + 1;
  if (static_cast<std::size_t>(decimals) < fraction.size() && fraction[decimals] >= '5') {
    std::size_t i = n;
    while (i-- > 0) {  // half away from zero on the decimal text
      if (digits[i] != '9') {
        ++digits[i];
        break;
      }
      digits[i] = '0';
    }
  }
  std::size_t first = 0;  // drop leading zeros of the whole part, keeping one
  while (first + 1 < whole_digits && digits[first] == '0') ++first;
  const bool zero = std::all_of(digits, digits + n, [](char c) { return c == '0'; });

  std::size_t out = 0;
  if (negative && !zero) buffer[out++] = '-';
  for (std::size_t i = first; i < whole_digits; ++i) buffer[out++] = digits[i];
  if (decimals > 0) {
    buffer[out++] = '.';
    for (std::size_t i = whole_digits; i < n; ++i) buffer[out++] = digits[i];
  }
  buffer[out] = '\0';
  return {buffer, out};
}

std::string_view join_elided(std::string_view text, std::size_t keep, char* buffer,
                             std::size_t buffer_size) {
  static constexpr std::string_view kMark = "...";
  const std::size_t tail = keep / 2, head = keep - tail;
  std::size_t out = 0;
  auto append = [&](std::string_view part) {
    const std::size_t n = std::min(part.size(), buffer_size - 1 - out);
    std::memcpy(buffer + out, part.data(), n);
    out += n;
  };
  if (buffer_size == 0) return {};
  append(text.substr(0, head));
  append(kMark);
  append(text.substr(text.size() - tail));
  buffer[out] = '\0';
  return {buffer, out};
}

}  // namespace mocap::viewer
