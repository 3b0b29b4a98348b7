// File > Open: a path field (focused when the dialog opens) and a small folder browser,
// driven by the mouse or the keyboard: Up/Down move through the folder, Enter opens the
// highlighted entry (or the path typed: a folder opens in the browser, a file opens),
// Backspace goes to the parent folder (in the list, or from an empty path field), Esc closes.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "viewer/panels/panel.h"

namespace mocap::viewer {

class OpenDialog {
 public:
  void request() { requested_ = true; }
  void draw(PanelContext& ctx);
  const std::string& folder() const { return dir_; }  // the folder shown
  void set_folder(std::string dir) { dir_ = std::move(dir); }
  bool shown() const { return shown_; }         // on screen this frame
  bool typing() const { return path_active_; }  // the path field has the keyboard
  std::string highlighted() const {             // the entry the keyboard is on, or ""
    return highlight_ >= 0 && highlight_ < static_cast<int>(entries_.size())
               ? entries_[static_cast<std::size_t>(highlight_)].first
               : std::string();
  }

 private:
  void refresh();
  void draw_browser(PanelContext& ctx);
  void handle_keys(PanelContext& ctx, bool path_was_empty, bool submitted);
  void submit_typed(PanelContext& ctx);  // Enter in the path field, or the Open button
  void activate(PanelContext& ctx, std::size_t entry);  // a folder opens, a file is asked for
  void go_to(std::string dir, const std::string& highlight_name = {});
  void open_file(PanelContext& ctx, const std::string& path);

  bool requested_ = false;
  char path_buffer_[1024] = "";
  std::string dir_;
  std::vector<std::pair<std::string, bool>> entries_;  // name, is a directory
  std::string error_;
  int highlight_ = -1;        // the entry the keyboard is on, -1: none
  bool focus_path_ = false;   // put the keyboard in the path field next frame
  bool path_active_ = false;  // the path field has the keyboard
  bool scroll_to_highlight_ = false;
  bool close_ = false;
  bool shown_ = false;
};

}  // namespace mocap::viewer
