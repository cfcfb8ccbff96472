#include "app/rig_json.h"

#include "session/missing_parts.h"

namespace app {

using session::InspectReport;
using session::kMaxMissingParts;
using session::missing_parts;
using session::SchemeReport;

using nlohmann::json;

namespace {

json stats_json(const rig::WeightStats& st, const rig::Skeleton& s) {
  json dominant = json::object();
  for (size_t j = 0; j < st.dominant.size(); ++j)
    if (st.dominant[j] > 0) dominant[s.names[j]] = st.dominant[j];
  return {{"vertices", st.vertices},     {"influences", st.influences}, {"max_influences", st.max_influences},
          {"over_four", st.over_four},   {"sum_off", st.sum_off},       {"out_of_range", st.out_of_range},
          {"unweighted", st.unweighted}, {"dominant", dominant}};
}

}  // namespace

json to_json(const InspectReport& report) {
  const rig::Rig& r = *report.rig;
  const rig::Skeleton& s = r.skeleton;
  json meshes = json::array();
  for (const rig::Mesh& m : r.meshes) {
    json jm = {{"name", m.name}, {"vertices", m.vertex_count()}, {"triangles", m.triangle_count()}};
    if (m.has_color) jm["color"] = {m.color.r, m.color.g, m.color.b, m.color.a};
    if (m.texture >= 0) {
      const rig::Texture& t = r.textures[static_cast<size_t>(m.texture)];
      jm["texture"] = {{"name", t.name}, {"width", t.width}, {"height", t.height}};
    }
    meshes.push_back(jm);
  }
  json joints = json::array();
  for (int j = 0; j < s.joint_count(); ++j)
    joints.push_back({{"name", s.names[j]},
                      {"parent", s.parents[j]},
                      {"bone", s.is_bone(j)},
                      {"synthetic", (s.flags[j] & rig::kJointSynthetic) != 0}});
  json clips = json::array();
  for (const rig::Clip& c : r.clips)
    clips.push_back({{"name", c.name},
                     {"duration_s", c.duration_s},
                     {"duration_ticks", c.duration_ticks},
                     {"ticks_per_second", c.ticks_per_second},
                     {"ticks_per_second_raw", c.ticks_per_second_raw},
                     {"channels", c.channel_count()},
                     {"tracks",
                      {{"linear", c.track_count(rig::Interpolation::kLinear)},
                       {"step", c.track_count(rig::Interpolation::kStep)},
                       {"cubic_spline", c.track_count(rig::Interpolation::kCubicSpline)}}}});
  json schemes = json::object();
  for (const SchemeReport& sr : report.schemes) {
    json js = stats_json(sr.stats, s);
    const rig::SchemeInfo& row = rig::scheme_info(sr.scheme);
    js["compute_ms"] = sr.compute_ms;
    js["label"] = row.label;
    js["work"] = rig::to_string(row.work);
    js["slow"] = row.slow;
    js["computed"] = sr.computed;  // false: a solving scheme inspect was not asked to --solve
    // Against the file's authored weights (rigscope compare's first figures), when it has any.
    if (sr.vs_authored_known)
      js["vs_authored"] = {{"mean_l1", sr.vs_authored.mean_l1},
                           {"dominant_agreement", sr.vs_authored.dominant_agreement},
                           {"share_l1_above_half", sr.vs_authored.share_above_half}};
    schemes[row.name] = js;
  }
  json warnings = json::array();
  for (const rig::Diagnostic& d : r.warnings) warnings.push_back({{"code", d.code}, {"message", d.message}});
  json missing = json::array();
  const char* parts[kMaxMissingParts];
  for (int i = 0, n = missing_parts(r, parts); i < n; ++i) missing.push_back(parts[i]);
  return {{"source", r.source},
          {"vertices", r.vertex_count()},
          {"triangles", r.triangle_count()},
          {"meshes", meshes},
          {"joints", joints},
          {"clips", clips},
          {"candidates", rig::to_string(report.candidates)},
          {"candidate_joints", report.candidate_count},
          {"schemes", schemes},
          {"missing", missing},
          {"warnings", warnings}};
}

namespace {

// A scalar as dump() writes it (strings escaped, floats as their shortest round trip; bytes that
// are not UTF-8, as in names from some files, become U+FFFD). Only scalars: their destruction
// never allocates.
std::string scalar(const json& value) {
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace

std::string weights_json_text(const rig::Rig& r, rig::Scheme scheme, rig::Candidates candidates,
                              const std::vector<rig::VertexWeights>& weights) {
  // The layout of dump(1): one space of indent per level, keys in sorted order, "[]" for an
  // empty array.
  std::vector<std::string> names;
  names.reserve(r.skeleton.names.size());
  for (const std::string& name : r.skeleton.names) names.push_back(scalar(name));
  std::string out = "{\n \"candidates\": ";
  out += scalar(rig::to_string(candidates));
  out += ",\n \"meshes\": ";
  if (r.meshes.empty()) out += "[]";
  for (size_t m = 0; m < r.meshes.size(); ++m) {
    const rig::Mesh& mesh = r.meshes[m];
    const rig::VertexWeights& w = weights[m];
    out += m == 0 ? "[\n  {\n   \"name\": " : ",\n  {\n   \"name\": ";
    out += scalar(mesh.name);
    out += ",\n   \"vertices\": ";
    const size_t n = mesh.vertex_count();
    if (n == 0) out += "[]";
    for (size_t v = 0; v < n; ++v) {
      out += v == 0 ? "[\n    {\n     \"influences\": " : ",\n    {\n     \"influences\": ";
      if (w.begin(v) == w.end(v)) out += "[]";
      for (const rig::Influence* i = w.begin(v); i != w.end(v); ++i) {
        out += i == w.begin(v) ? "[\n      {\n       \"joint\": " : ",\n      {\n       \"joint\": ";
        out += names[i->joint];
        out += ",\n       \"weight\": ";
        out += scalar(i->weight);
        out += "\n      }";
      }
      if (w.begin(v) != w.end(v)) out += "\n     ]";
      const glm::vec3& p = mesh.positions[v];
      out += ",\n     \"position\": [\n      ";
      out += scalar(p.x);
      out += ",\n      ";
      out += scalar(p.y);
      out += ",\n      ";
      out += scalar(p.z);
      out += "\n     ]\n    }";
    }
    if (n > 0) out += "\n   ]";
    out += "\n  }";
  }
  if (!r.meshes.empty()) out += "\n ]";
  out += ",\n \"scheme\": ";
  out += scalar(rig::to_string(scheme));
  out += ",\n \"source\": ";
  out += scalar(r.source);
  out += "\n}";
  return out;
}

}  // namespace app
