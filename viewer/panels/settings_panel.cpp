// The Settings panel: rotation order and skeleton for Neuron data, or a generic file's units;
// display units and decimals, labels, camera, avatars, panels.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "viewer/camera/camera_rig.h"
#include "viewer/number_format.h"
#include "viewer/panels/settings_panel.h"

namespace mocap::viewer {
namespace {

// Where the values start, right of their names ("labels", "camera"); wrapped rows of
// choices go on at the same place.
constexpr float kValueX = 92.0f;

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

}  // namespace mocap::viewer
