#!/usr/bin/env bash
# The heave free decay of the moored section's body (docs/floating.md, "Heave decay"): the body of
# cases/moored_section2d.ron (B = 0.4 m, draft 0.2 m, its mass, centre of gravity and inertia)
# alone in a tank 4 m wide filled to 1.0 m, held 0.04 m above its floating position for 1 s
# (`pause`) and released in heave only, at B/dp = 10, 20 and 30; then scripts/heave_decay.py
# over the three extrema after the release against the natural period measured in the
# experiment's decay tests, 1.17 s (Sundsdal et al. 2025). The waves the body makes come back
# from the tank's walls about 4 s after the release.
#
# Usage: scripts/section_decay.sh [SPH [DIR [B/dp ...]]]
#   SPH: the sph binary (default target/release/sph); DIR: where the runs go (default
#   section-decay-runs; each run in DIR/bN, refused by sph if it holds an earlier run);
#   B/dp: the resolutions (default 10 20 30; others must put 0.04 m on whole dp).
# The section's corners are rounded to the model's bilge radius, 0.0512 m, as in the moored
# case; SQUARE=1 in the environment leaves them square.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
sph="${1:-$here/target/release/sph}"
dir="${2:-section-decay-runs}"
shift $(( $# > 2 ? 2 : $# ))
resolutions=("${@:-10 20 30}")
corners=" corner_radius: Some(0.0512),"
[ "${SQUARE:-0}" = 1 ] && corners=""
mkdir -p "$dir"
for n in ${resolutions[@]}; do
  # the section's height the model's 0.256 m rounded up to whole dp
  read -r dp top < <(python3 -c "
import math
dp = 0.4 / $n
print(dp, 0.84 + math.ceil(0.256 / dp - 1e-9) * dp)")
  case_file="$dir/b$n.ron"
  cat > "$case_file" <<CASE
(
    name: "section_decay_b$n",
    dimension: 2,
    dp: $dp,
    smoothing: CoefH(1.0),
    rho0: 1000.0,
    sound_speed: CoefSound(coef: 10.0, depth: 1.0),
    gravity: [0.0, -9.81],
    kernel: WendlandC2,
    viscosity: Artificial(alpha: 0.01),
    ddt: (scheme: Fourtakas, delta: 0.1),
    boundary: Mdbc(),
    time: (end: 4.5, output_interval: 0.5, cfl: 0.2),
    geometry: (
        fluid: [(min: [0.0, 0.0], max: [4.0, 1.0], hydrostatic: true)],
        tanks: [(min: [0.0, 0.0], max: [4.0, 1.4], layers: 3, open_top: true, name: "tank")],
        walls: [(
            min: [1.8, 0.84], max: [2.2, $top], name: Some("section"),$corners
            floating: Some((
                mass: Some(79.86),
                centre: Some([2.0, 0.946]),
                inertia: Some([1.656]),
                fixed: [Surge, Pitch],
                pause: 1.0,
            )),
        )],
    ),
    probes: (interval: 0.005, elevation: [(name: "level_left", at: [0.5])]),
)
CASE
  /usr/bin/time -f "B/dp = $n: %e s wall" "$sph" run "$case_file" --out "$dir/b$n" --quiet
  echo "B/dp = $n:"
  python3 "$here/scripts/heave_decay.py" "$dir/b$n" section 1.0 1.17 3
done
