#pragma once
// Where the headless renderer and the editor put the camera.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/bounds.h"
#include "render/orbit_camera.h"
#include "rig/pose.h"
#include "rig/rig.h"
#include "session/rig_session.h"

namespace session {

// Camera directions: three-quarter (default), front (looking along -Z), side (along -X), top.
enum class CameraView : uint8_t { kThreeQuarter, kFront, kSide, kTop };

// What framing covers: the bind-pose meshes, the posed joints that deform (`deforming`: one flag
// per joint as rig::deforming_joints gives; null takes every joint), and the meshes posed with
// their authored weights (so the frame does not depend on the weighting scheme shown). Scene
// roots, cameras and helpers far from the mesh are left out. `scratch` is reused between calls.
render::Bounds framing_bounds(const rig::Rig& rig, const rig::Pose& pose, const uint8_t* deforming,
                              std::vector<glm::vec3>* scratch);

// What "frame selected" covers: joint `joint` and its children at the session's pose, and the
// vertices it weights under the current scheme, posed as drawn (RigSession::skin_mesh). Empty
// bounds for a joint outside the rig. `scratch` is reused between calls.
render::Bounds selection_bounds(const RigSession& session, int joint, std::vector<glm::vec3>* scratch);

// Points `camera` along `view` and frames `bounds` for a viewport of `aspect` (width / height).
void frame_camera(const render::Bounds& bounds, CameraView view, float aspect, render::OrbitCamera* camera);

}  // namespace session
