#pragma once
// Repairing the binary FBX that Assimp 5.2.5 writes, so that it holds what it was given. Seen in
// that writer's output (each one breaks the read-back of a rig):
// - no record list ends with its null record (25 zero bytes from version 7500 on, 13 before),
//   which every record holding records, or no properties, or being an AnimationStack or
//   AnimationLayer must have; readers that check, Assimp's own included ("FBX-Tokenize ... block
//   offset is out of range"), reject the whole file;
// - an AnimationStack's LocalStop and ReferenceStop are whole seconds (the clip length cut down),
//   and Assimp's reader drops every key after them;
// - a skin cluster's TransformLink is its bone node's rest transform and Transform the inverse
//   of that, whatever the aiBone's offset matrix says, so a mesh bound elsewhere than where its
//   bones rest reads back bound at the rest pose;
// - scale curves are connected to the property "Lcl Scale", which FBX does not have (it is "Lcl
//   Scaling"), so readers drop scale animation;
// - rotation keys are Euler angles in [-180, 180] each on its own, so a turn across 180 degrees
//   jumps by nearly a full turn between two keys, which Assimp's reader (it adds keys where an
//   angle changes by 180 or more) and any reader interpolating the angles play the long way.
// No Assimp type appears in this header.

#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace io::detail {

// A skin cluster's two matrices for the bone node called `node` (its name in the file):
// `link` the bone's model-space transform at bind time, `transform` the mesh's model transform
// in the bone's bind space (inverse(link) x the mesh node's world transform).
struct ClusterBind {
  std::string node;
  glm::mat4 link{1.0f}, transform{1.0f};
};

// What the file should hold.
struct FbxRepairs {
  std::vector<double> stack_durations_s;  // per AnimationStack, in file order
  std::vector<ClusterBind> binds;         // per bone node; clusters of other nodes keep theirs
};

// Rewrites `bytes`, a binary FBX file: adds the missing null records (moving every record's end
// offset to match), sets each AnimationStack's LocalStop and ReferenceStop to its duration (in
// FBX time, 46186158000 per second) and each cluster of a named bone node to its ClusterBind,
// connects scale curves to "Lcl Scaling" and moves each rotation angle by whole turns to within
// half a turn of the key before.
// Everything else, the footer included, is copied as it is. Returns an empty string, or why the
// file could not be followed (not binary FBX, a record ending outside the one holding it, more
// stacks than durations, cluster matrices or curve values that are not uncompressed arrays);
// `bytes` is then unchanged.
std::string repair_assimp_fbx(std::string* bytes, const FbxRepairs& repairs);

}  // namespace io::detail
