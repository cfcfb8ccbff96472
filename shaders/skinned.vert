#version 330 core
// The skinned mesh: each vertex posed by up to 4 influences through skin(), which the skinning
// method's file defines (the row's shader_file in rig/skinning_methods.cpp, compiled after this
// one). The pose's per-joint palette (rig::SkinningPalette) comes from a texture buffer of
// RGBA32F texels, as many per joint as the method reads (linear blend: the three rows of the
// skinning matrix's affine 3x4 part; dual quaternions: four), so the joint count has no fixed
// limit.

layout(location = 0) in vec3 a_position;  // bind pose, model space
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uvec4 a_joints;
layout(location = 3) in vec4 a_weights;   // sum to 1, or all 0 for "keep the bind position"
layout(location = 4) in vec4 a_color;
layout(location = 5) in vec2 a_uv;        // base-colour texture coordinates, (0, 0) without a texture

uniform samplerBuffer u_skinning;
uniform mat4 u_view_projection;
uniform bool u_skin;  // false draws the bind pose

out vec3 v_normal;
out vec4 v_color;
out vec2 v_uv;

// Poses a bind-pose position and normal by the joints and weights (weights sum to 1).
void skin(uvec4 joints, vec4 weights, vec3 position, vec3 normal, out vec3 posed_position, out vec3 posed_normal);

void main() {
  vec3 posed = a_position, normal = a_normal;
  float total = a_weights.x + a_weights.y + a_weights.z + a_weights.w;
  if (u_skin && total > 0.0) skin(a_joints, a_weights, a_position, a_normal, posed, normal);
  v_normal = normal;
  v_color = a_color;
  v_uv = a_uv;
  gl_Position = u_view_projection * vec4(posed, 1.0);
}
