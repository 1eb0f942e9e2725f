#!/usr/bin/python3
"""Virtual SGC curves against laboratory ones: %G_mm against gyrations on a log axis (as lab
software draws them), one panel per laboratory curve, its replicates' mean as a line and every
virtual run named for it beside it.

    scripts/plot_lab_curves.py OUT.png LAB.csv=LABEL:RUN_DIR[,LABEL:RUN_DIR...] [LAB.csv=...]

curve.csv and the laboratory CSV (gyrations,gmm_pct) are read by the hmadem Python module
(hmadem.read_csv), the program's own reader.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hmadem_module  # noqa: E402
from compaction_curves import lab_mean  # noqa: E402


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 0 if len(argv) == 2 and argv[1] in ("-h", "--help") else 2
    hmadem = hmadem_module.load()
    panels = [spec.split("=", 1) for spec in argv[2:]]
    fig, axes = plt.subplots(1, len(panels), figsize=(5.5 * len(panels), 4.2), squeeze=False)
    for ax, (lab, runs) in zip(axes[0], panels):
        ns, gmm = lab_mean(hmadem, lab)
        ax.plot([max(n, 0.7) for n in ns], gmm, color="black", lw=2,
                label="laboratory (mean of replicates)")
        for run in runs.split(","):
            label, folder = run.split(":", 1)
            c = hmadem.read_csv(os.path.join(folder, "curve.csv"))
            whole = [(max(n, 0.7), g) for n, g in zip(c["cycle"], c["gmm_pct"]) if n == int(n)]
            ax.plot([n for n, _ in whole], [g for _, g in whole], marker="o", ms=2.5, label=label)
        ax.set_xscale("log")
        ax.set_xlabel("gyrations (N = 0 drawn at 0.7)")
        ax.set_ylabel("%G_mm")
        ax.set_title(os.path.basename(lab), fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(argv[1], dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
