#pragma once
// A baseline animator written the way beginners' skeletal-animation tutorials write it, for the
// benchmarks: a recursive walk over a node tree that looks each node's channel up by name (a
// linear search with string comparison), the bone by name in a std::map, and each key by a
// linear scan from the first key. Not used by rigscope itself.

#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rig/rig.h"

namespace baseline {

class TutorialAnimator {
 public:
  // Copies the rig's first clip and skeleton into the tutorial's own structures.
  explicit TutorialAnimator(const rig::Rig& rig);
  // Computes the final bone matrices (global x offset) at `time_s`, as the tutorials do each frame.
  void update(float time_s);
  const std::vector<glm::mat4>& final_matrices() const { return final_; }

 private:
  struct Node {
    std::string name;
    glm::mat4 transform;
    std::vector<int> children;
  };
  struct Channel {
    std::string name;
    std::vector<std::pair<float, glm::vec3>> positions, scales;
    std::vector<std::pair<float, glm::quat>> rotations;
  };
  struct BoneInfo {
    int id;
    glm::mat4 offset;
  };
  void walk(int node, const glm::mat4& parent, float time_s);

  std::vector<Node> nodes_;
  std::vector<int> roots_;
  std::vector<Channel> channels_;
  std::map<std::string, BoneInfo> bones_;
  std::vector<glm::mat4> final_;
};

}  // namespace baseline
