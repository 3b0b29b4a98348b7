// Euler orders: names, axes and rotation matrices.
#include "stream/model/euler.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <glm/gtc/constants.hpp>

namespace mocap {
namespace {
constexpr std::string_view kNames[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
}

std::string_view to_string(EulerOrder order) {
  return kNames[static_cast<int>(order)];
}

std::optional<EulerOrder> parse_euler_order(std::string_view text) {
  if (text.size() != 3) return std::nullopt;
  for (int i = 0; i < 6; ++i) {
    bool same = true;
    for (int k = 0; k < 3; ++k)
      same = same && std::toupper(static_cast<unsigned char>(text[k])) == kNames[i][k];
    if (same) return static_cast<EulerOrder>(i);
  }
  return std::nullopt;
}

void axes_of(EulerOrder order, Axis out[3]) {
  std::string_view name = to_string(order);
  for (int k = 0; k < 3; ++k) out[k] = static_cast<Axis>(name[k] - 'X');
}

std::optional<EulerOrder> order_of(Axis a, Axis b, Axis c) {
  const char name[3] = {static_cast<char>('X' + static_cast<int>(a)),
                        static_cast<char>('X' + static_cast<int>(b)),
                        static_cast<char>('X' + static_cast<int>(c))};
  return parse_euler_order(std::string_view(name, 3));
}

glm::mat3 axis_rotation(Axis axis, float degrees) {
  const float r = glm::radians(degrees);
  const float c = std::cos(r), s = std::sin(r);
  // glm is column-major: m[col][row].
  glm::mat3 m(1.0f);
  switch (axis) {
    case Axis::X:
      m[1][1] = c;
      m[1][2] = s;
      m[2][1] = -s;
      m[2][2] = c;
      break;
    case Axis::Y:
      m[0][0] = c;
      m[0][2] = -s;
      m[2][0] = s;
      m[2][2] = c;
      break;
    case Axis::Z:
      m[0][0] = c;
      m[0][1] = s;
      m[1][0] = -s;
      m[1][1] = c;
      break;
  }
  return m;
}

glm::quat axis_quaternion(Axis axis, float degrees) {
  glm::vec3 v(0.0f);
  v[static_cast<int>(axis)] = 1.0f;
  return glm::angleAxis(glm::radians(degrees), v);
}

glm::mat3 euler_to_matrix(EulerOrder order, float a0, float a1, float a2) {
  Axis axes[3];
  axes_of(order, axes);
  const Channel channels[3] = {rotation_channel(axes[0]), rotation_channel(axes[1]),
                               rotation_channel(axes[2])};
  const float degrees[3] = {a0, a1, a2};
  return compose_rotation_channels<glm::mat3>(channels, degrees);
}

}  // namespace mocap

namespace mocap {

glm::vec3 matrix_to_euler(EulerOrder order, const glm::mat3& m) {
  Axis ax[3];
  axes_of(order, ax);
  const int i = static_cast<int>(ax[0]), j = static_cast<int>(ax[1]), k = static_cast<int>(ax[2]);
  // Even permutations of XYZ (XYZ, YZX, ZXY) give +sin(b) at row i, column k; odd ones -sin(b).
  const float s = ((j - i + 3) % 3 == 1) ? 1.0f : -1.0f;
  auto at = [&](int row, int col) { return m[col][row]; };  // glm is column-major
  const float sb = std::clamp(s * at(i, k), -1.0f, 1.0f);
  float a, b, c;
  if (std::abs(sb) < 0.9999995f) {
    b = std::asin(sb);
    a = std::atan2(-s * at(j, k), at(k, k));
    c = std::atan2(-s * at(i, j), at(i, i));
  } else {
    // Gimbal lock: only a +- c is defined; put it all in a.
    b = sb > 0 ? glm::half_pi<float>() : -glm::half_pi<float>();
    c = 0.0f;
    a = std::atan2(s * at(k, j), at(j, j));
  }
  return {glm::degrees(a), glm::degrees(b), glm::degrees(c)};
}

namespace {
float unwrap_near(float angle, float reference) {
  return angle + 360.0f * std::round((reference - angle) / 360.0f);
}
float distance3(const glm::vec3& x, const glm::vec3& y) {
  return std::abs(x[0] - y[0]) + std::abs(x[1] - y[1]) + std::abs(x[2] - y[2]);
}
}  // namespace

glm::vec3 matrix_to_euler_near(EulerOrder order, const glm::mat3& m, const glm::vec3& reference) {
  const glm::vec3 e = matrix_to_euler(order, m);
  glm::vec3 best, other(e[0] + 180.0f, 180.0f - e[1], e[2] + 180.0f);
  for (int k = 0; k < 3; ++k) {
    best[k] = unwrap_near(e[k], reference[k]);
    other[k] = unwrap_near(other[k], reference[k]);
  }
  return distance3(other, reference) < distance3(best, reference) ? other : best;
}

}  // namespace mocap
