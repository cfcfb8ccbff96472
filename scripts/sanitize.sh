#!/usr/bin/env bash
# Builds rigscope with AddressSanitizer and UndefinedBehaviorSanitizer (GCC) and runs every test
# under them; any report fails the run. Usage: scripts/sanitize.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build-sanitize}
jobs=$(nproc 2>/dev/null || echo 2)
bash scripts/setup.sh "$build_dir"
# -Wno-maybe-uninitialized: GCC 12 with ASan warns falsely inside libstdc++ (<regex>, <functional>).
# -fno-sanitize=vptr: the dynamic-type check keeps a cache that LeakSanitizer reports as leaked
# and cannot always attribute to libubsan (so no suppression matches it).
flags="-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all -fno-omit-frame-pointer -Wno-maybe-uninitialized"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRIGSCOPE_WERROR=ON \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DRIGSCOPE_BUILD_BENCH=OFF >/dev/null
cmake --build "$build_dir" -j "$jobs"
# Leaks inside libraries this project cannot change are listed, with why, in .ci/lsan.supp.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs"
