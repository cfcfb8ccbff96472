#include "app/camera_view.h"

namespace app {

void frame_camera(const render::Bounds& mesh_bounds, const std::vector<glm::mat4>& model, CameraView view,
                  render::OrbitCamera* camera) {
  switch (view) {
    case CameraView::kFront: camera->view_front(); break;
    case CameraView::kSide: camera->view_side(); break;
    case CameraView::kTop: camera->view_top(); break;
    case CameraView::kThreeQuarter: break;
  }
  render::Bounds framed = mesh_bounds;
  for (const glm::mat4& m : model) framed.add(glm::vec3(m[3]));
  camera->frame(framed);
}

}  // namespace app
