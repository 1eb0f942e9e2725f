#!/usr/bin/python3
"""Compaction curves of `hmadem run` SGC folders: specimen height and air voids (eq. 4-1 from the
height, and from particle volumes) against gyrations, one line per folder.

    scripts/plot_sgc_curves.py OUT.png LABEL=RUN_DIR [LABEL=RUN_DIR ...]

curve.csv is read by the hmadem Python module (hmadem.read_csv), the program's own reader.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hmadem_module  # noqa: E402


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 0 if len(argv) == 2 and argv[1] in ("-h", "--help") else 2
    hmadem = hmadem_module.load()
    out = argv[1]
    fig, (ax_h, ax_v) = plt.subplots(1, 2, figsize=(10, 4))
    for spec in argv[2:]:
        label, folder = spec.split("=", 1)
        c = hmadem.read_csv(os.path.join(folder, "curve.csv"))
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
