#!/usr/bin/env bash
# Installs what is missing, builds, and runs rigscope's main job on the embedded demo rig.
# Usage: scripts/run.sh [rigscope arguments...]   (default: inspect the demo arm)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh build
bash scripts/build.sh build
if [ $# -eq 0 ]; then set -- inspect demo:arm; fi
exec ./build/src/rigscope "$@"
