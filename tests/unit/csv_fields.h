// Reading back the CSV tables in tests: fields of a line, lines of a text, a field as a float
// (std::from_chars, the whole field or the test fails).
#pragma once
#include <doctest/doctest.h>

#include <charconv>
#include <string>
#include <vector>

namespace mocap::test {

inline std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t p = line.find(sep, start);
    out.push_back(line.substr(start, p == std::string::npos ? std::string::npos : p - start));
    if (p == std::string::npos) return out;
    start = p + 1;
  }
}

// The lines of `text`, without the empty one after a final newline.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out = split(text, '\n');
  if (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

inline float to_float(const std::string& s) {
  float v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  REQUIRE(ec == std::errc());
  REQUIRE(end == s.data() + s.size());
  return v;
}

}  // namespace mocap::test
