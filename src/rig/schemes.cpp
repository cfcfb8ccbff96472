#include "rig/schemes.h"

#include <algorithm>
#include <cmath>

#include "rig/scheme_heat.h"
#include "rig/scheme_nearest.h"
#include "rig/scheme_segment.h"
#include "rig/scheme_two_bone.h"
#include "rig/scheme_voxel.h"

namespace rig {

namespace {

// The file's own weights (what the artist painted), copied; a lone vertex has none to copy.
void authored_scheme(const SchemeInput& in, SchemeScratch*, VertexWeights* out) {
  if (in.mesh) {
    *out = in.mesh->authored;
  } else {
    out->offsets.assign(in.count + 1, 0);
    out->influences.clear();
  }
}

const std::array<SchemeInfo, kSchemeCount> kSchemes = {{
    {Scheme::kAuthored, "authored", "authored", "the weights stored in the file", SchemeWork::kFile, false,
     authored_scheme},
    {Scheme::kNearest, "nearest", "nearest joint", "each vertex bound with weight 1 to its nearest candidate joint",
     SchemeWork::kPerVertex, false, nearest_scheme},
    {Scheme::kTwoBone, "two-bone", "two nearest joints",
     "each vertex bound to its two nearest candidate joints, weighted by inverse distance", SchemeWork::kPerVertex,
     false, two_bone_scheme},
    {Scheme::kSegment, "segment", "nearest bone",
     "each vertex bound with weight 1 to the candidate whose bone segment (joint to child) is nearest",
     SchemeWork::kPerVertex, false, nearest_segment_scheme},
    {Scheme::kTwoSegment, "two-segment", "two nearest bones",
     "each vertex bound to the candidates of its two nearest bone segments, weighted by inverse distance",
     SchemeWork::kPerVertex, false, two_segment_scheme},
    {Scheme::kHeat, "heat", "bone heat",
     "bone heat diffusion over the welded surface from the nearest bone each vertex can see (Baran and Popovic)",
     SchemeWork::kGlobalSolve, true, heat_scheme},
    {Scheme::kVoxel, "voxel", "geodesic voxel",
     "each vertex bound to the bones nearest to it through the voxelised solid of the mesh, with the falloff of "
     "geodesic voxel binding (Dionne and de Lasa 2013)",
     SchemeWork::kGlobalSolve, true, voxel_scheme},
}};

}  // namespace

bool no_candidates(const SchemeInput& in, VertexWeights* out) {
  if (!in.candidates->joints.empty()) return false;
  out->offsets.assign(in.count + 1, 0);
  out->influences.clear();
  return true;
}

const char* to_string(SchemeWork work) {
  switch (work) {
    case SchemeWork::kFile:
      return "file";
    case SchemeWork::kPerVertex:
      return "per-vertex";
    case SchemeWork::kGlobalSolve:
      return "global-solve";
  }
  return "?";
}

const std::array<SchemeInfo, kSchemeCount>& schemes() {
  return kSchemes;
}

const SchemeInfo& scheme_info(Scheme scheme) {
  const size_t i = static_cast<size_t>(scheme);
  return kSchemes[i < kSchemeCount ? i : 0];
}

const char* to_string(Scheme scheme) {
  return scheme_info(scheme).name;
}

bool parse_scheme(const std::string& name, Scheme* out) {
  for (const SchemeInfo& row : kSchemes) {
    if (name == row.name) {
      *out = row.id;
      return true;
    }
  }
  return false;
}

bool compute_weights(Scheme scheme, const Mesh& mesh, const CandidateSet& candidates, SchemeScratch* scratch,
                     VertexWeights* out, const SchemeSettings* settings, SchemeProgress* progress) {
  SchemeInput in;
  in.positions = mesh.positions.data();
  in.count = mesh.positions.size();
  in.mesh = &mesh;
  in.candidates = &candidates;
  in.settings = settings;
  in.progress = progress;
  scratch->notes.clear();
  scheme_info(scheme).compute(in, scratch, out);
  if (progress && progress->cancelled()) return false;
  if (progress) progress->report(1.0f);
  return true;
}

SchemeSettings clamped(const SchemeSettings& s) {
  SchemeSettings c = s;
  c.max_influences = std::clamp(s.max_influences, 1, 8);
  c.prune_below = std::isnan(s.prune_below) ? SchemeSettings{}.prune_below : std::clamp(s.prune_below, 0.0f, 0.5f);
  c.voxel_resolution = s.voxel_resolution <= 0 ? 0 : std::clamp(s.voxel_resolution, 16, 1024);
  c.voxel_smoothing = std::clamp(s.voxel_smoothing, 0, 16);
  return c;
}

VertexWeights compute_weights(Scheme scheme, const Mesh& mesh, const CandidateSet& candidates) {
  SchemeScratch scratch;
  VertexWeights out;
  compute_weights(scheme, mesh, candidates, &scratch, &out);
  return out;
}

bool compute_one_vertex(Scheme scheme, const glm::vec3& position, const CandidateSet& candidates,
                        SchemeScratch* scratch, VertexWeights* out) {
  const SchemeInfo& row = scheme_info(scheme);
  if (row.work != SchemeWork::kPerVertex) return false;
  SchemeInput in;
  in.positions = &position;
  in.count = 1;
  in.candidates = &candidates;
  row.compute(in, scratch, out);
  return true;
}

}  // namespace rig
