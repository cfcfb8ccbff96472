#pragma once
// JSON forms of the inspect report and of a rig's weights (nlohmann::json).

#include <vector>

#include <nlohmann/json.hpp>

#include "app/inspect_report.h"
#include "rig/rig.h"
#include "rig/schemes.h"
#include "rig/weights.h"

namespace app {

// The inspect report as JSON: "source", "meshes", "joints" (name, parent index, bone flag),
// "clips" (duration_s, duration_ticks, ticks_per_second, ticks_per_second_raw, channels),
// "schemes" (per scheme its statistics and "dominant" {joint name: vertices}), "warnings".
nlohmann::json to_json(const InspectReport& report);

// Every mesh's vertices with their bind position (model space) and influences as
// {"joint": name, "weight": w}; `weights` holds one entry per mesh of `rig`.
nlohmann::json weights_to_json(const rig::Rig& rig, rig::Scheme scheme, rig::Candidates candidates,
                               const std::vector<rig::VertexWeights>& weights);

}  // namespace app
