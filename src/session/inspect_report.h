#pragma once
// What `rigscope inspect` reports about a rig: counts, the joint tree, clips, weight statistics
// per scheme and the load warnings, computed once and then printed as text or JSON.

#include <string>
#include <vector>

#include "rig/rig.h"
#include "rig/schemes.h"
#include "rig/weight_compare.h"
#include "rig/weight_stats.h"

namespace session {

// Statistics of one weighting scheme over every mesh of the rig.
struct SchemeReport {
  rig::Scheme scheme;
  rig::WeightStats stats;
  double compute_ms = 0.0;  // wall time to compute the weights of every mesh (0 for the file's)
  // Against the file's authored weights (rig/weight_compare.h), when it has any (vs_authored_known).
  bool vs_authored_known = false;
  rig::WeightDifference vs_authored;
};

struct InspectReport {
  const rig::Rig* rig = nullptr;
  rig::Candidates candidates = rig::Candidates::kBones;
  size_t candidate_count = 0;
  bool has_authored_weights = false;  // rig::has_authored_weights, found once with the report
  std::vector<SchemeReport> schemes;  // one per row of rig::schemes(), in table order
};

// Computes every scheme's weights over `candidates` and their statistics. `rig` must outlive
// the report.
InspectReport make_inspect_report(const rig::Rig& rig, rig::Candidates candidates);

// Writes the report for a person: one section per topic, the joint tree indented by depth.
std::string format_text(const InspectReport& report);

}  // namespace session
