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
#include <optional>
#include <utility>

#include "viewer/panels/curves_panel.h"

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

// A step of 1, 2 or 5 times a power of ten giving ticks at least `min_px` apart.
double tick_step(double span, float px, float min_px) {
  const double raw = span * min_px / std::max(px, 1.0f);
  const double decade = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-9))));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) return m * decade;
  return 10.0 * decade;
}

// The value axis (degrees: zero and the extremes) and the time axis under the plot
// (seconds of the clip; live, seconds before the newest sample).
void draw_axes(ImDrawList* dl, const PlotFrame& f, float pad, ImVec2 origin, bool live) {
  const ImU32 grid = IM_COL32(70, 74, 80, 255), text = IM_COL32(150, 150, 150, 255);
  const float font = ImGui::GetFontSize();
  char label[32];
  for (float v : {f.hi - pad, 0.0f, f.lo + pad}) {
    if (v < f.lo || v > f.hi) continue;
    dl->AddLine(ImVec2(f.p0.x, f.y_of(v)), ImVec2(f.p1.x, f.y_of(v)), grid);
    std::snprintf(label, sizeof label, "%.0f", static_cast<double>(v));
    dl->AddText(ImVec2(origin.x, f.y_of(v) - font * 0.5f), text, label);
  }
  dl->AddText(ImVec2(origin.x, f.p1.y + 2.0f), text, "deg");
  const double span = f.t1 - f.t0;
  if (span <= 0.0) return;
  const double step = tick_step(span, f.p1.x - f.p0.x, 70.0f);
  const double zero = live ? f.t1 : 0.0;  // the time shown as 0
  for (double t = zero + std::ceil((f.t0 - zero) / step - 1e-9) * step; t <= f.t1 + 1e-9;
       t += step) {
    const float x = f.x_of(t);
    dl->AddLine(ImVec2(x, f.p1.y), ImVec2(x, f.p1.y + 3.0f), text);
    dl->AddLine(ImVec2(x, f.p0.y), ImVec2(x, f.p1.y), IM_COL32(40, 43, 48, 255));
    std::snprintf(label, sizeof label, "%g s", std::round((t - zero) / step) * step);
    const float w = ImGui::CalcTextSize(label).x;
    dl->AddText(ImVec2(std::clamp(x - w * 0.5f, f.p0.x, f.p1.x - w), f.p1.y + 2.0f), text, label);
  }
}

}  // namespace

void CurvesPanel::draw(PanelContext& ctx) {
  Scene& scene = ctx.scene;
  if (ctx.layout.curves.empty()) return;
  if (!begin_docked("Curves", &ctx.settings.panels.curves, ctx.layout.curves)) {
    ImGui::End();
    return;
  }
  // The pinned bones, then the curve bone (the selection, kept when it is cleared) unless it
  // is one of them.
  scene.update_curve_bone();
  Track tracks[Scene::kMaxPinnedCurves + 1];
  int n = 0;
  for (const Scene::PinnedCurve& p : scene.pinned_curves)
    tracks[n++] = Track{p.avatar, p.joint, &p.history, true};
  if (scene.curve_joint >= 0 && !scene.curve_pinned(scene.curve_avatar, scene.curve_joint))
    tracks[n++] =
        Track{scene.curve_avatar, scene.curve_joint,
              scene.history_avatar == scene.curve_avatar && scene.history_joint == scene.curve_joint
                  ? &scene.angle_history
                  : nullptr,
              false};
  if (n == 0) {
    ImGui::TextDisabled("Select a bone (click it, or a row of the bone table).");
    ImGui::End();
    return;
  }
  if (curves_clip_ != scene.clip || (scene.clip && curves_frames_ != scene.clip->frame_count)) {
    clip_cache_.clear();  // another clip (or one still growing): extract again
    curves_clip_ = scene.clip;
    curves_frames_ = scene.clip ? scene.clip->frame_count : 0;
  }
  // Each plot gets an equal share of the strip, several at least a readable height each;
  // beyond that the strip scrolls.
  const float line = ImGui::GetFrameHeightWithSpacing();
  const float avail = ImGui::GetContentRegionAvail().y;
  const float share =
      n == 1
          ? avail
          : std::max(avail / static_cast<float>(n) - ImGui::GetStyle().ItemSpacing.y, line + 56.0f);
  int toggled = -1;
  bool toggled_to = false;
  if (ImGui::BeginChild("##tracks", ImVec2(0, 0), false)) {
    for (int i = 0; i < n; ++i) {
      ImGui::PushID(i);
      const bool pin = draw_track(ctx, tracks[i], share);
      if (pin != tracks[i].pinned) toggled = i, toggled_to = pin;
      ImGui::PopID();
    }
  }
  ImGui::EndChild();
  // After the loop: the tracks point into the pinned list.
  if (toggled >= 0) {
    const Track t = tracks[toggled];
    if (toggled_to)
      scene.pin_curve(t.avatar, t.joint);
    else
      scene.unpin_curve(t.avatar, t.joint);
  }
  ImGui::End();
}

