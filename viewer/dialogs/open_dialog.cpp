// File > Open: the path field and the small folder browser, by mouse or keyboard; the
// viewer only asks for the file (UiRequests::open_path), the app opens it.
#include "viewer/dialogs/open_dialog.h"

#include <imgui.h>
#include <imgui_internal.h>  // ClearActiveID: Up/Down take the keys from the path field

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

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

void OpenDialog::draw(PanelContext& ctx) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ImVec2 centre(display.x * 0.5f, display.y * 0.5f);
  if (requested_) {
    requested_ = false;
    if (dir_.empty() && !ctx.settings.recent_files.empty())
      dir_ = std::filesystem::path(ctx.settings.recent_files.front()).parent_path().string();
    refresh();
    highlight_ = -1;
    focus_path_ = true;
    close_ = false;
    ImGui::OpenPopup("Open a BVH file");
  }
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(
      ImVec2(std::min(620.0f, display.x - 40), std::min(440.0f, display.y - 40)),
      ImGuiCond_Appearing);
  shown_ = ImGui::BeginPopupModal("Open a BVH file", nullptr, ImGuiWindowFlags_NoSavedSettings);
  if (shown_) {
    const bool path_was_empty = path_buffer_[0] == '\0';
    if (focus_path_) {
      ImGui::SetKeyboardFocusHere();
      focus_path_ = false;
    }
    ImGui::SetNextItemWidth(-80);
    const bool enter =
        ImGui::InputTextWithHint("##path", "a file or folder, or pick one below", path_buffer_,
                                 sizeof path_buffer_, ImGuiInputTextFlags_EnterReturnsTrue);
    path_active_ = ImGui::IsItemActive();
    ImGui::SameLine();
    const bool submitted = ImGui::Button("Open") || enter;
    if (submitted) submit_typed(ctx);
    ImGui::TextDisabled("in %s", dir_.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("up"))
      go_to(std::filesystem::path(dir_).parent_path().string(),
            std::filesystem::path(dir_).filename().string());
    draw_browser(ctx);
    if (ImGui::Button("Cancel")) close_ = true;
    ImGui::SameLine();
    ImGui::TextDisabled("Up/Down, Enter, Backspace: parent folder, Esc: close");
    handle_keys(ctx, path_was_empty, submitted);
    if (close_) {
      close_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void OpenDialog::handle_keys(PanelContext& ctx, bool path_was_empty, bool submitted) {
  auto pressed = [](ImGuiKey key, bool repeat) {
    return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), repeat);
  };
  if (pressed(ImGuiKey_Escape, false)) {
    close_ = true;
    return;
  }
  const int count = static_cast<int>(entries_.size());
  const bool down = pressed(ImGuiKey_DownArrow, true), up = pressed(ImGuiKey_UpArrow, true);
  if ((down || up) && count > 0) {
    highlight_ = down ? std::min(highlight_ + 1, count - 1)
                      : (highlight_ < 0 ? count - 1 : std::max(highlight_ - 1, 0));
    scroll_to_highlight_ = true;
    // The keys now belong to the list: Enter opens the entry, Backspace goes up.
    if (path_active_) ImGui::ClearActiveID();
    path_active_ = false;
  }
  if (!submitted && !path_active_ && pressed(ImGuiKey_Enter, false) && highlight_ >= 0 &&
      highlight_ < count) {
    activate(ctx, static_cast<std::size_t>(highlight_));
    return;
  }
  // Backspace in a path field with text edits it; in the list, or from an empty field (not
  // a held key that just emptied it), it goes to the parent folder.
  if (pressed(ImGuiKey_Backspace, false) && (!path_active_ || path_was_empty))
    go_to(std::filesystem::path(dir_).parent_path().string(),
          std::filesystem::path(dir_).filename().string());
}

// What was typed: a folder opens in the browser ("is a directory" is no error here), a
// file is asked for; relative to the folder shown, "~" for the home folder.
void OpenDialog::submit_typed(PanelContext& ctx) {
  namespace fs = std::filesystem;
  std::string text = path_buffer_;
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  if (text.empty()) {
    if (highlight_ >= 0 && highlight_ < static_cast<int>(entries_.size()))
      activate(ctx, static_cast<std::size_t>(highlight_));
    return;
  }
  if (text == "~" || text.starts_with("~/"))
    if (const char* home = std::getenv("HOME")) text = std::string(home) + text.substr(1);
  fs::path path(text);
  if (path.is_relative()) path = fs::path(dir_) / path;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    go_to(fs::weakly_canonical(path, ec).string());
    path_buffer_[0] = '\0';
    focus_path_ = true;
    return;
  }
  if (!fs::exists(path, ec)) {
    error_ = text + ": no such file or folder";
    focus_path_ = true;
    return;
  }
  open_file(ctx, path.string());
}

void OpenDialog::activate(PanelContext& ctx, std::size_t entry) {
  const auto& [name, is_dir] = entries_[entry];
  const std::string full = (std::filesystem::path(dir_) / name).string();
  if (is_dir)
    go_to(full);
  else
    open_file(ctx, full);
}

void OpenDialog::go_to(std::string dir, const std::string& highlight_name) {
  if (dir.empty()) return;
  dir_ = std::move(dir);
  refresh();
  highlight_ = -1;
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (!highlight_name.empty() && entries_[i].first == highlight_name)
      highlight_ = static_cast<int>(i);  // back up: on the folder just left
  scroll_to_highlight_ = highlight_ >= 0;
}

void OpenDialog::open_file(PanelContext& ctx, const std::string& path) {
  ctx.requests.open_path = path;
  close_ = true;
}

void OpenDialog::draw_browser(PanelContext& ctx) {
  const float footer = ImGui::GetFrameHeightWithSpacing();
  if (ImGui::BeginChild("##browser", ImVec2(0, -footer), true)) {
    if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.35f, 1), "%s", error_.c_str());
    int clicked = -1;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      const auto& [name, dir] = entries_[i];
      char label[600];
      std::snprintf(label, sizeof label, "%s%s", name.c_str(), dir ? "/" : "");
      const bool highlighted = static_cast<int>(i) == highlight_;
      if (ImGui::Selectable(label, highlighted, ImGuiSelectableFlags_AllowDoubleClick))
        clicked = static_cast<int>(i);
      if (highlighted && scroll_to_highlight_) {
        ImGui::SetScrollHereY(0.5f);
        scroll_to_highlight_ = false;
      }
    }
    if (entries_.empty() && error_.empty()) ImGui::TextDisabled("no folders or .bvh files here");
    if (clicked >= 0) {
      // A click on a folder opens it; on a file it picks it (a double click opens it).
      highlight_ = clicked;
      const auto& [name, dir] = entries_[static_cast<std::size_t>(clicked)];
      if (dir || ImGui::IsMouseDoubleClicked(0)) {
        activate(ctx, static_cast<std::size_t>(clicked));
      } else {
        const std::string full = (std::filesystem::path(dir_) / name).string();
        std::snprintf(path_buffer_, sizeof path_buffer_, "%s", full.c_str());
      }
    }
  }
  ImGui::EndChild();
}

}  // namespace mocap::viewer
