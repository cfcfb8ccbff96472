#include "rig/scheme_voxel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <thread>
#include <vector>

#include "rig/influence_prune.h"
#include "rig/nearest_segments.h"
#include "rig/parallel_for.h"
#include "rig/plural.h"
#include "rig/point_bounds.h"
#include "rig/voxel_geodesic.h"
#include "rig/voxel_grid.h"
#include "rig/voxel_shells.h"
#include "rig/voxel_slots.h"
#include "rig/voxel_smoothing.h"
#include "rig/weld.h"

namespace rig {

namespace {

constexpr uint32_t kNone = kNoSlot;
constexpr float kInf = std::numeric_limits<float>::infinity();

// The paper's falloff (see kVoxelFalloff), d in units of the model's longest side.
float falloff(float d) {
  d = std::max(d, kVoxelMinDistance);
  const float f = (1.0f - kVoxelFalloff) * d + kVoxelFalloff * d * d;
  return 1.0f / (f * f);
}

// One binding: every buffer of the computation, sized to the mesh once.
class VoxelBinding {
 public:
  VoxelBinding(const SchemeInput& in, SchemeScratch* scratch, VertexWeights* out)
      : in_(in),
        c_(*in.candidates),
        settings_(clamped(in.settings ? *in.settings : SchemeSettings{})),
        k_(settings_.max_influences),
        progress_(in.progress),
        scratch_(scratch),
        out_(out) {}

  void run();

 private:
  bool cancelled() const { return progress_ && progress_->cancelled(); }
  void report(float f) const {
    if (progress_) progress_->report(f);
  }
  void weld();
  bool voxelize();
  void place_vertices();
  void rasterize_bones();
  float bone_distance(size_t j, const glm::vec3& p) const;
  void seeds(size_t j, std::vector<uint32_t>* cells, std::vector<float>* start) const;
  bool solve();
  void fall_back(uint32_t u);
  void normalise();
  bool smooth();
  void emit();
  void write_notes();

  const SchemeInput& in_;
  const CandidateSet& c_;
  const SchemeSettings settings_;
  const int k_;
  SchemeProgress* progress_;
  SchemeScratch* scratch_;
  VertexWeights* out_;

