// The status line along the bottom: source, frame, timing, camera, labels, selection.
#include "viewer/panels/status_line.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string_view>

#include "viewer/camera/camera_rig.h"
#include "viewer/frame_label.h"

namespace mocap::viewer {
namespace {

const char* overlay_name(OverlayMode m) {
  switch (m) {
    case OverlayMode::None:
      return "none";
    case OverlayMode::Sensor:
      return "sensor ID";
    case OverlayMode::Id:
      return "bone ID";
    case OverlayMode::Name:
      return "name";
  }
  return "?";
}

// The status line's fields in the order shown, each with its rank: a window too narrow for
// all of them drops the least important ones first (labels, then the avatar count, the
// clock, the camera), never the source, the frame or the selection.
struct StatusFields {
  struct Field {
    char text[192];
    int rank;  // 0..2: always shown; 3..6: may drop (the highest first); -1: dropped
  };
  Field fields[7];
  int count = 0;
  char* add(int rank) {
    fields[count].rank = rank;
    return fields[count++].text;
  }
  // Draws the line, or only measures it: the source, the frame and the selection as items of
  // their own, the fields of rank 3..6 that follow each other as one item (as the golden
  // images have them).
  float draw(bool measure) const {
    float width = 0;
    char item[7 * 196];
    std::size_t used = 0;
    bool first_item = true;
    auto flush = [&] {
      if (used == 0) return;
      if (measure) {
        width += ImGui::CalcTextSize(item, item + used).x +
                 (first_item ? 0.0f : ImGui::GetStyle().ItemSpacing.x);
      } else {
        if (!first_item) ImGui::SameLine();
        ImGui::TextUnformatted(item, item + used);
      }
      first_item = false;
      used = 0;
    };
    for (int i = 0; i < count; ++i) {
      if (fields[i].rank < 0) continue;
      const bool joins = fields[i].rank >= 3 && used > 0;
      if (!joins) flush();
      used += static_cast<std::size_t>(std::snprintf(item + used, sizeof item - used, "%s%s",
                                                     joins ? " | " : (first_item ? "" : "| "),
                                                     fields[i].text));
      used = std::min(used, sizeof item - 1);
      if (fields[i].rank <= 2) flush();
    }
    flush();
    return width;
  }
  void fit(float room) {
    for (int rank = 6; rank > 2 && draw(true) > room; --rank)
      for (int i = 0; i < count; ++i)
        if (fields[i].rank == rank) fields[i].rank = -1;
  }
};

}  // namespace

void StatusLine::draw(PanelContext& ctx) {
  const Scene& scene = ctx.scene;
  const Rect& r = ctx.layout.status;
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("##status", nullptr, flags)) {
    StatusFields f;
    constexpr std::size_t n = sizeof f.fields[0].text;
    std::snprintf(f.add(0), n, "%s", scene.source.c_str());
    if (scene.frame_count > 0) {
      char frame[64];
      format_frame_label(frame, sizeof frame, scene.frame_index, scene.frame_count);
      std::snprintf(f.add(1), n, "%s %s", frame, scene.playing ? "playing" : "paused");
    }
    if (ctx.settings.deterministic)
      std::snprintf(f.add(4), n, "fixed clock 60 fps");
    else
      std::snprintf(f.add(4), n, "%.1f fps  %.2f ms", 1.0 / ctx.smoothed_dt,
                    ctx.smoothed_dt * 1000.0);
    const std::string_view camera = ctx.camera.mode_name();
    std::snprintf(f.add(3), n, "camera %.*s", static_cast<int>(camera.size()), camera.data());
    std::snprintf(f.add(6), n, "labels %s", overlay_name(ctx.settings.overlay));
    std::size_t joints = 0;
    for (const Avatar& av : scene.avatars) joints += av.skeleton.joints.size();
    std::snprintf(f.add(5), n, "%zu avatar%s, %zu joints", scene.avatars.size(),
                  scene.avatars.size() == 1 ? "" : "s", joints);
    if (scene.selected_joint >= 0 && !scene.avatars.empty()) {
      const Avatar& av = scene.avatars[static_cast<std::size_t>(
          std::clamp(scene.selected_avatar, 0, static_cast<int>(scene.avatars.size()) - 1))];
      if (scene.selected_joint < static_cast<int>(av.skeleton.joints.size()))
        std::snprintf(
            f.add(2), n, "selected %s",
            av.skeleton.joints[static_cast<std::size_t>(scene.selected_joint)].name.c_str());
    }
    f.fit(ImGui::GetContentRegionAvail().x);
    f.draw(false);
  }
  ImGui::End();
}

}  // namespace mocap::viewer
