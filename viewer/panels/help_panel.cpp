// The Help panel (F1): every key and mouse action.
#include "viewer/panels/help_panel.h"

#include <imgui.h>

#include "viewer/frame_label.h"
#include "viewer/layout.h"

namespace mocap::viewer {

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
