#version 330 core
// Ground grid in data units (cm): 1 m squares everywhere, 10 cm lines near the character,
// everything fading with distance; the world X (red) and Z (blue) axes are tinted.
in vec2 v_xz;
uniform vec2 u_centre;
uniform float u_extent;
uniform float u_fine_radius;  // 10 cm lines fade out beyond this distance from the centre
out vec4 frag_colour;

float line_coverage(vec2 p, float spacing, float width_px) {
  vec2 c = p / spacing;
  vec2 d = max(fwidth(c), vec2(1e-5));
  vec2 g = abs(fract(c - 0.5) - 0.5) / d;  // distance to the nearest line, in pixels
  float cover = 1.0 - min(min(g.x, g.y) / width_px, 1.0);
  // Lines closer than ~3 pixels apart would alias into a grey mush: fade them out.
  float density = clamp(1.0 - (max(d.x, d.y) - 0.08) / 0.25, 0.0, 1.0);
  return cover * density;
}

void main() {
  float r = length(v_xz - u_centre);
  float fade = clamp(1.0 - r / u_extent, 0.0, 1.0);
  fade *= fade;
  float major = line_coverage(v_xz, 100.0, 1.3);
  float fine = line_coverage(v_xz, 10.0, 1.0) * clamp(1.0 - r / u_fine_radius, 0.0, 1.0);
  vec3 colour = vec3(0.55, 0.58, 0.62);
  float alpha = max(major * 0.75, fine * 0.35);
  vec2 axis_d = abs(v_xz) / max(fwidth(v_xz), vec2(1e-5));
  if (axis_d.y < 1.5) { colour = vec3(0.85, 0.30, 0.30); alpha = max(alpha, 0.8); }  // X axis (z=0)
  if (axis_d.x < 1.5) { colour = vec3(0.30, 0.45, 0.90); alpha = max(alpha, 0.8); }  // Z axis (x=0)
  // A faint floor so the shadow reads against it.
  vec3 floor_colour = vec3(0.20, 0.215, 0.235);
  float floor_alpha = 0.55 * fade;
  vec3 c = mix(floor_colour, colour, alpha);
  frag_colour = vec4(c, max(floor_alpha, alpha * fade));
}
