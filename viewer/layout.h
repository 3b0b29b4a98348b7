// The docked screen layout, worked out every frame from the window size and the open panels
// (ImGui 1.86 has no docking): a left column (Connection over Settings), a right column
// (Help over the bone table), a bottom strip (curves over the timeline) under the view and
// the right column, the status line along the bottom. The 3D view is exactly the area no
// panel covers. The user drags the splitters between them and collapses the columns and
// the strip; those
// sizes persist in imgui.ini and are clamped to the window every frame, so a layout saved
// in a large window still fits a small one.
#pragma once
#include <algorithm>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "viewer/viewer_types.h"

namespace mocap::viewer {

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
  bool empty() const { return w <= 0 || h <= 0; }
};

// The sizes the user chose (negative: the default for the window size).
struct DockSizes {
  float left = -1, right = -1, bottom = -1;  // column widths, the curves' height
  float left_split = 0.55f;                  // Connection's share of the left column
  bool left_collapsed = false, right_collapsed = false;
  bool bottom_collapsed = false;  // the strip (curves and timeline) folded to its splitter
};

class ScreenLayout {
 public:
  static constexpr float kSplitter = 8.0f;  // thickness of a splitter (and a collapsed column)
  // The timeline's second row (speed ... in/out) in one line needs this much width.
  static constexpr float kTimelineOneRowWidth = 860.0f;

  // Needs a current ImGui frame (the heights follow the font and the style).
  // `curve_plots`: how many plots the curves panel shows (the strip's default height grows
  // with them).
  void update(glm::ivec2 display, const PanelSet& panels, int curve_plots = 1);
  // The splitters and collapse buttons, as small ImGui windows in the gaps; dragging one
  // changes sizes() for the next frame.
  void draw_splitters();
  // Registers the [Layout][Dock] section of imgui.ini (before the first frame).
  void register_ini_handler();

  float menu_height() const { return menu_h_; }
  float status_line_height() const { return status_h_; }
  float timeline_height() const { return timeline_h_; }
  // Where each docked panel goes (empty when closed).
  Rect connection, settings, help, bones, curves, timeline, status;
  // The 3D view in display coordinates: x, y, w, h (origin top-left).
  const glm::vec4& view_rect() const { return view_rect_; }
  float view_aspect() const { return view_rect_.z / std::max(view_rect_.w, 1.0f); }
  bool in_view(glm::vec2 p) const {
    return p.x >= view_rect_.x && p.y >= view_rect_.y && p.x <= view_rect_.x + view_rect_.z &&
           p.y <= view_rect_.y + view_rect_.w;
  }
  DockSizes& sizes() { return sizes_; }
  const DockSizes& sizes() const { return sizes_; }

 private:
  void place_left(float top, float bottom);
  void place_right(float top, float bottom);
  float place_bottom(float x0, float bottom);  // returns the strip's top

  DockSizes sizes_;
  glm::vec2 display_{0, 0};
  PanelSet panels_;
  float menu_h_ = 0.0f, status_h_ = 0.0f, timeline_h_ = 0.0f;
  float left_w_ = 0, right_w_ = 0, curves_h_ = 0;  // this frame's, clamped
  bool has_left_ = false, has_right_ = false, has_bottom_ = false;
  Rect left_splitter_, right_splitter_, bottom_splitter_, inner_splitter_;
  glm::vec4 view_rect_{0.0f, 0.0f, 1.0f, 1.0f};
};

// Begins a docked panel window at `r` (ImGui::Begin; the caller calls ImGui::End).
bool begin_docked(const char* name, bool* open, const Rect& r, int extra_flags = 0);

}  // namespace mocap::viewer
