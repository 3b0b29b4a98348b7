// Draws a Scene with OpenGL 3.3: ground grid, ground projection (shadow), and every
// avatar's bones and joints in two instanced draws. Instance buffers are reused: in steady
// state a frame allocates nothing.
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "viewer/camera/orbit_camera.h"
#include "viewer/scene.h"

namespace mocap::viewer {

struct SolidInstance {
  glm::vec4 start_radius;  // xyz start, w radius
  glm::vec4 end;           // xyz end
  glm::vec4 colour;
};

// Which joint of which avatar a drawn solid belongs to (picking, highlighting).
struct SolidOwner {
  int avatar;
  int joint;
};

struct RenderStats {
  int draw_calls = 0;
  std::size_t bones = 0, joints = 0;
  // With set_profile_passes(true): wall time of clear, grid, shadow, solids, MSAA resolve,
  // each ended by glFinish (so only for measuring; it serialises the pipeline).
  double pass_ms[5] = {0, 0, 0, 0, 0};
};

class SceneRenderer {
 public:
  SceneRenderer() = default;
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;
  ~SceneRenderer();

  // Needs a current GL context. `samples`: MSAA of the 3D view, 0 for none.
  bool init(std::string& error, int samples = 4);
  // CPU half: instance lists from the scene's poses (no GL calls).
  void build(const Scene& scene);
  // GPU half: uploads instances and draws into the default framebuffer (through an MSAA
  // target when available): clears all of it, draws the scene into `viewport` (x, y, w, h
  // in GL pixels, origin bottom-left), and leaves the viewport set to the whole framebuffer.
  void draw(const OrbitCamera& camera, glm::ivec2 framebuffer, glm::ivec4 viewport,
            const glm::vec3& grid_centre);

  const std::vector<SolidInstance>& bones() const { return bones_; }
  const std::vector<SolidOwner>& bone_owners() const { return bone_owners_; }
  const std::vector<SolidInstance>& joints() const { return joints_; }
  const std::vector<SolidOwner>& joint_owners() const { return joint_owners_; }
  // The fading trail behind Scene::trail's joint: one stretched sphere per segment.
  const std::vector<SolidInstance>& trail() const { return trail_; }
  const RenderStats& stats() const { return stats_; }
  int msaa_samples() const { return samples_; }
  void set_profile_passes(bool on) { profile_passes_ = on; }

 private:
  struct Mesh {
    unsigned vao = 0, vertex_buffer = 0, index_buffer = 0, instance_buffer = 0;
    int index_count = 0;
    std::size_t instance_capacity = 0;
  };
  void make_mesh(Mesh& mesh, const std::vector<float>& interleaved);
  void upload(Mesh& mesh, const std::vector<SolidInstance>& instances);
  void ensure_target(glm::ivec2 size);
  void draw_grid(const glm::mat4& view_proj, const glm::vec3& grid_centre);
  void draw_shadow(const OrbitCamera& camera, const glm::mat4& view_proj);
  void draw_skeleton();

  unsigned solid_program_ = 0, grid_program_ = 0;
  Mesh bone_mesh_, sphere_mesh_, trail_mesh_;
  unsigned grid_vao_ = 0, grid_buffer_ = 0;
  unsigned msaa_fbo_ = 0, msaa_colour_ = 0, msaa_depth_ = 0;
  glm::ivec2 target_size_{0, 0};
  int samples_ = 0;
  bool profile_passes_ = false;

  std::vector<SolidInstance> bones_, joints_, trail_;
  std::vector<SolidOwner> bone_owners_, joint_owners_;
  RenderStats stats_;

  // Uniform locations.
  int u_solid_view_proj_ = -1, u_solid_shadow_ = -1, u_solid_ground_ = -1, u_solid_eye_ = -1,
      u_solid_light_ = -1, u_solid_shadow_colour_ = -1;
  int u_grid_view_proj_ = -1, u_grid_centre_ = -1, u_grid_extent_ = -1, u_grid_fine_ = -1;
};

// Colours shared by the renderer and the overlay labels.
glm::vec3 side_colour(Side side, const glm::vec3& centre);
inline constexpr glm::vec3 kSelectedColour{1.0f, 0.85f, 0.15f};
// Sensor health: a bone whose sensor jumped (red) or froze (magenta).
inline constexpr glm::vec3 kJumpColour{1.0f, 0.08f, 0.08f};
inline constexpr glm::vec3 kFrozenColour{0.85f, 0.2f, 1.0f};
inline const glm::vec3* alert_colour(JointAlert alert) {
  return alert == JointAlert::Jump     ? &kJumpColour
         : alert == JointAlert::Frozen ? &kFrozenColour
                                       : nullptr;
}

}  // namespace mocap::viewer
