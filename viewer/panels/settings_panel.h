#pragma once
#include "viewer/panels/panel.h"

namespace mocap::viewer {

// Settings: rotation order and skeleton variant (Neuron data) or file units (a generic
// file), units and decimals, labels, camera, avatars, panels.
class SettingsPanel {
 public:
  void draw(PanelContext& ctx);

 private:
  void draw_stream_settings(PanelContext& ctx);
  void draw_file_units(PanelContext& ctx);
  void draw_camera_settings(PanelContext& ctx);
  void draw_avatar_settings(PanelContext& ctx);
};

}  // namespace mocap::viewer
