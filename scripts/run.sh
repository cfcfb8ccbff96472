#!/usr/bin/env bash
# Installs what is missing, builds, and runs rigscope's main job on the embedded demo rig:
# the editor when there is a display; otherwise one frame rendered through Xvfb into a PNG,
# whose path it prints.
# Usage: scripts/run.sh [rigscope arguments...]   (given arguments replace the default job)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh build >&2
bash scripts/build.sh build >&2
exe=./build/src/rigscope
if [ $# -gt 0 ]; then exec "$exe" "$@"; fi
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then exec "$exe" demo:arm; fi
out="$PWD/build/rigscope-demo.png"
xvfb-run -a -s "-screen 0 1280x1024x24" "$exe" render demo:arm --output "$out" --resolution 1024,640 \
  --scheme two-bone --view heatmap --joint forearm --bones --animation-time 0.5
