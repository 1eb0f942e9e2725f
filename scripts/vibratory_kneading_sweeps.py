#!/usr/bin/python3
"""Runs the small-specimen sweeps of docs/validation/vibratory.md and kneading.md and plots them.

  scripts/vibratory_kneading_sweeps.py HMADEM OUT_DIR [--plot-only] [--cutoff-mm 9.5] [--only vib|knead]
                                       [--jobs 2]

Each sweep (vibratory, kneading) is one `hmadem study` (docs/formats/study.md) into
OUT_DIR/vibratory and OUT_DIR/kneading: a factor `run` whose levels are the runs below (their
--set overrides and the example they start from), one specimen each, `--jobs` at a time with one
thread each (OUT_DIR/<sweep>/logs/ has each run's console; run the same command again to go on
where it stopped). The specimens are SMALL on purpose (the SMA 19 mix cut at --cutoff-mm, default
9.5 mm, so a few hundred to a thousand particles) and the times short: the development machine
has two cores shared by a team. The figures go to OUT_DIR/*.png (docs/validation/ keeps copies).
curve.csv is read by the hmadem Python module (hmadem.read_csv, the program's own reader).

The runs are one-factor-at-a-time sweeps around one point, some with paired values (a force that
follows the frequency, passes that follow the speed setting): each is a level of the factor `run`
with its own `set`, and `seeds = "replicate"` gives every run the examples' seed (1), so that the
sweeps compare one packing.
"""
import argparse
import os
import shutil

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hmadem_module  # noqa: E402
from sweep_plan import sweep_plan  # noqa: E402

hmadem = hmadem_module.load()

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SETTLE = ["settle.max_time_s=0.5", "settle.min_time_s=0.05", "settle.kinetic_energy_ratio=1e-4"]

# name: (example, overrides)
VIBRATORY = {
    "v_time": ("vibratory", ["vibratory.time_s=1.0", "vibratory.record_cycles=3"]),
    **{f"v_set{s}": ("vibratory", [f"vibratory.eccentric_setting={s}", "vibratory.time_s=0.5",
                                   "vibratory.record_cycles=3"]) for s in (1, 2, 4, 5)},
    **{f"v_vpm{v}": ("vibratory", [f"vibratory.speed_vpm={v}.0", "vibratory.time_s=0.5",
                                   "vibratory.record_cycles=3"]) for v in (1800, 5400)},
    # A real eccentric vibrator's force grows as f²: setting 3's force (table 5.1, two vibrators:
    # 8455 N) at 3600 vpm scaled.
    **{f"v_f2_{v}": ("vibratory", [f"vibratory.speed_vpm={v}.0", f"vibratory.vibration_force_N={f}",
                                   "vibratory.time_s=0.5", "vibratory.record_cycles=3"])
       for v, f in ((v, hmadem.vibration_force_N(3) * (v / 3600) ** 2) for v in (1800, 5400))},
}
KNEADING = {
    "k_passes600": ("kneading", ["kneading.plate_pressure_kPa=600.0", "kneading.passes=20"]),
    **{f"k_p{p}": ("kneading", [f"kneading.plate_pressure_kPa={p}.0", "kneading.passes=10"])
       for p in (200, 300, 400, 500)},
    # Speed settings compared over the same 3 s of kneading at 300 kPa (table 6.1 periods, two
    # passes a cycle).
    **{f"k_speed{s}": ("kneading", ["kneading.plate_pressure_kPa=300.0", f"kneading.speed_setting={s}",
                                    f"kneading.passes={int(round(2 * 3.0 / hmadem.apa_cycle_period_s(s)))}"])
       for s in (10, 20, 30, 40, 50)},
    **{f"k_width{w}": ("kneading", ["kneading.plate_pressure_kPa=200.0", f"mold.width_mm={w}.0",
                                    "mix.specimen_height_mm=65.0", "kneading.passes=10"])
       for w in (50, 100, 200)},
}


SWEEPS = {"vib": ("vibratory", VIBRATORY), "knead": ("kneading", KNEADING)}


def specimen_file(out, name, file):
    """A file of run `name`'s folder in its sweep's study (OUT/<sweep>/specimens/<name>-1)."""
    sweep = "vibratory" if name.startswith("v_") else "kneading"
    return os.path.join(out, sweep, "specimens", f"{name}-1", file)


