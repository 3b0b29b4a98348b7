// SceneRenderer: its GL objects, instance lists and the draw sequence (the shader programs
// are built by viewer/gl_program, the meshes' vertices come from viewer/solid_meshes).
#include "viewer/render/scene_renderer.h"

#include <glad/gl.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <numbers>

#include "viewer/render/gl_program.h"
#include "viewer/render/solid_meshes.h"

namespace mocap::viewer {
namespace {

glm::vec4 with_alpha(glm::vec3 c) {
  return {c, 1.0f};
}

}  // namespace

glm::vec3 side_colour(Side side, const glm::vec3& centre) {
  switch (side) {
    case Side::Left:
      return {0.27f, 0.58f, 0.96f};  // cool
    case Side::Right:
      return {0.94f, 0.45f, 0.22f};  // warm
    case Side::Centre:
      break;
  }
  return centre;
}

SceneRenderer::~SceneRenderer() {
  if (!solid_program_) return;
  glDeleteProgram(solid_program_);
  glDeleteProgram(grid_program_);
  for (Mesh* m : {&bone_mesh_, &sphere_mesh_, &trail_mesh_}) {
    glDeleteVertexArrays(1, &m->vao);
    glDeleteBuffers(1, &m->vertex_buffer);
    glDeleteBuffers(1, &m->instance_buffer);
    glDeleteBuffers(1, &m->index_buffer);
  }
  glDeleteVertexArrays(1, &grid_vao_);
  glDeleteBuffers(1, &grid_buffer_);
  if (msaa_fbo_) {
    glDeleteFramebuffers(1, &msaa_fbo_);
    glDeleteRenderbuffers(1, &msaa_colour_);
    glDeleteRenderbuffers(1, &msaa_depth_);
  }
}

bool SceneRenderer::init(std::string& error, int samples) {
  solid_program_ = link_program("solid.vert", "solid.frag", error);
  if (!solid_program_) return false;
  grid_program_ = link_program("grid.vert", "grid.frag", error);
  if (!grid_program_) return false;
  u_solid_view_proj_ = glGetUniformLocation(solid_program_, "u_view_proj");
  u_solid_shadow_ = glGetUniformLocation(solid_program_, "u_shadow");
  u_solid_ground_ = glGetUniformLocation(solid_program_, "u_ground_y");
  u_solid_eye_ = glGetUniformLocation(solid_program_, "u_eye");
  u_solid_light_ = glGetUniformLocation(solid_program_, "u_light_dir");
  u_solid_shadow_colour_ = glGetUniformLocation(solid_program_, "u_shadow_colour");
  u_grid_view_proj_ = glGetUniformLocation(grid_program_, "u_view_proj");
  u_grid_centre_ = glGetUniformLocation(grid_program_, "u_centre");
  u_grid_extent_ = glGetUniformLocation(grid_program_, "u_extent");
  u_grid_fine_ = glGetUniformLocation(grid_program_, "u_fine_radius");

  make_mesh(bone_mesh_, bone_mesh_data());
  make_mesh(sphere_mesh_, sphere_mesh_data());
  make_mesh(trail_mesh_, sphere_mesh_data());

  const float corners[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
  glGenVertexArrays(1, &grid_vao_);
  glGenBuffers(1, &grid_buffer_);
  glBindVertexArray(grid_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, grid_buffer_);
  glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glBindVertexArray(0);

  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = samples > 1 ? std::min(samples, max_samples) : 0;
  bones_.reserve(256);
  joints_.reserve(256);
  bone_owners_.reserve(256);
  trail_.reserve(2048);
  joint_owners_.reserve(256);
  return true;
}

void SceneRenderer::make_mesh(Mesh& mesh, const std::vector<float>& soup) {
  // Triangle soup -> indexed mesh: llvmpipe shades each distinct vertex once per instance
  // instead of once per corner, which is most of the GL cost of a frame here.
  std::vector<float> vertices;
  std::vector<std::uint16_t> indices;
  std::map<std::array<float, 6>, std::uint16_t> seen;
  for (std::size_t i = 0; i + 6 <= soup.size(); i += 6) {
    std::array<float, 6> key;
    std::copy(soup.begin() + static_cast<std::ptrdiff_t>(i),
              soup.begin() + static_cast<std::ptrdiff_t>(i + 6), key.begin());
    auto [it, inserted] = seen.try_emplace(key, static_cast<std::uint16_t>(vertices.size() / 6));
    if (inserted) vertices.insert(vertices.end(), key.begin(), key.end());
    indices.push_back(it->second);
  }
  mesh.index_count = static_cast<int>(indices.size());
  glGenVertexArrays(1, &mesh.vao);
  glGenBuffers(1, &mesh.vertex_buffer);
  glGenBuffers(1, &mesh.index_buffer);
  glGenBuffers(1, &mesh.instance_buffer);
  glBindVertexArray(mesh.vao);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.vertex_buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
               vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.index_buffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint16_t)), indices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glBindBuffer(GL_ARRAY_BUFFER, mesh.instance_buffer);
  for (int k = 0; k < 3; ++k) {
    glEnableVertexAttribArray(2 + k);
    glVertexAttribPointer(2 + k, 4, GL_FLOAT, GL_FALSE, sizeof(SolidInstance),
                          reinterpret_cast<void*>(k * sizeof(glm::vec4)));
    glVertexAttribDivisor(2 + k, 1);
  }
  glBindVertexArray(0);
}

