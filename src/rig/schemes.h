#pragma once
// The table of weighting schemes: every source of weights a rig can be shown with, one row each.
// The CLI's --scheme names and --help, the Weights and Vertex panels, inspect (text and JSON),
// the fuzzer and the tests read this table and nothing else, so a new scheme is its own file
// (a SchemeFunction) plus one row in schemes.cpp and one enumerator here.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "rig/candidates.h"
#include "rig/mesh.h"
#include "rig/nearest_joints.h"
#include "rig/weights.h"

namespace rig {

// A scheme's id: its row in schemes(), in table order.
enum class Scheme : uint8_t { kAuthored, kNearest, kTwoBone, kSegment, kTwoSegment, kHeat, kVoxel };
inline constexpr size_t kSchemeCount = 7;

// What a scheme needs to compute a vertex's weights.
enum class SchemeWork : uint8_t {
  kFile,         // nothing: the weights stored in the file, copied
  kPerVertex,    // the vertex's own bind position and the candidates: one vertex can be computed alone
  kGlobalSolve,  // the whole mesh at once (a solve over its surface): no vertex can be computed alone
};

// Returns "file", "per-vertex" or "global-solve" (the JSON value of inspect's "work").
const char* to_string(SchemeWork work);

// The settings of the solving schemes (heat, voxel); the per-vertex schemes have none. Part of a
// computation's identity: weights computed under other settings are other weights.
struct SchemeSettings {
  // At most this many influences per vertex (1..8), the largest, renormalised to sum 1.
  int max_influences = 4;
  // Weights below this share (0..0.5) are dropped before renormalising.
  float prune_below = 0.01f;
  // voxel: cells along the longest side of the model's bounds (16..1024); 0 chooses it from the
  // model's size (rig/scheme_voxel.h says how).
  int voxel_resolution = 0;
  // voxel: passes of smoothing over the mesh's edges after binding (0..16). None by default: on
  // the test models two passes brought the weights further from the authored ones on four of
  // seven, rigged_simple by 0.056 in mean L1 (docs/WEIGHTS.md).
  int voxel_smoothing = 0;

  bool operator==(const SchemeSettings& o) const {
    return max_influences == o.max_influences && prune_below == o.prune_below &&
           voxel_resolution == o.voxel_resolution && voxel_smoothing == o.voxel_smoothing;
  }
  bool operator!=(const SchemeSettings& o) const { return !(*this == o); }
};

// Returns `settings` with every field brought into its range (a NaN prune_below becomes the default).
SchemeSettings clamped(const SchemeSettings& settings);

// How far a running computation has got, and a request to stop it; shared between the thread that
// computes and the one that shows it (every member is safe to use from both).
class SchemeProgress {
 public:
  // The part of the whole that the next report()s cover: a caller computing several meshes gives
  // each its share of [0, 1]. Set it only between computations.
  void set_span(float begin, float end) {
    begin_ = begin;
    end_ = end;
  }
  // Called by a scheme with its own fraction done (0..1); stores the span's share of it.
  void report(float fraction) { fraction_.store(begin_ + (end_ - begin_) * fraction, std::memory_order_relaxed); }
  // The fraction of the whole done, 0..1.
  float fraction() const { return fraction_.load(std::memory_order_relaxed); }
  // Asks the computation to stop; it returns at its next check (within a few milliseconds).
  void cancel() { cancel_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancel_.load(std::memory_order_relaxed); }

 private:
  std::atomic<float> fraction_{0.0f};
  std::atomic<bool> cancel_{false};
  float begin_ = 0.0f, end_ = 1.0f;
};

// What a scheme computes from: `count` bind positions (model space); the mesh they belong to
// (its authored weights and triangles), or null when the positions are a lone picked vertex,
// which only kPerVertex schemes accept; the candidate joints; the settings (null: the defaults);
// where to report progress and read a cancel request (null: neither).
struct SchemeInput {
  const glm::vec3* positions = nullptr;
  size_t count = 0;
  const Mesh* mesh = nullptr;
  const CandidateSet* candidates = nullptr;
  const SchemeSettings* settings = nullptr;
  SchemeProgress* progress = nullptr;
};

// Working memory of the computed schemes, kept between calls so that switching allocates nothing
// once the buffers have grown to the mesh.
struct SchemeScratch {
  std::vector<NearestPair> pairs;
  // What the last computation has to tell the user, one sentence (a fallback and how many
  // vertices it took); empty when nothing. Set by every computation.
  std::string notes;
};

// For a row function: when `input` has no candidate joint, gives every vertex no influence and
// returns true (the row then has nothing to compute); else returns false and changes nothing.
bool no_candidates(const SchemeInput& input, VertexWeights* out);

// Computes the weights of every input vertex into `out` (storage reused): weights in [0, 1]
// summing to 1 per vertex, or no influence where the scheme has nothing to bind to (no
// candidate). A scheme that can take long checks input.progress's cancel request and returns
// early when it is set, leaving `out` unspecified. Never throws except std::bad_alloc.
using SchemeFunction = void (*)(const SchemeInput& input, SchemeScratch* scratch, VertexWeights* out);

// One row of the table.
struct SchemeInfo {
  Scheme id;
  const char* name;     // the CLI's --scheme value and the JSON "scheme" value: lower case, no spaces
  const char* label;    // for people: panel buttons and headings
  const char* summary;  // one sentence for --help and the panel's tooltip
  SchemeWork work;
  // True when a switch may take longer than a frame (about 16 ms) on a mesh of 50,000 vertices;
  // the Weights panel marks such a scheme and inspect's JSON says it ("slow").
  bool slow;
  SchemeFunction compute;
};

// The table: kSchemeCount rows, row i has id Scheme(i).
const std::array<SchemeInfo, kSchemeCount>& schemes();

// The row of `scheme` (any value of the enum).
const SchemeInfo& scheme_info(Scheme scheme);

// Returns the row's name ("authored", "nearest", "two-bone", ...).
const char* to_string(Scheme scheme);

// Parses a row's name (exact, lower case); returns false and leaves `out` alone otherwise.
bool parse_scheme(const std::string& name, Scheme* out);

// Returns the weights of `mesh` under `scheme`: a copy of the authored weights, or the computed
// ones over `candidates`. Allocates.
VertexWeights compute_weights(Scheme scheme, const Mesh& mesh, const CandidateSet& candidates);

// compute_weights into caller-owned storage: `out`'s and `scratch`'s vectors are reused, so a
// live switch on a loaded mesh neither allocates nor faults in fresh pages. Same results. With
// `settings` (null: the defaults) and `progress` (null: none). Returns false when the progress's
// cancel request stopped it (`out` is then unspecified), true otherwise.
bool compute_weights(Scheme scheme, const Mesh& mesh, const CandidateSet& candidates, SchemeScratch* scratch,
                     VertexWeights* out, const SchemeSettings* settings = nullptr, SchemeProgress* progress = nullptr);

// The weights of one vertex at bind position `position` under a kPerVertex scheme, into `out`
// (one vertex; storage reused). Returns false, leaving `out` alone, for a scheme of another kind.
bool compute_one_vertex(Scheme scheme, const glm::vec3& position, const CandidateSet& candidates,
                        SchemeScratch* scratch, VertexWeights* out);

}  // namespace rig
