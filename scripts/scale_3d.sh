#!/usr/bin/env bash
# The 3D dam break (cases/dambreak3d.ron, its output interval raised past the end) at the given
# resolutions: for each "DP THREADS STEPS", runs about STEPS steps (END = STEPS x 0.00618 DP, the
# first step's size at this case's sound speed) and prints the particle counts, the rate `sph run`
# reports and the whole run's wall time and peak resident memory (KiB) from /usr/bin/time.
#
#   scripts/scale_3d.sh SPH "0.02 1 100" "0.02 2 100" "0.005 2 8" ...
#
# docs/performance.md, "Scale in 3D", quotes its output.
set -euo pipefail
sph=$1
shift
root="$(cd "$(dirname "$0")/.." && pwd)"
work=$(mktemp -d)
for spec in "$@"; do
  read -r dp threads steps <<<"$spec"
  case="$work/dambreak3d_$dp.ron"
  sed -e "s/dp: 0.04,/dp: $dp,/" -e "s/output_interval: 0.05/output_interval: 1000.0/" \
    "$root/cases/dambreak3d.ron" >"$case"
  end=$(awk -v n="$steps" -v dp="$dp" 'BEGIN { printf "%.3e", n * 0.00618 * dp }')
  rm -rf "$work/out"
  /usr/bin/time -f "wall %e s, peak RSS %M KiB" "$sph" run "$case" --end "$end" --threads "$threads" \
    --out "$work/out" >"$work/log" 2>&1
  counts=$(grep -o "([0-9]* fluid, [0-9]* wall particles)" "$work/log" | head -1)
  rate=$(grep -o "after [0-9]* steps in [0-9.]* s ([0-9.e+]* particle-steps/s)" "$work/log")
  wall=$(grep -o "wall .* KiB" "$work/log")
  echo "dp $dp, $threads threads $counts: $rate; $wall"
done
rm -rf "$work"
