#pragma once
#include "viewer/panels/panel.h"

namespace mocap::viewer {

// The timeline of file playback, docked under the 3D view.
class TimelinePanel {
 public:
  void draw(PanelContext& ctx);

 private:
  void draw_transport(PanelContext& ctx);
  void draw_options(PanelContext& ctx);
  int in_edit_ = 0, out_edit_ = 0;
};

}  // namespace mocap::viewer
