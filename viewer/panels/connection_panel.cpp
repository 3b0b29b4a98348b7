// The Connection panel: host, port, protocol and connect; the live state in detail, network
// and sensor health; recording. Plain ImGui over the ConnectionView the app fills.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "viewer/panels/connection_panel.h"

namespace mocap::viewer {

void ConnectionPanel::draw(PanelContext& ctx) {
  const ConnectionView& c = ctx.connection;
  if (ctx.layout.connection.empty()) return;
  if (!begin_docked("Connection", &ctx.settings.panels.connection, ctx.layout.connection)) {
    ImGui::End();
    return;
  }
  if (!fields_loaded_) {
    std::snprintf(host_buffer_, sizeof host_buffer_, "%s", c.host.c_str());
    port_value_ = c.port;
    if (!c.record_path.empty())
      std::snprintf(record_buffer_, sizeof record_buffer_, "%s", c.record_path.c_str());
    fields_loaded_ = true;
  }
  // The Record button first: nothing above it changes height, so it never moves.
  draw_record_bar(ctx);
  ImGui::Separator();
  draw_endpoint(ctx);
  const ImVec4 state_colour =
      c.state == ConnectionView::State::Connected  ? ImVec4(0.4f, 0.9f, 0.4f, 1)
      : c.state == ConnectionView::State::Error    ? ImVec4(1, 0.4f, 0.35f, 1)
      : c.state == ConnectionView::State::Retrying ? ImVec4(1, 0.7f, 0.3f, 1)
                                                   : ImVec4(0.8f, 0.8f, 0.8f, 1);
  ImGui::TextColored(state_colour, "%.*s", static_cast<int>(to_string(c.state).size()),
                     to_string(c.state).data());
  if (!c.available) {
    flow(ImGui::CalcTextSize("(no live client in this run)").x);
    ImGui::TextDisabled("(no live client in this run)");
  }
  if (!c.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.4f, 0.35f, 1));
    ImGui::TextWrapped("%s", c.error.c_str());  // wrapped: never cut off
    ImGui::PopStyleColor();
  }
  if (c.available) draw_live_state(c);
  // The stream's rate counts every avatar's frames; each avatar's own is in the list below.
  ImGui::Text("%.1f frames/s%s  %.1f kB/s", c.frames_per_second,
              c.avatars.size() > 1 ? " (all avatars)" : "", c.bytes_per_second / 1000.0);
  if (c.available) draw_network_health(c);
  ImGui::Text("%llu frames, %llu bytes", static_cast<unsigned long long>(c.frames_total),
              static_cast<unsigned long long>(c.bytes_total));
  ImGui::Text("format: %s", c.format.empty() ? "-" : c.format.c_str());
  ImGui::TextWrapped("layout: %s", c.layout.empty() ? "-" : c.layout.c_str());
  if (c.bad_frames.empty()) {
    ImGui::TextDisabled("bad frames: none");
  } else {
    ImGui::TextUnformatted("bad frames:");
    for (const auto& [kind, count] : c.bad_frames)
      ImGui::BulletText("%s: %llu", kind.c_str(), static_cast<unsigned long long>(count));
  }
  if (c.avatars.empty()) {
    ImGui::TextDisabled("avatars: none");
  } else {
    ImGui::TextUnformatted("avatars:");
    for (const std::string& a : c.avatars) {  // wrapped: a long name or path is never cut off
      ImGui::Bullet();
      ImGui::TextWrapped("%s", a.c_str());
    }
  }
  if (c.available) draw_sensor_flags(c);
  if (c.available) draw_recording_details(ctx);
  ImGui::End();
}