void SceneRenderer::upload(Mesh& mesh, const std::vector<SolidInstance>& instances) {
  glBindBuffer(GL_ARRAY_BUFFER, mesh.instance_buffer);
  const std::size_t bytes = instances.size() * sizeof(SolidInstance);
  if (instances.size() > mesh.instance_capacity) {
    mesh.instance_capacity = std::max<std::size_t>(instances.size() * 2, 128);
    glBufferData(GL_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(mesh.instance_capacity * sizeof(SolidInstance)), nullptr,
                 GL_DYNAMIC_DRAW);
  }
  if (bytes) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), instances.data());
}

void SceneRenderer::build(const Scene& scene) {
  bones_.clear();
  joints_.clear();
  bone_owners_.clear();
  joint_owners_.clear();
  for (std::size_t a = 0; a < scene.avatars.size(); ++a) {
    const Avatar& av = scene.avatars[a];
    const bool avatar_selected = static_cast<int>(a) == scene.selected_avatar;
    const int selected = avatar_selected ? scene.selected_joint : -1;
    const auto& joints = av.skeleton.joints;
    auto alert_of = [&](std::size_t j) {
      return j < av.alerts.size() ? alert_colour(av.alerts[j]) : nullptr;
    };
    auto owner_colour = [&](int j) {
      if (j == selected) return kSelectedColour;
      if (const glm::vec3* c = alert_of(static_cast<std::size_t>(j))) return *c;
      return side_colour(av.joints[static_cast<std::size_t>(j)].side, av.colour);
    };
    auto add_bone = [&](int owner, const glm::vec3& from, const glm::vec3& to) {
      const float len = glm::length(to - from);
      if (len < av.scale * 1e-4f) return;
      bones_.push_back({glm::vec4(from, av.bone_radius(len)), glm::vec4(to, 0.0f),
                        with_alpha(owner_colour(owner))});
      bone_owners_.push_back({static_cast<int>(a), owner});
    };
    for (std::size_t j = 0; j < joints.size(); ++j) {
      if (av.joints[j].hidden) continue;
      const glm::vec3 p = av.joint_position(j);
      const int parent = joints[j].parent;
      // A bone belongs to its parent joint: the parent's rotation is what turns it.
      if (parent >= 0 && !av.joints[static_cast<std::size_t>(parent)].hidden)
        add_bone(parent, av.joint_position(static_cast<std::size_t>(parent)), p);
      const float r = av.joint_radius[j];
      const glm::vec3* alert = alert_of(j);
      const glm::vec3 c =
          static_cast<int>(j) == selected ? kSelectedColour
          : alert                         ? *alert
                  : glm::mix(side_colour(av.joints[j].side, av.colour), glm::vec3(1.0f), 0.35f);
      joints_.push_back({glm::vec4(p - glm::vec3(0, r, 0), r), glm::vec4(p + glm::vec3(0, r, 0), 0),
                         with_alpha(c)});
      joint_owners_.push_back({static_cast<int>(a), static_cast<int>(j)});
    }
    // End sites are the tips of their parent's bone.
    for (std::size_t e = 0; e < av.skeleton.end_sites.size(); ++e) {
      const int parent = av.skeleton.end_sites[e].parent;
      add_bone(parent, av.joint_position(static_cast<std::size_t>(parent)),
               av.pose.end_site_position[e] + av.offset);
    }
  }
  stats_.bones = bones_.size();
  stats_.joints = joints_.size();

  // The trail: segment i joins points i-1 and i, thin and transparent at the old end.
  trail_.clear();
  const TrailView& tv = scene.trail;
  if (tv.joint >= 0 && tv.avatar >= 0 &&
      static_cast<std::size_t>(tv.avatar) < scene.avatars.size()) {
    const Avatar& av = scene.avatars[static_cast<std::size_t>(tv.avatar)];
    const float base = av.scale * 0.006f;
    const glm::vec3 colour(0.35f, 0.95f, 0.85f);
    for (std::size_t i = 1; i < tv.trail.size(); ++i) {
      const glm::vec3 a = tv.trail[i - 1].position, b = tv.trail[i].position;
      const float age = tv.trail.age_fraction(i);
      const float r = base * (0.35f + 0.65f * age);
      const glm::vec3 d = b - a;
      const float len = glm::length(d);
      const glm::vec3 dir = len > 1e-6f ? d / len : glm::vec3(0, 1, 0);
      // Stretched a radius past both points, so neighbours overlap into one tube.
      trail_.push_back({glm::vec4(a - dir * r, r), glm::vec4(b + dir * r, 0.0f),
                        glm::vec4(colour, 0.15f + 0.75f * age)});
    }
  }
}

