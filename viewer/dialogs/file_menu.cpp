// The main menu bar (Open..., Recent, Export), the loading progress window, the error popup
// and the question a file cut short asks; the viewer only asks, the app does the work.
#include "viewer/dialogs/file_menu.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
namespace mocap::viewer {

void FileMenu::draw_menu_bar(PanelContext& ctx) {
  const Scene& scene = ctx.scene;
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) open_.request();
    if (ImGui::BeginMenu("Recent files", !ctx.settings.recent_files.empty())) {
      for (const std::string& path : ctx.settings.recent_files)
        if (ImGui::MenuItem(path.c_str())) ctx.requests.open_path = path;
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::BeginMenu("Export")) {
      if (ImGui::MenuItem("Screenshot (PNG)...", "F12")) {
        export_.request(0, false);
      }
      if (ImGui::MenuItem("Angle table (CSV)...")) {
        export_.request(1, false);
      }
      if (ImGui::MenuItem("Joint positions (CSV)...")) {
        export_.request(1, true);
      }
      ImGui::Separator();
      const bool can = scene.clip != nullptr && !scene.export_job.running;
      if (ImGui::MenuItem("Clip (MP4, GIF, WebM)...", nullptr, false, can))
        export_.request(ExportDialog::kClip, false);
      if (ImGui::MenuItem("Contact sheet (PNG)...", nullptr, false, can))
        export_.request(ExportDialog::kSheet, false);
      if (!scene.clip && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("Open a file first: a clip is made of a take's frames");
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Q")) ctx.requests.quit = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Connection", "C", &ctx.settings.panels.connection);
    ImGui::MenuItem("Settings", "S", &ctx.settings.panels.settings);
    ImGui::MenuItem("Bones", "B", &ctx.settings.panels.bones);
    ImGui::MenuItem("Status line", "T", &ctx.settings.panels.status);
    ImGui::MenuItem("Timeline", nullptr, &ctx.settings.panels.timeline);
    ImGui::MenuItem("Curves", nullptr, &ctx.settings.panels.curves);
    ImGui::MenuItem("Help", "F1", &ctx.settings.panels.help);
    ImGui::EndMenu();
  }
  // Right side: the last outcome of a file action.
  const std::string& note = !ctx.message.empty() ? ctx.message : scene.file.message;
  if (!note.empty()) {
    ImGui::SameLine(0, 30);
    ImGui::TextDisabled("%s", note.c_str());
  }
  ImGui::EndMainMenuBar();
}

void FileMenu::draw_popups(PanelContext& ctx) {
  open_.draw(ctx);
  export_.draw(ctx);
  draw_error(ctx);
  draw_cut_short(ctx);
  draw_loading(ctx);
  draw_export_progress(ctx);
}

// A file cut short, from whichever entry point: say what is wrong, let the user choose.
void FileMenu::draw_cut_short(PanelContext& ctx) {
  const FileView& file = ctx.scene.file;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  if (!file.cut_short.empty() && file.cut_short_serial != shown_cut_short_serial_) {
    shown_cut_short_serial_ = file.cut_short_serial;
    ImGui::OpenPopup("File cut short");
  }
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal("File cut short", nullptr,
                              ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings))
    return;
  ImGui::PushTextWrapPos(std::min(700.0f, display.x - 60));
  ImGui::TextUnformatted(file.cut_short.c_str());
  ImGui::PopTextWrapPos();
  ImGui::Spacing();
  char open_label[64];
  if (file.cut_short_frames == 0)
    std::snprintf(open_label, sizeof open_label, "Open the skeleton (no frame is readable)");
  else
    std::snprintf(open_label, sizeof open_label, "Open the %zu readable frame%s",
                  file.cut_short_frames, file.cut_short_frames == 1 ? "" : "s");
  if (ImGui::Button(open_label)) {
    ctx.requests.open_cut_short = true;
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Do not open") ||
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
    ctx.requests.open_cut_short = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

// A failed open: once per error.
void FileMenu::draw_error(PanelContext& ctx) {
  const Scene& scene = ctx.scene;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ImVec2 centre(display.x * 0.5f, display.y * 0.5f);
  if (!scene.file.error.empty() && scene.file.error_serial != shown_error_serial_) {
    shown_error_serial_ = scene.file.error_serial;
    ImGui::OpenPopup("Cannot open the file");
  }
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal(
          "Cannot open the file", nullptr,
          ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::PushTextWrapPos(std::min(700.0f, display.x - 60));
    ImGui::TextUnformatted(scene.file.error.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

bool progress_window(const char* id, float y_fraction, float width, const std::string& what,
                     float progress, const char* status) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * y_fraction), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(width, display.x - 40), 0), ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoFocusOnAppearing;
  bool cancel = false;
  if (ImGui::Begin(id, nullptr, flags)) {
    ImGui::TextUnformatted(what.c_str());
    char overlay[32];
    std::snprintf(overlay, sizeof overlay, "%.0f%%", progress * 100.0f);
    ImGui::ProgressBar(progress, ImVec2(-70, 0), overlay);
    ImGui::SameLine();
    cancel = ImGui::Button("Cancel");
    if (status) ImGui::TextDisabled("%s", status);
  }
  ImGui::End();
  return cancel;
}

// Background load: progress and cancel, over everything, never modal (the view keeps going).
void FileMenu::draw_loading(PanelContext& ctx) {
  const FileView& file = ctx.scene.file;
  if (file.loading && progress_window("##loading", 0.3f, 460.0f, "Opening " + file.loading_path,
                                      file.progress, nullptr))
    ctx.requests.cancel_load = true;
}

// An export running beside the window: progress, Cancel; its failure once in a popup.
void FileMenu::draw_export_progress(PanelContext& ctx) {
  const ExportView& job = ctx.scene.export_job;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  if (job.running && progress_window("##exporting", 0.18f, 520.0f, "Exporting " + job.output,
                                     job.progress, job.status.c_str()))
    ctx.requests.cancel_export = true;
  if (!job.error.empty() && job.error_serial != shown_export_error_serial_) {
    shown_export_error_serial_ = job.error_serial;
    ImGui::OpenPopup("Export failed");
  }
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal(
          "Export failed", nullptr,
          ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::PushTextWrapPos(std::min(700.0f, display.x - 60));
    ImGui::TextUnformatted(job.error.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace mocap::viewer