  // Distinct positions (weld), in the model's box scaled to a longest side of 1.
  std::vector<uint32_t> ids_, first_vertex_;
  std::vector<glm::vec3> q_;
  size_t distinct_ = 0;
  glm::dvec3 lo_{0.0};
  double scale_ = 1.0;
  std::vector<uint32_t> triangles_;  // three distinct-position numbers per triangle, kNone when invalid
  // The solid.
  VoxelGrid grid_;
  SolidCells solid_;
  int resolution_ = 0, asked_resolution_ = 0;
  float cell_ = 0.0f;                  // the grid's cell edge, scaled frame
  std::vector<uint32_t> vertex_cell_;  // per distinct position: its solid cell, or kNone
  std::vector<float> vertex_offset_;   // ... and the distance to that cell's centre
  // Per candidate: the grid cells its bones pass through, and the seeds of its search.
  std::vector<uint32_t> raster_first_, raster_;
  std::vector<uint32_t> segment_first_;  // the candidate's bone segments in the scaled frame
  std::vector<glm::vec3> segment_a_, segment_axis_;
  std::vector<uint8_t> through_;  // per candidate: a bone of it passes through a solid cell
  bool any_through_ = false;
  ShellBones shells_;
  // The result: per distinct position k_ slots (candidate numbers) and how many are used.
  std::vector<Influence> slots_;
  std::vector<uint8_t> used_;
  size_t outside_ = 0, unreached_ = 0, not_finite_ = 0;
  const char* whole_fallback_ = nullptr;
};

void VoxelBinding::weld() {
  const std::vector<glm::vec3>* positions = nullptr;
  std::vector<glm::vec3> copy;
  if (in_.mesh && in_.mesh->positions.data() == in_.positions && in_.mesh->positions.size() == in_.count) {
    positions = &in_.mesh->positions;
  } else {
    copy.assign(in_.positions, in_.positions + in_.count);
    positions = &copy;
  }
  distinct_ = weld_positions(*positions, &ids_);
  first_vertex_.assign(distinct_, kNone);
  for (size_t v = in_.count; v-- > 0;) first_vertex_[ids_[v]] = static_cast<uint32_t>(v);
  PointBounds bounds;
  for (size_t v = 0; v < in_.count; ++v) bounds.add(in_.positions[v]);
  // The scale in double: a model in units of 1e-30 or 1e30 lands in [0, 1] all the same.
  double longest = 0.0;
  if (!bounds.empty()) {
    lo_ = glm::dvec3(bounds.lo);
    const glm::dvec3 size = glm::dvec3(bounds.hi) - lo_;
    longest = std::max({size.x, size.y, size.z});
  }
  scale_ = longest > 0.0 && std::isfinite(longest) ? 1.0 / longest : 0.0;
  q_.resize(distinct_);
  for (size_t u = 0; u < distinct_; ++u) {
    const glm::vec3 p = in_.positions[first_vertex_[u]];
    q_[u] = is_finite(p) ? glm::vec3((glm::dvec3(p) - lo_) * scale_) : glm::vec3(NAN);
  }
  triangles_.clear();
  if (in_.mesh) {
    const std::vector<uint32_t>& idx = in_.mesh->indices;
    triangles_.resize(idx.size() / 3 * 3);
    for (size_t i = 0; i < triangles_.size(); ++i) triangles_[i] = idx[i] < in_.count ? ids_[idx[i]] : kNone;
  }
}

bool VoxelBinding::voxelize() {
  if (triangles_.empty()) {
    whole_fallback_ = in_.mesh ? "the mesh has no triangles" : "there is no mesh";
    return false;
  }
  if (!(scale_ > 0.0)) {
    whole_fallback_ = "the mesh has no extent";
    return false;
  }
  asked_resolution_ = settings_.voxel_resolution > 0 ? settings_.voxel_resolution : default_voxel_resolution(distinct_);
  resolution_ = asked_resolution_;
  glm::vec3 hi(0.0f);
  for (const glm::vec3& p : q_) {
    if (is_finite(p)) hi = glm::max(hi, p);
  }
  const bool chosen = settings_.voxel_resolution <= 0;
  const size_t budget = chosen ? kVoxelDefaultCells : kVoxelMaxCells;
  const size_t triangle_count = triangles_.size() / 3;
  std::vector<uint32_t> queue;
  std::vector<uint8_t> votes;
  for (int attempt = 0;; ++attempt) {
    while (!layout_grid(glm::vec3(0.0f), hi, resolution_, budget, &grid_)) {
      if (resolution_ <= 1) {
        whole_fallback_ = "the mesh has no extent";
        return false;
      }
      resolution_ = std::max(1, resolution_ * 7 / 8);
    }
    size_t used = 0;
    if (!mark_surface(q_.data(), distinct_, triangles_.data(), nullptr, triangle_count, &grid_, progress_, &used)) {
      return false;
    }
    if (used == 0) {
      whole_fallback_ = "no triangle of the mesh has finite corners";
      return false;
    }
    fill_exterior(&grid_, &queue);
    fill_by_votes(q_.data(), distinct_, triangles_.data(), nullptr, triangle_count, &grid_, &votes);
    if (!number_solid(grid_, &solid_)) {
      whole_fallback_ = "the solid has too many voxels";
      return false;
    }
    rasterize_bones();
    // A chosen resolution keeps the searches' work (solid cells times the bones searched) within
    // kVoxelDefaultVisits: a bulky mesh crossed by many bones gets coarser voxels.
    size_t searched = 0;
    for (uint8_t t : through_) searched += t;
    if (searched == 0) searched = c_.joints.size();
    const double visits = static_cast<double>(solid_.size()) * static_cast<double>(searched);
    if (!chosen || attempt >= 3 || resolution_ <= 16 || visits <= static_cast<double>(kVoxelDefaultVisits)) break;
    const double shrink = std::cbrt(static_cast<double>(kVoxelDefaultVisits) / visits);
    resolution_ = std::max(16, static_cast<int>(static_cast<double>(resolution_) * shrink));
    if (cancelled()) return false;
  }
  return true;
}

// Each distinct position's solid cell: its own, or failing that (a vertex in no triangle) the
// nearest solid one of its 26 neighbours.
void VoxelBinding::place_vertices() {
  vertex_cell_.assign(distinct_, kNone);
  vertex_offset_.assign(distinct_, 0.0f);
  for (size_t u = 0; u < distinct_; ++u) {
    if (!is_finite(q_[u])) continue;
    const glm::ivec3 c = grid_.cell_of(q_[u]);
    const int32_t own = solid_.id_of[grid_.index(c.x, c.y, c.z)];
    if (own >= 0) {
      vertex_cell_[u] = static_cast<uint32_t>(own);
      vertex_offset_[u] = glm::length(q_[u] - grid_.center(c));
      continue;
    }
    float best = kInf;
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const glm::ivec3 n = c + glm::ivec3(dx, dy, dz);
          const int32_t s = solid_.id_of[grid_.index(n.x, n.y, n.z)];
          const float d = s < 0 ? kInf : glm::length(q_[u] - grid_.center(n));
          if (d < best) {
            best = d;
            vertex_cell_[u] = static_cast<uint32_t>(s);
            vertex_offset_[u] = d;
          }
        }
      }
    }
  }
}

