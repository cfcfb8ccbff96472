#version 330 core
// Headlight shading of the per-vertex colour; `u_flat` draws one colour unlit (wireframe).

in vec3 v_normal;
in vec4 v_color;

uniform vec3 u_light_dir;  // towards the light, view direction in model space
uniform bool u_flat;
uniform vec4 u_flat_color;

out vec4 frag_color;

void main() {
  if (u_flat) {
    frag_color = u_flat_color;
    return;
  }
  float len = length(v_normal);
  vec3 n = len > 0.0 ? v_normal / len : vec3(0.0, 0.0, 1.0);
  float diffuse = abs(dot(n, u_light_dir));  // two-sided: open meshes stay readable from inside
  frag_color = vec4(v_color.rgb * (0.3 + 0.7 * diffuse), 1.0);
}
