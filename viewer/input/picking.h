// Picking: the joint under a screen point, by a CPU ray test against the drawn solids
// (bones as capsules, joints as spheres).
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "viewer/render/scene_renderer.h"

namespace mocap::viewer {

struct Ray {
  glm::vec3 origin, direction;  // direction is unit length
};

// The ray through `pixel` (origin top-left, in the same units as `viewport`).
Ray screen_ray(const glm::mat4& view_proj, glm::vec2 pixel, glm::vec2 viewport);
// Distance along the ray to a sphere, or nullopt on a miss.
std::optional<float> ray_sphere(const Ray& ray, const glm::vec3& centre, float radius);
// The same against a drawn bone: a capsule whose radius follows the bone mesh's taper
// along a -> b.
std::optional<float> ray_bone(const Ray& ray, const glm::vec3& a, const glm::vec3& b, float radius);
// The bone mesh's radius profile (fraction of the bone radius) at `s` in 0..1 along it.
float bone_profile(float s);
// The nearest solid the ray hits among the renderer's last-built instances.
std::optional<SolidOwner> pick(const SceneRenderer& renderer, const Ray& ray);

}  // namespace mocap::viewer
