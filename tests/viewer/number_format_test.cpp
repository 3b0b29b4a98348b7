// The viewer's number and name formatting (viewer/number_format.h), tested directly: the
// bone table's fixed-point values and the middle elision of long joint names.
#include "viewer/number_format.h"

#include <doctest/doctest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <string>

using mocap::viewer::elide_middle;
using mocap::viewer::format_fixed;
using mocap::viewer::kFixedTextSize;

namespace {

std::string fixed(float v, int decimals) {
  char buf[kFixedTextSize];
  return std::string(format_fixed(v, decimals, buf));
}

// A value as a file writes it: the float read from that text.
float from_text(const char* text) {
  float v = 0;
  std::from_chars(text, text + std::char_traits<char>::length(text), v);
  return v;
}

}  // namespace

TEST_CASE("fixed point: the file's digits at the chosen precision") {
  CHECK(fixed(24.0f, 2) == "24.00");
  CHECK(fixed(from_text("24.000002"), 2) == "24.00");  // float noise hidden
  CHECK(fixed(from_text("-53.33128"), 2) == "-53.33");
  CHECK(fixed(from_text("6.466259"), 2) == "6.47");
  CHECK(fixed(from_text("-0.794351"), 2) == "-0.79");
  CHECK(fixed(from_text("34.575153"), 2) == "34.58");
  CHECK(fixed(from_text("94.56"), 2) == "94.56");  // a 2-decimal file reads back unchanged
  CHECK(fixed(from_text("15"), 2) == "15.00");
  CHECK(fixed(from_text("-25"), 2) == "-25.00");
  CHECK(fixed(from_text("0.1"), 3) == "0.100");
  CHECK(fixed(from_text("12.5"), 0) == "13");
  CHECK(fixed(from_text("-12.5"), 0) == "-13");
  CHECK(fixed(from_text("123456.789"), 1) == "123456.8");
}

TEST_CASE("fixed point: halves round away from zero on the decimal text, not the binary") {
  // 2.675f is 2.67499995..., but the file said 2.675: a reader expects 2.68.
  CHECK(fixed(from_text("2.675"), 2) == "2.68");
  CHECK(fixed(from_text("-2.675"), 2) == "-2.68");
  CHECK(fixed(from_text("0.125"), 2) == "0.13");
  CHECK(fixed(from_text("1.005"), 2) == "1.01");
  CHECK(fixed(from_text("0.124999"), 2) == "0.12");
  CHECK(fixed(from_text("2.5"), 0) == "3");
  CHECK(fixed(from_text("3.5"), 0) == "4");
}

TEST_CASE("fixed point: carries through nines") {
  CHECK(fixed(from_text("9.999"), 2) == "10.00");
  CHECK(fixed(from_text("-9.999"), 2) == "-10.00");
  CHECK(fixed(from_text("99.995"), 2) == "100.00");
  CHECK(fixed(from_text("0.995"), 2) == "1.00");
  CHECK(fixed(from_text("0.9999996"), 6) == "1.000000");
  CHECK(fixed(from_text("999.5"), 0) == "1000");
}

TEST_CASE("fixed point: never -0") {
  CHECK(fixed(-0.0f, 2) == "0.00");
  CHECK(fixed(-0.0f, 0) == "0");
  CHECK(fixed(from_text("-0.001"), 2) == "0.00");
  CHECK(fixed(from_text("-0.004999"), 2) == "0.00");
  CHECK(fixed(from_text("-0.005"), 2) == "-0.01");
  CHECK(fixed(from_text("-0.4"), 0) == "0");
  CHECK(fixed(0.0f, 2) == "0.00");
}

