// AvatarLayer's labels: sensor ID / bone ID / name beside each joint, projected every frame and
// placed greedily so labels do not pile up (try offsets around the joint, then farther ones
// with a leader line, else skip).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/common.hpp>
#include <glm/vec4.hpp>

#include "viewer/render/avatar_layer.h"

namespace mocap::viewer {
namespace {

bool overlaps(const ImVec4& a, const ImVec4& b) {
  return a.x < b.z && b.x < a.z && a.y < b.w && b.y < a.w;
}

ImU32 label_colour(Side side, bool selected) {
  if (selected) return IM_COL32(255, 225, 60, 255);
  switch (side) {
    case Side::Left:
      return IM_COL32(150, 200, 255, 255);
    case Side::Right:
      return IM_COL32(255, 180, 140, 255);
    case Side::Centre:
      break;
  }
  return IM_COL32(235, 235, 235, 255);
}

}  // namespace

void AvatarLayer::collect_labels(const Scene& scene, const ViewerSettings& settings,
                                 const glm::mat4& view_proj, const glm::vec4& v) {
  for (std::size_t a = 0; a < scene.avatars.size(); ++a) {
    const Avatar& av = scene.avatars[a];
    for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j) {
      const JointInfo& ji = av.joints[j];
      if (ji.hidden) continue;
      const glm::vec4 clip = view_proj * glm::vec4(av.joint_position(j), 1.0f);
      if (clip.w <= 1e-4f) continue;
      const ImVec2 p(v.x + (clip.x / clip.w * 0.5f + 0.5f) * v.z,
                     v.y + (1.0f - (clip.y / clip.w * 0.5f + 0.5f)) * v.w);
      if (p.x < v.x || p.y < v.y || p.x > v.x + v.z || p.y > v.y + v.w) continue;
      // Every joint on screen keeps a small keep-out square, so no label hides a joint.
      placed_rects_.push_back(ImVec4(p.x - 3, p.y - 3, p.x + 3, p.y + 3));
      if (ji.finger ? !settings.overlay_hands : !settings.overlay_body) continue;
      const bool selected = static_cast<int>(a) == scene.selected_avatar &&
                            static_cast<int>(j) == scene.selected_joint;
      LabelItem item{p,
                     nullptr,
                     label_colour(ji.side, selected),
                     selected ? 0 : 1,
                     false,
                     static_cast<int>(label_items_.size())};
      switch (settings.overlay) {
        case OverlayMode::Sensor:
          item.text = ji.sensor_label.c_str();
          if (!ji.sensor_id) {  // no sensor on this bone: a grey ring, no text
            item.dim = true;
            item.priority = selected ? 0 : 2;
            item.colour = IM_COL32(150, 150, 150, 170);
          }
          // A flagged sensor's label in its alert colour, placed first so it always shows.
          if (j < av.alerts.size() && av.alerts[j] != JointAlert::None && !selected) {
            item.colour = av.alerts[j] == JointAlert::Jump ? IM_COL32(255, 70, 70, 255)
                                                           : IM_COL32(230, 90, 255, 255);
            item.priority = 0;
          }
          break;
        case OverlayMode::Id:
          item.text = ji.id_label.c_str();
          break;
        case OverlayMode::Name:
          item.text = ji.short_name.c_str();
          break;
        case OverlayMode::None:
          break;
      }
      if (settings.overlay == OverlayMode::Name && av.neuron)
        item.text = av.skeleton.joints[j].name.c_str();
      label_items_.push_back(item);
    }
  }
}

void AvatarLayer::place_label(const LabelItem& item, const glm::vec4& v, ImDrawList* draw) {
  const float pad = 2.0f;
  const ImVec2 size = ImGui::CalcTextSize(item.text);
  const float w = size.x + 2 * pad, h = size.y + 2 * pad;
  const ImVec2 p = item.anchor;
  // Candidate top-left corners: beside, above, below, the diagonals; then farther out.
  const float near_d = 6.0f, far_d = 22.0f;
  const ImVec2 candidates[] = {
      {p.x + near_d, p.y - h * 0.5f},
      {p.x - near_d - w, p.y - h * 0.5f},
      {p.x - w * 0.5f, p.y - near_d - h},
      {p.x - w * 0.5f, p.y + near_d},
      {p.x + near_d * 0.7f, p.y - near_d * 0.7f - h},
      {p.x - near_d * 0.7f - w, p.y - near_d * 0.7f - h},
      {p.x + near_d * 0.7f, p.y + near_d * 0.7f},
      {p.x - near_d * 0.7f - w, p.y + near_d * 0.7f},
      {p.x + far_d, p.y - h * 0.5f},
      {p.x - far_d - w, p.y - h * 0.5f},
      {p.x - w * 0.5f, p.y - far_d - h},
      {p.x - w * 0.5f, p.y + far_d},
      {p.x + far_d * 0.7f, p.y - far_d * 0.7f - h},
      {p.x - far_d * 0.7f - w, p.y - far_d * 0.7f - h},
      {p.x + far_d * 0.7f, p.y + far_d * 0.7f},
      {p.x - far_d * 0.7f - w, p.y + far_d * 0.7f},
  };
  for (const ImVec2& c : candidates) {
    const ImVec4 r(c.x, c.y, c.x + w, c.y + h);
    bool free = r.x >= v.x && r.y >= v.y && r.z <= v.x + v.z && r.w <= v.y + v.w;
    for (std::size_t k = 0; free && k < placed_rects_.size(); ++k)
      free = !overlaps(r, placed_rects_[k]);
    if (!free) continue;
    placed_rects_.push_back(ImVec4(r.x - 1, r.y - 1, r.z + 1, r.w + 1));
    if (&c - candidates >= 8) {
      // Leader line from the joint to the nearest point of the box.
      const ImVec2 q(std::clamp(p.x, r.x, r.z), std::clamp(p.y, r.y, r.w));
      draw->AddLine(p, q, IM_COL32(220, 220, 220, 150), 1.0f);
    }
    draw->AddRectFilled(ImVec2(r.x, r.y), ImVec2(r.z, r.w),
                        item.dim ? IM_COL32(0, 0, 0, 110) : IM_COL32(10, 12, 16, 205), 2.0f);
    draw->AddText(ImVec2(r.x + pad, r.y + pad), item.colour, item.text);
    return;
  }
}

