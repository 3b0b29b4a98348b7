// The File side of the UI: the main menu bar (Open..., Recent, Export), the Open dialog with
// a small folder browser, the export dialog, the loading progress window and the error popup.
// The viewer only asks (UiRequests::open_path, export_csv, cancel_load); the app does the work.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "viewer/panels.h"

namespace mocap::viewer {
namespace {

bool is_bvh(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".bvh";
}

}  // namespace

void OpenDialog::refresh() {
  namespace fs = std::filesystem;
  entries_.clear();
  error_.clear();
  std::error_code ec;
  if (dir_.empty()) dir_ = fs::current_path(ec).string();
  fs::directory_iterator it(dir_, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    error_ = dir_ + ": " + ec.message();
    return;
  }
  for (const fs::directory_entry& e : it) {
    std::error_code entry_ec;
    const bool dir = e.is_directory(entry_ec);
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;  // hidden files and folders
    if (dir || is_bvh(e.path())) entries_.emplace_back(name, dir);
  }
  // Folders first, then files, each by name.
  std::sort(entries_.begin(), entries_.end(), [](const auto& a, const auto& b) {
    if (a.second != b.second) return a.second;
    return a.first < b.first;
  });
}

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

void OpenDialog::draw(PanelContext& ctx) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ImVec2 centre(display.x * 0.5f, display.y * 0.5f);
  if (requested_) {
    requested_ = false;
    if (dir_.empty() && !ctx.settings.recent_files.empty())
      dir_ = std::filesystem::path(ctx.settings.recent_files.front()).parent_path().string();
    refresh();
    ImGui::OpenPopup("Open a BVH file");
  }
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(
      ImVec2(std::min(620.0f, display.x - 40), std::min(440.0f, display.y - 40)),
      ImGuiCond_Appearing);
  if (ImGui::BeginPopupModal("Open a BVH file", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::SetNextItemWidth(-80);
    const bool enter = ImGui::InputText("##path", path_buffer_, sizeof path_buffer_,
                                        ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("Open") || enter) && path_buffer_[0]) {
      ctx.requests.open_path = std::string(path_buffer_);
      ImGui::CloseCurrentPopup();
    }
    ImGui::TextDisabled("in %s", dir_.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("up")) {
      dir_ = std::filesystem::path(dir_).parent_path().string();
      refresh();
    }
    draw_browser(ctx);
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

void OpenDialog::draw_browser(PanelContext& ctx) {
  if (ImGui::BeginChild("##browser", ImVec2(0, -ImGui::GetFrameHeightWithSpacing()), true)) {
    if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.35f, 1), "%s", error_.c_str());
    std::string enter_dir;
    for (const auto& [name, dir] : entries_) {
      char label[600];
      std::snprintf(label, sizeof label, "%s%s", name.c_str(), dir ? "/" : "");
      if (ImGui::Selectable(label, false, ImGuiSelectableFlags_AllowDoubleClick)) {
        const std::string full = (std::filesystem::path(dir_) / name).string();
        if (dir) {
          enter_dir = full;
        } else {
          std::snprintf(path_buffer_, sizeof path_buffer_, "%s", full.c_str());
          if (ImGui::IsMouseDoubleClicked(0)) {
            ctx.requests.open_path = full;
            ImGui::CloseCurrentPopup();
          }
        }
      }
    }
    if (entries_.empty() && error_.empty()) ImGui::TextDisabled("no folders or .bvh files here");
    if (!enter_dir.empty()) {
      dir_ = enter_dir;
      refresh();
    }
  }
  ImGui::EndChild();
}

void ExportDialog::request(int kind, bool positions) {
  kind_ = kind;
  if (kind == 1) positions_ = positions;
  requested_ = true;
}

void ExportDialog::draw(PanelContext& ctx) {
  const Scene& scene = ctx.scene;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ImVec2 centre(display.x * 0.5f, display.y * 0.5f);
  if (requested_) {
    requested_ = false;
    ImGui::OpenPopup("Export");
  }
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal(
          "Export", nullptr,
          ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::RadioButton("screenshot (PNG)", &kind_, 0);
    ImGui::SameLine();
    ImGui::RadioButton("table (CSV)", &kind_, 1);
    if (kind_ == 0) {
      ImGui::SetNextItemWidth(420);
      ImGui::InputText("path", screenshot_buffer_, sizeof screenshot_buffer_);
    } else {
      ImGui::SetNextItemWidth(420);
      ImGui::InputText("path", csv_buffer_, sizeof csv_buffer_);
      int what = positions_ ? 1 : 0;
      ImGui::RadioButton("angle table", &what, 0);
      ImGui::SameLine();
      ImGui::RadioButton("joint positions", &what, 1);
      positions_ = what == 1;
      int range = whole_clip_ ? 1 : 0;
      ImGui::RadioButton("current frame", &range, 0);
      ImGui::SameLine();
      if (scene.clip) {
        ImGui::RadioButton("whole clip", &range, 1);
      } else {
        ImGui::TextDisabled("(whole clip: open a file)");
        range = 0;
      }
      whole_clip_ = range == 1;
    }
    if (ImGui::Button("Export")) {
      if (kind_ == 0) {
        ctx.screenshot_request = screenshot_buffer_;  // next frame, without this dialog
      } else {
        ctx.requests.export_csv = UiRequests::CsvExport{csv_buffer_, whole_clip_, positions_};
      }
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

void FileMenu::draw_popups(PanelContext& ctx) {
  open_.draw(ctx);
  export_.draw(ctx);
  draw_error(ctx);
  draw_loading(ctx);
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

// Background load: progress and cancel, over everything, never modal (the view keeps going).
void FileMenu::draw_loading(PanelContext& ctx) {
  const Scene& scene = ctx.scene;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ImVec2 centre(display.x * 0.5f, display.y * 0.5f);
  if (scene.file.loading) {
    ImGui::SetNextWindowPos(ImVec2(centre.x, display.y * 0.3f), ImGuiCond_Always,
                            ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(std::min(460.0f, display.x - 40), 0), ImGuiCond_Always);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoFocusOnAppearing;
    if (ImGui::Begin("##loading", nullptr, flags)) {
      ImGui::Text("Opening %s", scene.file.loading_path.c_str());
      char overlay[32];
      std::snprintf(overlay, sizeof overlay, "%.0f%%", scene.file.progress * 100.0f);
      ImGui::ProgressBar(scene.file.progress, ImVec2(-70, 0), overlay);
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) ctx.requests.cancel_load = true;
    }
    ImGui::End();
  }
}

}  // namespace mocap::viewer
