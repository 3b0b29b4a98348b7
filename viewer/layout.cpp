// ScreenLayout: the columns and the strip, clamped to the window; the splitters; imgui.ini.
#include "viewer/layout.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <cmath>
#include <cstdio>
#include <cstring>

namespace mocap::viewer {
namespace {

constexpr float kGap = ScreenLayout::kSplitter;

float clamp_size(float wanted, float fallback, float lo, float hi) {
  const float v = wanted > 0 ? wanted : fallback;
  return std::clamp(v, lo, std::max(lo, hi));
}

}  // namespace

void ScreenLayout::update(glm::ivec2 display, const PanelSet& panels, int curve_plots) {
  display_ = glm::vec2(display);
  panels_ = panels;
  const float W = display_.x, H = display_.y;
  menu_h_ = panels.menu ? ImGui::GetFrameHeight() : 0.0f;
  status_h_ = ImGui::GetFrameHeight() + 8.0f;
  has_left_ = panels.connection || panels.settings;
  has_right_ = panels.bones || panels.help;
  has_bottom_ = panels.timeline || panels.curves;
  // Column widths: the user's, else a share of the window; never so wide that the view
  // gets less than 40 % of the width.
  left_w_ = !has_left_ ? 0.0f
            : sizes_.left_collapsed
                ? 0.0f
                : clamp_size(sizes_.left, std::clamp(0.235f * W, 240.0f, 380.0f), 160.0f, 0.3f * W);
  right_w_ =
      !has_right_ ? 0.0f
      : sizes_.right_collapsed
          ? 0.0f
          : clamp_size(sizes_.right, std::clamp((has_left_ ? 0.25f : 0.4f) * W, 260.0f, 620.0f),
                       180.0f, 0.45f * W);
  // Whole pixels, so the view's rectangle is whole pixels too.
  left_w_ = std::floor(left_w_);
  right_w_ = std::floor(right_w_);
  const float left_end = has_left_ ? left_w_ + kGap : 0.0f;
  // The timeline's options row wraps onto a third row in a strip narrower than it.
  const float timeline_rows = W - left_end >= kTimelineOneRowWidth ? 2.0f : 3.0f;
  timeline_h_ =
      ImGui::GetFrameHeightWithSpacing() * timeline_rows + ImGui::GetStyle().WindowPadding.y * 2.0f;
  const float min_view = std::max(120.0f, 0.3f * W);
  const float spare = W - left_end - (has_right_ ? right_w_ + kGap : 0.0f) - min_view;
  if (spare < 0) right_w_ = std::max(0.0f, right_w_ + spare);
  // Each plot beyond the first adds a readable height (the user's own size stays).
  const float plots_h = std::clamp(0.16f * H, 110.0f, 260.0f) +
                        static_cast<float>(std::clamp(curve_plots, 1, 4) - 1) * 80.0f;
  curves_h_ = panels.curves ? clamp_size(sizes_.bottom, plots_h, 60.0f, 0.35f * H) : 0.0f;
  curves_h_ = std::floor(curves_h_);
  const float top = menu_h_;
  const float bottom = H - (panels.status ? status_h_ : 0.0f);
  status = panels.status ? Rect{0, bottom, W, status_h_} : Rect{};
  place_left(top, bottom);
  const float strip_top = place_bottom(left_end, bottom);
  place_right(top, strip_top);
  const float right_start = has_right_ ? W - right_w_ - kGap : W;
  view_rect_ = glm::vec4(left_end, top, std::max(right_start - left_end, 16.0f),
                         std::max(strip_top - top, 16.0f));
}

void ScreenLayout::place_left(float top, float bottom) {
  connection = settings = Rect{};
  left_splitter_ = inner_splitter_ = Rect{};
  if (!has_left_) return;
  left_splitter_ = Rect{left_w_, top, kGap, bottom - top};
  if (sizes_.left_collapsed) return;
  const float h = bottom - top;
  if (panels_.connection && panels_.settings) {
    const float split = std::clamp(sizes_.left_split, 0.15f, 0.85f);
    const float ch = std::floor(h * split);
    connection = Rect{0, top, left_w_, ch};
    inner_splitter_ = Rect{0, top + ch, left_w_, kGap};
    settings = Rect{0, top + ch + kGap, left_w_, h - ch - kGap};
  } else if (panels_.connection) {
    connection = Rect{0, top, left_w_, h};
  } else {
    settings = Rect{0, top, left_w_, h};
  }
}

void ScreenLayout::place_right(float top, float bottom) {
  help = bones = Rect{};
  right_splitter_ = Rect{};
  if (!has_right_) return;
  const float x = display_.x - right_w_;
  right_splitter_ = Rect{x - kGap, top, kGap, bottom - top};
  if (sizes_.right_collapsed) return;
  const float h = bottom - top;
  if (panels_.help && panels_.bones) {
    const float hh = std::floor(std::min(h * 0.5f, 400.0f));
    help = Rect{x, top, right_w_, hh};
    bones = Rect{x, top + hh, right_w_, h - hh};
  } else if (panels_.help) {
    help = Rect{x, top, right_w_, h};
  } else {
    bones = Rect{x, top, right_w_, h};
  }
}

float ScreenLayout::place_bottom(float x0, float bottom) {
  curves = timeline = Rect{};
  bottom_splitter_ = Rect{};
  if (!has_bottom_) return bottom;
  const float w = display_.x - x0;
  // Always a splitter above the strip: it carries the collapse button, and drags the
  // curves' height when they are open.
  if (sizes_.bottom_collapsed) {
    bottom_splitter_ = Rect{x0, bottom - kGap, w, kGap};
    return bottom - kGap;
  }
  float y = bottom;
  if (panels_.timeline) {
    y -= timeline_h_;
    timeline = Rect{x0, y, w, timeline_h_};
  }
  if (panels_.curves) {
    y -= curves_h_;
    curves = Rect{x0, y, w, curves_h_};
  }
  bottom_splitter_ = Rect{x0, y - kGap, w, kGap};
  return y - kGap;
}

bool begin_docked(const char* name, bool* open, const Rect& r, int extra_flags) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus | extra_flags;
  return ImGui::Begin(name, open, flags);
}

