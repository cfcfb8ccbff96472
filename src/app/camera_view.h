#pragma once
// Where the headless renderer (and the editor's standard views) put the camera.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/orbit_camera.h"

namespace app {

// Camera directions: three-quarter (default), front (looking along -Z), side (along -X), top.
enum class CameraView : uint8_t { kThreeQuarter, kFront, kSide, kTop };

// Points `camera` along `view` and frames the bind-pose mesh bounds together with the posed joint
// positions (`model`: one matrix per joint), so that a bent limb stays in view and every scheme
// and view mode of the same pose gets the same camera.
void frame_camera(const render::Bounds& mesh_bounds, const std::vector<glm::mat4>& model, CameraView view,
                  render::OrbitCamera* camera);

}  // namespace app
