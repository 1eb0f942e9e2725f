#!/usr/bin/python3
"""Plots of a `hmadem study` folder (docs/validation/voids.md): for each correlation group the
vertical air-void profiles (layers, bottom to top: the "bathtub"), the lateral profiles (regions of
equal area, centre to wall) as the mean over each row's replicates, and the heterogeneity indices
against the factor (as figures 7.8–7.17 of the founding document).

usage: /usr/bin/python3 scripts/plot_study_voids.py STUDY_DIR OUT_PREFIX
writes OUT_PREFIX_vertical.png, OUT_PREFIX_lateral.png, OUT_PREFIX_hi.png

study.csv and correlations.json are read, and the layers' and regions' positions computed, by the
hmadem Python module (hmadem.open_study, hmadem.voids_profile_positions: the C++ of `hmadem
voids`), not by a copy here."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hmadem_module  # noqa: E402

if len(sys.argv) != 3 or sys.argv[1] in ("-h", "--help"):
    print(__doc__)
    sys.exit(0 if len(sys.argv) == 2 else 2)
hmadem = hmadem_module.load()
study, prefix = sys.argv[1], sys.argv[2]
opened = hmadem.open_study(study)
rows = [r for r in opened.rows if r["status"] == "done"]
groups = opened.correlations
layers = sum(1 for k in rows[0] if k.startswith("vertical_pct_"))
regions = sum(1 for k in rows[0] if k.startswith("lateral_pct_"))


def mean_profile(row_id, kind, count):
    reps = [r for r in rows if r["row"] == row_id]
    if not reps:
        return None
    return [sum(float(r[f"{kind}_pct_{i}"]) for r in reps) / len(reps) for i in range(count)]


def label(row_id, factor):
    r = next(r for r in rows if r["row"] == row_id)
    return f"row {row_id}: {factor} = {r[factor]}"


# Layer mid-heights over the height, region mid-boundaries over the wall's (regions of equal area),
# as voids.svg draws them.
z, rho = (list(a) for a in hmadem.voids_profile_positions(layers, regions))

for kind, count, xs, xlabel, name in [
    ("vertical", layers, z, "relative height (0 bottom, 1 top)", "vertical"),
    ("lateral", regions, rho, "relative radius of the region (0 centre, 1 wall)", "lateral"),
]:
    fig, axes = plt.subplots(1, len(groups), figsize=(4.2 * len(groups), 4.0), squeeze=False)
    for ax, g in zip(axes[0], groups):
        for row_id in g["rows"]:
            p = mean_profile(row_id, kind, count)
            if p is None:
                continue
            if kind == "vertical":
                ax.plot(p, xs, marker="o", ms=3, label=label(row_id, g["factor"]))
            else:
                ax.plot(xs, p, marker="o", ms=3, label=label(row_id, g["factor"]))
        ax.set_title(g["name"], fontsize=9)
        if kind == "vertical":
            ax.set_xlabel("air voids (%)")
            ax.set_ylabel(xlabel)
        else:
            ax.set_xlabel(xlabel)
            ax.set_ylabel("air voids (%)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"{kind} air-void profiles (mean of the replicates)", fontsize=10)
    fig.tight_layout()
    fig.savefig(f"{prefix}_{name}.png", dpi=110)

fig, axes = plt.subplots(2, len(groups), figsize=(3.4 * len(groups), 6.0), squeeze=False)
for j, g in enumerate(groups):
    pick = [r for r in rows if r["row"] in g["rows"]]
    for i, (hi, name) in enumerate([("hi_vertical", "vertical HI"), ("hi_lateral", "lateral HI")]):
        ax = axes[i][j]
        ax.plot([float(r[g["factor"] + "_code"]) for r in pick], [float(r[hi]) for r in pick], "o")
        cell = g["table"][0][i + 1] if g["table"] else None
        if cell and cell["pearson_r"] is not None:
            ax.set_title(f"{g['name']}\nr = {cell['pearson_r']:.3f}, p = {cell['p_two_tailed']:.3f}, N = {cell['n']}", fontsize=8)
        ax.set_xlabel(g["factor"] + " (code)", fontsize=8)
        ax.set_ylabel(name, fontsize=8)
        ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(f"{prefix}_hi.png", dpi=110)
print(f"wrote {prefix}_vertical.png, {prefix}_lateral.png, {prefix}_hi.png")
