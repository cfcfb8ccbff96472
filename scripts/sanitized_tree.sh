# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: one build tree for both, made with
# clang-14 (its sanitizer runtimes are linked into each executable), everything instrumented
# with AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's coverage counters, asserts on.
#   build_sanitized_tree BUILD_DIR [TARGET...]   configures once, then builds TARGETs (or all)
# It also exports the sanitizer options every run uses: any report aborts the process, and
# leaks inside libraries this project cannot change are listed, with why, in .ci/lsan.supp.

build_sanitized_tree() {
  local build_dir=$1
  shift
  local jobs
  jobs=$(nproc 2>/dev/null || echo 2)
  bash scripts/setup.sh "$build_dir"
  if [ ! -f "$build_dir/build.ninja" ]; then
    local flags="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all -fno-omit-frame-pointer"
    # -O1 -gline-tables-only: named, line-numbered stacks at a third of RelWithDebInfo's build time.
    CC=clang-14 CXX=clang++-14 cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
      -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
      -DRIGSCOPE_WERROR=ON -DRIGSCOPE_BUILD_BENCH=OFF -DRIGSCOPE_FUZZ=ON >/dev/null
  fi
  local targets=()
  for t in "$@"; do targets+=(--target "$t"); done
  cmake --build "$build_dir" -j "$jobs" "${targets[@]}"
}

# intercept_tls_get_addr=0: clang-14's runtime records each dlopen'ed library's thread-local block
# by intercepting __tls_get_addr, and at exit that record can hold a garbage entry (seen as
# "DTLS 12 at 0x2223-0x1800003325" with log_threads=1); LeakSanitizer's check then scans it and
# its tracer crashes ("Tracer caught signal 11 ... LeakSanitizer has encountered a fatal error",
# about 1 editor exit in 15 with Mesa's driver loaded; google/sanitizers#1353). Without the
# interception nothing in such a block counts as a root; no suppressed or reported leak changed.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:intercept_tls_get_addr=0"
export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
