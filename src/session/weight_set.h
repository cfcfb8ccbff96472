#pragma once
// One finished weight computation of a loaded rig: a scheme's weights over every mesh under one
// (scheme, candidates, settings), their packed GPU form and their figures (statistics, time, the
// distance to the file's weights). Computed on the UI thread for a fast scheme, on the weight
// worker (session/weight_job.h) for a slow one, by `rigscope inspect` for every scheme; kept in
// the session's cache (session/weight_cache.h) so that switching back is instant.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rig/candidates.h"
#include "rig/packed_weights.h"
#include "rig/rig.h"
#include "rig/schemes.h"
#include "rig/skinning_methods.h"
#include "rig/weight_compare.h"
#include "rig/weight_stats.h"

namespace session {

// What a computation is: the same key on the same rig always gives the same weights.
struct WeightKey {
  rig::Scheme scheme = rig::Scheme::kAuthored;
  rig::Candidates candidates = rig::Candidates::kBones;
  rig::SchemeSettings settings;

  bool operator==(const WeightKey& o) const {
    return scheme == o.scheme && candidates == o.candidates && settings == o.settings;
  }
  bool operator!=(const WeightKey& o) const { return !(*this == o); }
};

// Returns `key` with what its scheme does not read set to the default, so that keys giving the
// same weights compare equal: the file's weights depend on neither candidates nor settings, a
// per-vertex scheme's not on the settings; the settings are clamped (rig::clamped).
WeightKey normalized(const WeightKey& key);

// Statistics of one weighting scheme over every mesh of the rig.
struct SchemeReport {
  rig::Scheme scheme = rig::Scheme::kAuthored;
  // False until the scheme has been computed (the editor computes each scheme when first asked
  // for); the other members are then zero.
  bool computed = false;
  rig::WeightStats stats;
  double compute_ms = 0.0;  // wall time to compute the weights of every mesh (0 for the file's)
  // Against the file's authored weights (rig/weight_compare.h), when it has any (vs_authored_known).
  bool vs_authored_known = false;
  rig::WeightDifference vs_authored;
  // With vs_authored: per skinning method (indexed by rig::SkinningMethod), the posed distance to
  // the file's weights over every clip frame (rig::compare_deformation_by_method, both as the GPU
  // keeps them: the 4 largest renormalised) with both skinned by that method.
  rig::DeformationByMethod deformation;
};

// A finished computation. Immutable once made; shared between the cache, the session showing it
// and the worker that made it.
struct WeightSet {
  WeightKey key;                            // normalized
  std::vector<rig::VertexWeights> weights;  // per mesh of the rig
  std::vector<rig::PackedWeights> packed;   // per mesh: the 4 largest, as the GPU draws them
  std::vector<uint32_t> weighted_counts;    // per joint: vertices it weights (rig::count_weighted_vertices)
  SchemeReport report;                      // computed = true
  std::string notes;                        // what the scheme had to say (SchemeScratch::notes), or empty
};

// What the comparison with the file's weights reads, found once per load: per mesh the first
// vertex of each distinct bind position (rig::distinct_positions) and the authored weights.
struct AuthoredReference {
  std::vector<std::vector<uint32_t>> distinct;
  std::vector<rig::VertexWeights> authored;
};

// The reference of `rig`, or null when it has no authored weights (rig::has_authored_weights).
// Allocates; O(vertices log vertices).
std::shared_ptr<const AuthoredReference> make_authored_reference(const rig::Rig& rig);

// What a computation reads besides its key; every pointer stays valid and unchanged while it runs.
struct WeightInputs {
  const rig::Rig* rig = nullptr;
  const rig::CandidateSet* candidates = nullptr;  // rig::make_candidates(rig->skeleton, key.candidates)
  // When the rig has authored weights: rig::distinct_positions(*rig) and the meshes' authored
  // weights, one per mesh (what rig::compare_weights reads); the report then has vs_authored.
  // Both null otherwise.
  const std::vector<std::vector<uint32_t>>* distinct = nullptr;
  const std::vector<rig::VertexWeights>* authored = nullptr;

  // The inputs for `rig` and `candidates` with `reference`'s members (null: no comparison).
  static WeightInputs of(const rig::Rig& rig, const rig::CandidateSet& candidates, const AuthoredReference* reference) {
    WeightInputs in;
    in.rig = &rig;
    in.candidates = &candidates;
    in.distinct = reference ? &reference->distinct : nullptr;
    in.authored = reference ? &reference->authored : nullptr;
    return in;
  }
};

// Computes `key`'s weights over every mesh of `in.rig` into `out` (every member set, storage
// reused), with `progress` (null: none) given each mesh's share of [0, 1] by vertex count, then
// the statistics and, with in.distinct, the comparison with the authored weights (their L1 and
// the deformation over every clip frame: O(frames x vertices), which is why a rig whose frames
// times vertices exceed RigSession's budget computes on the worker). Returns false
// when progress's cancel request stopped it (`out` is then unspecified). Allocates.
bool compute_weight_set(const WeightInputs& in, const WeightKey& key, rig::SchemeScratch* scratch,
                        rig::SchemeProgress* progress, WeightSet* out);

}  // namespace session
