#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/progress_line.h"
#include "rig/weight_compare.h"
#include "rig/weight_stats.h"
#include "session/rig_source.h"
#include "session/weight_set.h"

namespace app {

namespace {

using nlohmann::json;

// The joints that differ most, at most this many per scheme.
constexpr size_t kJointsShown = 5;

// One scheme's row: its own statistics, and with authored weights its difference to them.
struct SchemeResult {
  const rig::SchemeInfo* row = nullptr;
  double ms = 0.0;  // computing the weights of every mesh
  rig::WeightStats stats;
  rig::WeightDifference weights;
  // Per skinning method (indexed by rig::SkinningMethod), with authored weights.
  rig::DeformationByMethod deformation;
  std::string notes;  // what the scheme had to say (a fallback and how many vertices took it)
};

json deformation_json(const rig::DeformationDifference& d) {
  return {{"mean_percent", d.mean_percent},
          {"max_percent", d.max_percent},
          {"moved_over_1_percent", d.moved_over_1_percent}};
}

std::string report_json(const rig::Rig& r, const CompareArgs& args, bool authored, size_t positions,
                        const std::vector<SchemeResult>& results, const rig::WeightStats& authored_stats,
                        const rig::DeformationDifference& four) {
  json schemes = json::array();
  for (const SchemeResult& s : results) {
    json row = {{"scheme", s.row->name},
                {"label", s.row->label},
                {"ms", s.ms},
                {"weights",
                 {{"max_influences", s.stats.max_influences},
                  {"unweighted", s.stats.unweighted},
                  {"sum_off", s.stats.sum_off}}},
                {"notes", s.notes}};
    if (authored) {
      json joints = json::array();
      for (size_t k = 0; k < s.weights.joints.size() && k < kJointsShown; ++k) {
        const rig::JointDifference& j = s.weights.joints[k];
        joints.push_back({{"joint", r.skeleton.names[j.joint]}, {"index", j.joint}, {"l1", j.l1}});
      }
      row["mean_l1"] = s.weights.mean_l1;
      row["dominant_agreement"] = s.weights.dominant_agreement;
      row["share_l1_above_half"] = s.weights.share_above_half;
      row["joints"] = joints;
      // Linear blend, as before there were methods.
      row["deformation"] = deformation_json(s.deformation[static_cast<size_t>(rig::SkinningMethod::kLinearBlend)]);
      json by_method = json::object();
      for (const rig::SkinningMethodInfo& method : rig::skinning_methods())
        by_method[method.name] = deformation_json(s.deformation[static_cast<size_t>(method.id)]);
      row["deformation_by_skinning"] = by_method;
    }
    schemes.push_back(row);
  }
  json out = {{"source", r.source},     {"candidates", rig::to_string(args.candidates)},
              {"authored", authored},   {"vertices", r.vertex_count()},
              {"positions", positions}, {"height", four.height},
              {"frames", four.frames},  {"clips", r.clips.size()},
              {"schemes", schemes}};
  if (authored)
    out["four_influences"] = {{"vertices_over_four", authored_stats.over_four},
                              {"max_dropped", authored_stats.max_dropped},
                              {"deformation", deformation_json(four)}};
  return out.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

void print_text(const rig::Rig& r, bool authored, size_t positions, const std::vector<SchemeResult>& results,
                const rig::WeightStats& authored_stats, const rig::DeformationDifference& four) {
  std::printf("%s: %zu vertices at %zu distinct positions, height %.4g, %zu poses of %zu clip%s\n", r.source.c_str(),
              r.vertex_count(), positions, four.height, four.frames, r.clips.size(), r.clips.size() == 1 ? "" : "s");
  if (!authored) {
    std::printf(
        "no authored weights (no mesh is skinned to a bone): nothing to compare against; each scheme's own weights:\n");
    std::printf("%-12s %8s %14s %10s\n", "scheme", "ms", "max influences", "unweighted");
    for (const SchemeResult& s : results)
      std::printf("%-12s %8.2f %14u %10zu\n", s.row->name, s.ms, s.stats.max_influences, s.stats.unweighted);
    return;
  }
  std::printf(
      "against the authored weights (L1 0 identical, 2 disjoint; deformation in %% of the height, both skinned by "
      "each method):\n");
  std::printf("%-12s %8s %8s %9s %9s", "scheme", "ms", "mean L1", "dominant", "L1 > 0.5");
  for (const rig::SkinningMethodInfo& method : rig::skinning_methods())
    std::printf(" %11s mean/max %6s > 1%%", method.name, "moved");
  std::printf("\n");
  for (const SchemeResult& s : results) {
    std::printf("%-12s %8.2f %8.3f %8.1f%% %8.1f%%", s.row->name, s.ms, s.weights.mean_l1,
                100.0 * s.weights.dominant_agreement, 100.0 * s.weights.share_above_half);
    for (const rig::DeformationDifference& d : s.deformation)
      std::printf(" %8.2f / %-8.2f %12zu", d.mean_percent, d.max_percent, d.moved_over_1_percent);
    std::printf("\n");
  }
  for (const SchemeResult& s : results)
    if (!s.notes.empty()) std::printf("  %s: %s\n", s.row->name, s.notes.c_str());
  for (const SchemeResult& s : results) {
    if (s.weights.joints.empty()) continue;
    std::printf("  %s differs most on:", s.row->name);
    for (size_t k = 0; k < s.weights.joints.size() && k < kJointsShown; ++k)
      std::printf("%s %s (%.1f)", k ? "," : "", r.skeleton.names[s.weights.joints[k].joint].c_str(),
                  s.weights.joints[k].l1);
    std::printf("\n");
  }
  std::printf(
      "4 influences (the authored weights' 4 largest, renormalised, as the GPU keeps them): %zu vertices "
      "have more; deformation %.3f / %.3f %% of the height, %zu positions move more than 1%%\n",
      authored_stats.over_four, four.mean_percent, four.max_percent, four.moved_over_1_percent);
}

}  // namespace

int run_compare(const CompareArgs& args) {
  rig::Scheme only = rig::Scheme::kAuthored;
  const bool all = args.scheme == "all";
  if (!all && !rig::parse_scheme(args.scheme, &only)) return fail("--scheme: '" + args.scheme + "' is not a scheme");
  const io::LoadResult loaded = session::load_source(args.source);
  if (!loaded.ok()) return report_load_failure(args.source, loaded.error);
  const rig::Rig& r = *loaded.rig;
  const bool authored = rig::has_authored_weights(r);
  std::vector<rig::VertexWeights> file;
  rig::WeightStats authored_stats;
  for (const rig::Mesh& m : r.meshes) {
    file.push_back(m.authored);
    rig::accumulate(m.authored, r.skeleton.joint_count(), &authored_stats);
  }
  const std::shared_ptr<const session::AuthoredReference> reference = session::make_authored_reference(r);
  const std::vector<std::vector<uint32_t>> distinct = reference ? reference->distinct : rig::distinct_positions(r);
  std::vector<SchemeResult> results;
  for (const rig::SchemeInfo& row : rig::schemes()) {
    if (all ? row.work == rig::SchemeWork::kFile : row.id != only) continue;
    SchemeResult s;
    s.row = &row;
    const session::WeightSet set = compute_with_progress(r, {row.id, args.candidates, args.settings}, reference.get());
    s.ms = set.report.compute_ms;
    s.stats = set.report.stats;
    s.notes = set.notes;
    if (set.report.vs_authored_known) {
      s.weights = set.report.vs_authored;
      s.deformation = set.report.deformation;
    } else if (authored) {  // the file's own weights, which the session never compares with themselves
      s.weights = rig::compare_weights(r, distinct, set.weights, file);
      s.deformation = rig::compare_deformation_by_method(r, distinct, set.weights, file);
    }
    results.push_back(std::move(s));
  }
  // The authored weights' own 4 largest against every influence; also gives the pose count and
  // the height for a file without authored weights.
  const rig::DeformationDifference four =
      rig::compare_deformation(r, distinct, file, rig::Skinner::kEveryInfluence, file, rig::Skinner::kTopFour);
  size_t positions = 0;
  for (const std::vector<uint32_t>& p : distinct) positions += p.size();
  if (args.json) {
    std::fputs(report_json(r, args, authored, positions, results, authored_stats, four).c_str(), stdout);
  } else {
    print_text(r, authored, positions, results, authored_stats, four);
  }
  return kExitOk;
}

}  // namespace app
