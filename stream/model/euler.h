// Euler rotation orders and the rotation a joint's rotation channels describe.
#pragma once
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <optional>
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

// The one Euler composition: rotations about axes in listed (channel) order compose
// intrinsically, R = R(first) * R(second) * ...; FK (a matrix), interpolation and sensor
// health (quaternions) and euler_to_matrix all compose through it, so they cannot drift
// apart. `Rotation` is glm::mat3 or glm::quat.
template <class Rotation>
struct EulerComposition;
// about(): one axis's rotation; then(): the next channel's, multiplied on the right. The
// first is taken as it is, not multiplied onto the identity.
template <>
struct EulerComposition<glm::mat3> {
  static glm::mat3 about(Axis axis, float degrees) { return axis_rotation(axis, degrees); }
  glm::mat3 rotation = glm::mat3(1.0f);
  bool identity = true;
  void then(Axis axis, float degrees) {
    rotation = identity ? about(axis, degrees) : rotation * about(axis, degrees);
    identity = false;
  }
};
template <>
struct EulerComposition<glm::quat> {
  static glm::quat about(Axis axis, float degrees) { return axis_quaternion(axis, degrees); }
  glm::quat rotation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  bool identity = true;
  void then(Axis axis, float degrees) {
    rotation = identity ? about(axis, degrees) : rotation * about(axis, degrees);
    identity = false;
  }
};
// Three angles about `axes` (an order's axes_of), in channel order: the same product as
// three then() calls, written out (sensor health composes 59 of these a frame, and the
// loop through then() measured 1.5x slower).
template <class Rotation>
Rotation compose_euler(const Axis axes[3], const float degrees[3]) {
  using C = EulerComposition<Rotation>;
  return C::about(axes[0], degrees[0]) * C::about(axes[1], degrees[1]) *
         C::about(axes[2], degrees[2]);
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
