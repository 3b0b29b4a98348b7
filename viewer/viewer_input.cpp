// Viewer input: the mouse goes to the camera and to picking when no panel wants it; keys
// change the view (camera presets, labels, panels) or become requests (play, step, seek).
#include <glad/gl.h>
// clang-format off
#include <GLFW/glfw3.h>
// clang-format on

#include <algorithm>
#include <cstdio>

#include "viewer/viewer.h"

namespace mocap::viewer {

void Viewer::handle_input(Scene& scene) {
  ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureMouse) {
    if (io.MouseDown[0] && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) &&
        io.MouseDragMaxDistanceSqr[0] > 9.0f)
      rig_.orbit(io.MouseDelta.x, io.MouseDelta.y);
    if ((io.MouseDown[1] || io.MouseDown[2]) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0))
      rig_.pan(io.MouseDelta.x, io.MouseDelta.y);
    if (io.MouseWheel != 0.0f) rig_.zoom(io.MouseWheel);
    // A click (press and release without dragging) picks.
    if (io.MouseReleased[0] && io.MouseDragMaxDistanceSqr[0] <= 9.0f) {
      if (auto hit = pick_at({io.MousePos.x, io.MousePos.y}))
        select(scene, hit->avatar, hit->joint);
      else
        scene.selected_joint = -1;
    }
  }
  // A dialog (Open, Export, an error) keeps the keys, even between its fields.
  const bool dialog =
      ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  if (io.WantCaptureKeyboard || dialog || !backend_.interactive()) return;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  if (pressed(GLFW_KEY_F)) rig_.frame_all(scene);
  if (pressed(GLFW_KEY_1)) rig_.apply_preset(CameraPreset::Front, scene);
  if (pressed(GLFW_KEY_2)) rig_.apply_preset(CameraPreset::Side, scene);
  if (pressed(GLFW_KEY_3)) rig_.apply_preset(CameraPreset::Top, scene);
  if (pressed(GLFW_KEY_4) || pressed(GLFW_KEY_L)) rig_.apply_preset(CameraPreset::LeftHand, scene);
  if (pressed(GLFW_KEY_5) || pressed(GLFW_KEY_R)) rig_.apply_preset(CameraPreset::RightHand, scene);
  if (pressed(GLFW_KEY_H)) settings_.follow_hips = !settings_.follow_hips;
  if (pressed(GLFW_KEY_N))
    settings_.overlay = static_cast<OverlayMode>((static_cast<int>(settings_.overlay) + 1) % 4);
  if (pressed(GLFW_KEY_B)) settings_.panels.bones = !settings_.panels.bones;
  if (pressed(GLFW_KEY_C)) settings_.panels.connection = !settings_.panels.connection;
  if (pressed(GLFW_KEY_S)) settings_.panels.settings = !settings_.panels.settings;
  if (pressed(GLFW_KEY_T)) settings_.panels.status = !settings_.panels.status;
  if (pressed(GLFW_KEY_F1) || pressed(GLFW_KEY_SLASH))
    settings_.panels.help = !settings_.panels.help;
  if (pressed(GLFW_KEY_SPACE)) requests_.toggle_pause = true;
  if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT, true)) requests_.step_frames = 1;
  if (ImGui::IsKeyPressed(GLFW_KEY_LEFT, true)) requests_.step_frames = -1;
  handle_playback_keys(scene);
  if (pressed(GLFW_KEY_ESCAPE)) scene.selected_joint = -1;
  if (pressed(GLFW_KEY_Q)) requests_.quit = true;
}

void Viewer::handle_playback_keys(const Scene& scene) {
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  const ImGuiIO& io = ImGui::GetIO();
  const PlaybackView& p = scene.playback;
  if (p.frame_count > 0 && !io.KeyCtrl) {
    if (pressed(GLFW_KEY_HOME)) requests_.seek_frame = static_cast<double>(p.in_frame);
    if (pressed(GLFW_KEY_END)) requests_.seek_frame = static_cast<double>(p.out_frame);
    if (pressed(GLFW_KEY_I)) requests_.range = {std::min(p.frame, p.out_frame), p.out_frame};
    if (pressed(GLFW_KEY_O)) requests_.range = {p.in_frame, std::max(p.frame, p.in_frame)};
  }
  if (pressed(GLFW_KEY_F12)) {
    char name[64];
    std::snprintf(name, sizeof name, "mocap-viewer-%03d.png", ++screenshot_count_);
    request_screenshot(name);
  }
  if (io.KeyCtrl && pressed(GLFW_KEY_O)) file_menu_.request_open();
}

}  // namespace mocap::viewer
