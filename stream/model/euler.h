// Euler rotation orders and the rotation a joint's rotation channels describe.
#pragma once
#include <cstddef>
#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <optional>
#include <span>
#include <string_view>

namespace mocap {

enum class Axis : unsigned char { X = 0, Y = 1, Z = 2 };

// The six orders, named as the rotation channels are listed: YXZ means channels
// "Yrotation Xrotation Zrotation", composed intrinsically: R = Ry * Rx * Rz.
enum class EulerOrder : unsigned char { XYZ, XZY, YXZ, YZX, ZXY, ZYX };

inline constexpr EulerOrder kAllEulerOrders[] = {EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ,
                                                 EulerOrder::YZX, EulerOrder::ZXY, EulerOrder::ZYX};

std::string_view to_string(EulerOrder order);
// Accepts "YXZ", "yxz"; nullopt for anything else.
std::optional<EulerOrder> parse_euler_order(std::string_view text);
// The three axes in channel order.
void axes_of(EulerOrder order, Axis out[3]);
// The order whose axes are a, b, c (all distinct); nullopt otherwise.
std::optional<EulerOrder> order_of(Axis a, Axis b, Axis c);

// Rotation of `degrees` about one axis (right-handed).
glm::mat3 axis_rotation(Axis axis, float degrees);
// The same rotation as a quaternion.
glm::quat axis_quaternion(Axis axis, float degrees);

// A BVH channel: a position along, or a rotation about, one axis.
enum class Channel : unsigned char {
  Xposition,
  Yposition,
  Zposition,
  Xrotation,
  Yrotation,
  Zrotation
};
inline bool is_rotation(Channel c) {
  return c >= Channel::Xrotation;
}
inline Axis axis_of(Channel c) {
  return static_cast<Axis>(static_cast<int>(c) % 3);
}
inline Channel rotation_channel(Axis axis) {
  return static_cast<Channel>(static_cast<int>(Channel::Xrotation) + static_cast<int>(axis));
}

// One axis's rotation as the type the composition below multiplies.
template <class Rotation>
Rotation rotation_about(Axis axis, float degrees);
template <>
inline glm::mat3 rotation_about<glm::mat3>(Axis axis, float degrees) {
  return axis_rotation(axis, degrees);
}
template <>
inline glm::quat rotation_about<glm::quat>(Axis axis, float degrees) {
  return axis_quaternion(axis, degrees);
}

// The one Euler composition: the rotation channels among `channels` (values[k] is the angle
// of channels[k], in degrees; position channels are skipped) compose intrinsically in
// listed order, R = R(first) * R(second) * ...; the identity when there are none. FK
// (glm::mat3), interpolation and sensor health (glm::quat) and euler_to_matrix all call it.
// The first rotation is taken as it is, not multiplied onto the identity.
template <class Rotation>
Rotation compose_rotation_channels(std::span<const Channel> channels, const float* values) {
  std::size_t k = 0;
  while (k < channels.size() && !is_rotation(channels[k])) ++k;
  if (k == channels.size()) return glm::identity<Rotation>();
  Rotation r = rotation_about<Rotation>(axis_of(channels[k]), values[k]);
  for (++k; k < channels.size(); ++k)
    if (is_rotation(channels[k])) r = r * rotation_about<Rotation>(axis_of(channels[k]), values[k]);
  return r;
}
// R = R(a0) * R(a1) * R(a2) for angles given in channel order.
glm::mat3 euler_to_matrix(EulerOrder order, float a0_deg, float a1_deg, float a2_deg);

}  // namespace mocap

namespace mocap {
// The inverse of euler_to_matrix: angles (degrees, channel order) with the middle angle in
// [-90, 90] and the others in (-180, 180]. At gimbal lock (middle angle +-90) the third
// angle is set to 0; the matrix still round-trips.
glm::vec3 matrix_to_euler(EulerOrder order, const glm::mat3& m);
// The same rotation as angles nearest to `reference` (e.g. the previous frame's angles):
// of the two equivalent triples (a, b, c) and (a + 180, 180 - b, c + 180), each angle
// unwrapped by whole turns toward the reference, the one closer to it. Keeps curves
// continuous across +-180 and beyond.
glm::vec3 matrix_to_euler_near(EulerOrder order, const glm::mat3& m, const glm::vec3& reference);
}  // namespace mocap
