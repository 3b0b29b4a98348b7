#pragma once
#include "viewer/panels/panel.h"

namespace mocap::viewer {

// The key and mouse reference (F1).
class HelpPanel {
 public:
  static void draw(PanelContext& ctx);
};

}  // namespace mocap::viewer
