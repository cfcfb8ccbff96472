#include "session/rig_source.h"

#include "rig/demo_rig.h"
#include "rig/synthetic_rig.h"
#include "session/size_limits.h"

namespace session {

io::LoadResult load_source(const std::string& source, const io::LoadOptions& options, const ImportLimits& limits) {
  const std::string synthetic = "synthetic:";
  if (source.compare(0, synthetic.size(), synthetic) == 0) {
    io::LoadResult result;
    SyntheticSize size;
    result.error = parse_synthetic_size(source.substr(synthetic.size()), &size);
    if (!result.error.empty()) return result;
    rig::SyntheticRigSpec spec;
    spec.vertices = size.vertices;
    spec.joints = size.joints;
    result.rig = rig::make_synthetic_rig(spec);
    return result;
  }
  const std::string prefix = "demo:";
  if (source.compare(0, prefix.size(), prefix) != 0) return load_isolated(source, options, limits);
  io::LoadResult result;
  rig::Rig r;
  if (rig::make_demo_rig(source.substr(prefix.size()), &r)) {
    result.rig = std::move(r);
  } else {
    result.error = "no such demo rig (";
    const auto names = rig::demo_rig_names();
    for (size_t i = 0; i < names.size(); ++i) result.error += (i ? ", demo:" : "demo:") + names[i];
    result.error += ")";
  }
  return result;
}

}  // namespace session
