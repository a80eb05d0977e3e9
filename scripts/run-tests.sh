#!/usr/bin/env bash
# The test command: installs what is missing, then
#   1. builds (Release, g++, build/) and runs the whole test suite with CTest;
#   2. builds the sanitizer tree (scripts/sanitize-build.sh: one clang build with
#      AddressSanitizer + UndefinedBehaviorSanitizer, -DVFBEAM_SANITIZE=ON -DVFBEAM_FUZZ=ON, in
#      SANITIZE_BUILD_DIR, default build-sanitize/): the library's suites and the libFuzzer
#      targets in one build command, and runs the suites in it again;
#   3. runs each fuzzer of that tree for FUZZ_SECONDS (default 30 s; scripts/run-fuzz.sh, which
#      finds them built).
# VFBEAM_QUICK=1 runs step 1 only (for a quick local check). New build trees use Ninja (one build
# graph, so -j keeps both cores busy across the suites); the suites share one precompiled header.
# Each step's start and the elapsed seconds are printed on stderr.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
stamp() { echo "== [$(date +%T), ${SECONDS} s] $*" >&2; }
stamp "installing what is missing"
bash "$root/scripts/install-deps.sh"
jobs="$(nproc)"
if [ -z "${CMAKE_GENERATOR:-}" ] && command -v ninja >/dev/null; then export CMAKE_GENERATOR=Ninja; fi

export BUILD_DIR="${BUILD_DIR:-$root/build}"
stamp "step 1: the Release build"
bash "$root/scripts/build.sh"
stamp "step 1: the whole suite"
(cd "$BUILD_DIR" && ctest --output-on-failure -j"$jobs")

if [ "${VFBEAM_QUICK:-0}" != "1" ]; then
  export SANITIZE_BUILD_DIR="${SANITIZE_BUILD_DIR:-$root/build-sanitize}"
  # The library's suites (physics, numerics, continuation, phonation, robustness sweeps): the command line
  # and the Python module only parse, call and print, and their tests ran in step 1; the
  # parsers are fuzzed in step 3. The fuzzers are built here, with the suites, in one build graph.
  suites=(core_tests continuation_tests solvers_tests phonation_tests robustness_tests)
  fuzzers=(fuzz_parameter_file fuzz_activation_path fuzz_fit_inputs)
  stamp "step 2: the sanitizer build (clang, ASan + UBSan): the library's suites and the fuzzers"
  bash "$root/scripts/sanitize-build.sh" "${suites[@]}" "${fuzzers[@]}"
  stamp "step 2: the library's suites under AddressSanitizer and UndefinedBehaviorSanitizer"
  # The whole robustness sweep (its 1000 random activation vectors, unless VFBEAM_ROBUSTNESS_RANDOM
  # says otherwise); CTest starts it first (COST), the other suites share the second core.
  (cd "$SANITIZE_BUILD_DIR" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     ctest --output-on-failure -j"$jobs" -R '^(core|continuation|solvers|phonation|robustness)_tests:')
  stamp "step 3: fuzzing the parameter-file, activation-path and fit-input parsers"
  bash "$root/scripts/run-fuzz.sh" "${FUZZ_SECONDS:-30}" 1000000
fi
stamp "done"
