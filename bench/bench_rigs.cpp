#include "bench_rigs.h"

#include <map>
#include <memory>
#include <tuple>

#include "rig/synthetic_rig.h"

namespace bench {

const rig::Rig& synthetic(size_t vertices, int joints, int influences) {
  static std::map<std::tuple<size_t, int, int>, std::unique_ptr<rig::Rig>> cache;
  auto& slot = cache[{vertices, joints, influences}];
  if (!slot) {
    rig::SyntheticRigSpec spec;
    spec.vertices = vertices;
    spec.joints = joints;
    spec.influences = influences;
    slot = std::make_unique<rig::Rig>(rig::make_synthetic_rig(spec));
  }
  return *slot;
}

}  // namespace bench
