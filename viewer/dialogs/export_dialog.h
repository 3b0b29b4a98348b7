// File > Export: a screenshot, a CSV table, a clip (MP4, GIF, WebM) or a contact sheet of
// the open take with the view as it is.
#pragma once
#include <string>

#include "viewer/panels/panel.h"

namespace mocap::viewer {

class ExportDialog {
 public:
  enum Kind : int { kScreenshot = 0, kCsv = 1, kClip = 2, kSheet = 3 };
  void request(int kind, bool positions);
  void draw(PanelContext& ctx);

 private:
  void draw_kind_choice(const Scene& scene);
  void draw_clip_options(PanelContext& ctx);
  // The default paths: beside the open take, after its name (once per take; edits stay).
  void name_after_take(const std::string& take);
  // The path the Export button writes to (the kind chosen).
  const char* target() const;
  void submit(PanelContext& ctx);
  bool requested_ = false;
  std::string named_after_;  // the take the default paths were made from
  int kind_ = kScreenshot;
  char screenshot_buffer_[1024] = "mocap-viewer.png";
  char csv_buffer_[1024] = "angles.csv";
  char clip_buffer_[1024] = "take.mp4";
  char sheet_buffer_[1024] = "sheet.png";
  bool whole_clip_ = true, positions_ = false;
  bool clip_panels_ = false;
  int clip_fps_ = 0;  // 0: the take's rate
  int sheet_count_ = 12;
  int clip_size_[2] = {0, 0};  // 0: the window's size
};

}  // namespace mocap::viewer
