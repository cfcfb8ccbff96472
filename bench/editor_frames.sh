#!/usr/bin/env bash
# Whole editor frames at 1600x1000 while playing, under Xvfb and this machine's renderer (Mesa's
# llvmpipe here), for each model with the mesh skinned on the CPU and on the GPU, alternating the
# two, ROUNDS times each: the medians of the --timing lines (the whole frame to glFinish and
# rigscope's own CPU part) against the 16 ms target. With BASELINE_BUILD (another build of an
# older commit, e.g. a `git worktree` built with scripts/build.sh), each round also runs that
# build's editor on the GPU path, and the table adds its frame and the ratio to it.
# Usage: bench/editor_frames.sh [BUILD_DIR] [ROUNDS] [BASELINE_BUILD]
set -euo pipefail
build=${1:-build}
rounds=${2:-3}
baseline=${3:-}
a=/usr/share/assimp/models
s=$(cd "$(dirname "$0")/../.." && pwd)/shared/models
export XDG_CONFIG_HOME=$(mktemp -d)
frame() {  # executable, model path, skinning path -> "whole_median own_median" of one run
  xvfb-run -a -s "-screen 0 1800x1200x24" "$1" "$2" --frames=90 --timing --play --window-size 1600,1000 \
    --skinning-path="$3" | sed -n 's/.*rigscope CPU median \([0-9.]*\).*whole frame to glFinish median \([0-9.]*\).*/\2 \1/p'
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
if [ -n "$baseline" ]; then
  echo "| model | CPU skinning: frame ms (own ms) | GPU skinning: frame ms (own ms) | GPU / CPU | baseline GPU frame ms | GPU / baseline |"
  echo "|---|---|---|---|---|---|"
else
  echo "| model | CPU skinning: frame ms (own ms) | GPU skinning: frame ms (own ms) | GPU / CPU |"
  echo "|---|---|---|---|"
fi
for f in synthetic:50000x65 demo:mannequin "$s/cesium_man.gltf" "$a/X/BCN_Epileptic.X" "$a/FBX/animation_with_skeleton.fbx" \
         "$a/SMD/WusonSMD.smd"; do
  case "$f" in synthetic:* | demo:*) ;; *) [ -f "$f" ] || continue ;; esac
  cpu_f=(); cpu_o=(); gpu_f=(); gpu_o=(); base_f=()
  for _ in $(seq "$rounds"); do
    read -r wf wo < <(frame "$build/src/rigscope" "$f" cpu); cpu_f+=("$wf"); cpu_o+=("$wo")
    read -r wf wo < <(frame "$build/src/rigscope" "$f" gpu); gpu_f+=("$wf"); gpu_o+=("$wo")
    if [ -n "$baseline" ]; then read -r wf wo < <(frame "$baseline/src/rigscope" "$f" gpu); base_f+=("$wf"); fi
  done
  cf=$(printf '%s\n' "${cpu_f[@]}" | median); co=$(printf '%s\n' "${cpu_o[@]}" | median)
  gf=$(printf '%s\n' "${gpu_f[@]}" | median); go=$(printf '%s\n' "${gpu_o[@]}" | median)
  if [ -n "$baseline" ]; then
    bf=$(printf '%s\n' "${base_f[@]}" | median)
    awk -v n="$(basename "$f")" -v cf="$cf" -v co="$co" -v gf="$gf" -v go="$go" -v bf="$bf" \
      'BEGIN { printf "| %s | %.1f (%.2f) | %.1f (%.2f) | %.2f | %.1f | %.2f |\n", n, cf, co, gf, go, gf / cf, bf, gf / bf }'
  else
    awk -v n="$(basename "$f")" -v cf="$cf" -v co="$co" -v gf="$gf" -v go="$go" \
      'BEGIN { printf "| %s | %.1f (%.2f) | %.1f (%.2f) | %.2f |\n", n, cf, co, gf, go, gf / cf }'
  fi
done
