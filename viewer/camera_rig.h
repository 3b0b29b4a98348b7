// The viewer's camera and what moves it: the presets (front, side, top, hand close-ups),
// framing the skeleton in the 3D view, following the hips. Owns the OrbitCamera.
#pragma once
#include "viewer/layout.h"
#include "viewer/orbit_camera.h"
#include "viewer/scene.h"
#include "viewer/viewer_types.h"

namespace mocap::viewer {

class CameraRig {
 public:
  CameraRig(ViewerSettings& settings, const ScreenLayout& layout)
      : settings_(settings), layout_(layout) {}

  OrbitCamera& camera() { return camera_; }
  const OrbitCamera& camera() const { return camera_; }
  // Sets settings.camera and moves the camera there.
  void apply_preset(CameraPreset preset, const Scene& scene);
  // Frames every visible joint and end site of every avatar in the 3D view.
  void frame_all(const Scene& scene);
  // The first frame with a scene applies settings.camera.
  void apply_pending(const Scene& scene);
  // settings.follow_hips: keeps the selected avatar's hips where they were on screen.
  void update_follow(const Scene& scene);

 private:
  void frame_hand(const Scene& scene, Side side);

  ViewerSettings& settings_;
  const ScreenLayout& layout_;
  OrbitCamera camera_;
  bool pending_ = true;  // apply settings_.camera on the first frame with a scene
  glm::vec3 follow_offset_{0.0f};
  bool follow_active_ = false;
};

// The hand joint on one side (-1: none), the hips joint (-1: no joints).
int hand_joint(const Avatar& av, Side side);
int hips_joint(const Avatar& av);

}  // namespace mocap::viewer
