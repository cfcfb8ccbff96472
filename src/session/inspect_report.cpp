#include "session/inspect_report.h"

#include "rig/plural.h"
#include "session/missing_parts.h"

#include <cstdio>
#include <memory>
#include <sstream>

namespace session {

InspectReport make_inspect_report(const rig::Rig& r, rig::Candidates candidates, bool schemes) {
  InspectReport report;
  report.rig = &r;
  report.candidates = candidates;
  const rig::CandidateSet set = rig::make_candidates(r.skeleton, candidates);
  report.candidate_count = r.skeleton.joint_count() > 0 ? set.joints.size() : 0;
  report.has_authored_weights = rig::has_authored_weights(r);
  for (const rig::SchemeInfo& scheme : rig::schemes()) {
    SchemeReport s;
    s.scheme = scheme.id;
    report.schemes.push_back(s);
  }
  if (!schemes) return report;
  const std::shared_ptr<const AuthoredReference> reference = make_authored_reference(r);
  for (const rig::SchemeInfo& scheme : rig::schemes())
    compute_scheme_report(&report, scheme.id, reference.get(), nullptr);
  return report;
}

bool compute_scheme_report(InspectReport* report, rig::Scheme scheme, const AuthoredReference* reference,
                           rig::SchemeProgress* progress) {
  const rig::Rig& r = *report->rig;
  const rig::CandidateSet set = rig::make_candidates(r.skeleton, report->candidates);
  WeightKey key;
  key.scheme = scheme;
  key.candidates = report->candidates;
  rig::SchemeScratch scratch;
  WeightSet weights;
  if (!compute_weight_set(WeightInputs::of(r, set, reference), key, &scratch, progress, &weights)) return false;
  report->schemes[static_cast<size_t>(scheme)] = weights.report;
  return true;
}

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

std::string format_text(const InspectReport& report) {
  const rig::Rig& r = *report.rig;
  const rig::Skeleton& s = r.skeleton;
  std::ostringstream o;
  o << "source: " << r.source << "\n";
  o << "meshes: " << r.meshes.size() << ", vertices: " << r.vertex_count() << ", triangles: " << r.triangle_count()
    << "\n";
  for (size_t i = 0; i < r.meshes.size(); ++i) {
    const rig::Mesh& m = r.meshes[i];
    o << "  [" << i << "] " << m.name << ": " << rig::counted(m.vertex_count(), "vertex", "vertices") << ", "
      << rig::counted(m.triangle_count(), "triangle", "triangles");
    if (m.has_color)
      o << ", colour " << fmt("%.3g", m.color.r) << " " << fmt("%.3g", m.color.g) << " " << fmt("%.3g", m.color.b);
    if (m.texture >= 0) {
      const rig::Texture& t = r.textures[static_cast<size_t>(m.texture)];
      o << ", texture '" << t.name << "' " << t.width << " x " << t.height;
    }
    o << "\n";
  }
  int bones = 0;
  for (int j = 0; j < s.joint_count(); ++j) bones += s.is_bone(j) ? 1 : 0;
  o << "joints: " << s.joint_count() << " (" << rig::counted(static_cast<size_t>(bones), "bone", "bones") << ")\n";
  // Indentation alone shows the tree because joints are in depth-first pre-order (rig::validate).
  std::vector<int> depth(static_cast<size_t>(s.joint_count()), 0);
  for (int j = 0; j < s.joint_count(); ++j) {
    depth[j] = s.parents[j] < 0 ? 0 : depth[s.parents[j]] + 1;
    o << "  " << std::string(static_cast<size_t>(2 * depth[j]), ' ') << s.names[j];
    if (s.is_bone(j)) o << "  [bone]";
    if (s.flags[j] & rig::kJointSynthetic) o << "  [no node in file]";
    o << "\n";
  }
  o << "clips: " << r.clips.size() << "\n";
  for (size_t i = 0; i < r.clips.size(); ++i) {
    const rig::Clip& c = r.clips[i];
    o << "  [" << i << "] " << (c.name.empty() ? "(unnamed)" : c.name) << ": " << fmt("%.4g", c.duration_s)
      << " s = " << fmt("%.6g", c.duration_ticks) << " ticks at " << fmt("%.6g", c.ticks_per_second)
      << " ticks/s (file: " << fmt("%.6g", c.ticks_per_second_raw) << "), "
      << rig::counted(static_cast<size_t>(c.channel_count()), "channel", "channels");
    const int step = c.track_count(rig::Interpolation::kStep), cubic = c.track_count(rig::Interpolation::kCubicSpline);
    if (step + cubic > 0)
      o << " (tracks: " << c.track_count(rig::Interpolation::kLinear) << " linear, " << step << " step, " << cubic
        << " cubic spline)";
    o << "\n";
  }
  o << "schemes (candidates: " << (report.candidates == rig::Candidates::kBones ? "bones" : "all joints") << ", "
    << rig::counted(report.candidate_count, "joint", "joints") << "):\n";
  for (const SchemeReport& sr : report.schemes) {
    const rig::WeightStats& st = sr.stats;
    if (!sr.computed) {
      o << "  " << rig::to_string(sr.scheme) << ": not computed (a solve: inspect --solve, or compare --scheme "
        << rig::to_string(sr.scheme) << ")\n";
      continue;
    }
    o << "  " << rig::to_string(sr.scheme) << ": max influences " << st.max_influences << ", >4: " << st.over_four
      << ", sum off 1: " << st.sum_off << ", outside [0,1]: " << st.out_of_range << ", unweighted: " << st.unweighted;
    if (rig::scheme_info(sr.scheme).work != rig::SchemeWork::kFile)
      o << ", computed in " << fmt("%.3f", sr.compute_ms) << " ms";
    if (sr.vs_authored_known)
      o << "; vs authored: L1 " << fmt("%.3f", sr.vs_authored.mean_l1) << ", dominant "
        << fmt("%.0f", 100.0 * sr.vs_authored.dominant_agreement) << "%";
    o << "\n    vertices per dominant joint:";
    bool any = false;
    for (size_t j = 0; j < st.dominant.size(); ++j) {
      if (st.dominant[j] == 0) continue;
      o << " " << s.names[j] << "=" << st.dominant[j];
      any = true;
    }
    o << (any ? "\n" : " none\n");
  }
  const char* missing[kMaxMissingParts];
  const int missing_count = missing_parts(r, missing);
  for (int i = 0; i < missing_count; ++i) o << "missing: " << missing[i] << "\n";
  o << "warnings: " << r.warnings.size() << "\n";
  for (const rig::Diagnostic& d : r.warnings) o << "  [" << d.code << "] " << d.message << "\n";
  return o.str();
}

}  // namespace session
