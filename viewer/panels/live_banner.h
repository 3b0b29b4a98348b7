// The live banner inside the 3D view (viewer/panels/live_banner.cpp).
#pragma once
#include "viewer/panels/panel.h"

namespace mocap::viewer {

class LiveBanner {
 public:
  static void draw(PanelContext& ctx);
};

}  // namespace mocap::viewer
