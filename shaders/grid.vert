#version 330 core
// A ground quad on y = 0 centred under the character; the lines are drawn per fragment.
layout(location = 0) in vec2 a_corner;  // -1..1
uniform mat4 u_view_proj;
uniform vec2 u_centre;   // xz
uniform float u_extent;  // half size of the quad
out vec2 v_xz;
void main() {
  v_xz = u_centre + a_corner * u_extent;
  gl_Position = u_view_proj * vec4(v_xz.x, 0.0, v_xz.y, 1.0);
}