def read_curve(out, name):
    path = specimen_file(out, name, "curve.csv")
    if not os.path.isfile(path):
        return None
    c = hmadem.read_csv(path)
    return c if c and len(next(iter(c.values()))) > 0 else None


def study_plan(cutoff, runs):
    """The study plan of a sweep: one row per run, each the level of the factor `run` that starts
    from its example with its overrides."""
    cases = {name: (sets, os.path.join(ROOT, "examples", f"{example}-sma.toml"))
             for name, (example, sets) in runs.items()}
    return sweep_plan(os.path.join(ROOT, "examples", "vibratory-sma.toml"),
                      [f"mix.cutoff_mm={cutoff}"] + SETTLE, cases, "run")


def run_sweep(out, sweep, cutoff, runs, jobs):
    os.makedirs(out, exist_ok=True)
    plan = os.path.join(out, f"{sweep}.plan.toml")
    with open(plan, "w") as f:
        f.write(study_plan(cutoff, runs))
    folder = os.path.join(out, sweep)
    hmadem.study(plan, folder, jobs=jobs, resume=os.path.isdir(folder))


def delta(c):
    return [v - c["air_voids_pct"][0] for v in c["air_voids_pct"]]


def plot_vibratory(out):
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    c = read_curve(out, "v_time")
    if c:
        t = [x - c["time_s"][0] for x in c["time_s"]]
        axes[0].plot(t, c["air_voids_pct"], "o-", ms=3)
        axes[0].set(xlabel="vibration time (s)", ylabel="air voids, eq. 4-1 (%)",
                    title="setting 3, 3600 vpm")
    force, final = [], []
    for s in (1, 2, 3, 4, 5):
        c = read_curve(out, "v_time" if s == 3 else f"v_set{s}")
        if not c:
            continue
        t = [x - c["time_s"][0] for x in c["time_s"]]
        k = min(range(len(t)), key=lambda i: abs(t[i] - 0.5))  # the row nearest 0.5 s
        force.append(s)
        final.append(c["air_voids_pct"][k] - c["air_voids_pct"][0])
    axes[1].plot(force, final, "o-")
    axes[1].set(xlabel="eccentric setting (table 5.1)", ylabel="change of air voids after 0.5 s (points)",
                title="3600 vpm")
    for v, name in ((1800, "v_vpm1800"), (3600, "v_time"), (5400, "v_vpm5400")):
        c = read_curve(out, name)
        if not c:
            continue
        t = [x - c["time_s"][0] for x in c["time_s"]]
        n = [i for i, x in enumerate(t) if x <= 0.5 + 0.01]
        axes[2].plot([t[i] for i in n], [delta(c)[i] for i in n], "o-", ms=3, label=f"{v} vpm")
    for v, name in ((1800, "v_f2_1800"), (5400, "v_f2_5400")):
        c = read_curve(out, name)
        if c:
            t = [x - c["time_s"][0] for x in c["time_s"]]
            axes[2].plot(t, delta(c), "s--", ms=3, label=f"{v} vpm, F_vib ∝ f²")
    axes[2].set(xlabel="vibration time (s)", ylabel="change of air voids (points)", title="setting 3")
    axes[2].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "vibratory_sweeps.png"), dpi=110)


def plot_kneading(out):
    fig, axes = plt.subplots(1, 4, figsize=(18, 4))
    c = read_curve(out, "k_passes600")
    if c:
        axes[0].plot(c["cycle"], c["air_voids_pct"], "o-", ms=3)
        axes[0].set(xlabel="passes", ylabel="air voids, eq. 4-1 (%)", title="600 kPa, speed 30")
    for p in (200, 300, 400, 500, 600):
        c = read_curve(out, "k_passes600" if p == 600 else f"k_p{p}")
        if c:
            n = [i for i, x in enumerate(c["cycle"]) if x <= 10]
            axes[1].plot([c["cycle"][i] for i in n], [delta(c)[i] for i in n], "o-", ms=3, label=f"{p} kPa")
    axes[1].set(xlabel="passes", ylabel="change of air voids (points)", title="pressure, speed 30")
    axes[1].legend(fontsize=7)
    for s in (10, 20, 30, 40, 50):
        c = read_curve(out, f"k_speed{s}")
        if c:
            t = [x - c["time_s"][0] for x in c["time_s"]]
            axes[2].plot(t, delta(c), "o-", ms=3, label=f"setting {s}")
    axes[2].set(xlabel="kneading time (s)", ylabel="change of air voids (points)", title="300 kPa")
    axes[2].legend(fontsize=7)
    for w in (50, 100, 200):
        c = read_curve(out, f"k_width{w}")
        if c:
            axes[3].plot(c["cycle"], c["air_voids_pct"], "o-", ms=3, label=f"{w} mm")
    axes[3].set(xlabel="passes", ylabel="air voids, eq. 4-1 (%)", title="box width, 200 kPa")
    axes[3].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "kneading_sweeps.png"), dpi=110)


