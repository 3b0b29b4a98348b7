#pragma once
#include "viewer/panels/panel.h"

namespace mocap::viewer {

// Connection: host, port, protocol, connect; live state, network and sensor health;
// recording.
class ConnectionPanel {
 public:
  void draw(PanelContext& ctx);

 private:
  void draw_live_state(const ConnectionView& c);
  void draw_network_health(const ConnectionView& c);
  void draw_sensor_flags(const ConnectionView& c);
  void draw_record_bar(PanelContext& ctx);
  void draw_endpoint(PanelContext& ctx);
  void draw_recording_details(PanelContext& ctx);
  void draw_last_take(PanelContext& ctx);

  char host_buffer_[128] = "127.0.0.1";
  int port_value_ = 7001;
  char record_buffer_[256] = "";  // empty: a new timestamped take in the takes folder
  char takes_buffer_[256] = "";   // the takes folder, while the user edits it
  bool takes_editing_ = false;
  bool fields_loaded_ = false;
};

}  // namespace mocap::viewer
