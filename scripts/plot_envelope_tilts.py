#!/usr/bin/python3
"""Draw paired and independent-tilt trim envelopes side by side, one panel per vehicle (PNG,
headless, matplotlib Agg).

Usage: scripts/plot_envelope_tilts.py -o envelope_tilts.png \
           --panel "TITLE" PAIRED.csv INDEPENDENT.csv [--panel ...]

Each CSV is written by `tiltsim envelope` (`--tilts paired` and `--tilts independent`). In each
panel the attitudes held with independent tilts are light, those held with paired tilts dark (the
paired envelope lies inside the independent one), each outlined. Needs python3-matplotlib and
python3-numpy (Debian packages).
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402


def read_held(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    rolls = sorted({float(r["roll_deg"]) for r in rows})
    pitches = sorted({float(r["pitch_deg"]) for r in rows})
    ri = {v: i for i, v in enumerate(rolls)}
    pi = {v: i for i, v in enumerate(pitches)}
    held = np.zeros((len(pitches), len(rolls)))
    for r in rows:
        held[pi[float(r["pitch_deg"])], ri[float(r["roll_deg"])]] = float(r["feasible"])
    return np.array(rolls), np.array(pitches), held


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", "--output", default="envelope_tilts.png")
    ap.add_argument("--panel", nargs=3, action="append", required=True,
                    metavar=("TITLE", "PAIRED_CSV", "INDEPENDENT_CSV"))
    a = ap.parse_args()

    fig, axes = plt.subplots(1, len(a.panel), figsize=(5.2 * len(a.panel), 5.0), dpi=100, squeeze=False)
    cmap = ListedColormap(["#ffffff", "#b9d7ea", "#2c6e9b"])
    for ax, (title, paired_csv, independent_csv) in zip(axes[0], a.panel):
        rolls, pitches, paired = read_held(paired_csv)
        _, _, independent = read_held(independent_csv)
        level = independent + paired  # 0 none, 1 independent only, 2 both
        ax.pcolormesh(rolls, pitches, level, cmap=cmap, vmin=-0.5, vmax=2.5, shading="nearest")
        for held in (independent, paired):
            if held.any():
                ax.contour(rolls, pitches, held, levels=[0.5], colors="k", linewidths=0.8)
        n_pair, n_ind = int(paired.sum()), int(independent.sum())
        ax.set_title(f"{title}\nheld: {n_pair} paired, {n_ind} independent of {paired.size}", fontsize=9)
        ax.set_xlabel("roll [deg]")
        ax.set_ylabel("pitch [deg]")
        ax.set_aspect("equal")
        print(f"plot_envelope_tilts: {title}: {n_pair} paired, {n_ind} independent of {paired.size}")
    handles = [Patch(color="#2c6e9b", label="paired tilts (theta3 = -theta1, theta4 = -theta2)"),
               Patch(color="#b9d7ea", label="four independent tilts only")]
    fig.legend(handles=handles, loc="lower center", ncol=2, fontsize=8, frameon=False)
    fig.suptitle("Attitudes that can be held at rest (exact trims)", fontsize=10)
    fig.tight_layout(rect=(0, 0.05, 1, 0.95))
    fig.savefig(a.output)
    print(f"plot_envelope_tilts: -> {a.output}")


if __name__ == "__main__":
    main()