const ClipCurves* CurvesPanel::clip_curves(const Scene& scene, int joint) {
  if (!scene.clip) return nullptr;
  for (const auto& [j, curves] : clip_cache_)
    if (j == joint) return &curves;
  std::optional<ClipCurves> curves =
      extract_rotation_curves(*scene.clip, static_cast<std::size_t>(joint), true);
  if (!curves) return nullptr;
  clip_cache_.emplace_back(joint, std::move(*curves));
  return &clip_cache_.back().second;
}

// The curve bone's trail and the live window, on its header line (wrapping when narrow).
void CurvesPanel::draw_controls(PanelContext& ctx, bool live) {
  Scene& scene = ctx.scene;
  flow(ImGui::CalcTextSize("trail at").x + 20.0f + 170.0f);
  ImGui::SetCursorPosX(ImGui::GetCursorPosX() + 12.0f);
  draw_trail_choice(ctx, scene.curve_joint);
  flow(110.0f);
  float trail_seconds = static_cast<float>(scene.trail.trail.length());
  ImGui::SetNextItemWidth(110);
  if (ImGui::SliderFloat("##trail_s", &trail_seconds, 0.1f, 10.0f, "%.1f s",
                         ImGuiSliderFlags_Logarithmic))
    ctx.requests.trail_seconds = trail_seconds;
  if (live) {
    flow(110.0f + ImGui::CalcTextSize("window").x + 20.0f);
    float window = static_cast<float>(ctx.settings.curves_seconds);
    ImGui::SetNextItemWidth(110);
    if (ImGui::SliderFloat("window", &window, 1.0f, 10.0f, "%.0f s"))
      ctx.settings.curves_seconds = window;
  }
}

// One bone: its pin, name and channel legend on a line, its plot under them.
bool CurvesPanel::draw_track(PanelContext& ctx, const Track& t, float height) {
  Scene& scene = ctx.scene;
  const Avatar& av = scene.avatars[static_cast<std::size_t>(t.avatar)];
  const Joint& j = av.skeleton.joints[static_cast<std::size_t>(t.joint)];
  std::array<Channel, 3> channels{Channel::Xrotation, Channel::Yrotation, Channel::Zrotation};
  int count = 0;
  for (Channel c : j.channels)
    if (is_rotation(c) && count < 3) channels[static_cast<std::size_t>(count++)] = c;
  bool pinned = t.pinned;
  const bool full = !pinned && scene.pinned_curves.size() >= Scene::kMaxPinnedCurves;
  ImGui::BeginDisabled(full);
  ImGui::Checkbox("pin", &pinned);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(full ? "Unpin a bone first (%zu at most)"
                           : "Keep this bone's curves whatever is selected (%zu at most)",
                      Scene::kMaxPinnedCurves);
  ImGui::SameLine();
  const bool selected = scene.selected_avatar == t.avatar && scene.selected_joint == t.joint;
  if (scene.avatars.size() > 1)
    ImGui::Text("%d: %s%s", t.avatar, j.name.c_str(), selected ? "  (selected)" : "");
  else
    ImGui::Text("%s%s", j.name.c_str(), selected ? "  (selected)" : "");
  for (int k = 0; k < count; ++k) {
    ImGui::SameLine(0, 14);
    ImGui::PushStyleColor(ImGuiCol_Text, kChannelColour[k]);
    ImGui::TextUnformatted(channel_name(channels[static_cast<std::size_t>(k)]));
    ImGui::PopStyleColor();
  }
  if (t.avatar == scene.curve_avatar && t.joint == scene.curve_joint)
    draw_controls(ctx, scene.clip == nullptr);
  // Playback curves belong to avatar 0, the clip's.
  const bool playback = scene.clip != nullptr && t.avatar == 0;
  const ClipCurves* cc = playback ? clip_curves(scene, t.joint) : nullptr;
  const AngleHistory* hist = playback ? nullptr : t.history;
  const std::size_t n = cc ? cc->angles.size() : hist ? hist->size() : 0;
  if (count == 0)
    ImGui::TextDisabled("this joint has no rotation channels");
  else if (n == 0)
    ImGui::TextDisabled(playback ? "no frames" : "no samples yet (waiting for frames)");
  else
    draw_plot(ctx, cc, hist, count, height - ImGui::GetFrameHeightWithSpacing());
  return pinned;
}

