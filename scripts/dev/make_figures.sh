#!/usr/bin/env bash
# Regenerates the figures of the paper scenario in docs/figures/ (paper Fig. 4-7, tilt angles,
# position error): runs scenarios/paper_pitch18.yaml, plots it with scripts/plot.py, and writes
# its run summary next to them (docs/figures/paper_pitch18.summary.yaml); and the paired and
# independent-tilt trim envelopes of configs/vehicle.yaml and configs/vehicle_actuated.yaml
# (docs/figures/envelope_tilts.png, scripts/plot_envelope_tilts.py; docs/trim.md); the rotor-loss
# figure and the 200-seed Monte Carlo bands (docs/figures/rotor_lost.png,
# monte_carlo_sensor_noise.png; docs/faults.md).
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
# Rotor lost in hover (docs/faults.md): full pose aware and unaware of the fault, the paper law.
"$tiltsim" run "$root/scenarios/fullpose_rotor_lost.yaml" -q -o "$work/aware.csv"
"$tiltsim" run "$root/scenarios/fullpose_rotor_lost.yaml" -q -o "$work/unaware.csv" \
  --set controller.fault_aware=false
"$tiltsim" run "$root/scenarios/hover.yaml" -q -o "$work/paper.csv" --set sim.duration=8 \
  --set 'faults=[{t: 3, rotor: 1, effectiveness: 0}]' || true  # diverges (exit 1), rows kept
"$root/scripts/plot_faults.py" -o "$out/rotor_lost.png" --fault-t 3 \
  --run "full_pose, fault_aware" "$work/aware.csv" --run "full_pose, unaware" "$work/unaware.csv" \
  --run "paper law (hover.yaml)" "$work/paper.csv"
# 200-seed Monte Carlo of the mission under mocap-grade feedback, first 4 s (docs/faults.md).
TILTSIM="$tiltsim" "$root/scripts/sweep_gains.sh" "$root/scenarios/paper_pitch18_sensor_noise.yaml" \
  -o "$work/mc" seed=1:200 sim.duration=4 output.every=10 >/dev/null
"$root/scripts/plot_monte_carlo.py" "$work/mc" -o "$out/monte_carlo_sensor_noise.png" \
  --title "paper_pitch18_sensor_noise, t < 4 s, seeds 1-200"
echo "make_figures: figures in $out"
