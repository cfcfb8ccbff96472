#include "rig/weight_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace rig {

void accumulate(const VertexWeights& w, int joint_count, WeightStats* s) {
  const size_t jn = static_cast<size_t>(joint_count > 0 ? joint_count : 0);
  if (s->dominant.size() < jn) s->dominant.resize(jn, 0);
  const size_t n = w.vertex_count();
  s->vertices += n;
  s->influences += w.influences.size();
  for (size_t v = 0; v < n; ++v) {
    const uint32_t count = w.count(v);
    if (count > s->max_influences) s->max_influences = count;
    if (count > 4) {
      ++s->over_four;
      // The GPU path keeps the 4 largest and renormalises: what share of the sum is lost.
      float top[4] = {0, 0, 0, 0}, total = 0.0f;
      for (const Influence* i = w.begin(v); i != w.end(v); ++i) {
        if (!(i->weight > 0.0f) || !std::isfinite(i->weight)) continue;
        total += i->weight;
        float x = i->weight;
        for (float& t : top)
          if (x > t) std::swap(x, t);
      }
      const float kept = top[0] + top[1] + top[2] + top[3];
      if (total > 0.0f) s->max_dropped = std::max(s->max_dropped, (total - kept) / total);
    }
    float sum = 0.0f, best = 0.0f;
    int best_joint = -1;
    for (const Influence* i = w.begin(v); i != w.end(v); ++i) {
      const bool finite = std::isfinite(i->weight);
      if (!finite || i->weight < 0.0f || i->weight > 1.0f) ++s->out_of_range;
      if (!finite) continue;
      sum += i->weight;
      if (i->weight > 0.0f && i->joint < jn && (best_joint < 0 || i->weight > best)) {
        best = i->weight;
        best_joint = static_cast<int>(i->joint);
      }
    }
    if (best_joint < 0) {
      ++s->unweighted;
    } else {
      ++s->dominant[static_cast<size_t>(best_joint)];
      if (std::fabs(sum - 1.0f) > 1e-3f) ++s->sum_off;
    }
  }
}

void count_weighted_vertices(const VertexWeights& w, std::vector<uint32_t>* counts) {
  const size_t joints = counts->size();
  for (size_t v = 0; v < w.vertex_count(); ++v) {
    for (const Influence* i = w.begin(v); i != w.end(v); ++i) {
      if (!(i->weight > 0.0f) || i->joint >= joints) continue;
      // Lists are a few influences long: look back for the same joint rather than keep a set.
      bool seen = false;
      for (const Influence* k = w.begin(v); k != i && !seen; ++k) seen = k->joint == i->joint && k->weight > 0.0f;
      if (!seen) ++(*counts)[i->joint];
    }
  }
}

namespace {

std::string percent(float share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f%%", 100.0 * static_cast<double>(share));
  return text;
}

}  // namespace

void report(const WeightStats& s, const std::string& what, Diagnostics* out) {
  // The count and `one` when it is 1, `many` otherwise.
  auto add = [&](const char* code, size_t n, const std::string& one, const std::string& many) {
    if (n > 0) out->push_back({code, std::to_string(n) + " " + (n == 1 ? one : many)});
  };
  const std::string over = " more than 4 " + what + " influences (at most " + std::to_string(s.max_influences) +
                           "); the GPU keeps the 4 largest and renormalises them, dropping up to " +
                           percent(s.max_dropped) + " of ";
  add("weights.over_four", s.over_four, "vertex has" + over + "its weight",
      "vertices have" + over + "a vertex's weight");
  const std::string sum = " " + what + " weights that do not sum to 1 (off by more than 1e-3)";
  add("weights.sum", s.sum_off, "vertex has" + sum, "vertices have" + sum);
  add("weights.range", s.out_of_range, what + " weight lies outside [0,1] or is not finite",
      what + " weights lie outside [0,1] or are not finite");
  add("weights.unweighted", s.unweighted, "vertex has no " + what + " weight: it stays at its bind position",
      "vertices have no " + what + " weight: they stay at their bind position");
}

}  // namespace rig