void VoxelBinding::rasterize_bones() {
  const size_t n = c_.joints.size();
  raster_first_.assign(n + 1, 0);
  raster_.clear();
  segment_first_.assign(n + 1, 0);
  segment_a_.clear();
  segment_axis_.clear();
  const glm::vec3 inner_lo = grid_.origin + grid_.cell;
  const glm::vec3 inner_hi = grid_.origin + glm::vec3(grid_.dims - 1) * grid_.cell;
  const bool has_segments = c_.segment_first.size() == n + 1;
  for (size_t j = 0; j < n; ++j) {
    const uint32_t s0 = has_segments ? c_.segment_first[j] : 0, s1 = has_segments ? c_.segment_first[j + 1] : 0;
    for (uint32_t s = s0; s < s1; ++s) {
      segment_a_.push_back(glm::vec3((glm::dvec3(c_.segment_start[s]) - lo_) * scale_));
      segment_axis_.push_back(glm::vec3(glm::dvec3(c_.segment_axis[s]) * scale_));
    }
    if (s0 == s1) {  // a candidate set built by hand: the joint's point
      segment_a_.push_back(glm::vec3((glm::dvec3(c_.positions[j]) - lo_) * scale_));
      segment_axis_.push_back(glm::vec3(0.0f));
    }
    segment_first_[j + 1] = static_cast<uint32_t>(segment_a_.size());
    for (uint32_t s = segment_first_[j]; s < segment_first_[j + 1]; ++s) {
      const glm::vec3 a = segment_a_[s], axis = segment_axis_[s];
      if (!is_finite(a) || !is_finite(axis)) continue;
      // Samples half a cell apart: every cell the segment crosses gets one.
      const float steps = std::min(std::ceil(glm::length(axis) / (0.5f * grid_.cell)), 1e5f);
      for (int k = 0, last = static_cast<int>(steps); k <= last; ++k) {
        const glm::vec3 p = a + axis * (last > 0 ? static_cast<float>(k) / steps : 0.0f);
        if (glm::any(glm::lessThan(p, inner_lo)) || glm::any(glm::greaterThanEqual(p, inner_hi))) continue;
        const glm::ivec3 cell = grid_.cell_of(p);
        const uint32_t index = static_cast<uint32_t>(grid_.index(cell.x, cell.y, cell.z));
        if (raster_.size() > raster_first_[j] && raster_.back() == index) continue;
        raster_.push_back(index);
      }
    }
    raster_first_[j + 1] = static_cast<uint32_t>(raster_.size());
  }
  // The bones that pass through this mesh's solid.
  through_.assign(n, 0);
  any_through_ = false;
  for (size_t j = 0; j < n; ++j) {
    for (uint32_t r = raster_first_[j]; r < raster_first_[j + 1] && !through_[j]; ++r) {
      through_[j] = solid_.id_of[raster_[r]] >= 0;
    }
    any_through_ = any_through_ || through_[j];
  }
}

float VoxelBinding::bone_distance(size_t j, const glm::vec3& p) const {
  float d = kInf;
  for (uint32_t s = segment_first_[j]; s < segment_first_[j + 1]; ++s) {
    d = std::min(d, glm::length(p - closest_on_segment(p, segment_a_[s], segment_axis_[s])));
  }
  return d;
}

