#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "app/commands.h"
#include "app/rig_json.h"
#include "app/rig_source.h"

namespace app {

namespace {

// Writes `text` to a temporary file beside `path` and renames it into place, so that an
// interrupted write leaves any earlier file whole. Returns an empty string or the reason.
std::string write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return "cannot create '" + tmp + "'";
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      return "cannot write '" + tmp + "'";
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return "cannot rename into '" + path + "'";
  }
  return {};
}

}  // namespace

int run_weights(const WeightsArgs& args) {
  const io::LoadResult loaded = load_source(args.source);
  if (!loaded.ok()) return report_load_failure(args.source, loaded.error);
  const rig::Rig& r = *loaded.rig;
  const rig::CandidateSet candidates = rig::make_candidates(r.skeleton, args.candidates);
  std::vector<rig::VertexWeights> weights;
  weights.reserve(r.meshes.size());
  for (const rig::Mesh& m : r.meshes) weights.push_back(rig::compute_weights(args.scheme, m, candidates));
  const std::string error =
      write_atomically(args.output, weights_to_json(r, args.scheme, args.candidates, weights).dump(1) + "\n");
  if (!error.empty()) {
    std::fprintf(stderr, "rigscope: %s\n", error.c_str());
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace app
