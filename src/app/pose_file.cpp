#include "app/pose_file.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "rig/euler.h"

namespace app {

namespace {

bool finite_numbers(const nlohmann::json& a, size_t count) {
  if (!a.is_array() || a.size() != count) return false;
  for (const nlohmann::json& v : a)
    if (!v.is_number() || !std::isfinite(v.get<double>())) return false;
  return true;
}

}  // namespace

std::string apply_pose_file(const std::string& path, session::RigSession* session) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot read the pose file '" + path + "'";
  std::ostringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  const std::string where = "pose file '" + path + "': ";
  if (j.is_discarded()) return where + "not JSON";
  if (!j.is_object() || !j.contains("joints") || !j["joints"].is_object())
    return where + "expected {\"joints\": {NAME: {\"euler_xyz_deg\": [x, y, z]} or {\"quaternion\": [x, y, z, w]}}}";
  const rig::Skeleton& sk = session->rig().skeleton;
  std::vector<std::pair<int, glm::quat>> rotations;
  for (const auto& [name, value] : j["joints"].items()) {
    const int joint = rig::find_joint(sk, name);
    if (joint < 0) return where + "no joint named '" + name + "' in the model";
    if (!value.is_object()) return where + "'" + name + "' is not an object";
    if (value.contains("quaternion")) {
      const nlohmann::json& q = value["quaternion"];
      if (!finite_numbers(q, 4)) return where + "'" + name + "': quaternion needs 4 finite numbers x, y, z, w";
      const glm::quat r(q[3].get<float>(), q[0].get<float>(), q[1].get<float>(), q[2].get<float>());
      if (!(glm::length(r) > 1e-6f)) return where + "'" + name + "': a zero quaternion is no rotation";
      rotations.emplace_back(joint, r);
    } else if (value.contains("euler_xyz_deg")) {
      const nlohmann::json& e = value["euler_xyz_deg"];
      if (!finite_numbers(e, 3)) return where + "'" + name + "': euler_xyz_deg needs 3 finite numbers";
      rotations.emplace_back(
          joint, rig::quat_from_euler_xyz_degrees(glm::vec3(e[0].get<float>(), e[1].get<float>(), e[2].get<float>())));
    } else {
      return where + "'" + name + "' needs \"quaternion\" or \"euler_xyz_deg\"";
    }
  }
  session->clear_hand_pose();
  for (const auto& [joint, rotation] : rotations) session->set_hand_rotation(joint, rotation);
  return "";
}

std::string pose_file_json(const session::RigSession& session) {
  nlohmann::json joints = nlohmann::json::object();
  const rig::Skeleton& sk = session.rig().skeleton;
  for (int j = 0; j < sk.joint_count(); ++j) {
    if (!session.hand_posed(j)) continue;
    const glm::quat q = session.hand_rotation(j);
    const glm::vec3 e = rig::euler_xyz_degrees(q);
    joints[sk.names[static_cast<size_t>(j)]] = {{"quaternion", {q.x, q.y, q.z, q.w}},
                                                {"euler_xyz_deg", {e.x, e.y, e.z}}};
  }
  return nlohmann::json{{"joints", joints}}.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace app
