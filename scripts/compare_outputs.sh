#!/usr/bin/env bash
# Runs every bundled case (to a short end time) and variants of the coarse dam break covering
# every density diffusion scheme, wall model, kernel, viscosity and integrator with two `sph`
# binaries, and compares their VTU, PVD and globals CSV files byte for byte.
#
#   scripts/compare_outputs.sh BASE_SPH NEW_SPH [WORK_DIR]
#   VTU=Ascii scripts/compare_outputs.sh ...   # both sides write ASCII VTU files
#
# The cases are run as bundled, so each side writes its default VTU encoding. With VTU=Ascii or
# VTU=Binary the cases get `output: (vtu: ...)`; VTU=Ascii with a BASE_SPH from before that field
# (which writes ASCII and refuses the field) gives the field to NEW_SPH only.
# BASE_SPH is, for instance, a release build of the commit before a refactoring
# (`git worktree add /tmp/base REV && cargo build --release -p sph-cli` there). Each run uses one
# thread (the results do not depend on the thread count; one thread keeps two builds from
# competing). Prints one line per run and exits 1 if any file differs.
set -euo pipefail
base=$1
new=$2
work=${3:-$(mktemp -d)}
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$work/cases"

# case file and output interval (s); each runs to two intervals (three output times), its
# interval shortened in the copy so that the comparison takes minutes, not hours
runs=(
  "dambreak2d 0.01" "dambreak2d_coarse 0.05" "dambreak3d 0.02" "hydrostatic2d 0.05"
  "sloshing2d 0.02" "standing_wave2d 0.05" "still_water2d 0.02" "taylor_green2d 0.05"
  "wave_flume2d 0.05" "wave_flume2d_coarse 0.1"
)
with_interval() {
  sed -i -E "s/output_interval: [0-9.e-]+/output_interval: $2/" "$1"
}
for r in "${runs[@]}"; do
  set -- $r
  cp "$root/cases/$1.ron" "$work/cases/$1.ron"
  with_interval "$work/cases/$1.ron" "$2"
done

# variants of the coarse dam break: name, output interval, then sed expressions applied to its
# case file
variant() {
  local name=$1 end=$2
  shift 2
  sed "s/dambreak2d_coarse/$name/" "$root/cases/dambreak2d_coarse.ron" >"$work/cases/$name.ron"
  for expr in "$@"; do sed -i "$expr" "$work/cases/$name.ron"; done
  with_interval "$work/cases/$name.ron" "$end"
  runs+=("$name $end")
}
variant v_none 0.05 's/scheme: Fourtakas/scheme: None/'
variant v_molteni 0.05 's/scheme: Fourtakas/scheme: Molteni/'
variant v_ferrari 0.05 's/scheme: Fourtakas/scheme: Ferrari/'
variant v_antuono 0.05 's/scheme: Fourtakas/scheme: Antuono/'
variant v_green 0.05 's/scheme: Fourtakas/scheme: Green/'
variant v_full 0.05 's/scheme: Fourtakas/scheme: FourtakasFull/'
variant v_mdbc_noslip 0.05 's/boundary: Dbc/boundary: Mdbc(velocity: NoSlip)/'
variant v_mdbc_antuono 0.05 's/boundary: Dbc/boundary: Mdbc(velocity: FreeSlip)/' 's/scheme: Fourtakas/scheme: Antuono/'
variant v_verlet 0.05 's/integrator: Symplectic/integrator: Verlet/'
variant v_c4_laminar 0.05 's/kernel: WendlandC2/kernel: WendlandC4/' 's/Artificial(alpha: 0.02)/Laminar(nu: 0.000001)/'
variant v_cubic_inviscid 0.05 's/kernel: WendlandC2/kernel: CubicSpline/' 's/Artificial(alpha: 0.02)/None/'
# the periodic Taylor-Green vortex with a scheme that keeps the pre-pass's neighbour list, whose
# offsets the force loop computes again as minimum images
sed -e "s/taylor_green2d/v_tg_antuono/" -e "s/scheme: Molteni/scheme: Antuono/" \
  "$root/cases/taylor_green2d.ron" >"$work/cases/v_tg_antuono.ron"
with_interval "$work/cases/v_tg_antuono.ron" 0.05
runs+=("v_tg_antuono 0.05")

# the encoding: the field added to NEW's copies (and BASE's, unless it refuses the field)
new_cases=$work/cases
base_cases=$work/cases
if [ -n "${VTU:-}" ]; then
  mkdir -p "$work/cases-$VTU"
  for f in "$work"/cases/*.ron; do
    sed -E "0,/^    time:/s//    output: (vtu: $VTU),\n    time:/" "$f" >"$work/cases-$VTU/$(basename "$f")"
  done
  new_cases=$work/cases-$VTU
  probe=$(ls "$new_cases"/*.ron | head -n 1)
  if "$base" check "$probe" >/dev/null 2>&1; then base_cases=$new_cases; fi
fi

status=0
for r in "${runs[@]}"; do
  set -- $r
  name=$1 end=$(awk "BEGIN { print 2 * $2 }")
  for side in base new; do
    bin=$base cases=$base_cases
    [ "$side" = new ] && bin=$new cases=$new_cases
    rm -rf "$work/$side/$name"
    "$bin" run "$cases/$name.ron" --out "$work/$side/$name" --end "$end" --threads 1 >"$work/$side-$name.log" 2>&1 || {
      echo "$name: $side run failed (see $work/$side-$name.log)"
      status=1
      continue 2
    }
  done
  files=0
  differ=()
  for f in "$work/base/$name"/*.vtu "$work/base/$name"/*.pvd "$work/base/$name"/*_globals.csv; do
    [ -e "$f" ] || continue
    files=$((files + 1))
    cmp -s "$f" "$work/new/$name/$(basename "$f")" || differ+=("$(basename "$f")")
  done
  if [ ${#differ[@]} -eq 0 ] && [ "$files" -gt 0 ]; then
    echo "$name: identical ($files files)"
  else
    echo "$name: DIFFERENT (${differ[*]:-no files}) of $files"
    status=1
  fi
done
exit $status
