// The ImGui panels, each a small class that owns its state and draws itself from a
// PanelContext. The Viewer holds one of each and calls them in a fixed order.
#pragma once
#include <imgui.h>

#include <cstdint>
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
  char record_buffer_[256] = "";  // empty: a new timestamped take in the takes folder
  char takes_buffer_[256] = "";   // the takes folder, while the user edits it
  bool takes_editing_ = false;
  bool fields_loaded_ = false;
};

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

// The bone table: every bone of the selected avatar with its values as received (live) or
// as in the file (the frame the clock stands on), in fixed point at the chosen precision;
// filtered, sortable by any column, scrolled to the selection. A Neuron skeleton shows its
// bone IDs, short names and sensors; a generic one only its full names (elided in the
// middle, with a tooltip, when the panel is too narrow).
class BoneTable {
 public:
  BoneTable() { rows_.reserve(512); }
  void draw(PanelContext& ctx);
  void reveal_selection() { scroll_to_selection_ = true; }

  enum class Column : std::uint8_t { Row, Id, Name, Short, Sensor, Health, Rotation, Position };
  static constexpr int kMaxColumns = 12;
  // The columns for one avatar's skeleton (worked out every frame without allocating).
  struct Shape {
    bool neuron = true;      // bone IDs, short names, sensor IDs
    bool one_order = false;  // every joint rotates in one order: named rotation columns
    char rotation_header[3][16] = {};
    char position_header[3][24] = {};
    bool any_position = false;
    bool health = false;  // live data: a health column beside the sensor ID
    int columns = 0;
    Column kind[kMaxColumns] = {};
    int axis[kMaxColumns] = {};  // rotation / position columns: which of the three
    int rotation_decimals = 2, position_decimals = 2;
    float position_factor = 1.0f;  // data units -> the units shown
  };

 private:
  void collect_rows(const Avatar& av);
  void sort_rows(const Avatar& av, const Shape& shape);
  void draw_rows(PanelContext& ctx, const Avatar& av, int avatar_index, const Shape& shape);
  void setup_columns(const Avatar& av, const Shape& shape, float room);

  ImGuiTextFilter filter_;
  std::vector<int> rows_;  // display order: row indices (sorted)
  bool scroll_to_selection_ = false;
  float name_width_ = -1.0f;  // generic skeletons: the name column's width last set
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

// The curves of the selected bone's rotation angles and of every pinned bone, one plot each
// (the clip, or live history), stacked; the strip scrolls when they do not fit.
class CurvesPanel {
 public:
  void draw(PanelContext& ctx);

 private:
  struct Track {
    int avatar = 0, joint = -1;
    const AngleHistory* history = nullptr;  // live samples
    bool pinned = false;
  };
  void draw_controls(PanelContext& ctx, bool live);
  // Returns the pin checkbox's new state.
  bool draw_track(PanelContext& ctx, const Track& t, float height);
  void draw_trail_choice(PanelContext& ctx, int joint);
  void draw_plot(PanelContext& ctx, const ClipCurves* cc, const AngleHistory* hist, int count,
                 float height);
  // A bone over the clip, extracted the first time it is shown (kept until the clip changes).
  const ClipCurves* clip_curves(const Scene& scene, int joint);
  std::vector<std::pair<int, ClipCurves>> clip_cache_;
  const Clip* curves_clip_ = nullptr;
  std::size_t curves_frames_ = 0;
};

// File > Open: a path field (focused when the dialog opens) and a small folder browser,
// driven by the mouse or the keyboard: Up/Down move through the folder, Enter opens the
// highlighted entry (or the path typed: a folder opens in the browser, a file opens),
// Backspace goes to the parent folder (in the list, or from an empty path field), Esc closes.
class OpenDialog {
 public:
  void request() { requested_ = true; }
  void draw(PanelContext& ctx);
  const std::string& folder() const { return dir_; }  // the folder shown
  void set_folder(std::string dir) { dir_ = std::move(dir); }
  bool shown() const { return shown_; }         // on screen this frame
  bool typing() const { return path_active_; }  // the path field has the keyboard
  std::string highlighted() const {             // the entry the keyboard is on, or ""
    return highlight_ >= 0 && highlight_ < static_cast<int>(entries_.size())
               ? entries_[static_cast<std::size_t>(highlight_)].first
               : std::string();
  }

 private:
  void refresh();
  void draw_browser(PanelContext& ctx);
  void handle_keys(PanelContext& ctx, bool path_was_empty, bool submitted);
  void submit_typed(PanelContext& ctx);  // Enter in the path field, or the Open button
  void activate(PanelContext& ctx, std::size_t entry);  // a folder opens, a file is asked for
  void go_to(std::string dir, const std::string& highlight_name = {});
  void open_file(PanelContext& ctx, const std::string& path);

  bool requested_ = false;
  char path_buffer_[1024] = "";
  std::string dir_;
  std::vector<std::pair<std::string, bool>> entries_;  // name, is a directory
  std::string error_;
  int highlight_ = -1;        // the entry the keyboard is on, -1: none
  bool focus_path_ = false;   // put the keyboard in the path field next frame
  bool path_active_ = false;  // the path field has the keyboard
  bool scroll_to_highlight_ = false;
  bool close_ = false;
  bool shown_ = false;
};

// File > Export: a screenshot, a CSV table, a clip (MP4, GIF, WebM) or a contact sheet of
// the open take with the view as it is.
class ExportDialog {
 public:
  enum Kind : int { kScreenshot = 0, kCsv = 1, kClip = 2, kSheet = 3 };
  void request(int kind, bool positions);
  void draw(PanelContext& ctx);

 private:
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

// A progress window over everything, never modal (the view keeps going on): what runs, a bar,
// Cancel and an optional status line under them; true when Cancel was clicked.
bool progress_window(const char* id, float y_fraction, float width, const std::string& what,
                     float progress, const char* status);

// The main menu bar (File, View), its dialogs, the error popup and the loading window.
class FileMenu {
 public:
  void draw_menu_bar(PanelContext& ctx);
  void draw_popups(PanelContext& ctx);
  void request_open() { open_.request(); }
  OpenDialog& open_dialog() { return open_; }
  const OpenDialog& open_dialog() const { return open_; }

 private:
  void draw_error(PanelContext& ctx);
  void draw_cut_short(PanelContext& ctx);
  static void draw_loading(PanelContext& ctx);
  void draw_export_progress(PanelContext& ctx);

  OpenDialog open_;
  ExportDialog export_;
  int shown_error_serial_ = 0;
  int shown_cut_short_serial_ = 0;
  int shown_export_error_serial_ = 0;
};

}  // namespace mocap::viewer