// Host, port (Enter in either reconnects to it), protocol, Connect / Disconnect.
void ConnectionPanel::draw_endpoint(PanelContext& ctx) {
  const ConnectionView& c = ctx.connection;
  UiRequests& requests = ctx.requests;
  const bool live = c.state == ConnectionView::State::Connected ||
                    c.state == ConnectionView::State::Connecting ||
                    c.state == ConnectionView::State::Retrying;
  const int enter_key = ImGui::GetKeyIndex(ImGuiKey_Enter);
  bool enter = false;
  ImGui::SetNextItemWidth(width_before_label("record to"));
  if (ImGui::InputText("host", host_buffer_, sizeof host_buffer_,
                       ImGuiInputTextFlags_EnterReturnsTrue))
    enter = true;
  if (ImGui::IsItemEdited() || enter) requests.host = host_buffer_;
  ImGui::SetNextItemWidth(width_before_label("record to"));
  if (ImGui::InputInt("port", &port_value_, 1, 100, ImGuiInputTextFlags_EnterReturnsTrue)) {
    port_value_ = std::clamp(port_value_, 1, 65535);
    requests.port = port_value_;
    enter = enter || ImGui::IsKeyPressed(enter_key, false);
  }
  int protocol = c.udp ? 1 : 0;
  if (ImGui::RadioButton("TCP", &protocol, 0)) requests.udp = false;
  flow(choice_width("UDP"));
  if (ImGui::RadioButton("UDP", &protocol, 1)) requests.udp = true;
  flow(button_width("Disconnect") + 12.0f);
  if (!live) {
    if (ImGui::Button("Connect")) requests.connect = true;
  } else if (ImGui::Button("Disconnect")) {
    requests.disconnect = true;
  }
  if (enter) {  // connect (again) to what the fields say
    requests.host = host_buffer_;
    requests.port = port_value_;
    requests.disconnect = live;
    requests.connect = true;
  }
}

// Start / Stop recording, REC with the time and frames, and the file to record to.
void ConnectionPanel::draw_record_bar(PanelContext& ctx) {
  const ConnectionView& c = ctx.connection;
  if (!c.recording) {
    if (ImGui::Button("Start recording", ImVec2(130, 0))) {
      ctx.requests.record_start = true;
      ctx.requests.record_path = record_buffer_;
    }
    if (!c.record_refused.empty()) {
      // Beside the button that was pressed, so a refused take is no dead button.
      const bool exists = c.record_refused.find(" exists") != std::string::npos;
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.45f, 0.35f, 1));
      ImGui::TextWrapped(
          "Not started: %s.%s", c.record_refused.c_str(),
          exists ? " Type another name, or empty \"record to\" for a new take." : "");
      ImGui::PopStyleColor();
    }
  } else {
    if (ImGui::Button("Stop recording", ImVec2(130, 0))) ctx.requests.record_stop = true;
    flow(ImGui::CalcTextSize("REC 00:00:00  00000 frames").x);
    const auto s = static_cast<long long>(c.record_elapsed_s);
    if (c.record_waiting)
      ImGui::TextColored(ImVec4(1, 0.35f, 0.35f, 1), "REC (waiting for a frame)");
    else
      ImGui::TextColored(ImVec4(1, 0.35f, 0.35f, 1), "REC %02lld:%02lld:%02lld  %llu frames",
                         s / 3600, s / 60 % 60, s % 60,
                         static_cast<unsigned long long>(c.record_frames));
  }
  // Empty: every take gets a new timestamped name in the takes folder (never an old one).
  char hint[300];
  std::snprintf(hint, sizeof hint, "new take in %s",
                c.takes_dir.empty() ? "the current folder" : c.takes_dir.c_str());
  ImGui::SetNextItemWidth(width_before_label("record to"));
  ImGui::InputTextWithHint("record to", hint, record_buffer_, sizeof record_buffer_);
  // The takes folder is a setting (settings.ini's takes_dir, --takes-dir): set here when
  // the field is left or Enter is pressed; the next take goes there.
  if (!takes_editing_)
    std::snprintf(takes_buffer_, sizeof takes_buffer_, "%s", c.takes_dir.c_str());
  ImGui::SetNextItemWidth(width_before_label("takes folder"));
  ImGui::InputTextWithHint("takes folder", "the current folder", takes_buffer_,
                           sizeof takes_buffer_);
  takes_editing_ = ImGui::IsItemActive();
  if (ImGui::IsItemDeactivatedAfterEdit()) ctx.requests.takes_dir = takes_buffer_;
  draw_last_take(ctx);
}

