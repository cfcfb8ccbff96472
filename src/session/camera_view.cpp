#include "session/camera_view.h"

#include "rig/skinning.h"

namespace session {

render::Bounds framing_bounds(const rig::Rig& rig, const rig::Pose& pose, const uint8_t* deforming,
                              std::vector<glm::vec3>* scratch) {
  render::Bounds b = render::mesh_bounds(rig);
  const std::vector<glm::mat4>& model = pose.model();
  for (size_t j = 0; j < model.size(); ++j)
    if (!deforming || deforming[j]) b.add(glm::vec3(model[j][3]));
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

render::Bounds selection_bounds(const RigSession& session, int joint, std::vector<glm::vec3>* scratch) {
  render::Bounds b;
  if (!session.loaded()) return b;
  const rig::Rig& r = session.rig();
  const rig::Skeleton& s = r.skeleton;
  if (joint < 0 || joint >= s.joint_count()) return b;
  const std::vector<glm::mat4>& model = session.pose().model();
  b.add(glm::vec3(model[static_cast<size_t>(joint)][3]));
  for (int j = joint + 1; j < s.joint_count(); ++j)
    if (s.parents[j] == joint) b.add(glm::vec3(model[static_cast<size_t>(j)][3]));
  for (size_t m = 0; m < r.meshes.size(); ++m) {
    const rig::VertexWeights& w = session.weights()[m];
    scratch->resize(r.meshes[m].vertex_count());
    session.skin_mesh(m, scratch->data(), nullptr);
    for (size_t v = 0; v < w.vertex_count(); ++v)
      for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i)
        if (static_cast<int>(i->joint) == joint && i->weight > 0.0f) b.add((*scratch)[v]);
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
