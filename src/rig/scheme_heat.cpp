#include "rig/scheme_heat.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "rig/bone_attachment.h"
#include "rig/cotangent_laplacian.h"
#include "rig/influence_prune.h"
#include "rig/parallel_for.h"
#include "rig/plural.h"
#include "rig/point_bounds.h"
#include "rig/ray_occlusion.h"
#include "rig/scheme_segment.h"
#include "rig/weld.h"

namespace rig {

namespace {

// Rays per point: the nearest bones are tried in order; past these many a point sees none.
constexpr int kMaxRays = 12;
// Hits this close to a ray's ends (in unit-size model units) are the surfaces the ends lie on.
constexpr float kRayMargin = 1e-4f;
// The constant c of H = c / d^2: how strongly a bone holds the surface it sees against the
// smoothing. Measured on the test models against their authored weights (docs/WEIGHTS.md): 1
// (the paper's) blends too wide, 2-8 come closest, beyond 16 the weights turn rigid.
constexpr double kHeatStrength = 4.0;
// The nearest a bone counts as being, in unit-size model units: keeps H finite on a bone.
constexpr double kMinDistance = 1e-4;

// The union-find of the surface's pieces.
uint32_t find_root(std::vector<uint32_t>& parent, uint32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// Whether the computation was asked to stop.
bool stopped(const SchemeInput& in) {
  return in.progress && in.progress->cancelled();
}

void report(const SchemeInput& in, float fraction) {
  if (in.progress) in.progress->report(fraction);
}

// The candidate set moved and scaled as the points are (p - center) * scale.
CandidateSet scaled(const CandidateSet& c, const glm::vec3& center, float scale) {
  CandidateSet s = c;
  for (glm::vec3& p : s.positions) p = (p - center) * scale;
  for (glm::vec3& p : s.segment_start) p = (p - center) * scale;
  for (glm::vec3& a : s.segment_axis) a *= scale;
  return s;
}

}  // namespace

void heat_scheme(const SchemeInput& in, SchemeScratch* scratch, VertexWeights* out) {
  if (no_candidates(in, out)) return;
  const size_t n = in.count;
  out->offsets.assign(n + 1, 0);
  out->influences.clear();
  if (!in.mesh || n == 0) return;
  const Mesh& mesh = *in.mesh;
  const SchemeSettings settings = clamped(in.settings ? *in.settings : SchemeSettings{});
  const CandidateSet& candidates = *in.candidates;

  // Weld, and scale the model to unit size around its centre.
  std::vector<glm::vec3> raw(in.positions, in.positions + n);
  std::vector<uint32_t> weld;
  const uint32_t points = weld_positions(raw, &weld);
  std::vector<glm::vec3> point(points);
  for (size_t v = 0; v < n; ++v) point[weld[v]] = raw[v];
  PointBounds bounds;
  for (const glm::vec3& p : point) bounds.add(p);
  const float side = bounds.longest_side();
  const float scale = side > 0.0f && std::isfinite(1.0f / side) ? 1.0f / side : 1.0f;
  const glm::vec3 center = bounds.center();
  for (glm::vec3& p : point) p = (p - center) * scale;
  const CandidateSet bones = scaled(candidates, center, scale);

  std::vector<uint32_t> triangles;
  triangles.reserve(mesh.indices.size());
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    if (a >= n || b >= n || c >= n) continue;
    const uint32_t wa = weld[a], wb = weld[b], wc = weld[c];
    if (wa == wb || wb == wc || wa == wc) continue;
    triangles.insert(triangles.end(), {wa, wb, wc});
  }
  const size_t triangle_count = triangles.size() / 3;

  std::vector<glm::dvec3> dpoint(point.begin(), point.end());
  std::vector<SparseEntry> entries;
  std::vector<double> mass;
  cotangent_laplacian(dpoint, triangles.data(), triangle_count, &entries, &mass);
  report(in, 0.05f);

  // Pieces of surface: points joined by a triangle with area.
  std::vector<uint32_t> parent(points);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const SparseEntry& e : entries)
    if (e.row != e.col) parent[find_root(parent, e.row)] = find_root(parent, e.col);
  std::vector<uint32_t> piece(points);
  for (uint32_t i = 0; i < points; ++i) piece[i] = find_root(parent, i);

