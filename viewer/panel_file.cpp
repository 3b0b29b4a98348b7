// The File side of the UI: the main menu bar (Open..., Recent, Export), the Open dialog with
// a small folder browser, the export dialog, the loading progress window and the error popup.
// The viewer only asks (UiRequests::open_path, export_csv, cancel_load); the app does the work.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "viewer/viewer.h"

namespace mocap::viewer {
namespace {

bool is_bvh(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".bvh";
}

}  // namespace

float Viewer::menu_height() const {
  return settings_.panels.menu ? ImGui::GetFrameHeight() : 0.0f;
}

void Viewer::refresh_browser() {
  namespace fs = std::filesystem;
  browse_entries_.clear();
  browse_error_.clear();
  std::error_code ec;
  if (browse_dir_.empty()) browse_dir_ = fs::current_path(ec).string();
  fs::directory_iterator it(browse_dir_, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    browse_error_ = browse_dir_ + ": " + ec.message();
    return;
  }
  for (const fs::directory_entry& e : it) {
    std::error_code entry_ec;
    const bool dir = e.is_directory(entry_ec);
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;  // hidden files and folders
    if (dir || is_bvh(e.path())) browse_entries_.emplace_back(name, dir);
  }
  // Folders first, then files, each by name.
  std::sort(browse_entries_.begin(), browse_entries_.end(), [](const auto& a, const auto& b) {
    if (a.second != b.second) return a.second;
    return a.first < b.first;
  });
}

void Viewer::draw_main_menu(const Scene& scene) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...", "Ctrl+O")) open_dialog_requested_ = true;
    if (ImGui::BeginMenu("Recent files", !settings_.recent_files.empty())) {
      for (const std::string& path : settings_.recent_files)
        if (ImGui::MenuItem(path.c_str())) requests_.open_path = path;
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::BeginMenu("Export")) {
      if (ImGui::MenuItem("Screenshot (PNG)...", "F12")) {
        export_kind_ = 0;
        export_dialog_requested_ = true;
      }
      if (ImGui::MenuItem("Angle table (CSV)...")) {
        export_kind_ = 1;
        csv_positions_ = false;
        export_dialog_requested_ = true;
      }
      if (ImGui::MenuItem("Joint positions (CSV)...")) {
        export_kind_ = 1;
        csv_positions_ = true;
        export_dialog_requested_ = true;
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Q")) requests_.quit = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Connection", "C", &settings_.panels.connection);
    ImGui::MenuItem("Settings", "S", &settings_.panels.settings);
    ImGui::MenuItem("Bones", "B", &settings_.panels.bones);
    ImGui::MenuItem("Status line", "T", &settings_.panels.status);
    ImGui::MenuItem("Timeline", nullptr, &settings_.panels.timeline);
    ImGui::MenuItem("Curves", nullptr, &settings_.panels.curves);
    ImGui::MenuItem("Help", "F1", &settings_.panels.help);
    ImGui::EndMenu();
  }
  // Right side: the last outcome of a file action.
  const std::string& note = !message_.empty() ? message_ : scene.file.message;
  if (!note.empty()) {
    ImGui::SameLine(0, 30);
    ImGui::TextDisabled("%s", note.c_str());
  }
  ImGui::EndMainMenuBar();
}

void Viewer::draw_file_popups(const Scene& scene) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ImVec2 centre(display.x * 0.5f, display.y * 0.5f);

  // Open dialog.
  if (open_dialog_requested_) {
    open_dialog_requested_ = false;
    if (browse_dir_.empty() && !settings_.recent_files.empty())
      browse_dir_ = std::filesystem::path(settings_.recent_files.front()).parent_path().string();
    refresh_browser();
    ImGui::OpenPopup("Open a BVH file");
  }
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(
      ImVec2(std::min(620.0f, display.x - 40), std::min(440.0f, display.y - 40)),
      ImGuiCond_Appearing);
  if (ImGui::BeginPopupModal("Open a BVH file", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::SetNextItemWidth(-80);
    const bool enter = ImGui::InputText("##path", open_buffer_, sizeof open_buffer_,
                                        ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("Open") || enter) && open_buffer_[0]) {
      requests_.open_path = std::string(open_buffer_);
      ImGui::CloseCurrentPopup();
    }
    ImGui::TextDisabled("in %s", browse_dir_.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("up")) {
      browse_dir_ = std::filesystem::path(browse_dir_).parent_path().string();
      refresh_browser();
    }
    if (ImGui::BeginChild("##browser", ImVec2(0, -ImGui::GetFrameHeightWithSpacing()), true)) {
      if (!browse_error_.empty())
        ImGui::TextColored(ImVec4(1, 0.4f, 0.35f, 1), "%s", browse_error_.c_str());
      std::string enter_dir;
      for (const auto& [name, dir] : browse_entries_) {
        char label[600];
        std::snprintf(label, sizeof label, "%s%s", name.c_str(), dir ? "/" : "");
        if (ImGui::Selectable(label, false, ImGuiSelectableFlags_AllowDoubleClick)) {
          const std::string full = (std::filesystem::path(browse_dir_) / name).string();
          if (dir) {
            enter_dir = full;
          } else {
            std::snprintf(open_buffer_, sizeof open_buffer_, "%s", full.c_str());
            if (ImGui::IsMouseDoubleClicked(0)) {
              requests_.open_path = full;
              ImGui::CloseCurrentPopup();
            }
          }
        }
      }
      if (browse_entries_.empty() && browse_error_.empty())
        ImGui::TextDisabled("no folders or .bvh files here");
      if (!enter_dir.empty()) {
        browse_dir_ = enter_dir;
        refresh_browser();
      }
    }
    ImGui::EndChild();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  // Export dialog: a path and what to write.
  if (export_dialog_requested_) {
    export_dialog_requested_ = false;
    ImGui::OpenPopup("Export");
  }
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal(
          "Export", nullptr,
          ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::RadioButton("screenshot (PNG)", &export_kind_, 0);
    ImGui::SameLine();
    ImGui::RadioButton("table (CSV)", &export_kind_, 1);
    if (export_kind_ == 0) {
      ImGui::SetNextItemWidth(420);
      ImGui::InputText("path", screenshot_buffer_, sizeof screenshot_buffer_);
    } else {
      ImGui::SetNextItemWidth(420);
      ImGui::InputText("path", csv_buffer_, sizeof csv_buffer_);
      int what = csv_positions_ ? 1 : 0;
      ImGui::RadioButton("angle table", &what, 0);
      ImGui::SameLine();
      ImGui::RadioButton("joint positions", &what, 1);
      csv_positions_ = what == 1;
      int range = csv_whole_clip_ ? 1 : 0;
      ImGui::RadioButton("current frame", &range, 0);
      ImGui::SameLine();
      if (scene.clip) {
        ImGui::RadioButton("whole clip", &range, 1);
      } else {
        ImGui::TextDisabled("(whole clip: open a file)");
        range = 0;
      }
      csv_whole_clip_ = range == 1;
    }
    if (ImGui::Button("Export")) {
      if (export_kind_ == 0) {
        request_screenshot(screenshot_buffer_);  // next frame, without this dialog
      } else {
        requests_.export_csv = UiRequests::CsvExport{csv_buffer_, csv_whole_clip_, csv_positions_};
      }
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  // A failed open: once per error.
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

  // Background load: progress and cancel, over everything, never modal (the view keeps going).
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
      if (ImGui::Button("Cancel")) requests_.cancel_load = true;
    }
    ImGui::End();
  }
}

}  // namespace mocap::viewer
