#!/usr/bin/env bash
# Regenerates the figures of the paper scenario in docs/figures/ (paper Fig. 4-7, tilt angles,
# position error): runs scenarios/paper_pitch18.yaml, plots it with scripts/plot.py, and writes
# its run summary next to them (docs/figures/paper_pitch18.summary.yaml); and the paired and
# independent-tilt trim envelopes of configs/vehicle.yaml and configs/vehicle_actuated.yaml
# (docs/figures/envelope_tilts.png, scripts/plot_envelope_tilts.py; docs/trim.md).
#   scripts/dev/make_figures.sh            (binary: $TILTSIM, else tiltsim on PATH, else build/tiltsim)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
source "$root/scripts/tiltsim_bin.sh"
tiltsim="$(find_tiltsim)" || exit 2
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
out="$root/docs/figures"
mkdir -p "$out"
# Every 10th step (100 Hz) is finer than any feature of the flight and keeps plotting quick.
"$tiltsim" run "$root/scenarios/paper_pitch18.yaml" --set output.every=10 -o "$work/paper_pitch18.csv" \
  --summary "$work/paper_pitch18.summary.yaml"
"$root/scripts/plot.py" "$work/paper_pitch18.csv" -o "$out" --dpi 90 --title paper_pitch18
grep -v '^wall_time_s:' "$work/paper_pitch18.summary.yaml" >"$out/paper_pitch18.summary.yaml"
# Trim envelopes, paired and independent tilts, 1 deg grid to +-85 deg (about 30 s of CPU).
panels=()
for vehicle in vehicle vehicle_actuated; do
  for tilts in paired independent; do
    "$tiltsim" envelope "$root/configs/$vehicle.yaml" --max-deg 85 --step-deg 1 --tilts "$tilts" \
      -o "$work/${vehicle}_$tilts.csv"
  done
  panels+=(--panel "configs/$vehicle.yaml" "$work/${vehicle}_paired.csv" "$work/${vehicle}_independent.csv")
done
"$root/scripts/plot_envelope_tilts.py" -o "$out/envelope_tilts.png" "${panels[@]}"
echo "make_figures: figures in $out"
