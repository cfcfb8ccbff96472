#pragma once
// The distance between two vertices' weights, as rigscope compare and the difference view measure
// it: each vertex's weights made a distribution (weights that are not positive and finite left
// out, a joint listed twice summed, the rest divided by their sum), then compared joint by joint.
// Allocation-free, for the per-vertex colour loops.

#include <cmath>
#include <cstddef>

#include "rig/weights.h"

namespace rig {

namespace detail {

inline bool usable(const Influence& i) {
  return i.weight > 0.0f && std::isfinite(i.weight);
}

// The usable weight of `joint` in [begin, end), summed.
inline double joint_total(const Influence* begin, const Influence* end, uint32_t joint) {
  double sum = 0.0;
  for (const Influence* i = begin; i != end; ++i)
    if (i->joint == joint && usable(*i)) sum += i->weight;
  return sum;
}

inline bool seen_before(const Influence* begin, const Influence* at, uint32_t joint) {
  for (const Influence* i = begin; i != at; ++i)
    if (i->joint == joint && usable(*i)) return true;
  return false;
}

}  // namespace detail

// Calls f(joint, share_a, share_b) once for every joint with a usable weight in vertex va of `a`
// or vertex vb of `b`: its share of each vertex's distribution (0 where the vertex lacks the joint
// or has no usable weight at all). Joints come in the order they first appear, those of `a` first.
// O(k^2) for k influences; allocates nothing.
template <class F>
void visit_shares(const VertexWeights& a, size_t va, const VertexWeights& b, size_t vb, F&& f) {
  const Influence *a0 = a.begin(va), *a1 = a.end(va), *b0 = b.begin(vb), *b1 = b.end(vb);
  double total_a = 0.0, total_b = 0.0;
  for (const Influence* i = a0; i != a1; ++i) total_a += detail::usable(*i) ? i->weight : 0.0;
  for (const Influence* i = b0; i != b1; ++i) total_b += detail::usable(*i) ? i->weight : 0.0;
  const double scale_a = total_a > 0.0 && std::isfinite(total_a) ? 1.0 / total_a : 0.0;
  const double scale_b = total_b > 0.0 && std::isfinite(total_b) ? 1.0 / total_b : 0.0;
  for (const Influence* i = a0; i != a1; ++i) {
    if (!detail::usable(*i) || detail::seen_before(a0, i, i->joint)) continue;
    f(i->joint, detail::joint_total(a0, a1, i->joint) * scale_a, detail::joint_total(b0, b1, i->joint) * scale_b);
  }
  for (const Influence* i = b0; i != b1; ++i) {
    if (!detail::usable(*i) || detail::seen_before(b0, i, i->joint) || detail::joint_total(a0, a1, i->joint) > 0.0)
      continue;
    f(i->joint, 0.0, detail::joint_total(b0, b1, i->joint) * scale_b);
  }
}

// True when vertex v of `w` has a usable weight (positive and finite): one that a distribution is
// made of.
inline bool has_usable_weight(const VertexWeights& w, size_t v) {
  for (const Influence* i = w.begin(v); i != w.end(v); ++i)
    if (detail::usable(*i)) return true;
  return false;
}

// The L1 distance of the two distributions: 0 identical, 2 disjoint, 1 from a vertex without
// usable weight to any distribution (0 between two such vertices).
inline double weight_l1(const VertexWeights& a, size_t va, const VertexWeights& b, size_t vb) {
  double l1 = 0.0;
  visit_shares(a, va, b, vb, [&](uint32_t, double x, double y) { l1 += std::fabs(x - y); });
  return l1;
}

}  // namespace rig