// The seeds of candidate j's search: the solid cells its bones pass through, each starting at the
// distance from its centre to the bones. Where a bone runs outside the solid (a shell with a hole
// lets the flood in, so a limb's inside is exterior; a bone can also poke out of the skin), the
// nearest solid cell within kReach cells of each outside cell seeds instead; a bone with no solid
// cell that near starts from the solid cells nearest to it (within 1.5 cells of the nearest).
void VoxelBinding::seeds(size_t j, std::vector<uint32_t>* cells, std::vector<float>* start) const {
  constexpr int kReach = 6;
  cells->clear();
  start->clear();
  const glm::ivec3 top = grid_.dims - 2;
  for (uint32_t r = raster_first_[j]; r < raster_first_[j + 1]; ++r) {
    int32_t s = solid_.id_of[raster_[r]];
    if (s < 0) {
      const glm::ivec3 c = grid_.coords(raster_[r]);
      const glm::vec3 at = grid_.center(c);
      float best = kInf;
      for (int k = 1; k <= kReach && s < 0; ++k) {
        const glm::ivec3 lo = glm::max(c - k, glm::ivec3(1)), hi = glm::min(c + k, top);
        for (int z = lo.z; z <= hi.z; ++z) {
          for (int y = lo.y; y <= hi.y; ++y) {
            // Only the shell at Chebyshev distance k: its whole rows at the top and bottom faces.
            const bool face = z == c.z - k || z == c.z + k || y == c.y - k || y == c.y + k;
            for (int x = lo.x; x <= hi.x; x += face ? 1 : std::max(1, hi.x - lo.x)) {
              const int32_t t = solid_.id_of[grid_.index(x, y, z)];
              if (t < 0) continue;
              const float d = glm::length(grid_.center({x, y, z}) - at);
              if (d < best) {
                best = d;
                s = t;
              }
            }
          }
        }
      }
      if (s < 0) continue;
    }
    cells->push_back(static_cast<uint32_t>(s));
    start->push_back(bone_distance(j, grid_.center(grid_.coords(solid_.cell[static_cast<size_t>(s)]))));
  }
  if (!cells->empty()) return;
  float nearest = kInf;
  for (size_t s = 0; s < solid_.size(); ++s) {
    nearest = std::min(nearest, bone_distance(j, grid_.center(grid_.coords(solid_.cell[s]))));
  }
  if (!std::isfinite(nearest)) return;
  const float reach = nearest + 1.5f * grid_.cell;
  for (size_t s = 0; s < solid_.size(); ++s) {
    const float d = bone_distance(j, grid_.center(grid_.coords(solid_.cell[s])));
    if (d <= reach) {
      cells->push_back(static_cast<uint32_t>(s));
      start->push_back(d);
    }
  }
}

// One search per candidate, the candidates shared among the threads as each finishes one; every
// thread keeps its own k_ best per distinct position, merged afterwards.
bool VoxelBinding::solve() {
  const size_t n = c_.joints.size();
  const size_t threads = std::max<size_t>(1, std::min<size_t>(std::thread::hardware_concurrency(), n));
  struct Worker {
    GeodesicWork work;
    std::vector<Influence> slots;
    std::vector<uint32_t> seed;
    std::vector<float> start;
  };
  std::vector<Worker> workers(threads);
  for (Worker& w : workers) w.slots.assign(distinct_ * k_, Influence{kNone, 0.0f});
  // The bones that pass through this mesh's solid bind it; the others (the hands hanging beside a
  // separate legs mesh) only when none does, from the solid nearest to them. Skipping them also
  // saves their searches, most of the work on a mesh that holds few of the skeleton's bones.
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  parallel_for(threads, 1, [&](size_t begin, size_t end) {
    for (size_t t = begin; t < end; ++t) {
      Worker& w = workers[t];
      for (size_t j = next++; j < n && !stop; j = next++) {
        if (any_through_ && !through_[j]) {
          ++done;
          continue;
        }
        seeds(j, &w.seed, &w.start);
        if (w.seed.empty()) continue;
        if (!geodesic_distances(grid_, solid_, w.seed.data(), w.start.data(), w.seed.size(), &w.work, progress_)) {
          stop = true;
          break;
        }
        const float* distance = w.work.distance.data();
        for (size_t u = 0; u < distinct_; ++u) {
          const uint32_t cell = vertex_cell_[u];
          if (cell == kNone || !shells_.allows(u, j)) continue;
          const float d = distance[cell] + vertex_offset_[u];
          if (d < kInf) offer_to_slots(&w.slots[u * k_], k_, static_cast<uint32_t>(j), falloff(d));
        }
        report(0.15f + 0.75f * static_cast<float>(++done) / static_cast<float>(n));
        if (cancelled()) stop = true;
      }
    }
  });
  if (stop || cancelled()) return false;
  slots_.swap(workers[0].slots);
  for (size_t t = 1; t < threads; ++t) {
    const Influence* other = workers[t].slots.data();
    for (size_t u = 0; u < distinct_; ++u) {
      for (int i = 0; i < k_ && other[u * k_ + i].joint != kNone; ++i) {
        offer_to_slots(&slots_[u * k_], k_, other[u * k_ + i].joint, other[u * k_ + i].weight);
      }
    }
  }
  return true;
}

// The vertex's nearest bone segment's candidate, weight 1 (nearest_segment_scheme's answer).
void VoxelBinding::fall_back(uint32_t u) {
  Influence* s = &slots_[u * k_];
  for (int i = 0; i < k_; ++i) s[i] = {kNone, 0.0f};
  const glm::vec3 p = in_.positions[first_vertex_[u]];
  if (!is_finite(p)) return;
  NearestPair pair{};
  nearest_segments_serial(&p, 1, c_, false, &pair);
  s[0] = {pair.first, 1.0f};
}

