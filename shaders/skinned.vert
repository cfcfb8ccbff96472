#version 330 core
// Linear blend skinning of up to 4 influences per vertex. Skinning matrices (model x inverse
// bind, one per joint) come from a texture buffer, three RGBA32F texels per joint holding the
// rows of its affine 3x4 part, so the joint count has no fixed limit. Blending rows instead of
// columns needs 12 fetches per vertex instead of 16.

layout(location = 0) in vec3 a_position;  // bind pose, model space
layout(location = 1) in vec3 a_normal;
layout(location = 2) in uvec4 a_joints;
layout(location = 3) in vec4 a_weights;   // sum to 1, or all 0 for "keep the bind position"
layout(location = 4) in vec4 a_color;

uniform samplerBuffer u_skinning;
uniform mat4 u_view_projection;
uniform bool u_skin;  // false draws the bind pose

out vec3 v_normal;
out vec4 v_color;

void main() {
  vec4 r0 = vec4(1.0, 0.0, 0.0, 0.0), r1 = vec4(0.0, 1.0, 0.0, 0.0), r2 = vec4(0.0, 0.0, 1.0, 0.0);
  float total = a_weights.x + a_weights.y + a_weights.z + a_weights.w;
  if (u_skin && total > 0.0) {
    ivec4 base = ivec4(a_joints) * 3;
    r0 = a_weights.x * texelFetch(u_skinning, base.x) + a_weights.y * texelFetch(u_skinning, base.y) +
         a_weights.z * texelFetch(u_skinning, base.z) + a_weights.w * texelFetch(u_skinning, base.w);
    r1 = a_weights.x * texelFetch(u_skinning, base.x + 1) + a_weights.y * texelFetch(u_skinning, base.y + 1) +
         a_weights.z * texelFetch(u_skinning, base.z + 1) + a_weights.w * texelFetch(u_skinning, base.w + 1);
    r2 = a_weights.x * texelFetch(u_skinning, base.x + 2) + a_weights.y * texelFetch(u_skinning, base.y + 2) +
         a_weights.z * texelFetch(u_skinning, base.z + 2) + a_weights.w * texelFetch(u_skinning, base.w + 2);
  }
  vec4 p = vec4(a_position, 1.0);
  vec3 skinned = vec3(dot(r0, p), dot(r1, p), dot(r2, p));
  vec3 c0 = vec3(r0.x, r1.x, r2.x), c1 = vec3(r0.y, r1.y, r2.y), c2 = vec3(r0.z, r1.z, r2.z);
  // Cofactor of the blended 3x3: the inverse transpose up to scale, so normals stay
  // perpendicular under non-uniform scale; the sign keeps mirrored joints facing out.
  mat3 cofactor = mat3(cross(c1, c2), cross(c2, c0), cross(c0, c1));
  float det = dot(c0, cofactor[0]);
  v_normal = (det < 0.0 ? -1.0 : 1.0) * (cofactor * a_normal);
  v_color = a_color;
  gl_Position = u_view_projection * vec4(skinned, 1.0);
}
