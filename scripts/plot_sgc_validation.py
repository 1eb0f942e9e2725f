#!/usr/bin/python3
"""Figures of docs/validation/sgc.md from the output of scripts/sgc_validation.py.

    scripts/plot_sgc_validation.py OUT FIGURE_DIR

Reads OUT/results.csv, OUT/curves.csv and, for the particle traces, the per-gyration specimen
files of OUT/runs/angle-1.25 and OUT/runs/angle-0. Writes sgc_<group>.png into FIGURE_DIR for
every group that has finished cases. Every file is read by the hmadem Python module
(hmadem.read_csv_rows for the tables, hmadem.open_run for the snapshots and their specimens).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hmadem_module  # noqa: E402

# Table 4.1 of the founding document: DEM air voids at 208 gyrations.
TABLE_41 = {"superpave": 1.24, "sma": 2.05}


def read(path):
    return hmadem_module.load().read_csv_rows(path)


def curves_by_case(out):
    curves = {}
    for r in read(os.path.join(out, "curves.csv")):
        c = curves.setdefault(r["case"], {"cycle": [], "height_mm": [], "air_voids_pct": []})
        for key in c:
            c[key].append(float(r[key]))
    return curves


def relative_height(c):
    return [h / c["height_mm"][0] for h in c["height_mm"]]


def plot_group(rows, curves, group, label, path, y="voids", extra=(), max_cycle=None):
    chosen = [r for r in rows if r["group"] == group or r["case"] in extra]
    if not chosen:
        return False
    fig, ax = plt.subplots(figsize=(6, 4))
    for r in chosen:
        c = curves[r["case"]]
        values = relative_height(c) if y == "relative" else c["air_voids_pct"]
        n = len(c["cycle"]) if max_cycle is None else sum(1 for g in c["cycle"] if g <= max_cycle)
        ax.plot(c["cycle"][:n], values[:n], label=label(r))
    ax.set_xlabel("gyrations")
    ax.set_ylabel("height / height after preload" if y == "relative" else "air voids, eq. 4-1 (%)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def plot_convergence(rows, path):
    chosen = [r for r in rows if r["group"] == "convergence" and r["time_step_safety"] == "0.2"
              and r["settle_mass_scale"] == "25.0"]
    if not chosen:
        return False
    chosen.sort(key=lambda r: float(r["mass_scale"]))
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogx([float(r["mass_scale"]) for r in chosen],
                [float(r["air_voids_50_pct"]) for r in chosen], marker="o")
    for r in chosen:
        ax.annotate(f"I={float(r['target_inertial_number']):g}",
                    (float(r["mass_scale"]), float(r["air_voids_50_pct"])), fontsize=7)
    ax.set_xlabel("inertial mass scale S")
    ax.set_ylabel("air voids at 50 gyrations, eq. 4-1 (%)")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def plot_table41(rows, curves, path):
    chosen = [r for r in rows if r["group"] == "table41"]
    if not chosen:
        return False
    fig, ax = plt.subplots(figsize=(6, 4))
    for r in chosen:
        c = curves[r["case"]]
        line = ax.plot(c["cycle"], c["air_voids_pct"], label=f"{r['mix']} (hmadem)")
        ax.plot([208], [TABLE_41[r["mix"]]], marker="*", ms=12, color=line[0].get_color(),
                ls="none", label=f"{r['mix']}, table 4.1 ({TABLE_41[r['mix']]} %)")
    ax.set_xlabel("gyrations")
    ax.set_ylabel("air voids, eq. 4-1 (%)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def specimen_series(run_dir):
    hmadem = hmadem_module.load()
    series, seen = [], set()
    for row in hmadem.open_run(run_dir).snapshots:
        if row["cycle"] in seen:
            continue
        seen.add(row["cycle"])
        series.append([tuple(p) for p in hmadem.Specimen(row["path"]).positions_mm.tolist()])
    return series


def plot_traces(out, path, tracked=8):
    runs = [("with gyration (1.25°)", "inertial-0.005"), ("without gyration (0°)", "angle-0")]
    runs = [(label, os.path.join(out, "runs", name)) for label, name in runs]
    runs = [(label, d) for label, d in runs if os.path.isfile(os.path.join(d, "snapshots/index.csv"))]
    if not runs:
        return False
    fig, axes = plt.subplots(1, 2 * len(runs), figsize=(5 * len(runs) * 2 / 2 + 2, 4))
    for k, (label, run_dir) in enumerate(runs):
        series = specimen_series(run_dir)
        n = len(series[0])
        # Mean over all particles of the horizontal and vertical path lengths, per gyration.
        steps = len(series) - 1
        horizontal = sum(
            ((b[p][0] - a[p][0]) ** 2 + (b[p][1] - a[p][1]) ** 2) ** 0.5
            for a, b in zip(series, series[1:]) for p in range(n)) / (n * steps)
        vertical = sum(abs(b[p][2] - a[p][2]) for a, b in zip(series, series[1:])
                       for p in range(n)) / (n * steps)
        print(f"traces {label}: {steps} gyrations, mean path per gyration: horizontal "
              f"{horizontal:.4f} mm, vertical {vertical:.4f} mm")
        # The same particles in both runs: evenly spread over the index (same seed, same packing).
        picks = [int(i * (n - 1) / (tracked - 1)) for i in range(tracked)]
        top, side = axes[2 * k], axes[2 * k + 1]
        for p in picks:
            xs = [s[p][0] for s in series]
            ys = [s[p][1] for s in series]
            zs = [s[p][2] for s in series]
            dx = [x - xs[0] for x in xs]
            dy = [y - ys[0] for y in ys]
            top.plot(dx, dy, lw=1)
            top.plot(dx[-1:], dy[-1:], "k.", ms=3)
            side.plot(range(len(zs)), [z - zs[0] for z in zs], lw=1)
        top.set_title(f"horizontal travel (top view), {label}", fontsize=8)
        top.set_xlabel("x − x₀ (mm)")
        top.set_ylabel("y − y₀ (mm)")
        top.set_aspect("equal")
        side.set_title(f"vertical travel, {label}", fontsize=8)
        side.set_xlabel("gyrations")
        side.set_ylabel("z − z₀ (mm)")
        for ax in (top, side):
            ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return True


def main(argv):
    if len(argv) != 3:
        print(__doc__)
        return 2
    out, figures = argv[1], argv[2]
    os.makedirs(figures, exist_ok=True)
    rows = read(os.path.join(out, "results.csv"))
    curves = curves_by_case(out)
    made = []
    fig = lambda name: os.path.join(figures, f"sgc_{name}.png")  # noqa: E731
    if plot_convergence(rows, fig("convergence")):
        made.append("convergence")
    groups = {
        "angles": lambda r: f"{float(r['angle_deg']):g}°" + (" (no gyration)" if float(r["angle_deg"]) == 0 else ""),
        "temperatures": lambda r: f"{r['temperature_C']} °C",
        "kinematics": lambda r: {"real": "real (tilted mold, parallel platens)",
                                 "seed": "document's variant (turning top plate)"}[r["kinematics"]],
        "cutoffs": lambda r: f"cut-off {r['cutoff_mm']} mm ({r['particles']} particles)",
    }
    for group, label in groups.items():
        # The 2.36 mm point of the cut-off sweep is the Superpave run of table 4.1 (I = 1e-2).
        extra = ("table41-superpave",) if group == "cutoffs" else ()
        # Eq. 4-1 means different things at different cut-offs: compare their heights instead.
        y = "relative" if group == "cutoffs" else "voids"
        if plot_group(rows, curves, group, label, fig(group), y=y, extra=extra, max_cycle=50):
            made.append(group)
    if plot_table41(rows, curves, fig("table41")):
        made.append("table41")
    if plot_traces(out, fig("traces")):
        made.append("traces")
    print("figures:", ", ".join(made) if made else "none")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
