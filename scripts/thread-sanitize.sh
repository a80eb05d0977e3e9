#!/usr/bin/env bash
# Builds solvers_tests with ThreadSanitizer (clang, -O1 -g1, in TSAN_BUILD_DIR, default
# build-tsan/) and runs the fit's tests, whose threads share their work through the gate of
# solvers/inverse/src/fit_tasks.hpp; a data race report fails the script (halt_on_error).
# Not part of scripts/run-tests.sh: the tree takes about 8 minutes to build on 2 cores.
# Usage: scripts/thread-sanitize.sh [CATCH_TEST_SPEC (default "[fit]")]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
spec="${1:-[fit]}"
bash "$root/scripts/install-deps.sh" clang libclang-rt-14-dev
build="${TSAN_BUILD_DIR:-$root/build-tsan}"
if [ -z "${CMAKE_GENERATOR:-}" ] && command -v ninja >/dev/null; then export CMAKE_GENERATOR=Ninja; fi
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" \
  -DVFBEAM_BUILD_TESTS=ON -DVFBEAM_BUILD_BENCH=OFF -DVFBEAM_BUILD_PYTHON=OFF >&2
cmake --build "$build" -j"$(nproc)" --target solvers_tests >&2
export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}"
"$build/tests/solvers_tests" "$spec"
echo "thread sanitizer: no data race reported ($spec)" >&2
