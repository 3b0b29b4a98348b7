// The curves panel: the selected bone's three rotation angles as a plot, three colours and a
// legend. File playback: over the whole clip (the in/out range shaded) with the playhead
// as a vertical line. Live: the last seconds of Scene::angle_history, newest at the right.
// Drawn with the window's draw list, column by column (min/max per pixel column), so a long
// clip costs no more than a short one and nothing is allocated per frame.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viewer/viewer.h"

namespace mocap::viewer {
namespace {

constexpr ImU32 kChannelColour[3] = {IM_COL32(240, 110, 90, 255), IM_COL32(120, 210, 100, 255),
                                     IM_COL32(100, 160, 250, 255)};

const char* channel_name(Channel c) {
  switch (c) {
    case Channel::Xrotation:
      return "Xrotation";
    case Channel::Yrotation:
      return "Yrotation";
    case Channel::Zrotation:
      return "Zrotation";
    default:
      return "?";
  }
}

}  // namespace

void Viewer::draw_curves_panel(const Scene& scene) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float view_w = view_rect_.z;
  ImGui::SetNextWindowPos(
      ImVec2(std::max(8.0f, view_w - std::min(460.0f, view_w * 0.5f) - 8.0f), top_margin()),
      ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(
      ImVec2(std::min(460.0f, view_w * 0.5f), std::min(230.0f, display.y * 0.35f)),
      ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Curves", &settings_.panels.curves, panel_window_flags(settings_))) {
    ImGui::End();
    return;
  }
  const bool have_avatar = scene.selected_avatar >= 0 &&
                           static_cast<std::size_t>(scene.selected_avatar) < scene.avatars.size();
  const Avatar* av =
      have_avatar ? &scene.avatars[static_cast<std::size_t>(scene.selected_avatar)] : nullptr;
  const int joint = scene.selected_joint;
  if (!av || joint < 0 || static_cast<std::size_t>(joint) >= av->skeleton.joints.size()) {
    ImGui::TextDisabled("Select a bone (click it, or a row of the bone table).");
    ImGui::End();
    return;
  }
  const Joint& j = av->skeleton.joints[static_cast<std::size_t>(joint)];
  // Playback curves belong to avatar 0, the clip's.
  const bool playback = scene.clip != nullptr && scene.selected_avatar == 0;
  if (playback && (curves_clip_ != scene.clip || curves_frames_ != scene.clip->frame_count ||
                   curves_joint_ != joint)) {
    clip_curves_ = extract_rotation_curves(*scene.clip, static_cast<std::size_t>(joint), true);
    curves_clip_ = scene.clip;
    curves_frames_ = scene.clip->frame_count;
    curves_joint_ = joint;
  }

  // Channel names and count.
  std::array<Channel, 3> channels{Channel::Xrotation, Channel::Yrotation, Channel::Zrotation};
  int count = 0;
  for (Channel c : j.channels)
    if (is_rotation(c) && count < 3) channels[static_cast<std::size_t>(count++)] = c;
  ImGui::Text("%s", j.name.c_str());
  for (int k = 0; k < count; ++k) {
    ImGui::SameLine(0, 14);
    ImGui::PushStyleColor(ImGuiCol_Text, kChannelColour[k]);
    ImGui::TextUnformatted(channel_name(channels[static_cast<std::size_t>(k)]));
    ImGui::PopStyleColor();
  }
  // The trail behind this bone, and its length.
  bool trail_here = scene.trail.joint == joint && scene.trail.avatar == scene.selected_avatar;
  if (ImGui::Checkbox("trail", &trail_here)) requests_.trail_joint = trail_here ? joint : -1;
  ImGui::SameLine();
  float trail_seconds = static_cast<float>(scene.trail.trail.length());
  ImGui::SetNextItemWidth(110);
  if (ImGui::SliderFloat("##trail_s", &trail_seconds, 0.1f, 10.0f, "%.1f s",
                         ImGuiSliderFlags_Logarithmic))
    requests_.trail_seconds = trail_seconds;
  if (!playback) {
    ImGui::SameLine(0, 16);
    float window = static_cast<float>(settings_.curves_seconds);
    ImGui::SetNextItemWidth(110);
    if (ImGui::SliderFloat("window", &window, 1.0f, 10.0f, "%.0f s"))
      settings_.curves_seconds = window;
  }
  if (count == 0) {
    ImGui::TextDisabled("this joint has no rotation channels");
    ImGui::End();
    return;
  }

  // Samples: a sample count, and accessors for time and angle by index.
  const ClipCurves* cc = playback && clip_curves_ ? &*clip_curves_ : nullptr;
  const AngleHistory& hist = scene.angle_history;
  const bool live_ok =
      !playback && scene.history_avatar == scene.selected_avatar && scene.history_joint == joint;
  const std::size_t n = cc ? cc->angles.size() : live_ok ? hist.size() : 0;
  if (n == 0) {
    ImGui::TextDisabled(playback ? "no frames" : "no samples yet (waiting for frames)");
    ImGui::End();
    return;
  }
  auto angle = [&](std::size_t i, int k) {
    return cc ? cc->angles[i][static_cast<std::size_t>(k)]
              : hist[i].angles[static_cast<std::size_t>(k)];
  };
  double t0, t1;
  if (cc) {
    t0 = 0.0;
    t1 = std::max(1e-9, static_cast<double>(n - 1) * cc->frame_time);
  } else {
    t1 = hist.newest().time;
    t0 = t1 - settings_.curves_seconds;
  }
  auto time_of = [&](std::size_t i) {
    return cc ? static_cast<double>(i) * cc->frame_time : hist[i].time;
  };
  float lo = 1e30f, hi = -1e30f;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < count; ++k) {
      lo = std::min(lo, angle(i, k));
      hi = std::max(hi, angle(i, k));
    }
  if (hi - lo < 1.0f) {
    const float mid = 0.5f * (lo + hi);
    lo = mid - 0.5f;
    hi = mid + 0.5f;
  }
  const float pad = (hi - lo) * 0.08f;
  lo -= pad;
  hi += pad;

