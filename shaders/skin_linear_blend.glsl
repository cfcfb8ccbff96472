// Linear blend skinning (rig::SkinningMethod::kLinearBlend): the weighted sum of the joints'
// skinning matrices. Blending rows instead of columns needs 12 fetches per vertex instead of 16.
void skin(uvec4 joints, vec4 weights, vec3 position, vec3 normal, out vec3 posed_position, out vec3 posed_normal) {
  ivec4 base = ivec4(joints) * 3;
  vec4 r0 = weights.x * texelFetch(u_skinning, base.x) + weights.y * texelFetch(u_skinning, base.y) +
            weights.z * texelFetch(u_skinning, base.z) + weights.w * texelFetch(u_skinning, base.w);
  vec4 r1 = weights.x * texelFetch(u_skinning, base.x + 1) + weights.y * texelFetch(u_skinning, base.y + 1) +
            weights.z * texelFetch(u_skinning, base.z + 1) + weights.w * texelFetch(u_skinning, base.w + 1);
  vec4 r2 = weights.x * texelFetch(u_skinning, base.x + 2) + weights.y * texelFetch(u_skinning, base.y + 2) +
            weights.z * texelFetch(u_skinning, base.z + 2) + weights.w * texelFetch(u_skinning, base.w + 2);
  vec4 p = vec4(position, 1.0);
  posed_position = vec3(dot(r0, p), dot(r1, p), dot(r2, p));
  vec3 c0 = vec3(r0.x, r1.x, r2.x), c1 = vec3(r0.y, r1.y, r2.y), c2 = vec3(r0.z, r1.z, r2.z);
  // Cofactor of the blended 3x3: the inverse transpose up to scale, so normals stay
  // perpendicular under non-uniform scale; the sign keeps mirrored joints facing out.
  mat3 cofactor = mat3(cross(c1, c2), cross(c2, c0), cross(c0, c1));
  float det = dot(c0, cofactor[0]);
  posed_normal = (det < 0.0 ? -1.0 : 1.0) * (cofactor * normal);
}
