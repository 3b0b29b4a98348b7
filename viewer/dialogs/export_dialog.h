// File > Export: a screenshot, a CSV table, a clip (MP4, GIF, WebM) or a contact sheet of
// the open take with the view as it is.
#pragma once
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
  bool requested_ = false;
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
