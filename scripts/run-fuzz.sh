#!/usr/bin/env bash
# Builds the libFuzzer targets in the sanitizer tree (scripts/sanitize-build.sh: one clang build
# with ASan + UBSan in SANITIZE_BUILD_DIR, default build-sanitize/, the same tree whose Catch2
# suites scripts/run-tests.sh runs; an up-to-date tree builds nothing again) and runs each one
# until it has executed RUNS inputs (default 1,000,000) or SECONDS have passed (default 60).
# Any crash, hang (-timeout=5 s per input), leak or sanitizer report fails the script.
# Usage: scripts/run-fuzz.sh [SECONDS] [RUNS]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
runs="${2:-1000000}"
export SANITIZE_BUILD_DIR="${SANITIZE_BUILD_DIR:-$root/build-sanitize}"
build="$SANITIZE_BUILD_DIR"
bash "$root/scripts/sanitize-build.sh" fuzz_parameter_file fuzz_activation_path fuzz_fit_inputs
# The targets are built with -fno-sanitize-recover=undefined; halt_on_error makes a UBSan report
# fatal even so.
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for target in parameter_file activation_path fit_inputs; do
  mkdir -p "$work/$target"
  cp "$root/tests/fuzz/corpus/$target/"* "$work/$target/"
  echo "fuzz_$target: up to $runs inputs or $seconds s" >&2
  "$build/tests/fuzz/fuzz_$target" -runs="$runs" -max_total_time="$seconds" -timeout=5 -max_len=4096 \
    -print_final_stats=1 "$work/$target" 2> "$work/$target.log" || { tail -40 "$work/$target.log" >&2; exit 1; }
  grep -E "stat::number_of_executed_units|Done" "$work/$target.log" >&2 || true
done
echo "fuzzing: no crash, hang or sanitizer report" >&2
