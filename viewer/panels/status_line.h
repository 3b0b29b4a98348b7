// The status line along the bottom: source, frame, timing, camera, labels, selection.
#pragma once
#include "viewer/panels/panel.h"

namespace mocap::viewer {

class StatusLine {
 public:
  static void draw(PanelContext& ctx);
};

}  // namespace mocap::viewer
