// The avatars on screen as one structure that owns its drawing (SceneRenderer: every
// avatar's bones and joints in two instanced draws, which is why this is one structure for
// all avatars rather than one per avatar), its labels (placed so they do not pile up) and
// its picking (the solid under a screen point).
#pragma once
#include <imgui.h>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "viewer/layout.h"
#include "viewer/scene.h"
#include "viewer/render/scene_renderer.h"
#include "viewer/viewer_types.h"

namespace mocap::viewer {

class AvatarLayer {
 public:
  bool init(std::string& error, int msaa_samples);
  // CPU half of drawing: the instance lists from the scene's poses.
  void build(const Scene& scene) { renderer_.build(scene); }
  // GPU half: the 3D view's rectangle of the framebuffer.
  void draw(const OrbitCamera& camera, glm::ivec2 framebuffer, glm::ivec2 display,
            const glm::vec4& view_rect, const Scene& scene);
  // The overlay labels (sensor ID, bone ID, name) in ImGui's background draw list.
  void draw_labels(const Scene& scene, const ViewerSettings& settings, const glm::mat4& view_proj,
                   const ScreenLayout& layout);
  // With several avatars, a tag above each one's head: its name and, live, its own frame rate.
  void draw_name_tags(const Scene& scene, const glm::mat4& view_proj, const ScreenLayout& layout);
  // The solid under a display point in the 3D view (the last build's instances).
  std::optional<SolidOwner> pick_at(glm::vec2 p, const glm::mat4& view_proj,
                                    const ScreenLayout& layout) const;

  SceneRenderer& renderer() { return renderer_; }
  const SceneRenderer& renderer() const { return renderer_; }
  // The boxes of the labels the last draw_labels placed (x0, y0, x1, y1, display
  // coordinates, a pixel of margin around each; name tags not included), for tests that
  // must know which joints a label covers.
  std::span<const ImVec4> label_rects() const {
    return std::span<const ImVec4>(placed_rects_).subspan(first_label_rect_);
  }
  // The boxes of the grey rings drawn on joints without a sensor (same coordinates).
  std::span<const ImVec4> ring_rects() const { return ring_rects_; }

 private:
  struct LabelItem {
    ImVec2 anchor;
    const char* text;
    ImU32 colour;
    int priority;  // lower first
    bool dim;
    int order;  // submission order, the tie-break of the sort
  };
  void collect_labels(const Scene& scene, const ViewerSettings& settings,
                      const glm::mat4& view_proj, const glm::vec4& view_rect);
  void place_label(const LabelItem& item, const glm::vec4& view_rect, ImDrawList* draw);

  SceneRenderer renderer_;
  // Label placement, reused every frame.
  std::vector<LabelItem> label_items_;
  // x0, y0, x1, y1: the joints' keep-out squares, then the labels.
  std::vector<ImVec4> placed_rects_;
  std::size_t first_label_rect_ = 0;  // where the labels begin in placed_rects_
  std::vector<ImVec4> ring_rects_;    // the no-sensor rings, for ring_rects()
};

}  // namespace mocap::viewer
