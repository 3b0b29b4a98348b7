// The timeline panel of file playback, docked under the 3D view: transport buttons, a
// scrubber showing frame and time with the in/out range marked, speed, loop, interpolation,
// root in place and the editable in/out frames. It only reads the PlaybackView and asks
// through UiRequests; the app owns the clock.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viewer/viewer.h"

namespace mocap::viewer {

float Viewer::timeline_height() const {
  return ImGui::GetFrameHeightWithSpacing() * 2.0f + ImGui::GetStyle().WindowPadding.y * 2.0f;
}

void Viewer::draw_timeline_panel(const Scene& scene) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float h = timeline_height();
  const float status_h = settings_.panels.status ? status_line_height() : 0.0f;
  const float width = settings_.panels.bones
                          ? std::max(200.0f, display.x - bone_table_width(display.x) - 16.0f)
                          : display.x;
  ImGui::SetNextWindowPos(ImVec2(0, display.y - status_h - h), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, h), ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (!ImGui::Begin("Timeline", nullptr, flags)) {
    ImGui::End();
    return;
  }
  const PlaybackView& p = scene.playback;
  if (p.frame_count == 0) {
    ImGui::TextDisabled("No clip. File > Open (Ctrl+O), or drop a .bvh file on the window.");
    ImGui::End();
    return;
  }
  const double last = static_cast<double>(p.frame_count - 1);

  // Row 1: transport and the scrubber.
  if (ImGui::Button("|<")) requests_.seek_frame = static_cast<double>(p.in_frame);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##back", ImGuiDir_Left)) requests_.step_frames = -1;
  ImGui::SameLine();
  if (ImGui::Button(p.playing ? "Pause" : "Play ", ImVec2(52, 0))) requests_.toggle_pause = true;
  ImGui::SameLine();
  if (ImGui::ArrowButton("##forward", ImGuiDir_Right)) requests_.step_frames = 1;
  ImGui::SameLine();
  if (ImGui::Button(">|")) requests_.seek_frame = static_cast<double>(p.out_frame);
  ImGui::SameLine();
  char format[96];
  std::snprintf(format, sizeof format, "frame %%.0f / %zu   %.3f / %.3f s", p.frame_count - 1,
                p.time, p.duration);
  float position = static_cast<float>(p.position);
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderFloat("##scrub", &position, 0.0f, static_cast<float>(last), format,
                         ImGuiSliderFlags_NoRoundToFormat | ImGuiSliderFlags_AlwaysClamp))
    requests_.seek_frame = std::round(position);  // scrubbing lands on whole frames
  if (last > 0) {
    // The in/out range as a band along the bottom of the scrubber.
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    const float grab = ImGui::GetStyle().GrabMinSize * 0.5f + 2.0f;
    auto x_of = [&](std::size_t f) {
      return lo.x + grab + (hi.x - lo.x - 2 * grab) * static_cast<float>(f / last);
    };
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(x_of(p.in_frame), hi.y - 3),
                                              ImVec2(x_of(p.out_frame), hi.y),
                                              IM_COL32(90, 200, 120, 220));
  }

  // Row 2: speed, loop, interpolation, root in place, in/out.
  float speed = static_cast<float>(p.speed);
  ImGui::SetNextItemWidth(130);
  if (ImGui::SliderFloat("speed", &speed, 0.1f, 4.0f, "%.2fx", ImGuiSliderFlags_Logarithmic))
    requests_.speed = speed;
  ImGui::SameLine();
  if (ImGui::SmallButton("1x")) requests_.speed = 1.0;
  ImGui::SameLine();
  bool loop = p.loop;
  if (ImGui::Checkbox("loop", &loop)) requests_.loop = loop;
  ImGui::SameLine();
  int interp = p.interpolation == InterpolationMode::Linear ? 1 : 0;
  ImGui::SetNextItemWidth(90);
  if (ImGui::Combo("##interp", &interp, "nearest\0linear\0"))
    requests_.interpolation = interp ? InterpolationMode::Linear : InterpolationMode::Nearest;
  ImGui::SameLine();
  bool in_place = p.root_in_place;
  if (ImGui::Checkbox("root in place", &in_place)) requests_.root_in_place = in_place;
  ImGui::SameLine(0, 16);
  // In/out: editable numbers (Enter or leaving the field applies), and set from the frame.
  if (!ImGui::IsAnyItemActive()) {
    in_edit_ = static_cast<int>(p.in_frame);
    out_edit_ = static_cast<int>(p.out_frame);
  }
  const int max_frame = static_cast<int>(p.frame_count - 1);
  ImGui::SetNextItemWidth(70);
  ImGui::DragInt("in", &in_edit_, 0.5f, 0, max_frame);
  if (ImGui::IsItemDeactivatedAfterEdit())
    requests_.range = {static_cast<std::size_t>(std::clamp(in_edit_, 0, max_frame)), p.out_frame};
  ImGui::SameLine();
  if (ImGui::SmallButton("I")) requests_.range = {std::min(p.frame, p.out_frame), p.out_frame};
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  ImGui::DragInt("out", &out_edit_, 0.5f, 0, max_frame);
  if (ImGui::IsItemDeactivatedAfterEdit())
    requests_.range = {p.in_frame, static_cast<std::size_t>(std::clamp(out_edit_, 0, max_frame))};
  ImGui::SameLine();
  if (ImGui::SmallButton("O")) requests_.range = {p.in_frame, std::max(p.frame, p.in_frame)};
  ImGui::SameLine();
  if (ImGui::SmallButton("clear")) requests_.range = {0, p.frame_count - 1};
  ImGui::End();
}

}  // namespace mocap::viewer
