#pragma once
// The finished weight computations of the loaded rig, one per (scheme, candidates, settings), so
// that switching back to weights computed before shows them at once. Cleared on load.

#include <memory>
#include <vector>

#include "session/weight_set.h"

namespace session {

class WeightCache {
 public:
  // The set computed for `key` (normalized first), or null. Allocates nothing: the editor asks
  // every frame.
  const std::shared_ptr<const WeightSet>* find(const WeightKey& key) const;
  // Keeps `set` (under its own key, which compute_weight_set normalized), replacing one of the
  // same key. Null is ignored.
  void insert(std::shared_ptr<const WeightSet> set);
  void clear() { sets_.clear(); }
  // Every set kept, in the order first computed.
  const std::vector<std::shared_ptr<const WeightSet>>& sets() const { return sets_; }

 private:
  std::vector<std::shared_ptr<const WeightSet>> sets_;
};

}  // namespace session
