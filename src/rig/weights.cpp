#include "rig/weights.h"

#include <algorithm>
#include <string>

namespace rig {

VertexWeights WeightsBuilder::build(size_t vertex_count, size_t* dropped) const {
  VertexWeights w;
  w.offsets.assign(vertex_count + 1, 0);
  size_t out_of_range = 0;
  for (const Entry& e : entries_) {
    if (e.vertex < vertex_count) {
      ++w.offsets[e.vertex + 1];
    } else {
      ++out_of_range;
    }
  }
  if (dropped) *dropped = out_of_range;
  for (size_t v = 0; v < vertex_count; ++v) w.offsets[v + 1] += w.offsets[v];
  w.influences.resize(w.offsets.back());
  std::vector<uint32_t> fill(w.offsets.begin(), w.offsets.end() - 1);
  for (const Entry& e : entries_)
    if (e.vertex < vertex_count) w.influences[fill[e.vertex]++] = e.influence;
  sort_influences(&w);
  return w;
}

void sort_influences(VertexWeights* w) {
  // Insertion sort per vertex: lists are a handful long, and std::stable_sort would allocate a
  // buffer for every vertex. Stable, so equal weights keep the order the file gave them.
  const size_t n = w->vertex_count();
  for (size_t v = 0; v < n; ++v) {
    Influence* first = w->influences.data() + w->offsets[v];
    Influence* last = w->influences.data() + w->offsets[v + 1];
    for (Influence* i = first + (first != last ? 1 : 0); i < last; ++i) {
      const Influence x = *i;
      Influence* j = i;
      for (; j > first && (j - 1)->weight < x.weight; --j) *j = *(j - 1);
      *j = x;
    }
  }
}

std::string validate(const VertexWeights& w, size_t vertex_count, int joint_count) {
  if (w.offsets.size() != vertex_count + 1)
    return "weights are sized for " + std::to_string(w.vertex_count()) + " vertices, the mesh has " +
           std::to_string(vertex_count);
  if (w.offsets.front() != 0 || w.offsets.back() != w.influences.size())
    return "weight offsets do not span the influence list";
  for (size_t v = 0; v < vertex_count; ++v)
    if (w.offsets[v + 1] < w.offsets[v]) return "weight offsets decrease at vertex " + std::to_string(v);
  for (const Influence& i : w.influences)
    if (static_cast<int64_t>(i.joint) >= joint_count)
      return "an influence names joint " + std::to_string(i.joint) + " of " + std::to_string(joint_count);
  return {};
}

int dominant_joint(const VertexWeights& w, size_t v) {
  int best = -1;
  float best_w = 0.0f;
  for (const Influence* i = w.begin(v); i != w.end(v); ++i) {
    if (best < 0 || i->weight > best_w) {
      best = static_cast<int>(i->joint);
      best_w = i->weight;
    }
  }
  return best;
}

VertexWeights combine_repeated_joints(const VertexWeights& w) {
  VertexWeights out;
  out.offsets.assign(w.vertex_count() + 1, 0);
  out.influences.reserve(w.influences.size());
  for (size_t v = 0; v < w.vertex_count(); ++v) {
    const size_t first = out.influences.size();
    for (const Influence* i = w.begin(v); i != w.end(v); ++i) {
      auto same = std::find_if(out.influences.begin() + static_cast<std::ptrdiff_t>(first), out.influences.end(),
                               [i](const Influence& o) { return o.joint == i->joint; });
      if (same == out.influences.end()) {
        out.influences.push_back(*i);
      } else {
        same->weight += i->weight;
      }
    }
    out.offsets[v + 1] = static_cast<uint32_t>(out.influences.size());
  }
  sort_influences(&out);
  return out;
}

VertexWeights keep_largest_influences(const VertexWeights& w, int max_influences, size_t* cut) {
  const size_t keep = static_cast<size_t>(std::max(max_influences, 1));
  VertexWeights out;
  out.offsets.assign(w.vertex_count() + 1, 0);
  out.influences.reserve(w.influences.size());
  size_t lost = 0;
  std::vector<Influence> row;
  for (size_t v = 0; v < w.vertex_count(); ++v) {
    row.assign(w.begin(v), w.end(v));
    std::stable_sort(row.begin(), row.end(),
                     [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
    if (row.size() > keep) {
      ++lost;
      float all = 0.0f, kept = 0.0f;
      for (size_t k = 0; k < row.size(); ++k) {
        all += row[k].weight;
        if (k < keep) kept += row[k].weight;
      }
      row.resize(keep);
      if (kept > 0.0f)
        for (Influence& i : row) i.weight *= all / kept;
    }
    out.influences.insert(out.influences.end(), row.begin(), row.end());
    out.offsets[v + 1] = static_cast<uint32_t>(out.influences.size());
  }
  if (cut) *cut = lost;
  return out;
}

}  // namespace rig
