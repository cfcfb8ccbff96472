#pragma once
// Per-vertex joint influences: the one representation shared by the file's weights and every
// computed scheme, so renderer, statistics and inspectors never care which produced them.

#include <cstdint>
#include <string>
#include <vector>

namespace rig {

// One joint's share of a vertex. `joint` indexes the Skeleton; `weight` is as given (authored
// weights are kept raw, computed schemes produce values in [0,1] summing to 1).
struct Influence {
  uint32_t joint;
  float weight;
};

// Compressed rows: the influences of vertex v are influences[offsets[v] .. offsets[v+1]).
// offsets has vertex_count()+1 entries and starts at 0; a vertex may have no influence.
struct VertexWeights {
  std::vector<uint32_t> offsets{0};
  std::vector<Influence> influences;

  size_t vertex_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  uint32_t count(size_t v) const { return offsets[v + 1] - offsets[v]; }
  const Influence* begin(size_t v) const { return influences.data() + offsets[v]; }
  const Influence* end(size_t v) const { return influences.data() + offsets[v + 1]; }
};

// Builds VertexWeights from unordered (vertex, joint, weight) triples, the form in which
// Assimp lists a bone's weights.
class WeightsBuilder {
 public:
  void add(uint32_t vertex, uint32_t joint, float weight) { entries_.push_back({vertex, {joint, weight}}); }
  // Returns the weights of `vertex_count` vertices, each vertex's influences ordered by
  // decreasing weight. Triples naming a vertex >= vertex_count are left out and counted in
  // `*dropped` when it is given.
  VertexWeights build(size_t vertex_count, size_t* dropped = nullptr) const;

 private:
  struct Entry {
    uint32_t vertex;
    Influence influence;
  };
  std::vector<Entry> entries_;
};

// Orders each vertex's influences by decreasing weight, keeping the order of equal weights.
void sort_influences(VertexWeights* weights);

// Returns an empty string when offsets are monotone, sized for `vertex_count` vertices and end
// at influences.size(), and every joint is below `joint_count`; otherwise the first problem.
std::string validate(const VertexWeights& weights, size_t vertex_count, int joint_count);

// Returns the joint with the largest weight of vertex v, or -1 when it has no influence.
int dominant_joint(const VertexWeights& weights, size_t v);

// Returns `weights` with each vertex's influences of one joint summed into one (at the place of
// the first), ordered by decreasing weight. Skinning is linear in the weights, so the pose is the
// same; formats that keep one weight per vertex and bone need it.
VertexWeights combine_repeated_joints(const VertexWeights& weights);

// Returns `weights` with each vertex holding at most `max_influences` (>= 1) influences: its
// largest (the earlier of equal ones), in decreasing order, scaled so that the vertex's sum of
// weights stays what it was (when the kept ones sum to more than 0). For formats that hold a
// fixed number per vertex (glTF through Assimp holds 4). `*cut`, when given, gets the number of
// vertices that lost influences.
VertexWeights keep_largest_influences(const VertexWeights& weights, int max_influences, size_t* cut = nullptr);

}  // namespace rig
