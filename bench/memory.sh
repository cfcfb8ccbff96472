#!/usr/bin/env bash
# Peak resident memory of loading a 1M-vertex, 256-joint synthetic rig: Assimp's ReadFile alone
# against rigscope's whole load (which holds Assimp's scene and the converted rig at once while
# converting). The rig is written once through rigscope export (Assimp's binary dump, which Assimp
# reads back exactly). Usage: bench/memory.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
file=$(mktemp -d)/rig1m.assbin
"$build/src/rigscope" export synthetic:1000000x256 --output "$file" >/dev/null
vertices=$("$build/src/rigscope" inspect "$file" --json | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["vertices"])')
peak() { "$build/bench/load_cost" "$1" "$file" | sed -n 's/peak_rss_kib //p'; }
base=$(peak none) assimp=$(peak assimp) rigscope=$(peak rigscope)
awk -v v="$vertices" -v b="$base" -v a="$assimp" -v r="$rigscope" 'BEGIN {
  printf "| vertices | process start KiB | Assimp alone peak KiB | rigscope peak KiB | Assimp bytes/vertex | rigscope bytes/vertex | ratio |\n|---|---|---|---|---|---|---|\n";
  printf "| %d | %d | %d | %d | %.1f | %.1f | %.2f |\n", v, b, a, r, (a-b)*1024/v, (r-b)*1024/v, (r-b)/(a-b) }'
rm -rf "$(dirname "$file")"
