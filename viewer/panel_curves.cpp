// The curves panel: the selected bone's three rotation angles as a plot, three colours and a
// legend. File playback: over the whole clip (the in/out range shaded) with the playhead
// as a vertical line. Live: the last seconds of Scene::angle_history, newest at the right.
// Drawn with the window's draw list, column by column (min/max per pixel column), so a long
// clip costs no more than a short one and nothing is allocated per frame.
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "viewer/panels.h"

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

// The samples a plot draws: the clip's frames, or the live history, by index.
struct Samples {
  const ClipCurves* clip;
  const AngleHistory& hist;
  std::size_t n;
  double t0, t1;
  float angle(std::size_t i, int k) const {
    return clip ? clip->angles[i][static_cast<std::size_t>(k)]
                : hist[i].angles[static_cast<std::size_t>(k)];
  }
  double time(std::size_t i) const {
    return clip ? static_cast<double>(i) * clip->frame_time : hist[i].time;
  }
};

// The plot's rectangle and value range.
struct PlotFrame {
  ImVec2 p0, p1;
  float lo, hi;
  double t0, t1;
  float x_of(double t) const {
    return p0.x + static_cast<float>((t - t0) / (t1 - t0)) * (p1.x - p0.x);
  }
  float y_of(float v) const { return p1.y - (v - lo) / (hi - lo) * (p1.y - p0.y); }
};

// The curves: one pass per channel. Where several samples share a pixel column, the path
// goes through their min and max (an envelope), so peaks survive on long clips.
void plot_channels(ImDrawList* dl, const Samples& s, const PlotFrame& f, int count) {
  const std::size_t n = s.n;
  const int columns = std::max(1, static_cast<int>(f.p1.x - f.p0.x));
  std::size_t first_shown = 0;
  while (first_shown < n && s.time(first_shown) < s.t0) ++first_shown;  // live: the window
  if (first_shown > 0) --first_shown;  // from just off the left edge
  const bool dense = n - first_shown > static_cast<std::size_t>(columns) * 2;
  for (int k = 0; k < count; ++k) {
    if (!dense) {
      for (std::size_t i = first_shown; i < n; ++i)
        dl->PathLineTo(ImVec2(f.x_of(s.time(i)), f.y_of(s.angle(i, k))));
    } else {
      std::size_t i = first_shown;
      for (int c = 0; c < columns && i < n; ++c) {
        const double column_end = s.t0 + (s.t1 - s.t0) * (static_cast<double>(c) + 1.0) / columns;
        if (s.time(i) > column_end) continue;  // no sample falls in this column
        float cmin = s.angle(i, k), cmax = cmin;
        std::size_t imin = i, imax = i;
        for (; i < n && s.time(i) <= column_end; ++i) {
          if (s.angle(i, k) < cmin) cmin = s.angle(i, k), imin = i;
          if (s.angle(i, k) > cmax) cmax = s.angle(i, k), imax = i;
        }
        const float x = f.p0.x + static_cast<float>(c) + 0.5f;
        dl->PathLineTo(ImVec2(x, f.y_of(imin <= imax ? cmin : cmax)));
        dl->PathLineTo(ImVec2(x, f.y_of(imin <= imax ? cmax : cmin)));
      }
    }
    dl->PathStroke(kChannelColour[k], 0, 1.5f);
  }
}

}  // namespace

