#!/usr/bin/env bash
# Configures the sanitizer tree and builds the given targets in it (all of them without any).
# The tree, SANITIZE_BUILD_DIR (default build-sanitize/), is one clang build with
# AddressSanitizer + UndefinedBehaviorSanitizer (-DVFBEAM_SANITIZE=ON) that builds both the
# Catch2 suites and the libFuzzer targets (-DVFBEAM_FUZZ=ON): scripts/run-tests.sh builds and
# runs its library suites, scripts/run-fuzz.sh its fuzzers. Line tables only (-g1): sanitizer
# reports keep file and line, the build stays quick. No benchmark and no Python module here.
# Usage: scripts/sanitize-build.sh [target ...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install-deps.sh" clang libclang-rt-14-dev
build="${SANITIZE_BUILD_DIR:-$root/build-sanitize}"
if [ -z "${CMAKE_GENERATOR:-}" ] && command -v ninja >/dev/null; then export CMAKE_GENERATOR=Ninja; fi
# CMAKE_CXX_COMPILER, not CXX: a tree first configured with another compiler is reconfigured
# from scratch (CMake empties its cache) instead of keeping that compiler.
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
  -DVFBEAM_SANITIZE=ON -DVFBEAM_FUZZ=ON -DVFBEAM_BUILD_TESTS=ON -DVFBEAM_BUILD_BENCH=OFF >&2
targets=()
for t in "$@"; do targets+=(--target "$t"); done
# One build command for all the targets, so that the build graph keeps both cores busy.
cmake --build "$build" -j"$(nproc)" "${targets[@]}" >&2