// After Stop, under the record fields: what was saved, and the take to review.
void ConnectionPanel::draw_last_take(PanelContext& ctx) {
  const ConnectionView& c = ctx.connection;
  if (!c.recording && !c.last_take.empty()) {
    const auto s = static_cast<long long>(c.last_take_saved.seconds + 0.5);
    char rate[48];
    if (c.last_take_saved.rate_measured)
      std::snprintf(rate, sizeof rate, "%.4g Hz", c.last_take_saved.hz);
    else
      std::snprintf(rate, sizeof rate, "%.4g Hz (rate not measured)", c.last_take_saved.hz);
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.55f, 0.9f, 0.55f, 1));
    ImGui::TextWrapped("saved %s: %llu frames, %lld:%02lld, %s, %d avatar%s", c.last_take.c_str(),
                       static_cast<unsigned long long>(c.last_take_saved.frames), s / 60, s % 60,
                       rate, c.last_take_saved.avatars, c.last_take_saved.avatars == 1 ? "" : "s");
    ImGui::PopStyleColor();
    if (ImGui::Button("Open take")) ctx.requests.open_take = c.last_take;
  }
}

void ConnectionPanel::draw_live_state(const ConnectionView& c) {
  if (!c.reason.empty() && c.reason != c.error) {
    // Without the client's countdown at the time of the failure ("; retrying in 4 s"): the
    // live one follows ("next try in 0.7 s"), and two numbers would disagree.
    const std::size_t cut = std::min(c.reason.find("; retrying"), c.reason.size());
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%.*s", static_cast<int>(cut), c.reason.c_str());
    ImGui::PopStyleColor();
  }
  if (c.state == ConnectionView::State::Retrying && c.retry_in_s >= 0.0) {
    flow(ImGui::CalcTextSize("next try in 00.0 s").x);
    ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "next try in %.1f s", c.retry_in_s);
  }
  if (c.since_last_frame_s < 0.0) {
    ImGui::TextDisabled("no frame yet");
  } else {
    // A stream that stalls shows at once: the age of the last frame turns orange.
    const bool stale = c.stalled || c.since_last_frame_s > 0.5;
    if (c.stalled) {
      ImGui::TextColored(ImVec4(1, 0.45f, 0.3f, 1), "STALLED: connected, no data");
      flow(ImGui::CalcTextSize("last frame 00.00 s ago").x);
    }
    ImGui::TextColored(stale ? ImVec4(1, 0.7f, 0.3f, 1) : ImVec4(0.7f, 0.7f, 0.7f, 1),
                       "last frame %.2f s ago", c.since_last_frame_s);
  }
}

void ConnectionPanel::draw_network_health(const ConnectionView& c) {
  const bool trouble = c.late_frames > 0 || c.missing_frames > 0;
  char health[96];
  std::snprintf(health, sizeof health, "late %llu  missing %llu",
                static_cast<unsigned long long>(c.late_frames),
                static_cast<unsigned long long>(c.missing_frames));
  flow(ImGui::CalcTextSize(health).x);
  ImGui::TextColored(trouble ? ImVec4(1, 0.7f, 0.3f, 1) : ImVec4(0.7f, 0.7f, 0.7f, 1), "%s",
                     health);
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

void ConnectionPanel::draw_sensor_flags(const ConnectionView& c) {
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

// Below the sensors: a recording that failed.
void ConnectionPanel::draw_recording_details(PanelContext& ctx) {
  const ConnectionView& c = ctx.connection;
  if (!c.record_error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.4f, 0.35f, 1));
    ImGui::TextWrapped("recording failed: %s", c.record_error.c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace mocap::viewer
