#include "session/weight_cache.h"

namespace session {

const std::shared_ptr<const WeightSet>* WeightCache::find(const WeightKey& key) const {
  const WeightKey k = normalized(key);
  for (const std::shared_ptr<const WeightSet>& set : sets_)
    if (set->key == k) return &set;
  return nullptr;
}

void WeightCache::insert(std::shared_ptr<const WeightSet> set) {
  if (!set) return;
  for (std::shared_ptr<const WeightSet>& kept : sets_) {
    if (kept->key == set->key) {
      kept = std::move(set);
      return;
    }
  }
  sets_.push_back(std::move(set));
}

}  // namespace session
