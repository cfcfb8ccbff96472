#pragma once
// JSON forms of the inspect report and of a rig's weights (nlohmann::json).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rig/rig.h"
#include "rig/schemes.h"
#include "rig/weights.h"
#include "session/inspect_report.h"

namespace app {

// The inspect report as JSON: "source", "meshes" (name, vertices, triangles, "color" when the
// file gives one, "texture" {name, width, height} when the mesh has one), "joints" (name, parent
// index, bone flag),
// "clips" (duration_s, duration_ticks, ticks_per_second, ticks_per_second_raw, channels),
// "schemes" (keyed by each row's name of rig::schemes(): its statistics, "dominant" {joint name:
// vertices}, "compute_ms", the row's "label", "work" and "slow", and for a computed scheme of a
// file with authored weights "vs_authored": mean_l1, dominant_agreement, share_l1_above_half),
// "missing", "warnings".
nlohmann::json to_json(const session::InspectReport& report);

// Every mesh's vertices with their bind position (model space) and influences as
// {"joint": name, "weight": w}, with "source", "scheme" and "candidates"; `weights` holds one
// entry per mesh of `rig`. The text is what nlohmann::json's dump(1) gives for that value, byte
// for byte (non-finite numbers as null, bytes that are not UTF-8 as U+FFFD), written straight
// into one string (about 300 bytes a vertex): as a JSON value it would take about ten times the
// memory. Throws std::bad_alloc when memory runs out
// and then frees what it built without allocating: a nlohmann::json array or object allocates
// while it is destroyed, which ends the process when it happens during that exception.
std::string weights_json_text(const rig::Rig& rig, rig::Scheme scheme, rig::Candidates candidates,
                              const std::vector<rig::VertexWeights>& weights);

}  // namespace app
