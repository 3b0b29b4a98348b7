// Where things go on the screen, worked out once per frame from the display size and the
// open panels: the 3D view's rectangle and the docked panels' sizes.
#pragma once
#include <algorithm>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "viewer/viewer_types.h"

namespace mocap::viewer {

class ScreenLayout {
 public:
  // Needs a current ImGui frame (the heights follow the font and the style).
  void update(glm::ivec2 display, const PanelSet& panels);

  float menu_height() const { return menu_h_; }
  float top_margin() const { return menu_h_ + 8.0f; }
  float status_line_height() const { return status_h_; }
  float timeline_height() const { return timeline_h_; }
  static float bone_table_width(float display_width) {
    return std::min(720.0f, display_width * 0.56f);
  }
  static float side_panel_width(float display_width) {
    return std::min(370.0f, display_width * 0.45f);
  }
  // The 3D view in display coordinates: x, y, w, h (origin top-left).
  const glm::vec4& view_rect() const { return view_rect_; }
  float view_aspect() const { return view_rect_.z / std::max(view_rect_.w, 1.0f); }
  bool in_view(glm::vec2 p) const {
    return p.x >= view_rect_.x && p.y >= view_rect_.y && p.x <= view_rect_.x + view_rect_.z &&
           p.y <= view_rect_.y + view_rect_.w;
  }

 private:
  float menu_h_ = 0.0f, status_h_ = 0.0f, timeline_h_ = 0.0f;
  glm::vec4 view_rect_{0.0f, 0.0f, 1.0f, 1.0f};
};

}  // namespace mocap::viewer
