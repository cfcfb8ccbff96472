#include "io/fbx_repair.h"

#include <cmath>
#include <cstring>
#include <unordered_map>

#include "io/fbx_records.h"

namespace io::detail {

namespace {

constexpr double kFbxTimePerSecond = 46186158000.0;  // FBX's KTime unit

std::string string_at(const FbxRecord& r, const FbxProperty& p) {
  return r.properties.substr(p.at, p.size);
}

int64_t int64_at(const FbxRecord& r, const FbxProperty& p) {
  int64_t v = 0;
  std::memcpy(&v, r.properties.data() + p.at, sizeof v);
  return v;
}

FbxRecord* child(FbxRecord* r, const char* name) {
  for (FbxRecord& c : r->children)
    if (c.name == name) return &c;
  return nullptr;
}

// Writes the 16 doubles of `m` (column by column, as FBX stores matrices) over the record's
// first property, which must be an uncompressed array of 16 doubles.
bool put_matrix(FbxRecord* r, const glm::mat4& m) {
  std::vector<FbxProperty> props;
  if (!split_properties(r->properties, &props) || props.empty() || props[0].type != 'd' || props[0].count != 16 ||
      props[0].encoding != 0 || props[0].size != 16 * sizeof(double))
    return false;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) {
      const double v = m[c][k];
      std::memcpy(&r->properties[props[0].at + (4 * c + k) * sizeof v], &v, sizeof v);
    }
  return true;
}

// Replaces the value of string property `p` of `r` (its length word included).
void put_string(FbxRecord* r, const FbxProperty& p, const std::string& value) {
  const uint32_t length = static_cast<uint32_t>(value.size());
  std::string encoded(sizeof length, '\0');
  std::memcpy(&encoded[0], &length, sizeof length);
  r->properties.replace(p.at - sizeof length, p.size + sizeof length, encoded + value);
}

// Sets the KTime of the stack's LocalStop and ReferenceStop properties.
void put_stop(FbxRecord* stack, double duration_s) {
  FbxRecord* p70 = child(stack, "Properties70");
  if (!p70) return;
  const int64_t ktime = std::llround(duration_s * kFbxTimePerSecond);
  for (FbxRecord& p : p70->children) {
    std::vector<FbxProperty> props;
    if (p.name != "P" || !split_properties(p.properties, &props) || props.size() < 5 || props[0].type != 'S') continue;
    const std::string what = string_at(p, props[0]);
    if ((what == "LocalStop" || what == "ReferenceStop") && props.back().type == 'L')
      std::memcpy(&p.properties[props.back().at], &ktime, sizeof ktime);
  }
}

// Moves each angle of a rotation curve (degrees) by whole turns to within half a turn of the one
// before. Returns false when the values are not an uncompressed float array.
bool unwrap_angles(FbxRecord* curve) {
  FbxRecord* values = child(curve, "KeyValueFloat");
  std::vector<FbxProperty> props;
  if (!values || !split_properties(values->properties, &props) || props.empty() || props[0].type != 'f' ||
      props[0].encoding != 0 || props[0].size != props[0].count * sizeof(float))
    return false;
  char* data = &values->properties[props[0].at];
  float before = 0.0f;
  for (uint32_t k = 0; k < props[0].count; ++k) {
    float v = 0.0f;
    std::memcpy(&v, data + k * sizeof v, sizeof v);
    if (k > 0) v -= 360.0f * std::round((v - before) / 360.0f);
    std::memcpy(data + k * sizeof v, &v, sizeof v);
    before = v;
  }
  return true;
}

// The objects the repairs touch, by uid.
struct Objects {
  std::unordered_map<int64_t, std::string> model_name;  // a Model's name is "NAME\x00\x01Model"
  std::unordered_map<int64_t, FbxRecord*> clusters, curves;
  std::unordered_map<int64_t, bool> rotation_node;  // AnimationCurveNode uid: is it "R"?
  std::vector<FbxRecord*> stacks;                   // in file order
};

Objects index(FbxRecord* objects) {
  Objects o;
  for (FbxRecord& r : objects->children) {
    std::vector<FbxProperty> props;
    if (!split_properties(r.properties, &props) || props.size() < 3 || props[0].type != 'L' || props[1].type != 'S')
      continue;
    const int64_t uid = int64_at(r, props[0]);
    const std::string name = string_at(r, props[1]);
    const std::string short_name = name.substr(0, name.find('\0'));
    if (r.name == "Model") o.model_name[uid] = short_name;
    if (r.name == "Deformer" && props[2].type == 'S' && string_at(r, props[2]) == "Cluster") o.clusters[uid] = &r;
    if (r.name == "AnimationCurve") o.curves[uid] = &r;
    if (r.name == "AnimationCurveNode") o.rotation_node[uid] = short_name == "R";
    if (r.name == "AnimationStack") o.stacks.push_back(&r);
  }
  return o;
}

}  // namespace

std::string repair_assimp_fbx(std::string* bytes, const FbxRepairs& repairs) {
  FbxFile file;
  if (std::string e = read_fbx(*bytes, &file); !e.empty()) return e;
  FbxRecord *objects = nullptr, *connections = nullptr;
  for (FbxRecord& r : file.records) {
    if (r.name == "Objects") objects = &r;
    if (r.name == "Connections") connections = &r;
  }
  if (objects && connections) {
    const Objects o = index(objects);
    if (o.stacks.size() > repairs.stack_durations_s.size())
      return std::to_string(o.stacks.size()) + " animation stacks for " +
             std::to_string(repairs.stack_durations_s.size()) + " clips";
    for (size_t s = 0; s < o.stacks.size(); ++s) put_stop(o.stacks[s], repairs.stack_durations_s[s]);

    std::unordered_map<std::string, const ClusterBind*> bind_of;
    for (const ClusterBind& b : repairs.binds) bind_of[b.node] = &b;
    // Links are C "OO", child, parent (a bone node to its cluster) and C "OP", child, parent,
    // property (a curve node to the model property it animates, a curve to its node's d|X).
    for (FbxRecord& c : connections->children) {
      std::vector<FbxProperty> props;
      if (c.name != "C" || !split_properties(c.properties, &props) || props.size() < 3 || props[1].type != 'L' ||
          props[2].type != 'L')
        continue;
      const int64_t from = int64_at(c, props[1]), to = int64_at(c, props[2]);
      if (props.size() == 4 && props[3].type == 'S') {
        if (string_at(c, props[3]) == "Lcl Scale") put_string(&c, props[3], "Lcl Scaling");
        const auto node = o.rotation_node.find(to);
        const auto curve = o.curves.find(from);
        if (node != o.rotation_node.end() && node->second && curve != o.curves.end() && !unwrap_angles(curve->second))
          return "a rotation curve holds no uncompressed float values";
        continue;
      }
      const auto cluster = o.clusters.find(to);
      const auto node = o.model_name.find(from);
      if (cluster == o.clusters.end() || node == o.model_name.end()) continue;
      const auto bind = bind_of.find(node->second);
      if (bind == bind_of.end()) continue;
      FbxRecord* transform = child(cluster->second, "Transform");
      FbxRecord* link = child(cluster->second, "TransformLink");
      if (!transform || !link || !put_matrix(transform, bind->second->transform) ||
          !put_matrix(link, bind->second->link))
        return "the cluster of '" + node->second + "' has no matrices of 16 uncompressed doubles";
    }
  }
  *bytes = write_fbx(file);
  return {};
}

}  // namespace io::detail
