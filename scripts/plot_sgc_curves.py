#!/usr/bin/env python3
"""Compaction curves of `hmadem run` SGC folders: specimen height and air voids (eq. 4-1 from the
height, and from particle volumes) against gyrations, one line per folder.

    scripts/plot_sgc_curves.py OUT.png LABEL=RUN_DIR [LABEL=RUN_DIR ...]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_curve(folder):
    with open(f"{folder}/curve.csv") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    out = argv[1]
    fig, (ax_h, ax_v) = plt.subplots(1, 2, figsize=(10, 4))
    for spec in argv[2:]:
        label, folder = spec.split("=", 1)
        c = read_curve(folder)
        ax_h.plot(c["cycle"], c["height_mm"], marker="o", ms=3, label=label)
        line = ax_v.plot(c["cycle"], c["air_voids_pct"], marker="o", ms=3, label=f"{label} (height)")
        ax_v.plot(c["cycle"], c["air_voids_particles_pct"], ls="--", color=line[0].get_color(),
                  label=f"{label} (particle volumes)")
    ax_h.set_xlabel("gyrations")
    ax_h.set_ylabel("specimen height (mm)")
    ax_v.set_xlabel("gyrations")
    ax_v.set_ylabel("air voids, eq. 4-1 (%)")
    for ax in (ax_h, ax_v):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
