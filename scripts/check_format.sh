#!/usr/bin/env bash
# Fails when a tracked C++ file differs from what clang-format-14 makes of it with the checked-in
# .clang-format (issue 11). Fix with: clang-format-14 -i $(git ls-files '*.cpp' '*.h')
# Usage: scripts/check_format.sh
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.h' | grep -v '^third_party/')
clang-format-14 --dry-run -Werror "${files[@]}"
echo "format: ${#files[@]} files match .clang-format"
