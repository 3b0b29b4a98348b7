// OrbitCamera: spherical coordinates around a target.
#include "viewer/camera/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace mocap::viewer {

glm::vec3 OrbitCamera::forward() const {
  const float yaw = glm::radians(yaw_deg), pitch = glm::radians(pitch_deg);
  // Direction from the target to the eye, negated.
  const glm::vec3 to_eye(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                         std::cos(yaw) * std::cos(pitch));
  return -to_eye;
}
glm::vec3 OrbitCamera::eye() const {
  return target - forward() * distance;
}
glm::vec3 OrbitCamera::right() const {
  const float yaw = glm::radians(yaw_deg);
  return {std::cos(yaw), 0.0f, -std::sin(yaw)};
}
glm::vec3 OrbitCamera::up() const {
  return glm::cross(right(), forward());
}

glm::mat4 OrbitCamera::view() const {
  return glm::lookAt(eye(), target, up());
}

glm::mat4 OrbitCamera::projection(float aspect) const {
  const float near_plane = std::max(0.5f, distance * 0.02f);
  const float far_plane = distance * 20.0f + 3000.0f;
  return glm::perspective(glm::radians(fov_y_deg), std::max(aspect, 1e-3f), near_plane, far_plane);
}

void OrbitCamera::rotate(float dx_px, float dy_px) {
  yaw_deg = std::fmod(yaw_deg - dx_px * 0.3f, 360.0f);
  pitch_deg = std::clamp(pitch_deg + dy_px * 0.3f, -89.0f, 89.0f);
}

void OrbitCamera::pan(float dx_px, float dy_px, float viewport_height) {
  // One pixel moves the target by the world size of a pixel at the target's depth.
  const float world_per_px =
      2.0f * distance * std::tan(glm::radians(fov_y_deg) * 0.5f) / std::max(viewport_height, 1.0f);
  target += (-dx_px * right() + dy_px * up()) * world_per_px;
}

void OrbitCamera::zoom(float wheel_steps) {
  distance = std::clamp(distance * std::pow(0.88f, wheel_steps), 2.0f, 50000.0f);
}

void OrbitCamera::frame_box(const glm::vec3& lo, const glm::vec3& hi, float aspect, float margin) {
  target = (lo + hi) * 0.5f;
  const glm::vec3 half = (hi - lo) * 0.5f;
  auto extent_along = [&](const glm::vec3& axis) {
    return std::abs(half.x * axis.x) + std::abs(half.y * axis.y) + std::abs(half.z * axis.z);
  };
  const float tan_y = std::tan(glm::radians(fov_y_deg) * 0.5f);
  const float tan_x = tan_y * std::max(aspect, 1e-3f);
  const float depth = extent_along(forward());
  // The nearest face of the box is `depth` closer than the target: fit the box there.
  const float fit = std::max(extent_along(right()) / tan_x, extent_along(up()) / tan_y) * margin;
  distance = std::clamp(fit + depth, 2.0f, 50000.0f);
}

void OrbitCamera::set_angles(float yaw, float pitch) {
  yaw_deg = yaw;
  pitch_deg = std::clamp(pitch, -89.0f, 89.0f);
}

void OrbitCamera::look_along(const glm::vec3& direction) {
  const glm::vec3 to_eye = -glm::normalize(direction);
  set_angles(glm::degrees(std::atan2(to_eye.x, to_eye.z)),
             glm::degrees(std::asin(std::clamp(to_eye.y, -1.0f, 1.0f))));
}

}  // namespace mocap::viewer