namespace {

// One splitter: a thin window in the gap, dragged along `axis` (0: x, 1: y); returns the
// drag distance this frame. A collapse button at its start (`arrow` >= 0: ImGuiDir) is
// reported in `clicked`.
float splitter(const char* id, const Rect& r, int axis, int arrow, bool& clicked) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                 ImGuiWindowFlags_NoScrollbar;
  float moved = 0.0f;
  clicked = false;
  if (ImGui::Begin(id, nullptr, flags)) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    // The collapse button sits at the splitter's start: its top (a column's splitter) or
    // its left end (the strip's).
    const float button = arrow >= 0 ? 28.0f : 0.0f;
    if (arrow >= 0) {
      const ImVec2 bs = axis == 0 ? ImVec2(r.w, button) : ImVec2(button, r.h);
      clicked = ImGui::InvisibleButton("##collapse", bs);
      const bool hot = ImGui::IsItemHovered();
      const ImVec2 c(r.x + bs.x * 0.5f, r.y + bs.y * 0.5f);
      dl->AddRectFilled(ImVec2(r.x, r.y), ImVec2(r.x + bs.x, r.y + bs.y),
                        hot ? IM_COL32(90, 110, 140, 255) : IM_COL32(60, 66, 78, 255), 2.0f);
      const float a = 3.0f;
      const ImU32 white = IM_COL32(220, 220, 220, 255);
      if (axis == 0) {
        const float d = arrow == ImGuiDir_Left ? -a : a;
        dl->AddTriangleFilled(ImVec2(c.x + d, c.y), ImVec2(c.x - d, c.y - a - 1),
                              ImVec2(c.x - d, c.y + a + 1), white);
      } else {
        const float d = arrow == ImGuiDir_Up ? -a : a;
        dl->AddTriangleFilled(ImVec2(c.x, c.y + d), ImVec2(c.x - a - 1, c.y - d),
                              ImVec2(c.x + a + 1, c.y - d), white);
      }
      if (axis == 1) ImGui::SameLine(0, 0);
    }
    const ImVec2 size = axis == 0 ? ImVec2(r.w, std::max(1.0f, r.h - button))
                                  : ImVec2(std::max(1.0f, r.w - button), r.h);
    ImGui::InvisibleButton("##drag", size);
    const bool active = ImGui::IsItemActive(), hot = ImGui::IsItemHovered();
    if (active || hot)
      ImGui::SetMouseCursor(axis == 0 ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
    if (active) moved = axis == 0 ? ImGui::GetIO().MouseDelta.x : ImGui::GetIO().MouseDelta.y;
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    const ImU32 line = active || hot ? IM_COL32(120, 150, 200, 255) : IM_COL32(55, 60, 70, 255);
    if (axis == 0)
      dl->AddLine(ImVec2((lo.x + hi.x) * 0.5f, lo.y), ImVec2((lo.x + hi.x) * 0.5f, hi.y), line,
                  2.0f);
    else
      dl->AddLine(ImVec2(lo.x, (lo.y + hi.y) * 0.5f), ImVec2(hi.x, (lo.y + hi.y) * 0.5f), line,
                  2.0f);
  }
  ImGui::End();
  ImGui::PopStyleVar(2);
  return moved;
}

}  // namespace

