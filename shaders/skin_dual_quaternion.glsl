// Dual quaternion skinning (rig::SkinningMethod::kDualQuaternion; the CPU path is
// rig/skinning_dual_quaternion.cpp). Four texels per joint (rig::DualQuatJoint): the rotation
// quaternion, the dual part carrying the translation, and the stretch S (xx yy zz xy, xz yz).
// The stretches blend linearly and apply first; the dual quaternions blend with each flipped to
// the hemisphere of the first influence's, are normalised and applied as a rigid motion.

vec3 rotate_by(vec4 q, vec3 v) {
  return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v);
}

void skin(uvec4 joints, vec4 weights, vec3 position, vec3 normal, out vec3 posed_position, out vec3 posed_normal) {
  ivec4 base = ivec4(joints) * 4;
  vec4 first = texelFetch(u_skinning, base.x);
  vec4 real = weights.x * first;
  vec4 dual = weights.x * texelFetch(u_skinning, base.x + 1);
  vec4 s0 = weights.x * texelFetch(u_skinning, base.x + 2);
  vec4 s1 = weights.x * texelFetch(u_skinning, base.x + 3);
  for (int k = 1; k < 4; ++k) {
    float w = weights[k];
    if (w == 0.0) continue;
    vec4 q = texelFetch(u_skinning, base[k]);
    float signed_w = dot(q, first) < 0.0 ? -w : w;
    real += signed_w * q;
    dual += signed_w * texelFetch(u_skinning, base[k] + 1);
    s0 += w * texelFetch(u_skinning, base[k] + 2);
    s1 += w * texelFetch(u_skinning, base[k] + 3);
  }
  float len = length(real);
  if (!(len > 0.0)) {
    posed_position = position;
    posed_normal = normal;
    return;
  }
  real /= len;
  dual /= len;
  mat3 s = mat3(vec3(s0.x, s0.w, s1.x), vec3(s0.w, s0.y, s1.y), vec3(s1.x, s1.y, s0.z));
  vec3 t = 2.0 * (real.w * dual.xyz - dual.w * real.xyz + cross(real.xyz, dual.xyz));
  posed_position = rotate_by(real, s * position) + t;
  // The stretch's cofactor keeps normals perpendicular under non-uniform scale; its sign keeps
  // mirrored joints facing out.
  mat3 cofactor = mat3(cross(s[1], s[2]), cross(s[2], s[0]), cross(s[0], s[1]));
  float det = dot(s[0], cofactor[0]);
  posed_normal = rotate_by(real, (det < 0.0 ? -1.0 : 1.0) * (cofactor * normal));
}
