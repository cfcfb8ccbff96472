#pragma once
// JSON forms of the inspect report and of a rig's weights (nlohmann::json).

#include <string>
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
// {"joint": name, "weight": w}; `weights` holds one entry per mesh of `rig`. As a value: it
// takes about ten times the memory of its text, see weights_json_text.
nlohmann::json weights_to_json(const rig::Rig& rig, rig::Scheme scheme, rig::Candidates candidates,
                               const std::vector<rig::VertexWeights>& weights);

// The text weights_to_json(...).dump(1) gives, byte for byte, written straight into one string
// (about 300 bytes a vertex) without the JSON value. Throws std::bad_alloc when memory runs out
// and then frees what it built without allocating: a nlohmann::json array or object allocates
// while it is destroyed, which ends the process when it happens during that exception.
std::string weights_json_text(const rig::Rig& rig, rig::Scheme scheme, rig::Candidates candidates,
                              const std::vector<rig::VertexWeights>& weights);

}  // namespace app
