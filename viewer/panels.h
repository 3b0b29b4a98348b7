// The ImGui panels, each a small class that owns its state and draws itself from a
// PanelContext. The Viewer holds one of each and calls them in a fixed order.
#pragma once
#include <imgui.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stream/analysis/angle_history.h"
#include "viewer/panel.h"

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

  char host_buffer_[128] = "127.0.0.1";
  int port_value_ = 7001;
  char record_buffer_[256] = "recording.bvh";
  bool fields_loaded_ = false;
};

// Settings: rotation order, skeleton variant, units, labels, camera, avatars, panels.
class SettingsPanel {
 public:
  void draw(PanelContext& ctx);

 private:
  void draw_camera_settings(PanelContext& ctx);
  void draw_avatar_settings(PanelContext& ctx);
};

// The bone table: every bone of the selected avatar with its IDs and its values as received,
// filtered, sortable by any column, scrolled to the selection.
class BoneTable {
 public:
  BoneTable() { rows_.reserve(512); }
  void draw(PanelContext& ctx);
  void reveal_selection() { scroll_to_selection_ = true; }

  // The columns for one avatar's skeleton (worked out every frame without allocating).
  struct Shape {
    bool one_order = false;  // every joint rotates in one order: named rotation columns
    char rotation_header[3][16] = {};
    bool any_position = false;
    bool health = false;  // live data: a health column beside the sensor ID
    int first_value = 5;  // the first rotation column
    int columns = 8;
    bool metres = false;
  };

 private:
  void collect_rows(const Avatar& av);
  void sort_rows(const Avatar& av, const Shape& shape);
  void draw_rows(PanelContext& ctx, const Avatar& av, int avatar_index, const Shape& shape);

  ImGuiTextFilter filter_;
  std::vector<int> rows_;  // display order: row indices (sorted)
  bool scroll_to_selection_ = false;
};

// The status line along the bottom: source, frame, timing, camera, labels, selection.
class StatusLine {
 public:
  static void draw(PanelContext& ctx);
};

// The live banner inside the 3D view (viewer/live_banner.cpp).
class LiveBanner {
 public:
  static void draw(PanelContext& ctx);
};

// The key and mouse reference (F1).
class HelpPanel {
 public:
  static void draw(PanelContext& ctx);
};

// The timeline of file playback, docked under the 3D view.
class TimelinePanel {
 public:
  void draw(PanelContext& ctx);

 private:
  void draw_transport(PanelContext& ctx);
  void draw_options(PanelContext& ctx);
  int in_edit_ = 0, out_edit_ = 0;
};

// The curves of the selected bone's rotation angles (the clip, or live history).
class CurvesPanel {
 public:
  void draw(PanelContext& ctx);

 private:
  void draw_header(PanelContext& ctx, const Joint& j, int joint, bool playback, int& count);
  void draw_trail_choice(PanelContext& ctx, int joint);
  void draw_plot(PanelContext& ctx, const ClipCurves* cc, bool live_ok, int count);
  // The selected bone over the clip, extracted when the selection changes.
  std::optional<ClipCurves> clip_curves_;
  const Clip* curves_clip_ = nullptr;
  std::size_t curves_frames_ = 0;
  int curves_joint_ = -1;
};

// File > Open: a path field and a small folder browser.
class OpenDialog {
 public:
  void request() { requested_ = true; }
  void draw(PanelContext& ctx);

 private:
  void refresh();
  void draw_browser(PanelContext& ctx);

  bool requested_ = false;
  char path_buffer_[1024] = "";
  std::string dir_;
  std::vector<std::pair<std::string, bool>> entries_;  // name, is a directory
  std::string error_;
};

// File > Export: a screenshot or a CSV table.
class ExportDialog {
 public:
  void request(int kind, bool positions);
  void draw(PanelContext& ctx);

 private:
  bool requested_ = false;
  int kind_ = 0;  // 0: screenshot, 1: CSV
  char screenshot_buffer_[1024] = "mocap-viewer.png";
  char csv_buffer_[1024] = "angles.csv";
  bool whole_clip_ = true, positions_ = false;
};

// The main menu bar (File, View), its dialogs, the error popup and the loading window.
class FileMenu {
 public:
  void draw_menu_bar(PanelContext& ctx);
  void draw_popups(PanelContext& ctx);
  void request_open() { open_.request(); }

 private:
  void draw_error(PanelContext& ctx);
  static void draw_loading(PanelContext& ctx);

  OpenDialog open_;
  ExportDialog export_;
  int shown_error_serial_ = 0;
};

}  // namespace mocap::viewer