void VoxelBinding::normalise() {
  used_.assign(distinct_, 0);
  for (size_t u = 0; u < distinct_; ++u) {
    Influence* s = &slots_[u * k_];
    if (!is_finite(in_.positions[first_vertex_[u]])) {
      ++not_finite_;
      for (int i = 0; i < k_; ++i) s[i] = {kNone, 0.0f};
      continue;
    }
    if (s[0].joint == kNone) {
      ++(vertex_cell_.empty() || vertex_cell_[u] == kNone ? outside_ : unreached_);
      fall_back(static_cast<uint32_t>(u));
    }
    float sum = 0.0f;
    int n = 0;
    while (n < k_ && s[n].joint != kNone) sum += s[n++].weight;
    for (int i = 0; i < n; ++i) s[i].weight /= sum;
    used_[u] = static_cast<uint8_t>(n);
  }
}

bool VoxelBinding::smooth() {
  return smooth_slots(triangles_, q_, cell_, c_.joints.size(), k_, settings_.voxel_smoothing, progress_, &slots_,
                      &used_);
}

void VoxelBinding::emit() {
  // Pruned once per distinct position: its vertices share the result.
  for (size_t u = 0; u < distinct_; ++u)
    used_[u] = static_cast<uint8_t>(prune_influences(&slots_[u * k_], used_[u], settings_));
  VertexWeights& w = *out_;
  w.offsets.resize(in_.count + 1);
  w.offsets[0] = 0;
  for (size_t v = 0; v < in_.count; ++v) w.offsets[v + 1] = w.offsets[v] + used_[ids_[v]];
  w.influences.resize(w.offsets[in_.count]);
  for (size_t v = 0; v < in_.count; ++v) {
    const Influence* s = &slots_[ids_[v] * k_];
    Influence* d = w.influences.data() + w.offsets[v];
    for (int i = 0; i < used_[ids_[v]]; ++i) d[i] = {c_.joints[s[i].joint], s[i].weight};
  }
}

void VoxelBinding::write_notes() {
  std::string& notes = scratch_->notes;
  notes.clear();
  const auto sentence = [&](const std::string& s) {
    if (!notes.empty()) notes += "; ";
    notes += s;
  };
  if (whole_fallback_) {
    sentence(std::string(whole_fallback_) + " to voxelise: every vertex was bound by nearest bone");
  } else {
    if (outside_ > 0)
      sentence(counted(outside_, "vertex", "vertices") + " outside the voxel solid bound by nearest bone");
    if (unreached_ > 0) {
      sentence(counted(unreached_, "vertex", "vertices") +
               " that no bone reaches through the voxels bound by nearest bone");
    }
    if (resolution_ != asked_resolution_ && settings_.voxel_resolution > 0) {
      sentence("voxel resolution lowered from " + std::to_string(asked_resolution_) + " to " +
               std::to_string(resolution_) + " to bound memory");
    }
  }
  if (not_finite_ > 0)
    sentence(counted(not_finite_, "vertex", "vertices") + " with a position that is not finite left unbound");
}

void VoxelBinding::run() {
  report(0.0f);
  weld();
  slots_.assign(distinct_ * k_, Influence{kNone, 0.0f});
  if (voxelize()) {
    if (cancelled()) return;
    report(0.1f);
    place_vertices();
    if (!find_shell_bones(grid_, q_.data(), distinct_, triangles_.data(), triangles_.size() / 3, raster_first_.data(),
                          raster_.data(), c_.joints.size(), progress_, &shells_)) {
      return;
    }
    report(0.15f);
    if (!solve()) return;
    // The grid's memory is not needed past the searches.
    cell_ = grid_.cell;
    grid_ = VoxelGrid{};
    solid_ = SolidCells{};
  } else if (cancelled()) {
    return;
  } else {
    vertex_cell_.clear();
  }
  normalise();
  if (!whole_fallback_ && !smooth()) return;
  emit();
  write_notes();
}

}  // namespace

int default_voxel_resolution(size_t distinct_positions) {
  const double r = 6.0 * std::cbrt(static_cast<double>(distinct_positions));
  return static_cast<int>(std::clamp(std::lround(r), 48l, 160l));
}

void voxel_scheme(const SchemeInput& in, SchemeScratch* scratch, VertexWeights* out) {
  scratch->notes.clear();
  if (no_candidates(in, out) || in.count == 0) {
    out->offsets.assign(in.count + 1, 0);
    out->influences.clear();
    return;
  }
  VoxelBinding binding(in, scratch, out);
  binding.run();
}

}  // namespace rig
