// AvatarLayer: drawing and picking (the labels are in viewer/render/labels.cpp).
#include "viewer/render/avatar_layer.h"

#include "viewer/camera/camera_rig.h"
#include "viewer/input/picking.h"

namespace mocap::viewer {

bool AvatarLayer::init(std::string& error, int msaa_samples) {
  if (!renderer_.init(error, msaa_samples)) return false;
  label_items_.reserve(512);
  placed_rects_.reserve(1024);
  ring_rects_.reserve(512);
  return true;
}

void AvatarLayer::draw(const OrbitCamera& camera, glm::ivec2 fb, glm::ivec2 display,
                       const glm::vec4& view_rect, const Scene& scene) {
  glm::vec3 grid_centre(0.0f);
  if (!scene.avatars.empty()) {
    const Avatar& av = scene.avatars[0];
    const int hips = hips_joint(av);
    if (hips >= 0) grid_centre = av.joint_position(static_cast<std::size_t>(hips));
  }
  // The 3D view's rectangle in framebuffer pixels (GL counts rows from the bottom).
  const float sx = static_cast<float>(fb.x) / static_cast<float>(std::max(display.x, 1));
  const float sy = static_cast<float>(fb.y) / static_cast<float>(std::max(display.y, 1));
  const glm::ivec4 viewport(
      static_cast<int>(view_rect.x * sx),
      static_cast<int>(static_cast<float>(fb.y) - (view_rect.y + view_rect.w) * sy),
      static_cast<int>(view_rect.z * sx), static_cast<int>(view_rect.w * sy));
  renderer_.draw(camera, fb, viewport, grid_centre);
}

std::optional<SolidOwner> AvatarLayer::pick_at(glm::vec2 p, const glm::mat4& view_proj,
                                               const ScreenLayout& layout) const {
  if (!layout.in_view(p)) return std::nullopt;
  const glm::vec4& r = layout.view_rect();
  const Ray ray = screen_ray(view_proj, p - glm::vec2(r.x, r.y), glm::vec2(r.z, r.w));
  return pick(renderer_, ray);
}

}  // namespace mocap::viewer
