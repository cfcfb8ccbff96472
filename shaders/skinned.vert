#version 330 core
// Linear blend skinning of up to 4 influences per vertex. Skinning matrices (model x inverse
// bind, one per joint) come from a texture buffer, four RGBA32F texels per joint, so the joint
// count has no fixed limit.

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

mat4 joint_matrix(uint joint) {
  int base = int(joint) * 4;
  return mat4(texelFetch(u_skinning, base), texelFetch(u_skinning, base + 1), texelFetch(u_skinning, base + 2),
              texelFetch(u_skinning, base + 3));
}

void main() {
  mat4 skin = mat4(1.0);
  float total = a_weights.x + a_weights.y + a_weights.z + a_weights.w;
  if (u_skin && total > 0.0) {
    skin = a_weights.x * joint_matrix(a_joints.x) + a_weights.y * joint_matrix(a_joints.y) +
           a_weights.z * joint_matrix(a_joints.z) + a_weights.w * joint_matrix(a_joints.w);
  }
  vec3 c0 = skin[0].xyz, c1 = skin[1].xyz, c2 = skin[2].xyz;
  // Cofactor of the blended 3x3: the inverse transpose up to scale, so normals stay
  // perpendicular under non-uniform scale; the sign keeps mirrored joints facing out.
  mat3 cofactor = mat3(cross(c1, c2), cross(c2, c0), cross(c0, c1));
  float det = dot(c0, cofactor[0]);
  v_normal = (det < 0.0 ? -1.0 : 1.0) * (cofactor * a_normal);
  v_color = a_color;
  gl_Position = u_view_projection * (skin * vec4(a_position, 1.0));
}
