// The main menu bar (File, View), its dialogs, the error popup and the loading window.
#pragma once
#include <string>

#include "viewer/dialogs/export_dialog.h"
#include "viewer/dialogs/open_dialog.h"
#include "viewer/panels/panel.h"

namespace mocap::viewer {

// A progress window over everything, never modal (the view keeps going on): what runs, a bar,
// Cancel and an optional status line under them; true when Cancel was clicked.
bool progress_window(const char* id, float y_fraction, float width, const std::string& what,
                     float progress, const char* status);

class FileMenu {
 public:
  void draw_menu_bar(PanelContext& ctx);
  void draw_popups(PanelContext& ctx);
  void request_open() { open_.request(); }
  OpenDialog& open_dialog() { return open_; }
  const OpenDialog& open_dialog() const { return open_; }

 private:
  void draw_error(PanelContext& ctx);
  void draw_cut_short(PanelContext& ctx);
  static void draw_loading(PanelContext& ctx);
  void draw_export_progress(PanelContext& ctx);

  OpenDialog open_;
  ExportDialog export_;
  int shown_error_serial_ = 0;
  int shown_cut_short_serial_ = 0;
  int shown_export_error_serial_ = 0;
};

}  // namespace mocap::viewer
