#version 330 core
// Instanced solids between two points: bones (tapered) and joints (spheres) share this.
// Mesh coordinates: y runs 0..1 from start to end, x and z are radial in units of the radius.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_start_radius;  // xyz: start, w: radius
layout(location = 3) in vec4 a_end;           // xyz: end
layout(location = 4) in vec4 a_colour;

uniform mat4 u_view_proj;
uniform int u_shadow;        // 1: flatten onto the ground plane (the ground projection)
uniform float u_ground_y;

out vec3 v_world;
out vec3 v_normal;
out vec4 v_colour;

void main() {
  vec3 start = a_start_radius.xyz;
  float radius = a_start_radius.w;
  vec3 axis = a_end.xyz - start;
  float len = length(axis);
  vec3 dir = len > 1e-6 ? axis / len : vec3(0.0, 1.0, 0.0);
  vec3 helper = abs(dir.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 u = normalize(cross(helper, dir));
  vec3 w = cross(dir, u);
  vec3 world = start + u * (a_position.x * radius) + dir * (a_position.y * len) +
               w * (a_position.z * radius);
  // Normals of a non-uniformly scaled mesh scale by the inverse of the scale.
  v_normal = u * (a_normal.x / radius) + dir * (a_normal.y / max(len, 1e-6)) +
             w * (a_normal.z / radius);
  if (u_shadow == 1) world.y = u_ground_y;
  v_world = world;
  v_colour = a_colour;
  gl_Position = u_view_proj * vec4(world, 1.0);
}