  // The plot rectangle.
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float axis_w = 46.0f;
  const ImVec2 p0(origin.x + axis_w, origin.y),
      p1(origin.x + avail.x, origin.y + std::max(avail.y, 40.0f));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, p1, IM_COL32(20, 22, 26, 255));
  const float pw = p1.x - p0.x, ph = p1.y - p0.y;
  auto x_of = [&](double t) { return p0.x + static_cast<float>((t - t0) / (t1 - t0)) * pw; };
  auto y_of = [&](float v) { return p1.y - (v - lo) / (hi - lo) * ph; };
  // The in/out range (playback).
  if (cc && scene.playback.frame_count > 0)
    dl->AddRectFilled(
        ImVec2(x_of(static_cast<double>(scene.playback.in_frame) * cc->frame_time), p0.y),
        ImVec2(x_of(static_cast<double>(scene.playback.out_frame) * cc->frame_time), p1.y),
        IM_COL32(60, 90, 70, 90));
  // Grid: zero and the extremes.
  char label[32];
  for (float v : {hi - pad, 0.0f, lo + pad}) {
    if (v < lo || v > hi) continue;
    dl->AddLine(ImVec2(p0.x, y_of(v)), ImVec2(p1.x, y_of(v)), IM_COL32(70, 74, 80, 255));
    std::snprintf(label, sizeof label, "%.0f", static_cast<double>(v));
    dl->AddText(ImVec2(origin.x, y_of(v) - ImGui::GetFontSize() * 0.5f),
                IM_COL32(150, 150, 150, 255), label);
  }
  // The curves: one pass per channel. Where several samples share a pixel column, the
  // path goes through their min and max (an envelope), so peaks survive on long clips.
  dl->PushClipRect(p0, p1, true);
  const int columns = std::max(1, static_cast<int>(pw));
  std::size_t first_shown = 0;
  while (first_shown < n && time_of(first_shown) < t0) ++first_shown;  // live: the window
  if (first_shown > 0) --first_shown;  // from just off the left edge
  const bool dense = n - first_shown > static_cast<std::size_t>(columns) * 2;
  for (int k = 0; k < count; ++k) {
    if (!dense) {
      for (std::size_t i = first_shown; i < n; ++i)
        dl->PathLineTo(ImVec2(x_of(time_of(i)), y_of(angle(i, k))));
    } else {
      std::size_t i = first_shown;
      for (int c = 0; c < columns && i < n; ++c) {
        const double column_end = t0 + (t1 - t0) * (static_cast<double>(c) + 1.0) / columns;
        if (time_of(i) > column_end) continue;  // no sample falls in this column
        float cmin = angle(i, k), cmax = cmin;
        std::size_t imin = i, imax = i;
        for (; i < n && time_of(i) <= column_end; ++i) {
          if (angle(i, k) < cmin) cmin = angle(i, k), imin = i;
          if (angle(i, k) > cmax) cmax = angle(i, k), imax = i;
        }
        const float x = p0.x + static_cast<float>(c) + 0.5f;
        dl->PathLineTo(ImVec2(x, y_of(imin <= imax ? cmin : cmax)));
        dl->PathLineTo(ImVec2(x, y_of(imin <= imax ? cmax : cmin)));
      }
    }
    dl->PathStroke(kChannelColour[k], 0, 1.5f);
  }
  // The playhead.
  if (cc) {
    const float x = x_of(scene.playback.time);
    dl->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), IM_COL32(255, 220, 60, 255), 1.5f);
  }
  dl->PopClipRect();
  ImGui::Dummy(ImVec2(avail.x, p1.y - p0.y));
  ImGui::End();
}

}  // namespace mocap::viewer
