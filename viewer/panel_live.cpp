// The live parts of the Connection panel (state detail, network health, sensor health,
// recording) and the avatar settings; plain ImGui over the ConnectionView the app fills.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "viewer/viewer.h"

namespace mocap::viewer {

void Viewer::draw_live_state(const ConnectionView& c) {
  if (!c.reason.empty() && c.reason != c.error) ImGui::TextDisabled("%s", c.reason.c_str());
  if (c.state == ConnectionView::State::Retrying && c.retry_in_s >= 0.0) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "next try in %.1f s", c.retry_in_s);
  }
  if (c.since_last_frame_s < 0.0) {
    ImGui::TextDisabled("no frame yet");
  } else {
    // A stream that stalls shows at once: the age of the last frame turns orange.
    const bool stale = c.stalled || c.since_last_frame_s > 0.5;
    if (c.stalled) {
      ImGui::TextColored(ImVec4(1, 0.45f, 0.3f, 1), "STALLED: connected, no data");
      ImGui::SameLine();
    }
    ImGui::TextColored(stale ? ImVec4(1, 0.7f, 0.3f, 1) : ImVec4(0.7f, 0.7f, 0.7f, 1),
                       "last frame %.2f s ago", c.since_last_frame_s);
  }
}

void Viewer::draw_network_health(const ConnectionView& c) {
  ImGui::SameLine();
  const bool trouble = c.late_frames > 0 || c.missing_frames > 0;
  ImGui::TextColored(trouble ? ImVec4(1, 0.7f, 0.3f, 1) : ImVec4(0.7f, 0.7f, 0.7f, 1),
                     "| late %llu  missing %llu", static_cast<unsigned long long>(c.late_frames),
                     static_cast<unsigned long long>(c.missing_frames));
  if (c.inter_arrival_ms.empty()) return;
  // Inter-arrival times of the last frames: a flat line at the frame period is a healthy
  // stream; spikes are late frames (Wi-Fi, a busy sender), a comb is bursts.
  float top = 0.0f;
  for (float v : c.inter_arrival_ms) top = std::max(top, v);
  top = std::max({top * 1.1f, static_cast<float>(c.median_inter_arrival_ms) * 2.0f, 1.0f});
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "inter-arrival, median %.1f ms (max %.0f)",
                c.median_inter_arrival_ms, top / 1.1f);
  ImGui::PlotLines("##arrivals", c.inter_arrival_ms.data(),
                   static_cast<int>(c.inter_arrival_ms.size()), 0, overlay, 0.0f, top,
                   ImVec2(ImGui::GetContentRegionAvail().x, 48));
}

void Viewer::draw_sensor_flags(const ConnectionView& c) {
  if (!c.sensor_health) return;
  if (c.sensor_flags.empty()) {
    ImGui::TextColored(ImVec4(0.4f, 0.9f, 0.4f, 1), "sensors: all ok");
    return;
  }
  ImGui::TextColored(ImVec4(1, 0.45f, 0.45f, 1), "sensors to check:");
  for (const ConnectionView::SensorFlag& f : c.sensor_flags) {
    const ImVec4 colour = f.jump ? ImVec4(1, 0.45f, 0.45f, 1) : ImVec4(0.95f, 0.55f, 1, 1);
    ImGui::Bullet();
    ImGui::SameLine();
    if (c.avatars.size() > 1)
      ImGui::TextColored(colour, "avatar %d  %s  %s (%.1f s)", f.avatar, f.label.c_str(),
                         f.jump ? "jumping" : "frozen", f.for_s);
    else
      ImGui::TextColored(colour, "%s  %s (%.1f s)", f.label.c_str(), f.jump ? "jumping" : "frozen",
                         f.for_s);
  }
}

void Viewer::draw_recording_details(const ConnectionView& c) {
  if (c.recording) {
    ImGui::SameLine();
    if (c.record_waiting)
      ImGui::TextDisabled("waiting for the first frame");
    else
      ImGui::Text("%.1f s  %llu frames", c.record_elapsed_s,
                  static_cast<unsigned long long>(c.record_frames));
  }
  if (!c.record_error.empty())
    ImGui::TextColored(ImVec4(1, 0.4f, 0.35f, 1), "recording failed: %s", c.record_error.c_str());
  if (!c.recording && !c.last_take.empty()) {
    ImGui::TextDisabled("last take: %s (%llu frames)", c.last_take.c_str(),
                        static_cast<unsigned long long>(c.record_frames));
    if (ImGui::Button("Open take")) requests_.open_take = c.last_take;
  }
}

void Viewer::draw_avatar_settings(Scene& scene) {
  ImGui::Separator();
  const int count = static_cast<int>(scene.avatars.size());
  const int current = std::clamp(scene.selected_avatar, 0, count - 1);
  char preview[64];
  std::snprintf(preview, sizeof preview, "%d: %s", current,
                scene.avatars[static_cast<std::size_t>(current)].name.c_str());
  if (ImGui::BeginCombo("avatar", preview)) {
    for (int a = 0; a < count; ++a) {
      char item[64];
      std::snprintf(item, sizeof item, "%d: %s", a,
                    scene.avatars[static_cast<std::size_t>(a)].name.c_str());
      if (ImGui::Selectable(item, a == current)) select(scene, a, -1);
    }
    ImGui::EndCombo();
  }
  int arrangement = settings_.avatars_side_by_side ? 0 : 1;
  ImGui::TextUnformatted("avatars");
  ImGui::SameLine(110);
  ImGui::RadioButton("side by side", &arrangement, 0);
  ImGui::SameLine();
  ImGui::RadioButton("in place", &arrangement, 1);
  settings_.avatars_side_by_side = arrangement == 0;
}

}  // namespace mocap::viewer
