// The viewer's camera and what moves it. A preset view (front, side, top, a hand close-up)
// follows the actor every frame, critically damped: the body views turn with the actor's
// facing (from the hips, projected on the ground; or stay fixed in the world) and keep the
// hips where they were framed, the hand close-ups keep the hand in the middle of the view.
// The user orbiting or panning makes the camera free (it stays where the user put it, or
// follows the hips with H). A new file, a new live actor or F frames the skeleton in the
// 3D view again. Owns the OrbitCamera.
#pragma once
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "viewer/layout.h"
#include "viewer/camera/orbit_camera.h"
#include "viewer/scene.h"
#include "viewer/viewer_types.h"

namespace mocap::viewer {

// Critically damped approach of `x` (with velocity `v`) toward `goal`, exact for any dt:
// no overshoot, no oscillation, and a low frame rate does not destabilise it.
template <class T>
void damp_toward(T& x, T& v, const T& goal, float omega, float dt) {
  const T c1 = x - goal;
  const T c2 = v + omega * c1;
  const float e = std::exp(-omega * dt);
  x = goal + (c1 + c2 * dt) * e;
  v = (c2 - omega * (c1 + c2 * dt)) * e;
}

class CameraRig {
 public:
  CameraRig(ViewerSettings& settings, const ScreenLayout& layout)
      : settings_(settings), layout_(layout) {}

  OrbitCamera& camera() { return camera_; }
  const OrbitCamera& camera() const { return camera_; }
  // Sets settings.camera and moves the camera there at once; the view follows from now on.
  // Forgets settings.orbit (as the user's other camera moves do).
  void apply_preset(CameraPreset preset, const Scene& scene);
  // The camera where `o` puts it (free): what --orbit asks, and what a window export passes.
  void apply_orbit(const OrbitView& o);
  // The free camera as an OrbitView (angles, distance, target); nullopt when not free.
  std::optional<OrbitView> free_view() const;
  // F: frames every avatar in the 3D view. A body preset is applied again; from a hand
  // close-up or a free camera, frames from the current direction (the camera is then free).
  void frame_all(const Scene& scene);
  // Every frame, before drawing: the first scene, a new skeleton or avatar (a file opened, a
  // new live actor) frames the scene; then the preset follows the actor, or a free camera
  // follows the hips (settings.follow_hips).
  void update(const Scene& scene, float dt);

  // The user's hands on the camera (pixels). Orbiting or panning frees the camera; zooming
  // a following view keeps it following, nearer or farther.
  void orbit(float dx_px, float dy_px);
  void pan(float dx_px, float dy_px);
  void zoom(float wheel_steps);
  bool free() const { return free_; }
  // The status line's words: "front", "side (world)", "right hand", "free", "free, follow hips".
  std::string_view mode_name() const;

 private:
  // Where a following preset wants the camera this frame.
  struct Aim {
    glm::vec3 target{0.0f};
    float yaw = 0.0f, pitch = 0.0f, distance = 400.0f;
  };
  void place_preset(CameraPreset preset, const Scene& scene);
  bool aim(const Scene& scene, Aim& out);
  void snap_to(const Aim& a);
  void frame_box_all(const Scene& scene);
  bool apply_hand(const Scene& scene, Side side);
  bool scene_changed(const Scene& scene);
  void update_follow_hips(const Scene& scene);
  float facing(const Scene& scene) const;

  ViewerSettings& settings_;
  const ScreenLayout& layout_;
  OrbitCamera camera_;
  bool pending_ = true;  // apply settings_.camera on the first frame with a scene
  bool free_ = false;
  // A body preset: the framed target relative to the avatars' mean hips, the framed
  // distance. A hand close-up: the view direction in the actor's frame (yaw removed).
  glm::vec3 anchor_offset_{0.0f};
  glm::vec3 hand_direction_{0.0f, 0.0f, -1.0f};
  float base_distance_ = 400.0f, zoom_ = 1.0f;
  float last_facing_ = 0.0f;  // the facing the view shows (it moves on a real turn)
  // The damped state: target, yaw, distance and their velocities.
  glm::vec3 target_velocity_{0.0f};
  float yaw_velocity_ = 0.0f, distance_velocity_ = 0.0f;
  // What the scene looked like last frame (a change frames it again).
  std::vector<std::uint32_t> seen_skeletons_;
  std::vector<char> hand_scratch_;  // hand_part's joint marks, reused every frame
  glm::vec3 follow_offset_{0.0f};
  bool follow_active_ = false;
};

// The hand joint on one side (-1: none), the hips joint (-1: no joints).
int hand_joint(const Avatar& av, Side side);
int hips_joint(const Avatar& av);
// The actor's facing: the hips' forward (+z of the rest pose) projected on the ground, as a
// yaw in degrees (0: facing +z, 90: facing +x). `fallback` when the hips point up or down.
float facing_yaw_deg(const Avatar& av, float fallback = 0.0f);

}  // namespace mocap::viewer
