// Ray tests for picking; analytic, allocation-free.
#include "viewer/input/picking.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace mocap::viewer {

Ray screen_ray(const glm::mat4& view_proj, glm::vec2 pixel, glm::vec2 viewport) {
  const glm::mat4 inv = glm::inverse(view_proj);
  const float x = 2.0f * pixel.x / viewport.x - 1.0f;
  const float y = 1.0f - 2.0f * pixel.y / viewport.y;
  glm::vec4 near_p = inv * glm::vec4(x, y, -1.0f, 1.0f);
  glm::vec4 far_p = inv * glm::vec4(x, y, 1.0f, 1.0f);
  const glm::vec3 a = glm::vec3(near_p) / near_p.w, b = glm::vec3(far_p) / far_p.w;
  return {a, glm::normalize(b - a)};
}

std::optional<float> ray_sphere(const Ray& ray, const glm::vec3& centre, float radius) {
  const glm::vec3 oc = ray.origin - centre;
  const float b = glm::dot(oc, ray.direction);
  const float c = glm::dot(oc, oc) - radius * radius;
  const float disc = b * b - c;
  if (disc < 0.0f) return std::nullopt;
  const float s = std::sqrt(disc);
  const float t = -b - s >= 0.0f ? -b - s : -b + s;
  if (t < 0.0f) return std::nullopt;
  return t;
}

float bone_profile(float s) {
  // Matches bone_mesh_data() in scene_renderer.cpp: 0.45 at the joint, 1 at 14 %, 0.32 at the end.
  s = std::clamp(s, 0.0f, 1.0f);
  return s < 0.14f ? 0.45f + (1.0f - 0.45f) * (s / 0.14f)
                   : 1.0f + (0.32f - 1.0f) * ((s - 0.14f) / 0.86f);
}

std::optional<float> ray_bone(const Ray& ray, const glm::vec3& a, const glm::vec3& b,
                              float radius) {
  const glm::vec3 d = b - a;
  const glm::vec3 r = ray.origin - a;
  const float dd = glm::dot(d, d), dr = glm::dot(d, ray.direction), rd = glm::dot(r, d),
              rr = glm::dot(r, ray.direction);
  const float denom = dd - dr * dr;
  const float s = std::clamp(denom > 1e-8f ? (rd - rr * dr) / denom : 0.0f, 0.0f, 1.0f);
  return ray_sphere(ray, a + d * s, radius * bone_profile(s));
}

std::optional<SolidOwner> pick(const SceneRenderer& renderer, const Ray& ray) {
  std::optional<SolidOwner> best;
  float best_t = 1e30f;
  const auto& joints = renderer.joints();
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const glm::vec3 centre = (glm::vec3(joints[i].start_radius) + glm::vec3(joints[i].end)) * 0.5f;
    // Joints get a slightly larger target than drawn: small finger joints are hard to hit.
    if (auto t = ray_sphere(ray, centre, joints[i].start_radius.w * 1.25f); t && *t < best_t) {
      best_t = *t;
      best = renderer.joint_owners()[i];
    }
  }
  const auto& bones = renderer.bones();
  for (std::size_t i = 0; i < bones.size(); ++i) {
    if (auto t = ray_bone(ray, glm::vec3(bones[i].start_radius), glm::vec3(bones[i].end),
                          bones[i].start_radius.w);
        t && *t < best_t) {
      best_t = *t;
      best = renderer.bone_owners()[i];
    }
  }
  return best;
}

}  // namespace mocap::viewer
