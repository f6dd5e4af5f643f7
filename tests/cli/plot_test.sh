#!/usr/bin/env bash
# scripts/plot.py and scripts/plot_sweep.py run headless (no display) and write the PNGs.
#   tests/cli/plot_test.sh TILTSIM
set -uo pipefail
T="$1"
source "$(dirname "$0")/../support/lib.sh"
unset DISPLAY WAYLAND_DISPLAY
export MPLBACKEND=TkAgg   # a GUI backend: the scripts must override it with Agg
is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] && [ "$(stat -c %s "$1")" -gt 5000 ]; }
png_size() { /usr/bin/python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print(*struct.unpack('>II', d[16:24]))" "$1"; }

"$T" run "$ROOT/scenarios/paper_pitch18.yaml" -q -o "$WORK/paper.csv" --set output.every=20
expect_exit "plot.py on a closed-loop run" 0 "$ROOT/scripts/plot.py" "$WORK/paper.csv" -o "$WORK/fig"
for f in fig4_trajectory_3d fig5_reference_attitude fig6_attitude fig7_rotor_speeds tilt_angles position_error; do
  check "closed loop: $f.png is a PNG" is_png "$WORK/fig/$f.png"
  check "closed loop: $f.png listed on stdout" grep -q "/$f.png$" "$WORK/out"
done
check "closed loop: 6 files, nothing else" [ "$(ls "$WORK/fig" | wc -l)" = 6 ]
check "--dpi 100 at 6.4 x 3.6 in gives 640 x 360 pixels" [ "$(png_size "$WORK/fig/fig7_rotor_speeds.png")" = "640 360" ]

"$T" run "$ROOT/scenarios/open_loop_climb.yaml" -q -o "$WORK/open.csv"
expect_exit "plot.py on an open-loop run" 0 "$ROOT/scripts/plot.py" "$WORK/open.csv" -o "$WORK/open"
check "open loop: the 4 figures that need no reference" \
  [ "$(ls "$WORK/open" | tr '\n' ' ')" = "fig4_trajectory_3d.png fig6_attitude.png fig7_rotor_speeds.png tilt_angles.png " ]
printf 'a,b\n1,2\n' >"$WORK/other.csv"
expect_exit "plot.py rejects a CSV that is not a tiltsim run" 2 "$ROOT/scripts/plot.py" "$WORK/other.csv" -o "$WORK/x"

TILTSIM="$T" "$ROOT/scripts/sweep_gains.sh" "$ROOT/scenarios/hover.yaml" -o "$WORK/sweep" -j 2 \
  gains.kp_z=-1,4,8 gains.kd_z=3,5 'initial.position=[0,0,0.5]' sim.duration=2 >/dev/null
expect_exit "plot_sweep.py, two swept keys and failed runs" 0 "$ROOT/scripts/plot_sweep.py" "$WORK/sweep/summary.csv" -o "$WORK/sweep.png"
check "plot_sweep.py wrote a PNG" is_png "$WORK/sweep.png"
expect_exit "plot_sweep.py --metric --x --log" 0 "$ROOT/scripts/plot_sweep.py" "$WORK/sweep/summary.csv" -o "$WORK/sweep2.png" --metric settling_time_s --x gains.kd_z --log
check "plot_sweep.py wrote the second PNG" is_png "$WORK/sweep2.png"
expect_exit "plot_sweep.py: unknown metric" 2 "$ROOT/scripts/plot_sweep.py" "$WORK/sweep/summary.csv" -o "$WORK/x.png" --metric nosuch
expect_exit "plot_sweep.py: --x not swept" 2 "$ROOT/scripts/plot_sweep.py" "$WORK/sweep/summary.csv" -o "$WORK/x.png" --x gains.kp_x

finish