void SceneRenderer::ensure_target(glm::ivec2 size) {
  if (samples_ == 0 || size == target_size_) return;
  if (!msaa_fbo_) {
    glGenFramebuffers(1, &msaa_fbo_);
    glGenRenderbuffers(1, &msaa_colour_);
    glGenRenderbuffers(1, &msaa_depth_);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_colour_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, size.x, size.y);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, size.x, size.y);
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_colour_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            msaa_depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) samples_ = 0;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  target_size_ = size;
}

void SceneRenderer::draw(const OrbitCamera& camera, glm::ivec2 fb, glm::ivec4 viewport,
                         const glm::vec3& grid_centre) {
  stats_.draw_calls = 0;
  if (fb.x <= 0 || fb.y <= 0) return;
  using PassClock = std::chrono::steady_clock;
  auto pass_start = PassClock::now();
  auto end_pass = [&](int pass) {
    if (!profile_passes_) return;
    glFinish();
    const auto now = PassClock::now();
    stats_.pass_ms[pass] = std::chrono::duration<double, std::milli>(now - pass_start).count();
    pass_start = now;
  };
  ensure_target(fb);
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ ? msaa_fbo_ : 0);
  glViewport(0, 0, fb.x, fb.y);
  glDisable(GL_SCISSOR_TEST);  // the ImGui backend leaves it on
  glClearColor(0.115f, 0.125f, 0.145f, 1.0f);
  glClearStencil(0);
  glDepthMask(GL_TRUE);
  glStencilMask(0xFF);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  viewport.z = std::max(viewport.z, 1);
  viewport.w = std::max(viewport.w, 1);
  glViewport(viewport.x, viewport.y, viewport.z, viewport.w);
  end_pass(0);

  const glm::mat4 view_proj =
      camera.projection(static_cast<float>(viewport.z) / static_cast<float>(viewport.w)) *
      camera.view();

  draw_grid(view_proj, grid_centre);
  end_pass(1);

  draw_shadow(camera, view_proj);
  end_pass(2);

  draw_skeleton();
  glBindVertexArray(0);
  end_pass(3);

  if (samples_) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, fb.x, fb.y, 0, 0, fb.x, fb.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  end_pass(4);
  glViewport(0, 0, fb.x, fb.y);
  glDisable(GL_DEPTH_TEST);
}

