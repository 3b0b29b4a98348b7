// The question a quit during a take asks (see quit_dialog.h).
#include "viewer/dialogs/quit_dialog.h"

#include <imgui.h>

namespace mocap::viewer {

bool QuitDialog::draw(PanelContext& ctx, bool asked) {
  const ConnectionView& c = ctx.connection;
  if (asked && !c.recording) return true;
  if (asked && !asking_) {
    asking_ = true;
    ImGui::OpenPopup("Quit while recording?");
  }
  if (!asking_) return false;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  bool quit = false;
  if (ImGui::BeginPopupModal(
          "Quit while recording?", nullptr,
          ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::Text("A take is being recorded: %s", c.record_path.c_str());
    ImGui::Text("%llu frames so far.", static_cast<unsigned long long>(c.record_frames));
    if (ImGui::Button("Stop recording and quit")) quit = true;
    stop_x_ = (ImGui::GetItemRectMin().x + ImGui::GetItemRectMax().x) * 0.5f;
    stop_y_ = (ImGui::GetItemRectMin().y + ImGui::GetItemRectMax().y) * 0.5f;
    ImGui::SameLine();
    const bool keep = ImGui::Button("Keep recording") ||
                      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false);
    if (quit || keep) {
      asking_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  } else {
    asking_ = false;
  }
  // The take ended by itself (the sender stopped it, an error): nothing left to ask about.
  if (!c.recording && asking_) asking_ = false;
  return quit;
}

}  // namespace mocap::viewer