// Where the trail is drawn, named: at this bone's joint (where it turns), or at the end of
// the bone (its child joint: the forearm's end is the wrist, where its motion shows).
void CurvesPanel::draw_trail_choice(PanelContext& ctx, int joint) {
  const Scene& scene = ctx.scene;
  const Avatar& av = scene.avatars[static_cast<std::size_t>(scene.curve_avatar)];
  const auto& joints = av.skeleton.joints;
  const bool ours = scene.trail.avatar == scene.curve_avatar && scene.trail.joint >= 0 &&
                    static_cast<std::size_t>(scene.trail.joint) < joints.size();
  char preview[96];
  std::snprintf(preview, sizeof preview, "%s",
                ours ? joints[static_cast<std::size_t>(scene.trail.joint)].name.c_str() : "off");
  ImGui::TextUnformatted("trail at");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(170);
  if (!ImGui::BeginCombo("##trail_at", preview)) return;
  if (ImGui::Selectable("off", !ours)) ctx.requests.trail_joint = -1;
  char item[128];
  auto offer = [&](int j, const char* role) {
    std::snprintf(item, sizeof item, "%s  (%s)", joints[static_cast<std::size_t>(j)].name.c_str(),
                  role);
    if (ImGui::Selectable(item, ours && scene.trail.joint == j)) ctx.requests.trail_joint = j;
  };
  offer(joint, "this joint");
  for (std::size_t c = static_cast<std::size_t>(joint) + 1; c < joints.size(); ++c)
    if (joints[c].parent == joint) offer(static_cast<int>(c), "end of the bone");
  ImGui::EndCombo();
}

void CurvesPanel::draw_plot(PanelContext& ctx, const ClipCurves* cc, const AngleHistory* live,
                            int count, float height) {
  const Scene& scene = ctx.scene;
  const AngleHistory& hist = live ? *live : scene.angle_history;
  Samples s{cc, hist, cc ? cc->angles.size() : live ? hist.size() : 0, 0.0, 0.0};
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
  const ImVec2 avail(ImGui::GetContentRegionAvail().x, std::max(height, 30.0f));
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float axis_w = 46.0f, time_h = ImGui::GetFontSize() + 4.0f;
  const PlotFrame f{ImVec2(origin.x + axis_w, origin.y),
                    ImVec2(origin.x + avail.x, origin.y + std::max(avail.y - time_h, 24.0f)),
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
  draw_axes(dl, f, pad, origin, cc == nullptr);
  dl->PushClipRect(f.p0, f.p1, true);
  plot_channels(dl, s, f, count);
  // The playhead.
  if (cc) {
    const float x = f.x_of(scene.playback.time);
    dl->AddLine(ImVec2(x, f.p0.y), ImVec2(x, f.p1.y), IM_COL32(255, 220, 60, 255), 1.5f);
  }
  dl->PopClipRect();
  ImGui::Dummy(ImVec2(avail.x, f.p1.y - f.p0.y + time_h));
}

}  // namespace mocap::viewer
