// What every panel's draw() is given: the frame's scene and connection view, the settings
// it edits, the requests it fills, the camera and the screen layout. A panel is a small
// class that owns its own state (edit buffers, scroll, caches) and draws itself from this.
#pragma once
#include <imgui.h>

#include <string>

#include "viewer/layout.h"
#include "viewer/scene.h"
#include "viewer/viewer_types.h"

namespace mocap::viewer {

class CameraRig;

struct PanelContext {
  Scene& scene;
  const ConnectionView& connection;
  ViewerSettings& settings;
  UiRequests& requests;
  CameraRig& camera;
  const ScreenLayout& layout;
  std::string& screenshot_request;  // a path here: the next frame is written as a PNG
  const std::string& message;       // the outcome of the last viewer-side file action
  float smoothed_dt = 1.0f / 60.0f;
};

// Selects a joint of an avatar (-1: none).
inline void select_joint(Scene& scene, int avatar, int joint) {
  scene.selected_avatar = avatar;
  scene.selected_joint = joint;
}

}  // namespace mocap::viewer
