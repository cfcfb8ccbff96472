#include "session/camera_view.h"

#include "rig/skinning.h"

namespace session {

render::Bounds framing_bounds(const rig::Rig& rig, const rig::Pose& pose, std::vector<glm::vec3>* scratch) {
  render::Bounds b = render::mesh_bounds(rig);
  for (const glm::mat4& m : pose.model()) b.add(glm::vec3(m[3]));
  // The general skinner, not skin_packed: the authored weights have no packed form kept (the
  // session packs the scheme shown), and framing runs on load and on request, not per frame.
  for (const rig::Mesh& mesh : rig.meshes) {
    scratch->resize(mesh.vertex_count());
    rig::skin_linear_blend(pose.skinning().data(), rig.skeleton.joint_count(), mesh.authored, mesh.positions.data(),
                           nullptr, mesh.vertex_count(), scratch->data(), nullptr);
    for (const glm::vec3& p : *scratch) b.add(p);
  }
  return b;
}

void frame_camera(const render::Bounds& bounds, CameraView view, float aspect, render::OrbitCamera* camera) {
  switch (view) {
    case CameraView::kFront:
      camera->view_front();
      break;
    case CameraView::kSide:
      camera->view_side();
      break;
    case CameraView::kTop:
      camera->view_top();
      break;
    case CameraView::kThreeQuarter:
      break;
  }
  camera->frame(bounds, aspect);
}

}  // namespace session
