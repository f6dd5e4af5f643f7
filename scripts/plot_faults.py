#!/usr/bin/python3
"""Plot runs with a rotor fault side by side: position error, attitude error (rotation angle to
the reference) and rotor speeds against time, one column per run, as a PNG (matplotlib Agg).

Usage: scripts/plot_faults.py -o OUT.png --run LABEL RUN.csv [--run LABEL RUN.csv ...] [--fault-t T]

Each RUN.csv is a closed-loop `tiltsim run` CSV (reference columns present). --fault-t draws a
vertical line at the fault time. A run that diverged ends where its rows end. Needs Debian's
python3-matplotlib and python3-numpy (hence /usr/bin/python3).
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def euler_to_quaternion(roll, pitch, yaw):
    """(w, x, y, z) of R = Rz(yaw) Ry(pitch) Rx(roll), angles in rad (docs/model.md convention)."""
    cr, sr = np.cos(roll / 2), np.sin(roll / 2)
    cp, sp = np.cos(pitch / 2), np.sin(pitch / 2)
    cy, sy = np.cos(yaw / 2), np.sin(yaw / 2)
    return np.stack([cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                     cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy])


def attitude_angle_deg(cols):
    """Rotation angle between the attitude and its reference, per row [deg]."""
    q = euler_to_quaternion(*(np.radians(cols[k]) for k in ("roll_deg", "pitch_deg", "yaw_deg")))
    r = euler_to_quaternion(*(np.radians(cols[k]) for k in ("roll_ref_deg", "pitch_ref_deg", "yaw_ref_deg")))
    dot = np.abs(np.sum(q * r, axis=0))
    return np.degrees(2 * np.arccos(np.clip(dot, 0.0, 1.0)))


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", "--output", required=True, help="PNG to write")
    ap.add_argument("--run", nargs=2, action="append", metavar=("LABEL", "CSV"), required=True)
    ap.add_argument("--fault-t", type=float, help="[s] the fault time, drawn as a line")
    ap.add_argument("--dpi", type=int, default=90)
    a = ap.parse_args()

    fig, axes = plt.subplots(3, len(a.run), figsize=(4.2 * len(a.run), 8), squeeze=False, sharex="col")
    for j, (label, path) in enumerate(a.run):
        c = read(path)
        t = c["t"]
        err = np.sqrt(sum((c[k] - c[k + "_ref"]) ** 2 for k in ("x", "y", "z")))
        axes[0][j].semilogy(t, np.maximum(err, 1e-12))
        axes[0][j].set_title(f"{label}\n(ends t = {t[-1]:g} s)", fontsize=9)
        axes[1][j].semilogy(t, np.maximum(attitude_angle_deg(c), 1e-12))
        for i in range(1, 5):
            axes[2][j].plot(t, c[f"w{i}"], label=f"w{i}")
        axes[2][j].set_xlabel("t [s]")
        for ax in axes[:, j]:
            ax.grid(True, alpha=0.3)
            if a.fault_t is not None:
                ax.axvline(a.fault_t, color="r", lw=0.8, ls="--")
    axes[0][0].set_ylabel("position error [m]")
    axes[1][0].set_ylabel("attitude error [deg]")
    axes[2][0].set_ylabel("rotor speed [rad/s]")
    axes[2][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.output, dpi=a.dpi)


if __name__ == "__main__":
    main()
