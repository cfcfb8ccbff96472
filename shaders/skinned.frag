#version 330 core
// Headlight shading of the per-vertex colour, times the mesh's base-colour texture when
// `u_textured` (the shaded view of a textured mesh); `u_flat` draws one colour unlit (wireframe).

in vec3 v_normal;
in vec4 v_color;
in vec2 v_uv;

uniform vec3 u_light_dir;  // towards the light, view direction in model space
uniform bool u_flat;
uniform vec4 u_flat_color;
uniform bool u_textured;
uniform sampler2D u_base_color;

out vec4 frag_color;

void main() {
  if (u_flat) {
    frag_color = u_flat_color;
    return;
  }
  float len = length(v_normal);
  vec3 n = len > 0.0 ? v_normal / len : vec3(0.0, 0.0, 1.0);
  float diffuse = abs(dot(n, u_light_dir));  // two-sided: open meshes stay readable from inside
  vec3 base = v_color.rgb;
  // Texture coordinates have v = 0 at the image's bottom (OpenGL's convention, which Assimp
  // gives for every format); the texture's rows were uploaded from the top.
  if (u_textured) base *= texture(u_base_color, vec2(v_uv.x, 1.0 - v_uv.y)).rgb;
  frag_color = vec4(base * (0.3 + 0.7 * diffuse), 1.0);
}
