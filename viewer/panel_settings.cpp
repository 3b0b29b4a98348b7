// The Settings panel (rotation order and skeleton for Neuron data, or a generic file's units;
// display units and decimals, labels, camera, avatars, panels), the status line along the
// bottom and the Help panel.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "viewer/camera_rig.h"
#include "viewer/frame_label.h"
#include "viewer/number_format.h"
#include "viewer/panels.h"

namespace mocap::viewer {
namespace {

// Where the values start, right of their names ("labels", "camera"); wrapped rows of
// choices go on at the same place.
constexpr float kValueX = 92.0f;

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

}  // namespace

void SettingsPanel::draw(PanelContext& ctx) {
  Scene& scene = ctx.scene;
  if (ctx.layout.settings.empty()) return;
  if (!begin_docked("Settings", &ctx.settings.panels.settings, ctx.layout.settings)) {
    ImGui::End();
    return;
  }
  const bool generic_file = scene.clip && !scene.avatars.empty() && !scene.avatars[0].neuron;
  if (generic_file)
    draw_file_units(ctx);  // rotation order and skeleton names are the Neuron stream's
  else
    draw_stream_settings(ctx);
  int units = static_cast<int>(ctx.settings.units);
  ImGui::TextUnformatted("units");
  ImGui::SameLine(kValueX);
  ImGui::RadioButton("cm", &units, 0);
  flow(choice_width("m"), kValueX);
  ImGui::RadioButton("m", &units, 1);
  ctx.settings.units = static_cast<Units>(units);
  ImGui::TextUnformatted("decimals");
  ImGui::SameLine(kValueX);
  ImGui::SetNextItemWidth(90);
  if (ImGui::InputInt("##decimals", &ctx.settings.decimals, 1, 1))
    ctx.settings.decimals = std::clamp(ctx.settings.decimals, 0, kMaxDecimals);
  flow(ImGui::CalcTextSize("(table)").x, kValueX);
  ImGui::TextDisabled("(table)");
  int overlay = static_cast<int>(ctx.settings.overlay);
  ImGui::TextUnformatted("labels");
  ImGui::SameLine(kValueX);
  ImGui::RadioButton("sensor", &overlay, static_cast<int>(OverlayMode::Sensor));
  flow(choice_width("ID"), kValueX);
  ImGui::RadioButton("ID", &overlay, static_cast<int>(OverlayMode::Id));
  flow(choice_width("name"), kValueX);
  ImGui::RadioButton("name", &overlay, static_cast<int>(OverlayMode::Name));
  flow(choice_width("none"), kValueX);
  ImGui::RadioButton("none", &overlay, static_cast<int>(OverlayMode::None));
  ctx.settings.overlay = static_cast<OverlayMode>(overlay);
  ImGui::SetCursorPosX(kValueX);
  ImGui::Checkbox("body", &ctx.settings.overlay_body);
  flow(choice_width("hands"), kValueX);
  ImGui::Checkbox("hands", &ctx.settings.overlay_hands);
  draw_camera_settings(ctx);
  if (scene.avatars.size() > 1) draw_avatar_settings(ctx);
  ImGui::Separator();
  ImGui::Checkbox("connection", &ctx.settings.panels.connection);
  flow(choice_width("bones"));
  ImGui::Checkbox("bones", &ctx.settings.panels.bones);
  flow(choice_width("status"));
  ImGui::Checkbox("status", &ctx.settings.panels.status);
  flow(choice_width("help"));
  ImGui::Checkbox("help", &ctx.settings.panels.help);
  ImGui::End();
}

// The live stream's rotation order and skeleton names (also the T-pose's): a Neuron matter.
void SettingsPanel::draw_stream_settings(PanelContext& ctx) {
  char order_name[8];
  std::snprintf(order_name, sizeof order_name, "%.*s",
                static_cast<int>(to_string(ctx.settings.order).size()),
                to_string(ctx.settings.order).data());
  ImGui::SetNextItemWidth(width_before_label("rotation order"));
  if (ImGui::BeginCombo("rotation order", order_name)) {
    for (EulerOrder o : kAllEulerOrders) {
      char name[8];
      std::snprintf(name, sizeof name, "%.*s", static_cast<int>(to_string(o).size()),
                    to_string(o).data());
      if (ImGui::Selectable(name, o == ctx.settings.order)) {
        ctx.settings.order = o;
        ctx.requests.order = o;
      }
    }
    ImGui::EndCombo();
  }
  int variant = static_cast<int>(ctx.settings.variant);
  ImGui::SetNextItemWidth(width_before_label("rotation order"));  // as wide as the one above
  if (ImGui::Combo("skeleton", &variant, "Axis Neuron\0Axis Studio\0")) {
    ctx.settings.variant = static_cast<NeuronVariant>(variant);
    ctx.requests.variant = ctx.settings.variant;
  }
}

// A generic file: the units its lengths are in (a take in inches shows at its real size).
void SettingsPanel::draw_file_units(PanelContext& ctx) {
  int file_units = static_cast<int>(ctx.settings.file_units);
  ImGui::TextUnformatted("file in");
  ImGui::SameLine(kValueX);
  ImGui::RadioButton("cm##file", &file_units, static_cast<int>(FileUnits::Centimetres));
  flow(choice_width("m"), kValueX);
  ImGui::RadioButton("m##file", &file_units, static_cast<int>(FileUnits::Metres));
  flow(choice_width("inches"), kValueX);
  ImGui::RadioButton("inches##file", &file_units, static_cast<int>(FileUnits::Inches));
  ctx.settings.file_units = static_cast<FileUnits>(file_units);
}

// The camera presets, follow and frame.
void SettingsPanel::draw_camera_settings(PanelContext& ctx) {
  const Scene& scene = ctx.scene;
  ImGui::Separator();
  ImGui::TextUnformatted("camera");
  ImGui::SameLine(kValueX);
  const CameraPreset presets[] = {CameraPreset::Front, CameraPreset::Side, CameraPreset::Top,
                                  CameraPreset::LeftHand, CameraPreset::RightHand};
  const char* labels[] = {"front", "side", "top", "L hand", "R hand"};
  for (int i = 0; i < 5; ++i) {
    if (i) flow(small_button_width(labels[i]), kValueX);
    if (ImGui::SmallButton(labels[i])) ctx.camera.apply_preset(presets[i], scene);
  }
  ImGui::SetCursorPosX(kValueX);
  // The presets follow the actor's facing unless fixed in the world.
  if (ImGui::Checkbox("fixed in the world", &ctx.settings.camera_world))
    ctx.camera.apply_preset(ctx.settings.camera, scene);
  ImGui::SetCursorPosX(kValueX);
  ImGui::Checkbox("follow hips (free)", &ctx.settings.follow_hips);
  flow(small_button_width("frame (F)"), kValueX);
  if (ImGui::SmallButton("frame (F)")) ctx.camera.frame_all(scene);
}

void SettingsPanel::draw_avatar_settings(PanelContext& ctx) {
  Scene& scene = ctx.scene;
  ImGui::Separator();
  const int count = static_cast<int>(scene.avatars.size());
  const int current = std::clamp(scene.selected_avatar, 0, count - 1);
  char preview[64];
  std::snprintf(preview, sizeof preview, "%d: %s", current,
                scene.avatars[static_cast<std::size_t>(current)].name.c_str());
  ImGui::SetNextItemWidth(width_before_label("avatar"));
  if (ImGui::BeginCombo("avatar", preview)) {
    for (int a = 0; a < count; ++a) {
      char item[64];
      std::snprintf(item, sizeof item, "%d: %s", a,
                    scene.avatars[static_cast<std::size_t>(a)].name.c_str());
      if (ImGui::Selectable(item, a == current)) select_joint(scene, a, -1);
    }
    ImGui::EndCombo();
  }
  int arrangement = ctx.settings.avatars_side_by_side ? 0 : 1;
  ImGui::TextUnformatted("avatars");
  ImGui::SameLine(kValueX);
  ImGui::RadioButton("side by side", &arrangement, 0);
  flow(choice_width("in place"), kValueX);
  ImGui::RadioButton("in place", &arrangement, 1);
  ctx.settings.avatars_side_by_side = arrangement == 0;
}

namespace {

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
  // Draws the line, or only measures it. Drawn as before fields could drop (the goldens keep
  // their pixels): the source, the frame and the selection as items of their own, the
  // fields of rank 3..6 that follow each other as one item.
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

void HelpPanel::draw(PanelContext& ctx) {
  if (ctx.layout.help.empty()) return;
  if (!begin_docked("Help", &ctx.settings.panels.help, ctx.layout.help)) {
    ImGui::End();
    return;
  }
  static constexpr const char* kShortcuts[][2] = {
      {"left drag", "rotate the camera"},
      {"right / middle drag", "pan"},
      {"wheel", "zoom"},
      {"left click", "select the bone under the mouse (and its table row)"},
      {"F", "frame the skeleton"},
      {"1 / 2 / 3", "front / side / top view"},
      {"4 or L / 5 or R", "left hand / right hand close-up"},
      {"H", "follow the hips on / off"},
      {"N", "cycle labels: sensor ID, bone ID, name, none"},
      {"C / S / B / T", "connection / settings / bones / status panel"},
      {"F1 or /", "this help"},
      {"Space", "pause / play (file playback)"},
      {"Left / Right", "previous / next frame (hold to repeat)"},
      {"Home / End", "go to the in / out frame"},
      {"I / O", "set the in / out frame to the current frame"},
      {"Ctrl+O", "open a .bvh file (or drop one on the window)"},
      {"F12", "save a screenshot (mocap-viewer-NNN.png)"},
      {"Esc", "clear the selection"},
      {"Q", "quit"},
  };
  if (ImGui::BeginTable("help_table", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    for (const auto& [keys, action] : kShortcuts) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextWrapped("%s", keys);  // wrapped in their column: a narrow panel cuts nothing
      ImGui::TableNextColumn();
      ImGui::TextWrapped("%s", action);
    }
    ImGui::EndTable();
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Mouse and keys reach the camera only when no panel has focus.");
  ImGui::TextWrapped("Frames: %s.", kFrameConvention);
  ImGui::PopStyleColor();
  ImGui::End();
}

}  // namespace mocap::viewer