void ScreenLayout::draw_splitters() {
  bool clicked = false;
  if (!left_splitter_.empty()) {
    const float d = splitter("##split_left", left_splitter_, 0,
                             sizes_.left_collapsed ? ImGuiDir_Right : ImGuiDir_Left, clicked);
    if (clicked) sizes_.left_collapsed = !sizes_.left_collapsed;
    if (d != 0.0f && !sizes_.left_collapsed) sizes_.left = left_w_ + d;
  }
  if (!right_splitter_.empty()) {
    const float d = splitter("##split_right", right_splitter_, 0,
                             sizes_.right_collapsed ? ImGuiDir_Left : ImGuiDir_Right, clicked);
    if (clicked) sizes_.right_collapsed = !sizes_.right_collapsed;
    if (d != 0.0f && !sizes_.right_collapsed) sizes_.right = right_w_ - d;
  }
  if (!bottom_splitter_.empty()) {
    const float d = splitter("##split_bottom", bottom_splitter_, 1,
                             sizes_.bottom_collapsed ? ImGuiDir_Up : ImGuiDir_Down, clicked);
    if (clicked) sizes_.bottom_collapsed = !sizes_.bottom_collapsed;
    if (d != 0.0f && panels_.curves && !sizes_.bottom_collapsed) sizes_.bottom = curves_h_ - d;
  }
  if (!inner_splitter_.empty()) {
    const float d = splitter("##split_inner", inner_splitter_, 1, -1, clicked);
    const float h = connection.h + settings.h + kGap;
    if (d != 0.0f && h > 0) sizes_.left_split = (connection.h + d) / h;
  }
  if (ImGui::GetIO().MouseReleased[0] && ImGui::GetCurrentContext()->SettingsHandlers.Size > 0)
    ImGui::MarkIniSettingsDirty();
}

void ScreenLayout::register_ini_handler() {
  ImGuiSettingsHandler h;
  h.TypeName = "Layout";
  h.TypeHash = ImHashStr("Layout");
  h.UserData = this;
  h.ReadOpenFn = [](ImGuiContext*, ImGuiSettingsHandler* self, const char* name) -> void* {
    return std::strcmp(name, "Dock") == 0 ? self->UserData : nullptr;
  };
  h.ReadLineFn = [](ImGuiContext*, ImGuiSettingsHandler*, void* entry, const char* line) {
    DockSizes& s = static_cast<ScreenLayout*>(entry)->sizes_;
    float f = 0;
    int i = 0;
    if (std::sscanf(line, "Left=%f", &f) == 1) s.left = f;
    if (std::sscanf(line, "Right=%f", &f) == 1) s.right = f;
    if (std::sscanf(line, "Bottom=%f", &f) == 1) s.bottom = f;
    if (std::sscanf(line, "LeftSplit=%f", &f) == 1) s.left_split = f;
    if (std::sscanf(line, "LeftCollapsed=%d", &i) == 1) s.left_collapsed = i != 0;
    if (std::sscanf(line, "RightCollapsed=%d", &i) == 1) s.right_collapsed = i != 0;
    if (std::sscanf(line, "BottomCollapsed=%d", &i) == 1) s.bottom_collapsed = i != 0;
  };
  h.WriteAllFn = [](ImGuiContext*, ImGuiSettingsHandler* self, ImGuiTextBuffer* out) {
    const DockSizes& s = static_cast<ScreenLayout*>(self->UserData)->sizes_;
    out->appendf("[Layout][Dock]\nLeft=%.0f\nRight=%.0f\nBottom=%.0f\nLeftSplit=%.3f\n", s.left,
                 s.right, s.bottom, s.left_split);
    out->appendf("LeftCollapsed=%d\nRightCollapsed=%d\nBottomCollapsed=%d\n\n",
                 s.left_collapsed ? 1 : 0, s.right_collapsed ? 1 : 0, s.bottom_collapsed ? 1 : 0);
  };
  ImGui::GetCurrentContext()->SettingsHandlers.push_back(h);
}

}  // namespace mocap::viewer