  // Outward normals per point: the file's, summed over the vertices welded into it; the triangles'
  // own when the file has none. Their agreement with the winding says which side is the front.
  std::vector<glm::vec3> normal(points, glm::vec3(0.0f));
  if (mesh.normals.size() == n) {
    for (size_t v = 0; v < n; ++v)
      if (std::isfinite(mesh.normals[v].x + mesh.normals[v].y + mesh.normals[v].z)) normal[weld[v]] += mesh.normals[v];
  } else {
    normal = compute_normals(point, triangles);
  }
  for (glm::vec3& nv : normal) {
    const float len = glm::length(nv);
    nv = len > 0.0f ? nv / len : glm::vec3(0.0f);
  }
  double agreement = 0.0;
  for (size_t t = 0; t < triangle_count; ++t) {
    const glm::vec3 &a = point[triangles[3 * t]], &b = point[triangles[3 * t + 1]], &c = point[triangles[3 * t + 2]];
    agreement += glm::dot(glm::cross(b - a, c - a),
                          normal[triangles[3 * t]] + normal[triangles[3 * t + 1]] + normal[triangles[3 * t + 2]]);
  }
  const int facing = agreement > 0.0 ? 1 : agreement < 0.0 ? -1 : 0;

  RayOcclusion occlusion;
  const bool rays = occlusion.build(point.data(), points, triangles.data(), triangle_count, facing);
  std::vector<BoneAttachment> attach(points);
  attach_to_bones(point.data(), normal.data(), points, bones, occlusion, kRayMargin, kMaxRays, !rays, attach.data());
  if (stopped(in)) return;
  report(in, 0.25f);

  // A point on the surface (mass > 0) that sees no bone gets its heat from its neighbours; a
  // piece of which no point sees one is attached through the mesh; a point on no surface takes
  // the two-segment scheme's weights.
  std::vector<uint8_t> piece_sees(points, 0);
  for (uint32_t i = 0; i < points; ++i)
    if (attach[i].first >= 0 && mass[i] > 0.0) piece_sees[piece[i]] = 1;
  std::vector<uint32_t> blind;
  size_t unseen = 0;
  for (uint32_t i = 0; i < points; ++i) {
    if (mass[i] > 0.0 && !piece_sees[piece[i]]) blind.push_back(i);
    if (mass[i] > 0.0 && attach[i].first < 0) ++unseen;
  }
  size_t blind_pieces = 0;
  if (!blind.empty()) {
    std::vector<glm::vec3> blind_points(blind.size());
    for (size_t b = 0; b < blind.size(); ++b) blind_points[b] = point[blind[b]];
    std::vector<BoneAttachment> blind_attach(blind.size());
    attach_to_bones(blind_points.data(), nullptr, blind.size(), bones, occlusion, kRayMargin, kMaxRays, true,
                    blind_attach.data());
    for (size_t b = 0; b < blind.size(); ++b) {
      attach[blind[b]] = blind_attach[b];
      if (piece[blind[b]] == blind[b]) ++blind_pieces;
    }
  }

  // The system: L + M H, with an identity row for a point on no surface.
  const size_t k = candidates.joints.size();
  std::vector<double> heat(points, 0.0);  // M_i H_i
  std::vector<uint8_t> solved(points, 0);
  std::vector<uint8_t> active(k, 0);
  for (uint32_t i = 0; i < points; ++i) {
    if (!(mass[i] > 0.0)) {
      entries.push_back({i, i, 1.0});
      continue;
    }
    solved[i] = 1;
    const BoneAttachment& a = attach[i];
    if (a.first < 0) continue;
    const double d = std::max(static_cast<double>(a.distance), kMinDistance);
    const double ties = a.second >= 0 ? 2.0 : 1.0;
    heat[i] = kHeatStrength * mass[i] * ties / (d * d);
    entries.push_back({i, i, heat[i]});
    active[static_cast<size_t>(a.first)] = 1;
    if (a.second >= 0) active[static_cast<size_t>(a.second)] = 1;
  }
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(entries.size());
  for (const SparseEntry& e : entries)
    triplets.emplace_back(static_cast<Eigen::Index>(e.row), static_cast<Eigen::Index>(e.col), e.value);
  std::vector<SparseEntry>().swap(entries);
  Eigen::SparseMatrix<double> system(static_cast<Eigen::Index>(points), static_cast<Eigen::Index>(points));
  system.setFromTriplets(triplets.begin(), triplets.end());
  std::vector<Eigen::Triplet<double>>().swap(triplets);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  solver.compute(system);
  if (stopped(in)) return;
  report(in, 0.45f);

