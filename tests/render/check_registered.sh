#!/usr/bin/env bash
# Fails when a test of the render_tests executable (argument 1) is matched by none of the
# GoogleTest filters that follow (the ones tests/CMakeLists.txt gives ctest), naming it.
set -euo pipefail
exe=$1
shift
missing=0
while read -r name; do
  covered=0
  for filter in "$@"; do
    # A filter is Suite.Case or Suite.*; the names are Suite.Case.
    case "$name" in $filter) covered=1; break ;; esac
  done
  if [ "$covered" = 0 ]; then
    echo "not run by ctest: $name (add rigscope_render_test($name) to tests/CMakeLists.txt)"
    missing=1
  fi
done < <("$exe" --gtest_list_tests | awk '/^[^ ]/ { suite = $1 } /^  / { print suite $1 }')
exit "$missing"
