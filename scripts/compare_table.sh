#!/usr/bin/env bash
# The table of docs/WEIGHTS.md: `rigscope compare --json` on every skinned model of
# assimp-testmodels and ../shared/models that is present, as Markdown rows (model, scheme, mean
# L1, dominant agreement, share of positions with L1 > 0.5, deformation mean / max in % of the
# height), with the figures of Blender 3.4's "With Automatic Weights" from issue 13 for reference.
# Usage: scripts/compare_table.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
a=/usr/share/assimp/models
s=$(cd "$(dirname "$0")/../.." && pwd)/shared/models
models=("$a/X/BCN_Epileptic.X" "$a/X/Testwuson.X" "$a/X/anim_test.x" "$a/FBX/animation_with_skeleton.fbx"
        "$a/FBX/huesitos.fbx" "$s/cesium_man.gltf" "$s/rigged_simple.gltf" "$a/glTF2/simple_skin/simple_skin.gltf"
        "$a/MD5/SimpleCube.md5mesh" "$a/SMD/WusonSMD.smd")
echo "| model | scheme | mean L1 | dominant | L1 > 0.5 | deformation mean / max (% of height) | Blender bone heat L1 / dominant |"
echo "|---|---|---|---|---|---|---|"
for f in "${models[@]}"; do
  [ -f "$f" ] || continue
  "$build/src/rigscope" compare "$f" --json | /usr/bin/python3 -c '
import json, os, sys
blender = {"BCN_Epileptic.X": "0.922 / 57%", "Testwuson.X": "fails (1.000 / 0%)",
           "animation_with_skeleton.fbx": "0.757 / 37%", "huesitos.fbx": "0.064 / 98%",
           "cesium_man.gltf": "0.337 / 86%", "rigged_simple.gltf": "0.144 / 91%", "simple_skin.gltf": "0.600 / 60%"}
r = json.load(sys.stdin)
name = os.path.basename(r["source"])
if not r["authored"]:
    print("| %s | (no authored weights) | | | | | |" % name)
for s in r["schemes"] if r["authored"] else []:
    d = s["deformation"]
    print("| %s | %s | %.3f | %.0f%% | %.0f%% | %.2f / %.2f | %s |" % (name, s["scheme"], s["mean_l1"],
          100 * s["dominant_agreement"], 100 * s["share_l1_above_half"], d["mean_percent"], d["max_percent"],
          blender.get(name, "")))
'
done
