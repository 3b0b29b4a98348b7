// ScreenLayout: the bone table docks on the right, the status line and the timeline at the
// bottom, the Connection and Settings panels in a column on the left; the 3D view is what
// is left.
#include "viewer/layout.h"

#include <imgui.h>

namespace mocap::viewer {

void ScreenLayout::update(glm::ivec2 display, const PanelSet& panels) {
  menu_h_ = panels.menu ? ImGui::GetFrameHeight() : 0.0f;
  status_h_ = ImGui::GetFrameHeight() + 8.0f;
  timeline_h_ =
      ImGui::GetFrameHeightWithSpacing() * 2.0f + ImGui::GetStyle().WindowPadding.y * 2.0f;
  float w = static_cast<float>(display.x), h = static_cast<float>(display.y);
  // A floating panel over the skeleton hides what the operator came to see. When the bone
  // table is open too and the window is narrow, a left column would leave the view a
  // sliver: then the left panels float over it instead.
  const float display_w = w;
  if (panels.bones) w -= bone_table_width(w) + 16.0f;
  float left = panels.connection || panels.settings ? side_panel_width(display_w) + 16.0f : 0.0f;
  if (w - left < 0.4f * display_w) left = 0.0f;
  w -= left;
  if (panels.status) h -= status_h_;
  if (panels.timeline) h -= timeline_h_;
  h -= menu_h_;
  view_rect_ = glm::vec4(left, menu_h_, std::max(w, 16.0f), std::max(h, 16.0f));
}

}  // namespace mocap::viewer
