#include "rig/influence_prune.h"

#include <algorithm>
#include <cmath>

namespace rig {

size_t prune_influences(Influence* list, size_t count, const SchemeSettings& settings) {
  float sum = 0.0f;
  for (size_t i = 0; i < count; ++i) {
    float w = list[i].weight;
    w = std::isfinite(w) ? std::clamp(w, 0.0f, 1.0f) : 0.0f;
    list[i].weight = w;
    sum += w;
  }
  if (!(sum > 0.0f)) return 0;
  std::sort(list, list + count, [](const Influence& a, const Influence& b) {
    return a.weight != b.weight ? a.weight > b.weight : a.joint < b.joint;
  });
  const float floor = settings.prune_below * sum;
  const size_t most = static_cast<size_t>(std::max(settings.max_influences, 1));
  size_t kept = 0;
  float kept_sum = 0.0f;
  while (kept < count && kept < most && list[kept].weight > 0.0f && (kept == 0 || list[kept].weight >= floor)) {
    kept_sum += list[kept].weight;
    ++kept;
  }
  for (size_t i = 0; i < kept; ++i) list[i].weight /= kept_sum;
  return kept;
}

}  // namespace rig
