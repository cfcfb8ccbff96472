// (b) Pose evaluation per frame (sampling + local-to-model + skinning matrices), forward playback
// at 60 fps and random scrubbing, against a tutorial-style animator; (i) the same on a rig whose
// channels start late and end early, against the rig whose channels cover the clip.

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "baselines/tutorial_animator.h"
#include "bench_rigs.h"
#include "io/load.h"
#include "io/test_models.h"
#include "rig/pose.h"

namespace {

void args(benchmark::internal::Benchmark* b) {
  for (long j : {20L, 65L, 256L, 1024L}) b->Arg(j);
}

// Times visited by the two modes: 60 fps steps, or a fixed pseudo-random sequence.
float next_time(bool scrub, uint32_t* state, float t, float duration) {
  if (!scrub) {
    t += 1.0f / 60.0f;
    return t >= duration ? t - duration : t;
  }
  *state = *state * 1664525u + 1013904223u;
  return duration * static_cast<float>(*state >> 8) / 16777216.0f;
}

void set_counters(benchmark::State& state, int joints) {
  state.counters["per_joint"] = benchmark::Counter(static_cast<double>(state.iterations()) * joints,
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void run_pose(benchmark::State& state, bool scrub, bool partial_keys = false) {
  const int joints = static_cast<int>(state.range(0));
  const rig::Rig& r = partial_keys ? bench::synthetic_partial_keys(2000, joints) : bench::synthetic(2000, joints);
  const rig::Clip& clip = r.clips[0];
  rig::Pose pose;
  pose.reset(r.skeleton, &clip);
  float t = 0.0f;
  uint32_t seed = 7;
  for (auto _ : state) {
    t = next_time(scrub, &seed, t, clip.duration_s);
    pose.evaluate(r.skeleton, clip, t, true);
    benchmark::DoNotOptimize(pose.skinning().data());
    benchmark::ClobberMemory();
  }
  // Checked once, outside the timed loop: a refused evaluation would time nothing.
  if (pose.refused_evaluations() != 0) state.SkipWithError("the pose refused the clip it was reset for");
  set_counters(state, joints);
}

void run_tutorial(benchmark::State& state, bool scrub) {
  const int joints = static_cast<int>(state.range(0));
  const rig::Rig& r = bench::synthetic(2000, joints);
  baseline::TutorialAnimator animator(r);
  float t = 0.0f;
  uint32_t seed = 7;
  for (auto _ : state) {
    t = next_time(scrub, &seed, t, r.clips[0].duration_s);
    animator.update(t);
    benchmark::DoNotOptimize(animator.final_matrices().data());
    benchmark::ClobberMemory();
  }
  set_counters(state, joints);
}

// The finiteness pass every evaluation ends with (rig::all_finite over the skinning matrices),
// alone: its share of an evaluation.
void BM_PoseFiniteCheck(benchmark::State& state) {
  const int joints = static_cast<int>(state.range(0));
  const rig::Rig& r = bench::synthetic(2000, joints);
  rig::Pose pose;
  pose.reset(r.skeleton, &r.clips[0]);
  for (auto _ : state) {
    benchmark::DoNotOptimize(rig::all_finite(pose.skinning().data(), joints));
    benchmark::ClobberMemory();
  }
  set_counters(state, joints);
}

void BM_PoseForward(benchmark::State& s) {
  run_pose(s, false);
}
void BM_PoseScrub(benchmark::State& s) {
  run_pose(s, true);
}
// Channels keyed over only part of the clip (issue 14 point 3): held before and after their keys.
void BM_PoseForwardPartialKeys(benchmark::State& s) {
  run_pose(s, false, true);
}
void BM_PoseScrubPartialKeys(benchmark::State& s) {
  run_pose(s, true, true);
}
void BM_TutorialForward(benchmark::State& s) {
  run_tutorial(s, false);
}
void BM_TutorialScrub(benchmark::State& s) {
  run_tutorial(s, true);
}

// Real models' first clips, forward and scrubbing: CesiumMan (issue 14's ozz comparison) and
// a Collada character (FBX COLLADA exporter) whose 192 keyed channels all start 1/30 s after the clip's start.
void run_model_pose(benchmark::State& state, std::string path, bool scrub) {
  static std::vector<std::pair<std::string, std::unique_ptr<rig::Rig>>> loaded;
  const rig::Rig* r = nullptr;
  for (const auto& entry : loaded)
    if (entry.first == path) r = entry.second.get();
  if (!r) {
    io::LoadResult result = io::load_rig(path);
    if (!result.ok() || result.rig->clips.empty()) {
      state.SkipWithError("the model did not load or has no clip");
      return;
    }
    loaded.emplace_back(path, std::make_unique<rig::Rig>(std::move(*result.rig)));
    r = loaded.back().second.get();
  }
  const rig::Clip& clip = r->clips[0];
  rig::Pose pose;
  pose.reset(r->skeleton, &clip);
  float t = 0.0f;
  uint32_t seed = 7;
  for (auto _ : state) {
    t = next_time(scrub, &seed, t, clip.duration_s);
    pose.evaluate(r->skeleton, clip, t, true);
    benchmark::DoNotOptimize(pose.skinning().data());
    benchmark::ClobberMemory();
  }
  if (pose.refused_evaluations() != 0) state.SkipWithError("the pose refused the clip it was reset for");
  set_counters(state, r->skeleton.joint_count());
}

const int kModelPoseRegistered = [] {
  const std::vector<test_models::Model> models = {
      {"shared_cesium_man", std::string(RIGSCOPE_SHARED_MODELS) + "/cesium_man.gltf"},
      {"Collada_late_channels",
       std::string(RIGSCOPE_ASSIMP_MODELS) + "/Collada/anims_with_full_rotations_between_keys.DAE"},
      {"X_BCN_Epileptic", std::string(RIGSCOPE_ASSIMP_MODELS) + "/X/BCN_Epileptic.X"}};
  for (const test_models::Model& m : models) {
    if (!test_models::available(m)) continue;
    benchmark::RegisterBenchmark(("BM_PoseForwardModel/" + m.label).c_str(), run_model_pose, m.path, false);
    benchmark::RegisterBenchmark(("BM_PoseScrubModel/" + m.label).c_str(), run_model_pose, m.path, true);
  }
  return 0;
}();

BENCHMARK(BM_PoseForward)->Apply(args);
BENCHMARK(BM_PoseFiniteCheck)->Apply(args);
BENCHMARK(BM_PoseScrub)->Apply(args);
BENCHMARK(BM_PoseForwardPartialKeys)->Apply(args);
BENCHMARK(BM_PoseScrubPartialKeys)->Apply(args);
BENCHMARK(BM_TutorialForward)->Apply(args);
BENCHMARK(BM_TutorialScrub)->Apply(args);

}  // namespace