  // Per point, the joints whose heat reaches it (above half the pruning share), from every solve.
  std::vector<uint32_t> targets;
  for (size_t j = 0; j < k; ++j)
    if (active[j]) targets.push_back(static_cast<uint32_t>(j));
  const bool factored = solver.info() == Eigen::Success;
  const float keep_above = std::max(1e-4f, 0.5f * settings.prune_below);
  struct Sample {
    uint32_t point;
    Influence influence;
  };
  std::vector<std::vector<Sample>> found(targets.size());
  std::atomic<size_t> done{0};
  if (factored && !targets.empty()) {
    parallel_for(targets.size(), 1, [&](size_t begin, size_t end) {
      Eigen::VectorXd rhs(static_cast<Eigen::Index>(points));
      Eigen::VectorXd w(static_cast<Eigen::Index>(points));
      for (size_t t = begin; t < end; ++t) {
        if (stopped(in)) return;
        const int32_t j = static_cast<int32_t>(targets[t]);
        for (uint32_t i = 0; i < points; ++i) {
          const BoneAttachment& a = attach[i];
          const double share = a.first == j ? (a.second >= 0 ? 0.5 : 1.0) : (a.second == j ? 0.5 : 0.0);
          rhs[i] = heat[i] * share;
        }
        w = solver.solve(rhs);
        std::vector<Sample>& mine = found[t];
        for (uint32_t i = 0; i < points; ++i) {
          const float value = static_cast<float>(w[i]);
          if (solved[i] && value > keep_above) mine.push_back({i, {candidates.joints[static_cast<size_t>(j)], value}});
        }
        report(in, 0.45f + 0.5f * static_cast<float>(done.fetch_add(1) + 1) / static_cast<float>(targets.size()));
      }
    });
    if (stopped(in)) return;
  }

  // Gather per point, prune, and map back to the vertices; the points left out take the
  // two-segment scheme's weights.
  std::vector<uint32_t> count(points + 1, 0);
  for (const auto& list : found)
    for (const Sample& s : list) ++count[s.point + 1];
  for (uint32_t i = 0; i < points; ++i) count[i + 1] += count[i];
  std::vector<Influence> gathered(count[points]);
  std::vector<uint32_t> fill(count.begin(), count.end() - 1);
  for (const auto& list : found)
    for (const Sample& s : list) gathered[fill[s.point]++] = s.influence;
  std::vector<std::vector<Sample>>().swap(found);
  std::vector<uint32_t> kept(points, 0);
  std::vector<uint8_t> fallback(points, 0);
  size_t fallback_points = 0;
  for (uint32_t i = 0; i < points; ++i) {
    kept[i] = static_cast<uint32_t>(prune_influences(gathered.data() + count[i], count[i + 1] - count[i], settings));
    if (kept[i] == 0) {
      fallback[i] = 1;
      ++fallback_points;
    }
  }
  VertexWeights segment;
  if (fallback_points > 0) {
    std::vector<glm::vec3> positions;
    positions.reserve(fallback_points);
    for (uint32_t i = 0; i < points; ++i)
      if (fallback[i]) positions.push_back(point[i]);
    SchemeInput sub;
    sub.positions = positions.data();
    sub.count = positions.size();
    sub.candidates = &bones;
    SchemeScratch sub_scratch;
    two_segment_scheme(sub, &sub_scratch, &segment);
  }
  std::vector<uint32_t> segment_row(points, 0);
  for (uint32_t i = 0, r = 0; i < points; ++i)
    if (fallback[i]) segment_row[i] = r++;
  for (size_t v = 0; v < n; ++v) {
    const uint32_t i = weld[v];
    if (fallback[i]) {
      const uint32_t r = segment_row[i];
      out->influences.insert(out->influences.end(), segment.begin(r), segment.end(r));
    } else {
      out->influences.insert(out->influences.end(), gathered.begin() + count[i], gathered.begin() + count[i] + kept[i]);
    }
    out->offsets[v + 1] = static_cast<uint32_t>(out->influences.size());
  }
  report(in, 1.0f);

  std::string& notes = scratch->notes;
  notes.clear();
  const auto add = [&](const std::string& s) { notes += (notes.empty() ? "" : "; ") + s; };
  if (!rays) add(std::string(occlusion.error()) + ": every bone counted as visible");
  if (!factored)
    add("the heat system could not be factored: every vertex took two-segment weights");
  else if (fallback_points > 0)
    add(counted(fallback_points, "point", "points") + " on no surface took two-segment weights");
  if (blind_pieces > 0)
    add(counted(blind_pieces, "piece", "pieces") + " of surface no bone can see (" +
        counted(blind.size(), "point", "points") + ") attached to the nearest bones");
  if (unseen > blind.size())
    add(counted(unseen - blind.size(), "point", "points") + " that see no bone took their neighbours' heat");
}

}  // namespace rig
