// The live banner, drawn inside the 3D view's top-left corner so the operator sees the
// stream's state with every panel closed: LIVE host:port, NO SIGNAL for N s, retrying in
// N s (with the reason, never cut off), and REC hh:mm:ss with the frames and the file name.
#include <imgui.h>

#include <cstdio>
#include <cstring>

#include "viewer/panels/live_banner.h"

namespace mocap::viewer {
namespace {

constexpr ImU32 kGreen = IM_COL32(90, 230, 110, 255), kOrange = IM_COL32(255, 170, 60, 255),
                kRed = IM_COL32(255, 80, 70, 255), kGrey = IM_COL32(200, 200, 200, 255);

// One line: a coloured dot and the text, on a dark box; returns the next line's y.
float banner_line(ImDrawList* dl, ImVec2 at, ImU32 colour, const char* text, float max_w) {
  const float pad = 5.0f, dot = 5.0f;
  const ImVec2 size = ImGui::CalcTextSize(text, nullptr, false, max_w - 3 * pad - 2 * dot);
  const ImVec2 hi(at.x + size.x + 3 * pad + 2 * dot, at.y + size.y + 2 * pad);
  dl->AddRectFilled(at, hi, IM_COL32(10, 12, 16, 215), 3.0f);
  dl->AddCircleFilled(ImVec2(at.x + pad + dot, at.y + pad + ImGui::GetFontSize() * 0.5f), dot,
                      colour);
  dl->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(at.x + 2 * pad + 2 * dot, at.y + pad),
              colour, text, nullptr, max_w - 3 * pad - 2 * dot);
  return hi.y + 4.0f;
}

// The client's reason without the target and the countdown the banner already shows
// ("127.0.0.1:9 (tcp): Connection refused; retrying in 4 s" -> "Connection refused").
void short_reason(const std::string& reason, char (&out)[160]) {
  std::size_t from = reason.find("): ");
  from = from == std::string::npos ? 0 : from + 3;
  std::size_t to = reason.find("; retrying", from);
  if (to == std::string::npos) to = reason.size();
  std::snprintf(out, sizeof out, "%.*s", static_cast<int>(to - from), reason.c_str() + from);
}

// The connection line's text and colour.
ImU32 connection_line(const ConnectionView& c, bool deterministic, char (&text)[384]) {
  using S = ConnectionView::State;
  const char* udp = c.udp ? " (UDP)" : "";
  const bool fresh = c.since_last_frame_s >= 0.0 && c.since_last_frame_s < 0.5 && !c.stalled;
  switch (c.state) {
    case S::Connected:
      if (fresh) {
        if (deterministic)
          std::snprintf(text, sizeof text, "LIVE %s:%d%s", c.host.c_str(), c.port, udp);
        else
          std::snprintf(text, sizeof text, "LIVE %s:%d%s  %.0f fps", c.host.c_str(), c.port, udp,
                        c.frames_per_second);
        return kGreen;
      }
      if (c.since_last_frame_s < 0.0) {
        std::snprintf(text, sizeof text, "CONNECTED %s:%d%s, no data yet", c.host.c_str(), c.port,
                      udp);
        return kOrange;
      }
      std::snprintf(text, sizeof text, "NO SIGNAL for %.0f s from %s:%d%s", c.since_last_frame_s,
                    c.host.c_str(), c.port, udp);
      return kRed;
    case S::Connecting:
      std::snprintf(text, sizeof text, "connecting to %s:%d%s", c.host.c_str(), c.port, udp);
      return kOrange;
    case S::Retrying: {
      char reason[160];
      short_reason(c.reason, reason);
      std::snprintf(text, sizeof text, "NO SIGNAL from %s:%d%s, retrying in %.0f s (%s)",
                    c.host.c_str(), c.port, udp, c.retry_in_s < 0 ? 0.0 : c.retry_in_s,
                    reason[0] ? reason : "no sender");
      return kRed;
    }
    case S::Error:
      std::snprintf(text, sizeof text, "ERROR %s:%d%s: %s", c.host.c_str(), c.port, udp,
                    c.error.c_str());
      return kRed;
    case S::Disconnected:
      break;
  }
  if (c.since_last_frame_s >= 0.0)
    std::snprintf(text, sizeof text, "DISCONNECTED (last frame %.0f s ago)", c.since_last_frame_s);
  else
    std::snprintf(text, sizeof text, "DISCONNECTED");
  return kGrey;
}

const char* file_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path.c_str() : path.c_str() + slash + 1;
}

}  // namespace

void LiveBanner::draw(PanelContext& ctx) {
  const ConnectionView& c = ctx.connection;
  const bool active = c.state != ConnectionView::State::Disconnected;
  if (!c.available || !(c.live_shown || active || c.recording)) return;
  const glm::vec4& v = ctx.layout.view_rect();
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  ImVec2 at(v.x + 8.0f, v.y + 8.0f);
  const float max_w = v.z - 16.0f;
  char text[384];
  const ImU32 colour = connection_line(c, ctx.settings.deterministic, text);
  at.y = banner_line(dl, at, colour, text, max_w);
  if (!c.recording) return;
  if (c.record_waiting) {
    std::snprintf(text, sizeof text, "REC waiting for the first frame  %s",
                  file_name(c.record_path));
  } else {
    const auto s = static_cast<long long>(c.record_elapsed_s);
    std::snprintf(text, sizeof text, "REC %02lld:%02lld:%02lld  %llu frames  %s", s / 3600,
                  s / 60 % 60, s % 60, static_cast<unsigned long long>(c.record_frames),
                  file_name(c.record_path));
  }
  banner_line(dl, at, kRed, text, max_w);
}

}  // namespace mocap::viewer
