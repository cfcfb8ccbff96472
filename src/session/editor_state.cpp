#include "session/editor_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "rig/euler.h"
#include "rig/sampler.h"
#include "rig/weight_stats.h"

namespace session {

void apply_load_result(EditorState* s, io::LoadResult result, const std::string& source) {
  if (!result.ok()) {
    s->error = "cannot load '" + source + "': " + result.error;
    // Only a model that is there can have been kept; without one the Scene panel says so itself.
    s->status = s->session.loaded() ? "kept the current model, '" + s->session.rig().source + "'" : std::string();
    return;
  }
  s->session.reset(std::move(*result.rig), RigSession::Compute::kAuto);
  select_joint(s, -1);
  s->playback = Playback{};
  s->picked = PickedVertex{};
  s->curves_joint = s->curves_clip = -2;
  s->key_times_joint = s->key_times_clip = -2;
  s->frame_requested = true;
  all_joint_rows(s->session.rig().skeleton, &s->joint_rows);
  refresh_weighted_vertices(s);
  s->pose_path = pose_file_name(source);
  s->export_path = export_file_name(source);
  s->error.clear();
  s->status = "loaded '" + source + "'";
}

namespace {

// The model's file name without its extension, ':' as '_' ("demo:arm" -> "demo_arm"); `fallback`
// when that is empty.
std::string file_stem(const std::string& source, const char* fallback) {
  std::string stem = std::filesystem::path(source).stem().string();
  std::replace(stem.begin(), stem.end(), ':', '_');
  return stem.empty() ? std::string(fallback) : stem;
}

}  // namespace

std::string pose_file_name(const std::string& source) {
  return file_stem(source, "pose") + ".pose.json";
}

std::string export_file_name(const std::string& source) {
  return file_stem(source, "model") + "_export.glb";
}

void request_load(EditorState* s, const std::string& source) {
  if (s->loader.start(source)) {
    s->status.clear();
  } else {
    s->status = "a model is still loading (" + s->loader.source() + "); open " + source + " again when it has finished";
  }
}

void select_joint(EditorState* s, int joint) {
  s->session.set_heatmap_joint(joint);
  // The session validates the index against its rig; the selection is whatever it accepted.
  s->selected_joint_ = s->session.heatmap_joint();
}

void toggle_authored(EditorState* s) {
  const rig::Scheme now = s->session.scheme();
  if (rig::scheme_info(now).work == rig::SchemeWork::kFile) {
    switch_scheme(s, s->last_computed);
  } else {
    switch_scheme(s, rig::Scheme::kAuthored);
  }
}

namespace {

// The new weights are shown: what derives from them, and the status line.
void weights_shown(EditorState* s) {
  const rig::Scheme scheme = s->session.scheme();
  char buf[96];
  if (rig::scheme_info(scheme).work == rig::SchemeWork::kFile)
    std::snprintf(buf, sizeof buf, "%s weights (from the file)", rig::to_string(scheme));
  else
    std::snprintf(buf, sizeof buf, "%s weights computed in %.3f ms", rig::to_string(scheme),
                  s->session.last_compute_ms());
  s->status = buf;
  refresh_weighted_vertices(s);
  if (s->picked.mesh >= 0) pick_vertex(s, s->picked.mesh, s->picked.vertex);
}

// After a switch: shown now, or being computed.
void switched(EditorState* s, bool shown) {
  if (shown) {
    weights_shown(s);
  } else if (s->session.computing()) {
    s->status = std::string("computing ") + rig::to_string(s->session.requested().scheme) + " weights";
  }
}

}  // namespace

void switch_scheme(EditorState* s, rig::Scheme scheme) {
  if (rig::scheme_info(scheme).work != rig::SchemeWork::kFile) s->last_computed = scheme;
  switched(s, s->session.set_scheme(scheme, RigSession::Compute::kAuto));
}

void switch_candidates(EditorState* s, rig::Candidates candidates) {
  switched(s, s->session.set_candidates(candidates, RigSession::Compute::kAuto));
}

void switch_settings(EditorState* s, const rig::SchemeSettings& settings) {
  switched(s, s->session.set_settings(rig::clamped(settings), RigSession::Compute::kAuto));
}

void poll_weights(EditorState* s) {
  const bool was_computing = s->session.computing();
  if (s->session.poll()) {
    weights_shown(s);
  } else if (was_computing && !s->session.computing() && !s->session.computation_error().empty()) {
    s->error = s->session.computation_error();
  }
}

void cancel_weights(EditorState* s) {
  if (!s->session.computing()) return;
  const rig::Scheme pending = s->session.requested().scheme;
  s->session.cancel_computation();
  s->status = std::string("cancelled the ") + rig::to_string(pending) + " weights; showing " +
              rig::to_string(s->session.scheme());
}

void refresh_weighted_vertices(EditorState* s) {
  if (!s->session.loaded()) {
    s->deforming_rows = JointRows{};
    return;
  }
  deforming_joint_rows(s->session.rig().skeleton, s->session.weighted_vertex_counts(), &s->deforming_rows);
}

void switch_clip(EditorState* s, int clip) {
  s->session.set_clip(clip);
  const rig::Clip* c = s->session.current_clip();
  s->playback.set_time(0.0f, c ? c->duration_s : 0.0f);
  refresh_key_times(s);
  refresh_curves(s);
}

double clip_fps(const rig::Clip& clip) {
  return clip.ticks_per_second <= 120.0 ? clip.ticks_per_second : 30.0;
}

void step_frames(EditorState* s, int frames) {
  const rig::Clip* c = s->session.current_clip();
  if (!c) return;
  const double fps = clip_fps(*c);
  // From the nearest frame, so that repeated steps land on whole frames.
  const double frame = std::round(static_cast<double>(s->playback.time_s()) * fps) + frames;
  s->playback.set_playing(false);
  s->playback.set_time(static_cast<float>(frame / fps), c->duration_s);
}

void jump_to_key(EditorState* s, int direction) {
  const rig::Clip* c = s->session.current_clip();
  if (!c || direction == 0) return;
  refresh_key_times(s);
  const float now = s->playback.time_s();
  const std::vector<float>& k = s->key_times;
  if (direction > 0) {
    auto it = std::upper_bound(k.begin(), k.end(), now + 1e-5f);
    if (it != k.end()) s->playback.set_time(*it, c->duration_s);
  } else {
    auto it = std::lower_bound(k.begin(), k.end(), now - 1e-5f);
    if (it != k.begin()) s->playback.set_time(*(it - 1), c->duration_s);
  }
}

void pick_vertex(EditorState* s, int mesh, int vertex) {
  const rig::Rig& r = s->session.rig();
  s->picked = PickedVertex{};
  if (mesh < 0 || mesh >= static_cast<int>(r.meshes.size())) return;
  const rig::Mesh& m = r.meshes[static_cast<size_t>(mesh)];
  if (vertex < 0 || vertex >= static_cast<int>(m.vertex_count())) return;
  s->picked.mesh = mesh;
  s->picked.vertex = vertex;
  s->picked.bind_position = m.positions[static_cast<size_t>(vertex)];
  const std::vector<glm::vec3> joint_positions = rig::bind_joint_positions(r.skeleton);
  rig::SchemeScratch scratch;
  rig::VertexWeights single;
  for (const rig::SchemeInfo& scheme : rig::schemes()) {
    const rig::VertexWeights* w = nullptr;
    size_t v = static_cast<size_t>(vertex);
    if (scheme.work == rig::SchemeWork::kFile) {
      w = &m.authored;
    } else if (rig::compute_one_vertex(scheme.id, s->picked.bind_position, s->session.candidate_set(), &scratch,
                                       &single)) {
      w = &single;
      v = 0;
    } else if (const WeightSet* set = s->session.cached(scheme.id)) {
      w = &set->weights[static_cast<size_t>(mesh)];
    }
    if (!w) continue;
    const size_t k = static_cast<size_t>(scheme.id);
    s->picked.known[k] = true;
    for (const rig::Influence* i = w->begin(v); i != w->end(v); ++i) {
      auto row = std::find_if(s->picked.rows.begin(), s->picked.rows.end(),
                              [&](const PickedVertex::Row& x) { return x.joint == i->joint; });
      if (row == s->picked.rows.end()) {
        PickedVertex::Row fresh;
        fresh.joint = i->joint;
        fresh.distance =
            i->joint < joint_positions.size() ? glm::length(joint_positions[i->joint] - s->picked.bind_position) : 0.0f;
        s->picked.rows.push_back(fresh);
        row = s->picked.rows.end() - 1;
      }
      row->weight[k] += i->weight;
      row->has[k] = true;
    }
  }
  std::sort(s->picked.rows.begin(), s->picked.rows.end(),
            [](const PickedVertex::Row& a, const PickedVertex::Row& b) { return a.distance < b.distance; });
}

void refresh_curves(EditorState* s) {
  const int joint = s->selected_joint(), clip = s->session.clip();
  if (joint == s->curves_joint && clip == s->curves_clip) return;
  s->curves_joint = joint;
  s->curves_clip = clip;
  const int n = EditorState::kCurveSamples;
  s->curves.assign(static_cast<size_t>(9 * n), 0.0f);
  const rig::Clip* c = s->session.current_clip();
  if (!c || joint < 0) return;
  for (int i = 0; i < n; ++i) {
    const float t = c->duration_s * static_cast<float>(i) / static_cast<float>(n - 1);
    const rig::JointProbe p = rig::probe_joint(*c, s->session.rig().skeleton, joint, t);
    glm::vec3 euler = rig::euler_xyz_degrees(p.local.rotation);
    // Unwrapped: an angle that passes +-180 continues past it instead of jumping by 360.
    for (int k = 0; i > 0 && k < 3; ++k) {
      const float previous = s->curves[static_cast<size_t>((3 + k) * n + i - 1)];
      euler[k] += 360.0f * std::round((previous - euler[k]) / 360.0f);
    }
    const glm::vec3 values[3] = {p.local.translation, euler, p.local.scale};
    for (int ch = 0; ch < 3; ++ch)
      for (int k = 0; k < 3; ++k) s->curves[static_cast<size_t>((ch * 3 + k) * n + i)] = values[ch][k];
  }
}

void refresh_key_times(EditorState* s) {
  const int joint = s->selected_joint(), clip = s->session.clip();
  if (joint == s->key_times_joint && clip == s->key_times_clip) return;
  s->key_times_joint = joint;
  s->key_times_clip = clip;
  selected_key_times(*s, &s->key_times);
}

void selected_key_times(const EditorState& s, std::vector<float>* out) {
  out->clear();
  const rig::Clip* c = s.session.current_clip();
  const int joint = s.selected_joint();
  if (!c || joint < 0) return;
  const rig::JointChannels& j = c->joints[static_cast<size_t>(joint)];
  for (const rig::Track* t : {&j.translation, &j.rotation, &j.scale})
    out->insert(out->end(), c->times_s(*t), c->times_s(*t) + t->count);
  std::sort(out->begin(), out->end());
  out->erase(std::unique(out->begin(), out->end()), out->end());
}

KeyTimes channel_key_times(const EditorState& s, rig::Channel channel) {
  const rig::Clip* c = s.session.current_clip();
  const int joint = s.selected_joint();
  if (!c || joint < 0 || joint >= static_cast<int>(c->joints.size())) return {};
  const rig::Track& t = c->joints[static_cast<size_t>(joint)].track(channel);
  if (t.count == 0) return {};
  return {c->times_s(t), static_cast<int>(t.count)};
}

void jump_to_channel_key(EditorState* s, rig::Channel channel, int key) {
  const KeyTimes keys = channel_key_times(*s, channel);
  if (key < 0 || key >= keys.count) return;
  s->playback.set_playing(false);
  s->playback.set_time(keys.times_s[key], s->session.current_clip()->duration_s);
}

}  // namespace session
