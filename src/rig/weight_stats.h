#pragma once
// Statistics over a set of vertex weights, and the warnings they raise.

#include <cstdint>
#include <string>
#include <vector>

#include "rig/diagnostics.h"
#include "rig/weights.h"

namespace rig {

// Counts over every vertex of one or more meshes. A "sum off" vertex has |sum - 1| > 1e-3.
struct WeightStats {
  size_t vertices = 0;
  size_t influences = 0;
  uint32_t max_influences = 0;
  size_t over_four = 0;          // vertices with more than 4 influences
  float max_dropped = 0.0f;      // largest share of a vertex's weight beyond its 4 largest
  size_t sum_off = 0;            // vertices whose weights do not sum to 1
  size_t out_of_range = 0;       // influences with a weight outside [0,1] or not finite
  size_t unweighted = 0;         // vertices with no influence of positive weight
  std::vector<size_t> dominant;  // per joint: vertices for which it has the largest weight
};

// Adds the weights of one mesh to `stats`; `joint_count` sizes the per-joint arrays.
void accumulate(const VertexWeights& weights, int joint_count, WeightStats* stats);

// Adds to (*counts)[j], for every joint j below counts->size(), the number of vertices of
// `weights` that give j a weight > 0: a vertex that lists j twice counts once, a NaN or negative
// weight does not count, and joints at or past counts->size() are skipped. Allocates nothing.
void count_weighted_vertices(const VertexWeights& weights, std::vector<uint32_t>* counts);

// Appends one warning per kind of problem in `stats` (codes "weights.over_four", "weights.sum",
// "weights.range", "weights.unweighted"), each with a count and the word `what` ("authored").
void report(const WeightStats& stats, const std::string& what, Diagnostics* out);

}  // namespace rig
