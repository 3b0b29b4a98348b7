// What every panel's draw() is given: the frame's scene and connection view, the settings
// it edits, the requests it fills, the camera and the screen layout. A panel is a small
// class that owns its own state (edit buffers, scroll, caches) and draws itself from this.
#pragma once
#include <imgui.h>

#include <algorithm>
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

// Rows of choices that wrap in a narrow panel instead of running off its edge: the next
// item, `width` pixels wide, goes on this line when it fits, else on a new line at `indent`
// (a panel's value column). The widths of the usual items follow the style and the font.
inline void flow(float width, float indent = 0.0f) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x + style.ItemSpacing.x + width <= right) {
    ImGui::SameLine();
  } else if (indent > 0.0f) {
    ImGui::SetCursorPosX(indent);
  }
}
inline float choice_width(const char* label) {  // a radio button or a checkbox
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
         ImGui::CalcTextSize(label, nullptr, true).x;
}
inline float small_button_width(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + ImGui::GetStyle().FramePadding.x * 2.0f;
}
inline float button_width(const char* label) {
  return small_button_width(label);
}
// The width of a combo or field whose label follows it: what the line has left after the
// label, at least `min`.
inline float width_before_label(const char* label, float min = 80.0f) {
  return std::max(min, ImGui::GetContentRegionAvail().x -
                           ImGui::CalcTextSize(label, nullptr, true).x -
                           ImGui::GetStyle().ItemInnerSpacing.x);
}

// Selects a joint of an avatar (-1: none).
inline void select_joint(Scene& scene, int avatar, int joint) {
  scene.selected_avatar = avatar;
  scene.selected_joint = joint;
}

}  // namespace mocap::viewer
