#!/usr/bin/python3
"""Runs the small-specimen sweeps of docs/validation/vibratory.md and kneading.md and plots them.

  scripts/vibratory_kneading_sweeps.py HMADEM OUT_DIR [--plot-only] [--cutoff-mm 9.5] [--only vib|knead]

Every run is `hmadem run examples/{vibratory,kneading}-sma.toml` with `--set` overrides (printed
and written to OUT_DIR/runs.txt), one thread each, one after the other. The specimens are SMALL on
purpose (the SMA 19 mix cut at --cutoff-mm, default 9.5 mm, so a few hundred to a thousand
particles) and the times short: the development machine has two cores shared by a team. The
figures go to OUT_DIR/*.png (docs/validation/ keeps copies). curve.csv is read by the hmadem
Python module (hmadem.read_csv, the program's own reader).

The runs are one-factor-at-a-time sweeps around one point, all with the example's seed, some with
paired values (a force that follows the frequency, passes that follow the speed setting): a
study plan's [grid] (a full factorial, every specimen its own seed) cannot express them.
"""
import argparse
import os
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hmadem_module  # noqa: E402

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


def read_curve(out, name):
    path = os.path.join(out, name, "curve.csv")
    if not os.path.isfile(path):
        return None
    c = hmadem.read_csv(path)
    return c if c and len(next(iter(c.values()))) > 0 else None


def run_all(hmadem, out, cutoff, runs):
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "runs.txt"), "a") as log:
        for name, (example, sets) in runs.items():
            if os.path.isfile(os.path.join(out, name, "summary.json")):
                continue
            args = [hmadem, "run", os.path.join(ROOT, "examples", f"{example}-sma.toml"), "-o",
                    os.path.join(out, name), "--force", "--threads", "1"]
            for s in [f"mix.cutoff_mm={cutoff}"] + SETTLE + sets:
                args += ["--set", s]
            start = time.time()
            r = subprocess.run(args, capture_output=True, text=True)
            line = f"{name}: rc={r.returncode} wall={time.time() - start:.1f}s  {' '.join(args[1:])}"
            print(line, flush=True)
            log.write(line + "\n")
            if r.returncode != 0:
                print(r.stderr[-2000:], file=sys.stderr)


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
        k = max(i for i, x in enumerate(t) if x <= 0.5 + 1e-6)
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
        n = [i for i, x in enumerate(t) if x <= 0.5 + 1e-6]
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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hmadem")
    ap.add_argument("out")
    ap.add_argument("--plot-only", action="store_true")
    ap.add_argument("--cutoff-mm", default="9.5")
    ap.add_argument("--only", choices=["vib", "knead"])
    ap.add_argument("--prefix", default="", help="run only the runs whose name starts so (a,b,...)")
    a = ap.parse_args()
    if not a.plot_only:
        prefixes = tuple(a.prefix.split(",")) if a.prefix else ("",)

        def pick(runs):
            return {k: v for k, v in runs.items() if k.startswith(prefixes)}

        if a.only != "knead":
            run_all(a.hmadem, a.out, a.cutoff_mm, pick(VIBRATORY))
        if a.only != "vib":
            run_all(a.hmadem, a.out, a.cutoff_mm, pick(KNEADING))
    plot_vibratory(a.out)
    plot_kneading(a.out)


if __name__ == "__main__":
    main()
