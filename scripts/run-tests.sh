#!/usr/bin/env bash
# The test command: installs what is missing, then
#   1. builds (Release) and runs the whole test suite with CTest;
#   2. builds the library's suites again with AddressSanitizer + UndefinedBehaviorSanitizer
#      (VFBEAM_SANITIZE=ON, in build-asan/) and runs them again;
#   3. builds the libFuzzer targets with clang and runs each for FUZZ_SECONDS (default 10 s).
# VFBEAM_QUICK=1 runs step 1 only (for a quick local check).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh"
jobs="$(nproc)"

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
  # parsers are fuzzed in step 3. (The whole tree under the sanitizers would take CI past its
  # 20 minutes on 2 cores.)
  suites=(core_tests continuation_tests solvers_tests phonation_tests robustness_tests)
  cmake --build "$asan" -j"$jobs" --target "${suites[@]}" >&2
  # The robustness sweep takes 250 of its 1000 random activation vectors here (the same code
  # paths; under the sanitizers the whole sweep alone took 111 s of the 20 minutes).
  (cd "$asan" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     VFBEAM_ROBUSTNESS_RANDOM=250 ctest --output-on-failure -j"$jobs" -R '^(core|continuation|solvers|phonation|robustness)_tests:')
  echo "== fuzzing the parameter-file and activation-path parsers" >&2
  bash "$root/scripts/run-fuzz.sh" "${FUZZ_SECONDS:-10}" 1000000
fi
