// An orbit camera around a target point: rotate, pan, zoom, framing and preset views.
// World: y up, data in cm. Front view: camera on +Z looking toward -Z, so a Neuron actor
// (x -> actor's left, z forward) faces the camera with the left hand on the image's right.
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace mocap::viewer {

enum class CameraPreset { Front, Side, Top, LeftHand, RightHand };

class OrbitCamera {
 public:
  glm::vec3 target{0.0f, 90.0f, 0.0f};
  float distance = 400.0f;
  float yaw_deg = 0.0f;    // 0: camera on +Z; 90: camera on +X
  float pitch_deg = 8.0f;  // positive: camera above the target
  float fov_y_deg = 40.0f;

  glm::vec3 eye() const;
  glm::vec3 forward() const;  // unit, from the eye toward the target
  glm::vec3 right() const;
  glm::vec3 up() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;

  // Mouse deltas in pixels of a viewport `viewport_height` tall.
  void rotate(float dx_px, float dy_px);
  void pan(float dx_px, float dy_px, float viewport_height);
  void zoom(float wheel_steps);
  // Keeps the angles; places the target at the box centre and backs off until the box, as
  // seen from this direction, fits the view with `margin` (1.1 = 10 % spare) around it.
  void frame_box(const glm::vec3& lo, const glm::vec3& hi, float aspect, float margin);
  void set_angles(float yaw, float pitch);
  // Orientation that looks along `direction` (from the eye toward the target).
  void look_along(const glm::vec3& direction);
};

}  // namespace mocap::viewer
