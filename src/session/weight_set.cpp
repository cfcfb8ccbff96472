#include "session/weight_set.h"

#include <chrono>

namespace session {

WeightKey normalized(const WeightKey& key) {
  WeightKey k = key;
  const rig::SchemeWork work = rig::scheme_info(key.scheme).work;
  if (work == rig::SchemeWork::kFile) k.candidates = rig::Candidates::kBones;
  k.settings = work == rig::SchemeWork::kGlobalSolve ? rig::clamped(key.settings) : rig::SchemeSettings{};
  return k;
}

std::shared_ptr<const AuthoredReference> make_authored_reference(const rig::Rig& r) {
  if (!rig::has_authored_weights(r)) return nullptr;
  auto reference = std::make_shared<AuthoredReference>();
  reference->distinct = rig::distinct_positions(r);
  reference->authored.reserve(r.meshes.size());
  for (const rig::Mesh& m : r.meshes) reference->authored.push_back(m.authored);
  return reference;
}

bool compute_weight_set(const WeightInputs& in, const WeightKey& key, rig::SchemeScratch* scratch,
                        rig::SchemeProgress* progress, WeightSet* out) {
  const rig::Rig& r = *in.rig;
  out->key = normalized(key);
  out->weights.resize(r.meshes.size());
  out->packed.resize(r.meshes.size());
  out->notes.clear();
  const size_t total = r.vertex_count();
  size_t done = 0;
  const auto start = std::chrono::steady_clock::now();
  for (size_t m = 0; m < r.meshes.size(); ++m) {
    const size_t count = r.meshes[m].vertex_count();
    if (progress && total > 0)
      progress->set_span(static_cast<float>(done) / static_cast<float>(total),
                         static_cast<float>(done + count) / static_cast<float>(total));
    done += count;
    if (!rig::compute_weights(out->key.scheme, r.meshes[m], *in.candidates, scratch, &out->weights[m],
                              &out->key.settings, progress))
      return false;
    if (!scratch->notes.empty()) {
      if (!out->notes.empty()) out->notes += ' ';
      out->notes += r.meshes.size() > 1 ? r.meshes[m].name + ": " + scratch->notes : scratch->notes;
    }
  }
  const bool file = rig::scheme_info(out->key.scheme).work == rig::SchemeWork::kFile;
  SchemeReport& report = out->report;
  report = SchemeReport{};
  report.scheme = out->key.scheme;
  report.computed = true;
  report.compute_ms =
      file ? 0.0 : std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const int joints = r.skeleton.joint_count();
  out->weighted_counts.assign(static_cast<size_t>(joints > 0 ? joints : 0), 0u);
  for (size_t m = 0; m < r.meshes.size(); ++m) {
    rig::accumulate(out->weights[m], joints, &report.stats);
    rig::count_weighted_vertices(out->weights[m], &out->weighted_counts);
    rig::pack_weights(out->weights[m], &out->packed[m]);
  }
  if (progress && progress->cancelled()) return false;
  if (!file && in.distinct && in.authored) {
    report.vs_authored = rig::compare_weights(r, *in.distinct, out->weights, *in.authored);
    if (progress && progress->cancelled()) return false;
    report.deformation = rig::compare_deformation_by_method(r, *in.distinct, out->weights, *in.authored);
    if (progress && progress->cancelled()) return false;
    report.vs_authored_known = true;
  }
  if (progress) progress->set_span(0.0f, 1.0f);
  if (progress) progress->report(1.0f);
  return !(progress && progress->cancelled());
}

}  // namespace session