// Ground grid: blended, no depth writes.
void SceneRenderer::draw_grid(const glm::mat4& view_proj, const glm::vec3& grid_centre) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glUseProgram(grid_program_);
  glUniformMatrix4fv(u_grid_view_proj_, 1, GL_FALSE, glm::value_ptr(view_proj));
  glUniform2f(u_grid_centre_, std::round(grid_centre.x / 100.0f) * 100.0f,
              std::round(grid_centre.z / 100.0f) * 100.0f);
  glUniform1f(u_grid_extent_, 1500.0f);
  glUniform1f(u_grid_fine_, 250.0f);
  glBindVertexArray(grid_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  ++stats_.draw_calls;
}

// The solid program's uniforms, then the ground projection of the bones.
void SceneRenderer::draw_shadow(const OrbitCamera& camera, const glm::mat4& view_proj) {
  upload(bone_mesh_, bones_);
  upload(sphere_mesh_, joints_);

  glUseProgram(solid_program_);
  glUniformMatrix4fv(u_solid_view_proj_, 1, GL_FALSE, glm::value_ptr(view_proj));
  const glm::vec3 eye = camera.eye();
  glUniform3fv(u_solid_eye_, 1, glm::value_ptr(eye));
  // Key light from above-left of the camera, so it lights whatever the camera looks at.
  const glm::vec3 light = glm::normalize(-camera.forward() + 0.6f * camera.up() -
                                         0.45f * camera.right() + glm::vec3(0.0f, 0.4f, 0.0f));
  glUniform3fv(u_solid_light_, 1, glm::value_ptr(light));

  // Ground projection: the bones flattened onto y = 0, every pixel darkened once
  // (stencil), so height above the ground can be read.
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glUniform1i(u_solid_shadow_, 1);
  glUniform1f(u_solid_ground_, 0.0f);
  glUniform4f(u_solid_shadow_colour_, 0.0f, 0.0f, 0.0f, 0.45f);
  glBindVertexArray(bone_mesh_.vao);
  glDrawElementsInstanced(GL_TRIANGLES, bone_mesh_.index_count, GL_UNSIGNED_SHORT, nullptr,
                          static_cast<GLsizei>(bones_.size()));
  // (Bones only: the joints' shadows hide under theirs, and on llvmpipe every instance of
  // this pass costs about as much as a drawn one.)
  ++stats_.draw_calls;
  glDisable(GL_STENCIL_TEST);
}

// The skeleton and its trail (the solid program is bound).
void SceneRenderer::draw_skeleton() {
  // Opaque, depth-tested.
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glUniform1i(u_solid_shadow_, 0);
  glBindVertexArray(bone_mesh_.vao);
  glDrawElementsInstanced(GL_TRIANGLES, bone_mesh_.index_count, GL_UNSIGNED_SHORT, nullptr,
                          static_cast<GLsizei>(bones_.size()));
  glBindVertexArray(sphere_mesh_.vao);
  glDrawElementsInstanced(GL_TRIANGLES, sphere_mesh_.index_count, GL_UNSIGNED_SHORT, nullptr,
                          static_cast<GLsizei>(joints_.size()));
  stats_.draw_calls += 2;
  if (!trail_.empty()) {
    // Transparent, depth-tested against the skeleton but not writing depth.
    upload(trail_mesh_, trail_);
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    glBindVertexArray(trail_mesh_.vao);
    glDrawElementsInstanced(GL_TRIANGLES, trail_mesh_.index_count, GL_UNSIGNED_SHORT, nullptr,
                            static_cast<GLsizei>(trail_.size()));
    ++stats_.draw_calls;
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
}

}  // namespace mocap::viewer