void AvatarLayer::draw_labels(const Scene& scene, const ViewerSettings& settings,
                              const glm::mat4& view_proj, const ScreenLayout& layout) {
  label_items_.clear();
  placed_rects_.clear();
  ring_rects_.clear();
  first_label_rect_ = 0;
  if (settings.overlay == OverlayMode::None) return;
  const glm::vec4& v = layout.view_rect();
  collect_labels(scene, settings, view_proj, v);
  first_label_rect_ = placed_rects_.size();  // the keep-out squares end here
  // std::sort with the joint order as tie-break: stable, and unlike std::stable_sort it
  // needs no temporary buffer (nothing allocated per frame).
  std::sort(label_items_.begin(), label_items_.end(), [](const LabelItem& x, const LabelItem& y) {
    return x.priority != y.priority ? x.priority < y.priority : x.order < y.order;
  });
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  // No sensor on a bone: a small grey ring on its joint says so without adding text (drawn
  // first, so real labels stay on top).
  for (const LabelItem& item : label_items_) {
    if (!item.dim) continue;
    draw->AddCircle(item.anchor, 4.5f, IM_COL32(20, 20, 20, 200), 12, 3.0f);
    draw->AddCircle(item.anchor, 4.5f, IM_COL32(190, 190, 190, 220), 12, 1.2f);
    ring_rects_.push_back(ImVec4(item.anchor.x - 6.0f, item.anchor.y - 6.0f, item.anchor.x + 6.0f,
                                 item.anchor.y + 6.0f));
  }
  for (const LabelItem& item : label_items_)
    if (!item.dim) place_label(item, v, draw);
}

void AvatarLayer::draw_name_tags(const Scene& scene, const glm::mat4& view_proj,
                                 const ScreenLayout& layout) {
  if (scene.avatars.size() < 2) return;
  const glm::vec4& v = layout.view_rect();
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  for (std::size_t a = 0; a < scene.avatars.size(); ++a) {
    const Avatar& av = scene.avatars[a];
    if (av.skeleton.joints.empty()) continue;
    // Above the highest point of the avatar (the head, or a raised hand).
    glm::vec3 top = av.joint_position(0);
    for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j)
      if (!av.joints[j].hidden && av.joint_position(j).y > top.y) top = av.joint_position(j);
    const glm::vec4 clip = view_proj * glm::vec4(top + glm::vec3(0, av.scale * 0.06f, 0), 1.0f);
    if (clip.w <= 1e-4f) continue;
    char text[96];
    if (av.rate_hz > 0.0)
      std::snprintf(text, sizeof text, "%zu: %s  %.0f frames/s", a, av.name.c_str(), av.rate_hz);
    else
      std::snprintf(text, sizeof text, "%zu: %s", a, av.name.c_str());
    const ImVec2 size = ImGui::CalcTextSize(text);
    const float x = v.x + (clip.x / clip.w * 0.5f + 0.5f) * v.z - size.x * 0.5f - 4.0f;
    const float y = v.y + (1.0f - (clip.y / clip.w * 0.5f + 0.5f)) * v.w - size.y - 6.0f;
    // Kept inside the 3D view, so a tag never hides under a panel.
    const ImVec2 p0(std::clamp(x, v.x, std::max(v.x, v.x + v.z - size.x - 8.0f)),
                    std::clamp(y, v.y, std::max(v.y, v.y + v.w - size.y - 4.0f)));
    const ImVec2 p1(p0.x + size.x + 8.0f, p0.y + size.y + 4.0f);
    const bool selected = static_cast<int>(a) == scene.selected_avatar;
    const glm::vec3 c = glm::clamp(av.colour * 255.0f, 0.0f, 255.0f);
    draw->AddRectFilled(p0, p1, IM_COL32(10, 12, 16, 210), 3.0f);
    draw->AddRect(p0, p1, IM_COL32(c.r, c.g, c.b, selected ? 255 : 120), 3.0f, 0,
                  selected ? 2.0f : 1.0f);
    draw->AddText(ImVec2(p0.x + 4.0f, p0.y + 2.0f),
                  selected ? IM_COL32(255, 225, 60, 255) : IM_COL32(235, 235, 235, 255), text);
  }
}

}  // namespace mocap::viewer
