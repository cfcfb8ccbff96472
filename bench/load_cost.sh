#!/usr/bin/env bash
# Instructions (callgrind) of rigscope's whole load against Assimp's ReadFile alone, per model,
# with the start-up of the process subtracted. Usage: bench/load_cost.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
exe="$build/bench/load_cost"
count() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'; }
a=/usr/share/assimp/models
s=$(cd "$(dirname "$0")/../.." && pwd)/shared/models
base=$(count "$exe" none x)
echo "| model | Assimp ReadFile (M instructions) | rigscope load (M instructions) | ratio |"
echo "|---|---|---|---|"
for f in $a/X/Testwuson.X $a/X/BCN_Epileptic.X $a/X/anim_test.x $a/FBX/animation_with_skeleton.fbx \
         $a/FBX/huesitos.fbx $a/glTF2/simple_skin/simple_skin.gltf $a/MD5/SimpleCube.md5mesh $a/SMD/WusonSMD.smd \
         $s/cesium_man.gltf $s/rigged_simple.gltf; do
  [ -f "$f" ] || continue
  ia=$(( $(count "$exe" assimp "$f") - base ))
  ir=$(( $(count "$exe" rigscope "$f") - base ))
  awk -v n="$(basename "$f")" -v a="$ia" -v r="$ir" 'BEGIN { printf "| %s | %.2f | %.2f | %.3f |\n", n, a/1e6, r/1e6, r/a }'
done
