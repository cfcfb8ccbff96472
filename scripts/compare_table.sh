#!/usr/bin/env bash
# The tables of docs/WEIGHTS.md: `rigscope compare --json` on every skinned model of
# assimp-testmodels and ../shared/models that is present, as Markdown rows (model, scheme, mean
# L1, dominant agreement, share of positions with L1 > 0.5, deformation mean / max in % of the
# height), with the figures of Blender 3.4's "With Automatic Weights" from issue 13 for reference;
# then per model the best automatic scheme (lowest mean L1) against Blender's figures, and the
# means over the models, against issue 13's target.
# Usage: scripts/compare_table.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
a=/usr/share/assimp/models
s=$(cd "$(dirname "$0")/../.." && pwd)/shared/models
models=("$a/X/BCN_Epileptic.X" "$a/X/Testwuson.X" "$a/X/anim_test.x" "$a/FBX/animation_with_skeleton.fbx"
        "$a/FBX/huesitos.fbx" "$s/cesium_man.gltf" "$s/rigged_simple.gltf" "$a/glTF2/simple_skin/simple_skin.gltf"
        "$a/MD5/SimpleCube.md5mesh" "$a/SMD/WusonSMD.smd")
reports=$(mktemp)
trap 'rm -f "$reports"' EXIT
for f in "${models[@]}"; do
  [ -f "$f" ] || continue
  "$build/src/rigscope" compare "$f" --json | /usr/bin/python3 -c 'import json, sys; print(json.dumps(json.load(sys.stdin)))' >>"$reports"
done
/usr/bin/python3 - "$reports" <<'PY'
import json, os, sys
# Blender 3.4 bone heat as shipped (issue 13): mean L1, dominant agreement; None where it fails.
blender = {"BCN_Epileptic.X": (0.922, 0.57), "Testwuson.X": None, "animation_with_skeleton.fbx": (0.757, 0.37),
           "huesitos.fbx": (0.064, 0.98), "cesium_man.gltf": (0.337, 0.86), "rigged_simple.gltf": (0.144, 0.91),
           "simple_skin.gltf": (0.600, 0.60)}
def blender_text(name):
    if name not in blender: return ""
    b = blender[name]
    return "fails (1.000 / 0%)" if b is None else "%.3f / %.0f%%" % (b[0], 100 * b[1])
reports = [json.loads(line) for line in open(sys.argv[1])]
print("| model | scheme | mean L1 | dominant | L1 > 0.5 | deformation mean / max (% of height) | Blender bone heat L1 / dominant |")
print("|---|---|---|---|---|---|---|")
for r in reports:
    name = os.path.basename(r["source"])
    if not r["authored"]:
        print("| %s | (no authored weights) | | | | | |" % name)
        continue
    for s in r["schemes"]:
        d = s["deformation"]
        print("| %s | %s | %.3f | %.0f%% | %.0f%% | %.2f / %.2f | %s |" % (name, s["scheme"], s["mean_l1"],
              100 * s["dominant_agreement"], 100 * s["share_l1_above_half"], d["mean_percent"], d["max_percent"],
              blender_text(name)))
print()
print("| model | best automatic scheme | mean L1 / dominant | Blender bone heat | lower L1 and at least Blender's dominant |")
print("|---|---|---|---|---|")
l1s, doms = [], []
for r in reports:
    if not r["authored"]:
        continue
    name = os.path.basename(r["source"])
    best = min(r["schemes"], key=lambda s: (round(s["mean_l1"], 6), -s["dominant_agreement"]))
    l1s.append(best["mean_l1"])
    doms.append(best["dominant_agreement"])
    verdict = ""
    if name in blender:
        b = blender[name]
        ok = b is None or (best["mean_l1"] < b[0] and best["dominant_agreement"] >= b[1] - 1e-9)
        verdict = "yes" if ok else "**no**"
    print("| %s | %s | %.3f / %.0f%% | %s | %s |" % (name, best["scheme"], best["mean_l1"],
          100 * best["dominant_agreement"], blender_text(name), verdict))
print()
print("Over the %d models: mean L1 %.3f (target at most 0.5), dominant agreement %.1f%% (target at least 80%%)."
      % (len(l1s), sum(l1s) / len(l1s), 100 * sum(doms) / len(doms)))
PY
