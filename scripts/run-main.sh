#!/usr/bin/env bash
# The main job: installs what is missing, builds, and reproduces the paper's Section 4
# (the five maneuvers: figures, CSV data and summary.md) into OUT_DIR (default: paper-output).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/paper-output}"
bash "$root/scripts/install-deps.sh"
export BUILD_DIR="${BUILD_DIR:-$root/build}"
bash "$root/scripts/build.sh"
"$BUILD_DIR/apps/vfbeam" paper -o "$out"
