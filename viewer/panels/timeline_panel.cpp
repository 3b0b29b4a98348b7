// The timeline panel of file playback, docked under the 3D view: transport buttons, a
// scrubber showing frame and time with the in/out range marked, speed, loop, interpolation,
// root in place and the editable in/out frames. It only reads the PlaybackView and asks
// through UiRequests; the app owns the clock.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viewer/frame_label.h"
#include "viewer/panels/timeline_panel.h"

namespace mocap::viewer {

void TimelinePanel::draw(PanelContext& ctx) {
  const Scene& scene = ctx.scene;
  const Rect& r = ctx.layout.timeline;
  if (r.empty()) return;  // closed, or the bottom strip folded away
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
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
  draw_transport(ctx);
  draw_options(ctx);
  ImGui::End();
}

// Row 1: transport and the scrubber.
void TimelinePanel::draw_transport(PanelContext& ctx) {
  const PlaybackView& p = ctx.scene.playback;
  const double last = static_cast<double>(p.frame_count - 1);

  if (ImGui::Button("|<")) ctx.requests.seek_frame = static_cast<double>(p.in_frame);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##back", ImGuiDir_Left)) ctx.requests.step_frames = -1;
  ImGui::SameLine();
  if (ImGui::Button(p.playing ? "Pause" : "Play ", ImVec2(52, 0))) ctx.requests.toggle_pause = true;
  ImGui::SameLine();
  if (ImGui::ArrowButton("##forward", ImGuiDir_Right)) ctx.requests.step_frames = 1;
  ImGui::SameLine();
  if (ImGui::Button(">|")) ctx.requests.seek_frame = static_cast<double>(p.out_frame);
  ImGui::SameLine();
  char format[96];
  // The slider prints this text as it is (no conversion in it): the frame it names is the
  // one the clock stands on, in the one convention of the viewer.
  const int n = format_frame_label(format, sizeof format, p.frame, p.frame_count);
  std::snprintf(format + n, sizeof format - static_cast<std::size_t>(n), "   %.3f / %.3f s", p.time,
                p.duration);
  float position = static_cast<float>(p.position);
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderFloat("##scrub", &position, 0.0f, static_cast<float>(last), format,
                         ImGuiSliderFlags_NoRoundToFormat | ImGuiSliderFlags_AlwaysClamp))
    ctx.requests.seek_frame = std::round(position);  // scrubbing lands on whole frames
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
}

// Row 2: speed, loop, interpolation, root in place, in/out; in a narrow strip it wraps onto a
// third row (the layout gives the timeline that row: ScreenLayout::update).
void TimelinePanel::draw_options(PanelContext& ctx) {
  const PlaybackView& p = ctx.scene.playback;
  float speed = static_cast<float>(p.speed);
  ImGui::SetNextItemWidth(130);
  if (ImGui::SliderFloat("speed", &speed, 0.1f, 4.0f, "%.2fx", ImGuiSliderFlags_Logarithmic))
    ctx.requests.speed = speed;
  flow(small_button_width("1x"));
  if (ImGui::SmallButton("1x")) ctx.requests.speed = 1.0;
  flow(choice_width("loop"));
  bool loop = p.loop;
  if (ImGui::Checkbox("loop", &loop)) ctx.requests.loop = loop;
  flow(90.0f);
  int interp = p.interpolation == InterpolationMode::Linear ? 1 : 0;
  ImGui::SetNextItemWidth(90);
  if (ImGui::Combo("##interp", &interp, "nearest\0linear\0"))
    ctx.requests.interpolation = interp ? InterpolationMode::Linear : InterpolationMode::Nearest;
  flow(choice_width("root in place"));
  bool in_place = p.root_in_place;
  if (ImGui::Checkbox("root in place", &in_place)) ctx.requests.root_in_place = in_place;
  // In/out (kept together: both fields and their buttons on one row)
  const float in_out_width = 2.0f * (70.0f + ImGui::CalcTextSize("out").x + 12.0f) +
                             small_button_width("I") + small_button_width("O") +
                             small_button_width("clear") + 6.0f * ImGui::GetStyle().ItemSpacing.x;
  flow(in_out_width + 16.0f);
  if (ImGui::GetCursorPosX() > ImGui::GetStyle().WindowPadding.x + 1.0f)
    ImGui::SetCursorPosX(ImGui::GetCursorPosX() + 16.0f);
  // In/out: editable numbers (Enter or leaving the field applies), and set from the frame.
  if (!ImGui::IsAnyItemActive()) {
    in_edit_ = static_cast<int>(p.in_frame);
    out_edit_ = static_cast<int>(p.out_frame);
  }
  const int max_frame = static_cast<int>(p.frame_count - 1);
  ImGui::SetNextItemWidth(70);
  ImGui::DragInt("in", &in_edit_, 0.5f, 0, max_frame);
  if (ImGui::IsItemDeactivatedAfterEdit())
    ctx.requests.range = {static_cast<std::size_t>(std::clamp(in_edit_, 0, max_frame)),
                          p.out_frame};
  ImGui::SameLine();
  if (ImGui::SmallButton("I")) ctx.requests.range = {std::min(p.frame, p.out_frame), p.out_frame};
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  ImGui::DragInt("out", &out_edit_, 0.5f, 0, max_frame);
  if (ImGui::IsItemDeactivatedAfterEdit())
    ctx.requests.range = {p.in_frame,
                          static_cast<std::size_t>(std::clamp(out_edit_, 0, max_frame))};
  ImGui::SameLine();
  if (ImGui::SmallButton("O")) ctx.requests.range = {p.in_frame, std::max(p.frame, p.in_frame)};
  ImGui::SameLine();
  if (ImGui::SmallButton("clear")) ctx.requests.range = {0, p.frame_count - 1};
}

}  // namespace mocap::viewer
