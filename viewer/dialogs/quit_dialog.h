// Quitting during a take asks first (Q, File > Quit, closing the window): stop the take and
// quit, or keep recording. Without a take the program quits at once.
#pragma once
#include "viewer/panels/panel.h"

namespace mocap::viewer {

class QuitDialog {
 public:
  // `asked`: something asked to quit this frame. True when the program should quit now.
  bool draw(PanelContext& ctx, bool asked);
  bool asking() const { return asking_; }
  // Where "Stop recording and quit" was drawn (screen pixels, its centre), for scripts
  // that drive the window.
  float stop_button_x() const { return stop_x_; }
  float stop_button_y() const { return stop_y_; }

 private:
  bool asking_ = false;
  float stop_x_ = -1.0f, stop_y_ = -1.0f;
};

}  // namespace mocap::viewer