void CurvesPanel::draw(PanelContext& ctx) {
  const Scene& scene = ctx.scene;
  if (ctx.layout.curves.empty()) return;
  if (!begin_docked("Curves", &ctx.settings.panels.curves, ctx.layout.curves)) {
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
  int count = 0;
  draw_header(ctx, j, joint, playback, count);
  if (count == 0) {
    ImGui::TextDisabled("this joint has no rotation channels");
    ImGui::End();
    return;
  }
  const ClipCurves* cc = playback && clip_curves_ ? &*clip_curves_ : nullptr;
  const bool live_ok =
      !playback && scene.history_avatar == scene.selected_avatar && scene.history_joint == joint;
  const std::size_t n = cc ? cc->angles.size() : live_ok ? scene.angle_history.size() : 0;
  if (n == 0)
    ImGui::TextDisabled(playback ? "no frames" : "no samples yet (waiting for frames)");
  else
    draw_plot(ctx, cc, live_ok, count);
  ImGui::End();
}

// The bone's name and channel legend, its trail, the live window length.
void CurvesPanel::draw_header(PanelContext& ctx, const Joint& j, int joint, bool playback,
                              int& count) {
  const Scene& scene = ctx.scene;
  std::array<Channel, 3> channels{Channel::Xrotation, Channel::Yrotation, Channel::Zrotation};
  count = 0;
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
  if (ImGui::Checkbox("trail", &trail_here)) ctx.requests.trail_joint = trail_here ? joint : -1;
  ImGui::SameLine();
  float trail_seconds = static_cast<float>(scene.trail.trail.length());
  ImGui::SetNextItemWidth(110);
  if (ImGui::SliderFloat("##trail_s", &trail_seconds, 0.1f, 10.0f, "%.1f s",
                         ImGuiSliderFlags_Logarithmic))
    ctx.requests.trail_seconds = trail_seconds;
  if (!playback) {
    ImGui::SameLine(0, 16);
    float window = static_cast<float>(ctx.settings.curves_seconds);
    ImGui::SetNextItemWidth(110);
    if (ImGui::SliderFloat("window", &window, 1.0f, 10.0f, "%.0f s"))
      ctx.settings.curves_seconds = window;
  }
}

void CurvesPanel::draw_plot(PanelContext& ctx, const ClipCurves* cc, bool live_ok, int count) {
  const Scene& scene = ctx.scene;
  const AngleHistory& hist = scene.angle_history;
  Samples s{cc, hist, cc ? cc->angles.size() : live_ok ? hist.size() : 0, 0.0, 0.0};
  if (cc) {
    s.t0 = 0.0;
    s.t1 = std::max(1e-9, static_cast<double>(s.n - 1) * cc->frame_time);
  } else {
    s.t1 = hist.newest().time;
    s.t0 = s.t1 - ctx.settings.curves_seconds;
  }
  float lo = 1e30f, hi = -1e30f;
  for (std::size_t i = 0; i < s.n; ++i)
    for (int k = 0; k < count; ++k) {
      lo = std::min(lo, s.angle(i, k));
      hi = std::max(hi, s.angle(i, k));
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
  const PlotFrame f{ImVec2(origin.x + axis_w, origin.y),
                    ImVec2(origin.x + avail.x, origin.y + std::max(avail.y, 40.0f)),
                    lo,
                    hi,
                    s.t0,
                    s.t1};
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(f.p0, f.p1, IM_COL32(20, 22, 26, 255));
  // The in/out range (playback).
  if (cc && scene.playback.frame_count > 0)
    dl->AddRectFilled(
        ImVec2(f.x_of(static_cast<double>(scene.playback.in_frame) * cc->frame_time), f.p0.y),
        ImVec2(f.x_of(static_cast<double>(scene.playback.out_frame) * cc->frame_time), f.p1.y),
        IM_COL32(60, 90, 70, 90));
  // Grid: zero and the extremes.
  char label[32];
  for (float v : {hi - pad, 0.0f, lo + pad}) {
    if (v < lo || v > hi) continue;
    dl->AddLine(ImVec2(f.p0.x, f.y_of(v)), ImVec2(f.p1.x, f.y_of(v)), IM_COL32(70, 74, 80, 255));
    std::snprintf(label, sizeof label, "%.0f", static_cast<double>(v));
    dl->AddText(ImVec2(origin.x, f.y_of(v) - ImGui::GetFontSize() * 0.5f),
                IM_COL32(150, 150, 150, 255), label);
  }
  dl->PushClipRect(f.p0, f.p1, true);
  plot_channels(dl, s, f, count);
  // The playhead.
  if (cc) {
    const float x = f.x_of(scene.playback.time);
    dl->AddLine(ImVec2(x, f.p0.y), ImVec2(x, f.p1.y), IM_COL32(255, 220, 60, 255), 1.5f);
  }
  dl->PopClipRect();
  ImGui::Dummy(ImVec2(avail.x, f.p1.y - f.p0.y));
}

}  // namespace mocap::viewer