def finished(out, runs):
    """(name, curve, summary.json) of each run of `runs` that has both."""
    for name in runs:
        c, path = read_curve(out, name), specimen_file(out, name, "summary.json")
        if c and os.path.isfile(path):
            yield name, c, hmadem.read_json(path)


def print_tables(out):
    """The tables of vibratory.md and kneading.md, in markdown: per vibratory run the force, the
    frequency, the head's height at the start and at the row nearest 0.5 s of vibration, the
    change of air voids, the mean head amplitude, the largest contact pressure and the head's
    lift-off fraction (mean, most) over the rows to it; per kneading run the passes, the mean
    plate height at the start and the end, the change of air voids after 2, 4 and 10 passes and at
    the end, the mean pressure of the rows and the plates' spread at the end."""
    print("| run | F_vib (N) | f (Hz) | height start → 0.5 s (mm) | Δ air voids at 0.5 s (points) "
          "| mean head amplitude (mm) | peak pressure (kPa) | head lift-off (mean, max) | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, c, summary in finished(out, VIBRATORY):
        t = [x - c["time_s"][0] for x in c["time_s"]]
        k = min(range(len(t)), key=lambda i: abs(t[i] - 0.5))  # the row nearest 0.5 s
        n = list(range(k + 1))
        v = summary["vibratory"]
        amplitude = sum(c["head_amplitude_mm"][i] for i in n[1:]) / max(1, len(n) - 1)
        lift = [c["lift_off_fraction"][i] for i in n]
        print(f"| {name} | {v['vibration_force_N']:.0f} | {v['frequency_Hz']:g} | "
              f"{c['height_mm'][0]:.2f} → {c['height_mm'][k]:.2f} | {delta(c)[k]:+.2f} | "
              f"{amplitude:.2f} | {max(c['max_pressure_kPa'][i] for i in n):.0f} | "
              f"{sum(lift[1:]) / max(1, len(lift) - 1):.2f}, {max(lift):.2f} | "
              f"{summary['wall_seconds']:.0f} |")
    print()
    print("| run | passes | mean height start → end (mm) | Δ air voids at pass 2 / 4 / 10 / end (points) "
          "| mean pressure of the rows (kPa) | plate spread at the end (mm) | wall (s) |")
    print("|---|---|---|---|---|---|---|")
    for name, c, summary in finished(out, KNEADING):
        by = {int(cycle): i for i, cycle in enumerate(c["cycle"])}
        changes = " / ".join([f"{delta(c)[by[p]]:+.1f}" if p in by else "–" for p in (2, 4, 10)]
                             + [f"{delta(c)[-1]:+.1f}"])
        rows = c["pressure_kPa"][1:]
        final = summary["final"]
        print(f"| {name} | {final['cycle']} | {c['height_mm'][0]:.2f} → {c['height_mm'][-1]:.2f} | "
              f"{changes} | {sum(rows) / max(1, len(rows)):.0f} | "
              f"{final['height_max_mm'] - final['height_min_mm']:.1f} | "
              f"{summary['wall_seconds']:.0f} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hmadem")
    ap.add_argument("out")
    ap.add_argument("--plot-only", action="store_true")
    ap.add_argument("--cutoff-mm", default="9.5")
    ap.add_argument("--only", choices=["vib", "knead"])
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    # The program hmadem.study runs (a path, or a name on PATH).
    os.environ["HMADEM_BIN"] = shutil.which(a.hmadem) or os.path.abspath(a.hmadem)
    if not a.plot_only:
        for key, (sweep, runs) in SWEEPS.items():
            if a.only in (None, key):
                run_sweep(a.out, sweep, a.cutoff_mm, runs, a.jobs)
    plot_vibratory(a.out)
    plot_kneading(a.out)
    print_tables(a.out)


if __name__ == "__main__":
    main()
