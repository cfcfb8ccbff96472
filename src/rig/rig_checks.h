#pragma once
// Degenerate data that loads but misleads: the warnings a rigger needs to see before trusting
// what the viewport shows. Each check appends at most one rig::Diagnostic per kind, with a count
// and the first offender named. Lengths are compared against a tolerance of 1e-5 of the rig's
// size (the diagonal of the box around its joints and vertices), so "coincident" means "closer
// than that".

#include <vector>

#include "rig/clip.h"
#include "rig/diagnostics.h"
#include "rig/mesh.h"
#include "rig/rig.h"
#include "rig/skeleton.h"

namespace rig {

// The joint count above which 8-bit joint indices (glTF's UNSIGNED_BYTE JOINTS_0, the 256-bone
// limit of many engines) cannot address every joint. rigscope itself has no fixed limit.
inline constexpr int kByteIndexJointLimit = 256;

// Returns the tolerance for a rig: 1e-5 of its size, or 1e-9 for an empty or point-sized one.
float degenerate_tolerance(const Skeleton& skeleton, const std::vector<Mesh>& meshes);

// "skeleton.coincident_joints" (two bones that are not parent and child at one bind position),
// "skeleton.zero_length_bone" (a bone at its parent bone's bind position), "skeleton.joint_limit"
// (more than kByteIndexJointLimit joints). Only bones (joints the file binds vertices to) count
// for the first two: a root bone at its armature node's origin is normal.
void check_skeleton(const Skeleton& skeleton, float tolerance, Diagnostics* out);

// "mesh.vertex_on_joint": vertices at a joint's bind position, where distance-based weighting
// has no direction to go by.
void check_meshes(const Skeleton& skeleton, const std::vector<Mesh>& meshes, float tolerance, Diagnostics* out);

// "clip.zero_scale" (scale keys with a component of 0: the joint and its children collapse),
// "clip.single_key" (channels with one key: constant), "clip.duplicate_key_times" (two keys of a
// channel at one time: a jump), "clip.negative_key_times" (keys before the clip's start).
// `skeleton` names the joints.
void check_clip(const Clip& clip, const Skeleton& skeleton, Diagnostics* out);

// All of the above for a converted rig.
void check_rig(const Rig& rig, Diagnostics* out);

}  // namespace rig
