#!/usr/bin/env bash
# The main job: installs what is missing, builds, and reproduces the paper's simulations
# into OUT_DIR (default: paper-output).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/paper-output}"
bash "$root/scripts/install-deps.sh"
export BUILD_DIR="${BUILD_DIR:-$root/build}"
bash "$root/scripts/build.sh"
mkdir -p "$out"
vf="$BUILD_DIR/apps/vfbeam"
# The paper's three beam reference configurations (strain, theta_G, a_ta).
while read -r name strain theta ata; do
  "$vf" beam --strain "$strain" --theta-g "$theta" --a-ta "$ata" -o "$out/beam_$name.json"
  "$vf" beam --strain "$strain" --theta-g "$theta" --a-ta "$ata" --format csv -o "$out/beam_$name.csv"
  printf '%-12s %s\n' "$name" "$(grep -E '"pattern"|"curvature"' "$out/beam_$name.json" | tr -d ' \n')"
done <<'CASES'
lca_ia_0.6 -0.07556 0.03964 0.0
ta_1.0 -0.36849 0.18333 1.0
hourglass -0.23563 0.00929 0.2
CASES
echo "results in $out" >&2
