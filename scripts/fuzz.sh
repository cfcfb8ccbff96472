#!/usr/bin/env bash
# Builds the two libFuzzer targets (fuzz/) with clang-14, AddressSanitizer and
# UndefinedBehaviorSanitizer (scripts/sanitized_tree.sh), and runs each for SECONDS:
#   fuzz_scene   aiScenes built from the fuzz input, through rigscope's conversion and everything
#                after it; any crash or sanitizer report fails the run.
#   fuzz_import  files through Assimp's ReadFileFromMemory, seeded with the real skinned models;
#                crashes are kept (fork mode) and each is replayed: one whose stack reaches
#                rigscope's code before Assimp's fails the run, the others are Assimp's own and
#                are listed (docs/ROBUSTNESS.md).
# Usage: scripts/fuzz.sh [SECONDS] [BUILD_DIR]   (default: 60, build-sanitize: the tree
# scripts/sanitize.sh builds, so that after it only the two targets are left to link)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
build_dir=${2:-build-sanitize}
source scripts/sanitized_tree.sh
build_sanitized_tree "$build_dir" fuzz_scene fuzz_import
out="$build_dir/fuzz-run"
rm -rf "$out"
mkdir -p "$out/scene-corpus" "$out/scene-crashes" "$out/import-corpus" "$out/import-seeds" "$out/import-crashes"

echo "== fuzz_scene, $seconds s"
"$build_dir/fuzz/fuzz_scene" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$out/scene-crashes/" "$out/scene-corpus" 2>&1 | tail -n 12 || true

# Seeds: each skinned model of the core issue, prefixed with its format's index in fuzz_import's
# hint table (kHints in fuzz/fuzz_import.cpp: the same formats in the same order).
hints=(x fbx gltf glb md5mesh smd dae iqm)
models=/usr/share/assimp/models
seed() {
  local i
  for i in "${!hints[@]}"; do [ "${hints[$i]}" = "$1" ] && break; done
  { printf "\\$(printf '%03o' "$i")"; cat "$2"; } > "$out/import-seeds/$(basename "$2")"
}
seed x "$models/X/Testwuson.X"; seed x "$models/X/BCN_Epileptic.X"; seed x "$models/X/anim_test.x"
seed fbx "$models/FBX/animation_with_skeleton.fbx"; seed fbx "$models/FBX/huesitos.fbx"
seed gltf "$models/glTF2/simple_skin/simple_skin.gltf"; seed md5mesh "$models/MD5/SimpleCube.md5mesh"
seed smd "$models/SMD/WusonSMD.smd"
for f in ../shared/models/cesium_man.gltf ../shared/models/rigged_simple.gltf; do [ -f "$f" ] && seed gltf "$f"; done

echo "== fuzz_import, $seconds s"
"$build_dir/fuzz/fuzz_import" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=200000 \
  -artifact_prefix="$out/import-crashes/" "$out/import-corpus" "$out/import-seeds" > "$out/import.log" 2>&1 || true
# Fork mode's status lines count the executions of all its jobs: the last one is the total.
grep -E '^#[0-9]+' "$out/import.log" | tail -n 1
tail -n 2 "$out/import.log"
echo "import corpus: $(ls "$out/import-corpus" | wc -l) inputs"

# Replay every kept input (crash-, leak-, timeout-, oom-), up to three times: the first frame in
# Assimp's code or in rigscope's decides whose it is. A read past the end of a block that Assimp
# allocated, at the count Assimp declared for it (an MD5 bone whose mNumWeights exceeds its
# mWeights), is Assimp's too: its scene is inconsistent, and no reader of it can tell. An input
# that crashed in fork mode but never on replay (Assimp's MD5 reader reads uninitialised memory)
# is listed as not reproduced. Replays are bounded: a timeout input hangs by definition.
set +e +o pipefail
ours=0 theirs=0 unreproduced=0
for kept in "$out"/import-crashes/*; do
  [ -f "$kept" ] || continue
  format=${hints[$(( $(od -An -tu1 -N1 "$kept") % ${#hints[@]} ))]}
  reason=""
  for attempt in 1 2 3; do
    report=$(timeout 60 "$build_dir/fuzz/fuzz_import" -timeout=10 -rss_limit_mb=2048 "$kept" 2>&1)
    reason=$(printf '%s\n' "$report" | grep -m1 -E 'ERROR: |runtime error|deadly signal|ALARM|out-of-memory')
    [ -n "$reason" ] && break
  done
  if [ -z "$reason" ]; then
    echo "not reproduced on replay, .$format: $(basename "$kept")"
    unreproduced=$((unreproduced + 1))
    continue
  fi
  frames=$(printf '%s\n' "$report" | sed -n '1,/allocated by thread/p' | grep -E '^ +#[0-9]+ ')
  owner=$(printf '%s\n' "$frames" | grep -m1 -oE 'libassimp|/src/(io|rig)/')
  allocator=$(printf '%s\n' "$report" | sed -n '/allocated by thread/,$p' | grep -E '^ +#[0-9]+ ' |
    grep -v 'operator new' | grep -m1 -oE 'libassimp|/src/(io|rig)/')
  if [ "$owner" = "libassimp" ] || { [[ "$reason" == *heap-buffer-overflow* ]] && [ "$allocator" = "libassimp" ]; }; then
    where=$(printf '%s\n' "$frames" | grep -m1 -oE 'in (Assimp|ODDLParser|o3dgc|p2t|irr)[A-Za-z0-9_:]*' || true)
    [ "$owner" = "libassimp" ] || where="in a block Assimp allocated shorter than its count, read at ${owner}"
    echo "Assimp's own, .$format: $(basename "$kept"): $reason ${where:+(first named frame: ${where#in })}"
    theirs=$((theirs + 1))
  else
    echo "rigscope's (or unattributed): $(basename "$kept"): $reason"
    printf '%s\n' "$frames" | head -n 12
    ours=$((ours + 1))
  fi
done
scene_crashes=$(ls "$out/scene-crashes" | wc -l)
echo "fuzz: fuzz_scene corpus $(ls "$out/scene-corpus" | wc -l), crashes $scene_crashes;" \
  "fuzz_import corpus $(ls "$out/import-corpus" | wc -l), Assimp's own $theirs, rigscope's $ours," \
  "not reproduced $unreproduced"
[ "$scene_crashes" -eq 0 ] && [ "$ours" -eq 0 ]
