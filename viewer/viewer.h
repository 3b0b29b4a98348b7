// The viewer: one frame = input -> camera -> ImGui panels and labels -> GL -> present.
// Runs the same over any RenderBackend (window or OSMesa). The app fills the Scene and the
// ConnectionView every frame and acts on the UiRequests that come back.
#pragma once
#include <algorithm>
#include <filesystem>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "stream/analysis/angle_history.h"
#include "viewer/render_backend.h"
#include "viewer/scene.h"
#include "viewer/scene_renderer.h"
#include "viewer/viewer_types.h"

namespace mocap::viewer {

// CPU time of the render thread per frame, in milliseconds.
struct FrameTimings {
  double scene_ms = 0;    // camera, instance lists (build)
  double ui_ms = 0;       // ImGui NewFrame .. Render: panels, table, labels
  double gl_ms = 0;       // GL submission: SceneRenderer::draw + ImGui_ImplOpenGL3_RenderDrawData
  double present_ms = 0;  // swap / glFinish: waiting for the GPU (llvmpipe)
  double total_ms = 0;
  double own_cpu_ms() const { return scene_ms + ui_ms; }  // ours, outside the GL driver
};

class Viewer {
 public:
  Viewer(RenderBackend& backend, ViewerSettings settings);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  bool init(std::string& error);
  // Draws one frame. `delta_seconds` is the time since the previous frame (the status line
  // shows it; deterministic settings ignore it and show a fixed clock).
  const UiRequests& frame(Scene& scene, const ConnectionView& connection, float delta_seconds);
  // Only the clear + present, for a baseline in benchmarks.
  void empty_frame();

  // The default framebuffer as RGBA rows, top row first.
  void read_pixels(std::vector<unsigned char>& rgba, glm::ivec2& size) const;

  ViewerSettings& settings() { return settings_; }
  OrbitCamera& camera() { return camera_; }
  const FrameTimings& timings() const { return timings_; }
  const SceneRenderer& renderer() const { return renderer_; }
  SceneRenderer& renderer() { return renderer_; }
  void apply_camera_preset(CameraPreset preset, const Scene& scene);
  void frame_all(const Scene& scene);
  // The 3D view's rectangle (display coordinates: x, y, w, h) and its view-projection.
  const glm::vec4& view_rect() const { return view_rect_; }
  glm::mat4 view_projection() const;
  // Where a display point falls on screen, and what solid is under it (the last frame's).
  glm::vec2 project(const glm::vec3& world) const;
  std::optional<SolidOwner> pick_at(glm::vec2 display_point) const;
  // Selects a joint and scrolls the bone table to it.
  void select(Scene& scene, int avatar, int joint);
  // Writes the next frame (as shown, panels included) to a PNG through write_png, before it
  // is presented (File > Export > Screenshot, F12). The outcome is in last_message().
  void request_screenshot(std::string path) { pending_screenshot_ = std::move(path); }
  const std::string& last_message() const { return message_; }

 private:
  void handle_input(Scene& scene);
  void draw_connection_panel(const ConnectionView& connection);
  void draw_settings_panel(Scene& scene);
  // viewer/panel_live.cpp: the live parts of the connection panel, the avatar settings.
  void draw_live_state(const ConnectionView& connection);
  void draw_network_health(const ConnectionView& connection);
  void draw_sensor_flags(const ConnectionView& connection);
  void draw_recording_details(const ConnectionView& connection);
  void draw_avatar_settings(Scene& scene);
  void draw_bone_table(Scene& scene);
  void draw_status_line(const Scene& scene);
  void draw_help_panel();
  // Workflow panels (viewer/panel_*.cpp).
  void draw_main_menu(const Scene& scene);
  void draw_file_popups(const Scene& scene);
  void draw_timeline_panel(const Scene& scene);
  void draw_curves_panel(const Scene& scene);
  void refresh_browser();
  float menu_height() const;
  float timeline_height() const;
  float top_margin() const { return menu_height() + 8.0f; }
  void handle_playback_keys(const Scene& scene);
  void capture_screenshot();
  void draw_labels(const Scene& scene, const glm::mat4& view_proj);
  void frame_hand(const Scene& scene, Side side);
  void update_follow(const Scene& scene);
  void update_view_rect();
  float view_aspect() const;
  static float bone_table_width(float display_width) {
    return std::min(720.0f, display_width * 0.56f);
  }
  static float side_panel_width(float display_width) {
    return std::min(370.0f, display_width * 0.45f);
  }
  static float status_line_height();

  RenderBackend& backend_;
  ViewerSettings settings_;
  OrbitCamera camera_;
  SceneRenderer renderer_;
  UiRequests requests_;
  FrameTimings timings_;
  ImGuiContext* imgui_ = nullptr;
  bool initialised_ = false;
  bool camera_pending_ = true;  // apply settings_.camera on the first frame with a scene
  glm::vec3 follow_offset_{0.0f};
  bool follow_active_ = false;
  float smoothed_dt_ = 1.0f / 60.0f;
  std::uint64_t frame_number_ = 0;
  glm::vec4 view_rect_{0.0f, 0.0f, 1.0f, 1.0f};  // 3D view in display coordinates: x, y, w, h

  // Connection panel edit buffers.
  char host_buffer_[128] = "127.0.0.1";
  int port_value_ = 7001;
  bool port_edited_ = false;
  char record_buffer_[256] = "recording.bvh";
  bool connection_fields_loaded_ = false;

  // Bone table.
  ImGuiTextFilter filter_;
  std::vector<int> table_rows_;  // display order: row indices (sorted)
  bool scroll_to_selection_ = false;

  // Label placement, reused every frame.
  struct LabelItem {
    ImVec2 anchor;
    const char* text;
    ImU32 colour;
    int priority;  // lower first
    bool dim;
    int order;  // submission order, the tie-break of the sort
  };
  std::vector<LabelItem> label_items_;
  std::vector<ImVec4> placed_rects_;  // x0, y0, x1, y1

  // File menu: Open dialog (path field + a small browser), export paths, messages.
  char open_buffer_[1024] = "";
  std::string browse_dir_;
  std::vector<std::pair<std::string, bool>> browse_entries_;  // name, is a directory
  std::string browse_error_;
  bool open_dialog_requested_ = false, export_dialog_requested_ = false;
  int export_kind_ = 0;  // 0: screenshot, 1: CSV
  char screenshot_buffer_[1024] = "mocap-viewer.png";
  char csv_buffer_[1024] = "angles.csv";
  bool csv_whole_clip_ = true, csv_positions_ = false;
  int shown_error_serial_ = 0;
  std::string pending_screenshot_;
  std::string message_;
  int screenshot_count_ = 0;
  // Curves panel: the selected bone over the clip, extracted when the selection changes.
  std::optional<ClipCurves> clip_curves_;
  const Clip* curves_clip_ = nullptr;
  std::size_t curves_frames_ = 0;
  int curves_joint_ = -1;
  // Timeline: in/out edit fields.
  int in_edit_ = 0, out_edit_ = 0;
};

// The panels' window flags: saved in imgui.ini only when the settings name one (window mode).
inline ImGuiWindowFlags panel_window_flags(const ViewerSettings& settings) {
  return settings.imgui_ini.empty() ? ImGuiWindowFlags_NoSavedSettings : ImGuiWindowFlags_None;
}

// Writes RGBA rows (top row first) as a PNG. False and `error` on failure.
bool write_png(const std::filesystem::path& path, const std::vector<unsigned char>& rgba,
               glm::ivec2 size, std::string& error);

}  // namespace mocap::viewer
