#pragma once
// What `rigscope inspect` reports about a rig: counts, the joint tree, clips, weight statistics
// per scheme and the load warnings, computed once and then printed as text or JSON.

#include <string>
#include <vector>

#include "rig/rig.h"
#include "rig/schemes.h"
#include "rig/weight_compare.h"
#include "rig/weight_stats.h"
#include "session/weight_set.h"

namespace session {

struct InspectReport {
  const rig::Rig* rig = nullptr;
  rig::Candidates candidates = rig::Candidates::kBones;
  size_t candidate_count = 0;
  bool has_authored_weights = false;  // rig::has_authored_weights, found once with the report
  std::vector<SchemeReport> schemes;  // one per row of rig::schemes(), in table order
};

// Computes every scheme's weights over `candidates` and their statistics (compute_weight_set).
// `rig` must outlive the report. With `schemes` false, computes none: every row has computed
// false, for the caller to fill with compute_scheme_report.
InspectReport make_inspect_report(const rig::Rig& rig, rig::Candidates candidates, bool schemes = true);

// Computes `scheme`'s row of `report` (made by make_inspect_report for its rig and candidates)
// with `reference` (make_authored_reference of the rig, null without authored weights) and
// `progress` (null: none). Returns false, leaving the row as it was, when progress cancelled it.
bool compute_scheme_report(InspectReport* report, rig::Scheme scheme, const AuthoredReference* reference,
                           rig::SchemeProgress* progress);

// Writes the report for a person: one section per topic, the joint tree indented by depth.
std::string format_text(const InspectReport& report);

}  // namespace session
