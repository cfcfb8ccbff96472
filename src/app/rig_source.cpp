#include "app/rig_source.h"

#include "rig/demo_rig.h"

namespace app {

io::LoadResult load_source(const std::string& source, const io::LoadOptions& options) {
  const std::string prefix = "demo:";
  if (source.compare(0, prefix.size(), prefix) != 0) return io::load_rig(source, options);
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

}  // namespace app
