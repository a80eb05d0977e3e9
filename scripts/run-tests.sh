#!/usr/bin/env bash
# The test command: installs what is missing, then
#   1. builds (Release) and runs the whole test suite with CTest;
#   2. builds the library's suites again with AddressSanitizer + UndefinedBehaviorSanitizer
#      (VFBEAM_SANITIZE=ON, in build-asan/) and runs them again;
#   3. builds the libFuzzer targets with clang and runs each for FUZZ_SECONDS (default 30 s).
# VFBEAM_QUICK=1 runs step 1 only (for a quick local check). New build trees use Ninja (one build
# graph, so -j keeps both cores busy across the suites); the suites share one precompiled header.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
jobs="$(nproc)"
if [ -z "${CMAKE_GENERATOR:-}" ] && command -v ninja >/dev/null; then export CMAKE_GENERATOR=Ninja; fi

export BUILD_DIR="${BUILD_DIR:-$root/build}"
bash "$root/scripts/build.sh"
(cd "$BUILD_DIR" && ctest --output-on-failure -j"$jobs")

if [ "${VFBEAM_QUICK:-0}" != "1" ]; then
  echo "== the whole suite under AddressSanitizer and UndefinedBehaviorSanitizer" >&2
  asan="${ASAN_BUILD_DIR:-$root/build-asan}"
  # Line tables only (-g1): sanitizer reports keep file and line, the build stays quick.
  cmake -S "$root" -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
    -DVFBEAM_SANITIZE=ON -DVFBEAM_BUILD_BENCH=OFF >&2
  # The library's suites (physics, numerics, continuation, phonation, robustness sweeps): the command line
  # and the Python module only parse, call and print, and their tests ran in step 1; the
  # parsers are fuzzed in step 3. No benchmark and no Python module here (both built in step 1).
  # One build command for all the suites, so that the build graph keeps both cores busy.
  suites=(core_tests continuation_tests solvers_tests phonation_tests robustness_tests)
  cmake --build "$asan" -j"$jobs" --target "${suites[@]}" >&2
  # The whole robustness sweep (its 1000 random activation vectors, unless VFBEAM_ROBUSTNESS_RANDOM
  # says otherwise); CTest starts it first (COST), the other suites share the second core.
  (cd "$asan" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     ctest --output-on-failure -j"$jobs" -R '^(core|continuation|solvers|phonation|robustness)_tests:')
  echo "== fuzzing the parameter-file and activation-path parsers" >&2
  bash "$root/scripts/run-fuzz.sh" "${FUZZ_SECONDS:-30}" 1000000
fi
