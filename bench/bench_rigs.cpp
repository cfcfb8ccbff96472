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

const rig::Rig& synthetic_partial_keys(size_t vertices, int joints) {
  static std::map<std::tuple<size_t, int>, std::unique_ptr<rig::Rig>> cache;
  auto& slot = cache[{vertices, joints}];
  if (!slot) {
    rig::SyntheticRigSpec spec;
    spec.vertices = vertices;
    spec.joints = joints;
    spec.late_start_s = 0.5f;
    spec.early_end_s = 0.5f;
    slot = std::make_unique<rig::Rig>(rig::make_synthetic_rig(spec));
  }
  return *slot;
}

}  // namespace bench
