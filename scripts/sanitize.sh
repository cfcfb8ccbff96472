#!/usr/bin/env bash
# Builds rigscope with AddressSanitizer and UndefinedBehaviorSanitizer (clang-14, see
# scripts/sanitized_tree.sh) and runs every test under them; any report fails the run.
# Usage: scripts/sanitize.sh [BUILD_DIR]   (default: build-sanitize, shared with scripts/fuzz.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build-sanitize}
source scripts/sanitized_tree.sh
build_sanitized_tree "$build_dir"
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc 2>/dev/null || echo 2)"
