// The bone and sphere meshes' vertices (see solid_meshes.h).
#include "viewer/render/solid_meshes.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <numbers>

namespace mocap::viewer {
namespace {

void push_vertex(std::vector<float>& out, glm::vec3 p, glm::vec3 n) {
  out.insert(out.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
}

}  // namespace

// A tapered bone along y in 0..1: narrow at the joint, widest near the parent end, then
// tapering to the child, so the direction of a bone reads at a glance (like Blender's
// octahedral bones, but rounder).
std::vector<float> bone_mesh_data() {
  constexpr int kSegments = 8;
  const float profile_y[] = {0.0f, 0.14f, 1.0f};
  const float profile_r[] = {0.45f, 1.0f, 0.32f};
  std::vector<float> out;
  const float two_pi = 2.0f * std::numbers::pi_v<float>;
  auto ring = [&](float a) { return glm::vec3(std::cos(a), 0.0f, std::sin(a)); };
  for (int band = 0; band < 2; ++band) {
    const float y0 = profile_y[band], y1 = profile_y[band + 1];
    const float r0 = profile_r[band], r1 = profile_r[band + 1];
    // Outward normal of the band's slanted side in (radial, y).
    const glm::vec2 n2 = glm::normalize(glm::vec2(y1 - y0, -(r1 - r0)));
    for (int s = 0; s < kSegments; ++s) {
      const float a0 = two_pi * s / kSegments, a1 = two_pi * (s + 1) / kSegments;
      const glm::vec3 d0 = ring(a0), d1 = ring(a1);
      const glm::vec3 n0 = d0 * n2.x + glm::vec3(0, n2.y, 0);
      const glm::vec3 n1 = d1 * n2.x + glm::vec3(0, n2.y, 0);
      const glm::vec3 p00 = d0 * r0 + glm::vec3(0, y0, 0), p01 = d1 * r0 + glm::vec3(0, y0, 0);
      const glm::vec3 p10 = d0 * r1 + glm::vec3(0, y1, 0), p11 = d1 * r1 + glm::vec3(0, y1, 0);
      push_vertex(out, p00, n0);
      push_vertex(out, p10, n0);
      push_vertex(out, p11, n1);
      push_vertex(out, p00, n0);
      push_vertex(out, p11, n1);
      push_vertex(out, p01, n1);
    }
  }
  // Caps.
  for (int cap = 0; cap < 2; ++cap) {
    const float y = cap == 0 ? profile_y[0] : profile_y[2];
    const float r = cap == 0 ? profile_r[0] : profile_r[2];
    const glm::vec3 n(0, cap == 0 ? -1.0f : 1.0f, 0);
    for (int s = 0; s < kSegments; ++s) {
      const float a0 = two_pi * s / kSegments, a1 = two_pi * (s + 1) / kSegments;
      push_vertex(out, glm::vec3(0, y, 0), n);
      push_vertex(out, ring(a0) * r + glm::vec3(0, y, 0), n);
      push_vertex(out, ring(a1) * r + glm::vec3(0, y, 0), n);
    }
  }
  return out;
}

// A UV sphere laid out for the two-point instance form: y in 0..1 (start = centre - r,
// end = centre + r), so the shader's normal scaling gives the true sphere normal.
std::vector<float> sphere_mesh_data() {
  constexpr int kRings = 7, kSegments = 12;
  const float pi = std::numbers::pi_v<float>;
  auto point = [&](int ring, int seg) {
    const float theta = pi * ring / kRings, phi = 2.0f * pi * seg / kSegments;
    return glm::vec3(std::sin(theta) * std::cos(phi), -std::cos(theta),
                     std::sin(theta) * std::sin(phi));
  };
  std::vector<float> out;
  auto emit = [&](glm::vec3 s) {
    push_vertex(out, glm::vec3(s.x, 0.5f + 0.5f * s.y, s.z), glm::vec3(s.x, 2.0f * s.y, s.z));
  };
  for (int r = 0; r < kRings; ++r) {
    for (int s = 0; s < kSegments; ++s) {
      const glm::vec3 a = point(r, s), b = point(r + 1, s), c = point(r + 1, s + 1),
                      d = point(r, s + 1);
      emit(a);
      emit(b);
      emit(c);
      emit(a);
      emit(c);
      emit(d);
    }
  }
  return out;
}

}  // namespace mocap::viewer
