#version 330 core
// Lit solids: a key light that follows the camera, a sky/ground hemisphere and a highlight.
in vec3 v_world;
in vec3 v_normal;
in vec4 v_colour;

uniform vec3 u_eye;
uniform vec3 u_light_dir;  // toward the light
uniform int u_shadow;
uniform vec4 u_shadow_colour;

out vec4 frag_colour;

void main() {
  if (u_shadow == 1) {
    frag_colour = u_shadow_colour;
    return;
  }
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye - v_world);
  if (dot(n, v) < 0.0) n = -n;
  float diffuse = max(dot(n, u_light_dir), 0.0);
  float hemi = 0.5 + 0.5 * n.y;
  vec3 h = normalize(u_light_dir + v);
  float spec = pow(max(dot(n, h), 0.0), 40.0) * 0.28;
  float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * 0.15;
  vec3 base = v_colour.rgb;
  vec3 lit = base * (0.22 + 0.18 * hemi + 0.72 * diffuse) + vec3(spec + rim);
  frag_colour = vec4(lit, v_colour.a);
}