TEST_CASE("fixed point: no scientific notation, small or large") {
  // "3.112101e-05" cut by a column read as 3.1: in fixed point it is 0.00.
  CHECK(fixed(from_text("3.112101e-05"), 2) == "0.00");
  CHECK(fixed(from_text("3.112101e-05"), 6) == "0.000031");
  CHECK(fixed(from_text("-7.5e-06"), 6) == "-0.000008");
  CHECK(fixed(1e-30f, 2) == "0.00");
  CHECK(fixed(std::numeric_limits<float>::denorm_min(), 6) == "0.000000");
  CHECK(fixed(1e10f, 2) == "10000000000.00");
  // Large integers are the float's own digits (its shortest fixed-point form).
  CHECK(fixed(std::numeric_limits<float>::max(), 0) == "340282346638528859811704183484516925440");
  CHECK(fixed(-std::numeric_limits<float>::max(), 2) ==
        "-340282346638528859811704183484516925440.00");
  for (float v : {1e-7f, 1e-20f, 5e20f, -3e15f, 1.17549435e-38f})
    CHECK_MESSAGE(fixed(v, 4).find('e') == std::string::npos, fixed(v, 4));
}

TEST_CASE("fixed point: precision is clamped, non-finite values are words") {
  CHECK(fixed(1.23456789f, -3) == "1");
  CHECK(fixed(1.23456789f, 40) == "1.234568");  // at most kMaxDecimals
  CHECK(fixed(std::nanf(""), 2) == "nan");
  CHECK(fixed(std::numeric_limits<float>::infinity(), 2) == "inf");
  CHECK(fixed(-std::numeric_limits<float>::infinity(), 2) == "-inf");
}

TEST_CASE("fixed point: every precision of a sweep reads back within half a unit") {
  // Half a unit of the last decimal shown, plus the float's own spacing: past a float's
  // 7 significant digits the shortest form pads with zeros (-273.9041 at 5 decimals is
  // -273.90410, though the float is -273.904114).
  // Values across the ranges a table shows (angles, centimetres, metres).
  for (int i = -20000; i <= 20000; i += 7) {
    const float v = static_cast<float>(i) * 0.0137f;
    for (int d = 0; d <= mocap::viewer::kMaxDecimals; ++d) {
      const std::string text = fixed(v, d);
      double back = 0;
      std::from_chars(text.data(), text.data() + text.size(), back);
      const double unit = std::pow(10.0, -d);
      const double ulp = static_cast<double>(std::nextafter(std::abs(v), 1e30f) - std::abs(v));
      REQUIRE_MESSAGE(std::abs(back - static_cast<double>(v)) <= unit * 0.5 + ulp,
                      v << " at " << d << " decimals: " << text);
      const std::size_t point = text.find('.');
      const std::size_t expected_point =
          d == 0 ? std::string::npos : text.size() - 1 - static_cast<std::size_t>(d);
      REQUIRE(point == expected_point);
      const bool negative_zero =
          text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos;
      REQUIRE_FALSE(negative_zero);
    }
  }
}

namespace {
// A fixed-width font: every character 7 px wide.
float mono(std::string_view s) {
  return 7.0f * static_cast<float>(s.size());
}
std::string elide(std::string_view text, float width) {
  char buf[256];
  return std::string(elide_middle(text, width, mono, buf, sizeof buf));
}
}  // namespace

TEST_CASE("elide in the middle: a fitting name is unchanged, a long one keeps both ends") {
  CHECK(elide("Hips", 100) == "Hips");
  CHECK(elide("mixamorig:LeftHandMiddle1", 25 * 7) == "mixamorig:LeftHandMiddle1");
  const std::string cut = elide("mixamorig:LeftHandMiddle1", 16 * 7);
  CHECK(cut == "mixamor...iddle1");
  CHECK(cut.size() == 16);
  CHECK(elide("mixamorig:LeftHandMiddle1", 16 * 7 + 6) == cut);  // not one more character
  // Both ends survive: the prefix and the finger number tell the rows apart.
  const std::string a = elide("mixamorig:LeftHandMiddle1", 12 * 7);
  const std::string b = elide("mixamorig:LeftHandMiddle2", 12 * 7);
  CHECK(a != b);
  CHECK(a.back() == '1');
  CHECK(a.front() == 'm');
  // Too narrow for anything: one character each side.
  CHECK(elide("mixamorig:LeftHandMiddle1", 3) == "m...1");
  // The buffer bounds the result.
  char small[8];
  CHECK(elide_middle("mixamorig:LeftHandMiddle1", 10 * 7, mono, small, sizeof small).size() == 7);
}
