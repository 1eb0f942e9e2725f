#!/usr/bin/python3
"""Runs the Superpave gyratory validation cases of docs/validation/sgc.md and tabulates them.

    scripts/sgc_validation.py OUT [--cases convergence,angles,...] [--jobs 2] [--hmadem PATH]

Every case is a `hmadem run` of a scenario written into OUT/inputs from the repository's mixes
(examples/mixes), with the specimen resized for this machine (the sizes are in CASES below and in
the page). A case whose OUT/runs/NAME/summary.json says "done" is not run again, so the script can
be interrupted and started again. At the end it writes OUT/results.csv (one row per case) and
OUT/curves.csv (every curve row of every case), which scripts/plot_sgc_validation.py plots.
summary.json and curve.csv are read by the hmadem Python module (hmadem.read_json,
hmadem.read_csv_rows: the program's own readers; the rows keep the numbers as the run wrote them,
so the tables copy them unchanged).

The cases are a hand-picked list, not a factorial: one-factor sweeps around one base run that
share its packing (seed) or its mass scale (scale_from, same_as), each writing its own mix file
(specimen size, cut-off). A study plan now expresses shared seeds (`seeds = "replicate"`, a
packing factor) and the mix changes (`mix.cutoff_mm`, `mix.specimen_height_mm`), as
scripts/sgc_film_comparisons.py uses them; what it cannot express is a run whose --set depends on
another run's result (scale_from: the angle sweep at the base run's automatic mass scale), so the
list stays here.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import hmadem_module
from compaction_curves import slope_per_decade

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Table 4.2 of the founding document (seed-figures.md): Burgers parameters of the mastics.
BURGERS = {
    ("superpave", 110): (53.227, 1085.284, 24.711, 5.496),
    ("superpave", 130): (30.006, 1031.328, 20.505, 4.233),
    ("superpave", 150): (19.960, 1030.856, 19.255, 3.717),
    ("sma", 150): (15.996, 652.714, 10.891, 1.898),
}
MIX_FILES = {"superpave": "superpave-19.toml", "sma": "sma-19.toml"}


def case(name, group, mix="superpave", cutoff=4.75, diameter=100.0, height=50.0, angle=1.25,
         kinematics="real", temperature=150, gyrations=50, inertial=5e-3, seed=2,
         snapshots=None, safety=0.2, settle_scale=25.0, scale_from=None, same_as=None,
         film=True, core_GPa=None, speed=30.0, residual_um=None, thickness_um=None,
         size_cap=None):
    """film: the mastic film of the coated-stone contact ([contact.film], defaults from the mix);
    False is the bare Burgers law of the first version (the unlimited creep). size_cap: the
    size-dependent density scaling ([engine] size_density_scaling) with that cap; None: off."""
    return dict(name=name, group=group, mix=mix, cutoff=cutoff, diameter=diameter, height=height,
                angle=angle, kinematics=kinematics, temperature=temperature, gyrations=gyrations,
                inertial=inertial, seed=seed, snapshots=snapshots or [0, 8, gyrations],
                safety=safety, settle_scale=settle_scale, scale_from=scale_from, same_as=same_as,
                film=film, core_GPa=core_GPa, speed=speed, residual_um=residual_um,
                thickness_um=thickness_um, size_cap=size_cap)


# The small specimen: 100 mm mold, 50 mm at 4 % air voids, Superpave 19 cut at 4.75 mm (about 740
# particles), 150 °C, 1.25°, real kinematics, 50 gyrations, I = 5e-3. That run ("base") is the
# 1.25° point of the angle sweep, the 150 °C point of the temperatures and so on (same_as).
BASE = "inertial-0.005"
CASES = [
    *[case(f"inertial-{i:g}", "convergence", inertial=i,
           snapshots=list(range(0, 51)) if f"inertial-{i:g}" == BASE else None)
      for i in (1e-2, 5e-3, 2.5e-3)],
    # The same factors on two more packings (seeds): how much of a difference is the scatter of
    # one realisation to the next rather than the mass scale.
    *[case(f"inertial-{i:g}-seed-{seed}", "convergence-seeds", inertial=i, seed=seed)
      for seed in (3, 4) for i in (1e-2, 5e-3, 2.5e-3)],
    case("inertial-5e-3-safety-0.4", "convergence", safety=0.4),
    case("inertial-5e-3-settle-scale-1", "convergence", settle_scale=1.0),
    # The angle sweep shares the mass scale of the 1.25° run (the automatic one follows the angle's
    # shear rate), so the runs differ in the motion only.
    *[case(f"angle-{a:g}", "angles", angle=a, snapshots=list(range(0, 51)) if a == 0 else None,
           scale_from=BASE, same_as=BASE if a == 1.25 else None)
      for a in (0.0, 0.25, 1.0, 1.25, 2.0, 3.0)],
    *[case(f"temperature-{t}", "temperatures", temperature=t, same_as=BASE if t == 150 else None)
      for t in (110, 130, 150)],
    case("kinematics-seed", "kinematics", kinematics="seed"),
    case("kinematics-real", "kinematics", same_as=BASE),
    *[case(f"cutoff-{c:g}", "cutoffs", cutoff=c, same_as=BASE if c == 4.75 else None)
      for c in (9.5, 4.75)],
    # Table 4.1: both mixes at the document's 2.36 mm cut-off to 208 gyrations (the 2.36 mm point
    # of the cut-off sweep is the Superpave one).
    case("table41-superpave", "table41", mix="superpave", cutoff=2.36, gyrations=208, inertial=1e-2,
         snapshots=[0, 8, 50, 100, 160, 208]),
    case("table41-sma", "table41", mix="sma", cutoff=2.36, gyrations=208, inertial=1e-2,
         snapshots=[0, 8, 50, 100, 160, 208]),
    # The mastic film (issue 13): the stone core's stiffness until the result stops moving, and
    # the gyration speed (the air voids should follow gyrations, not seconds).
    *[case(f"core-{e:g}", "core", core_GPa=e, gyrations=20, thickness_um=12.34, residual_um=0.0)
      for e in (0.1, 0.3, 1.0)],
    *[case(f"speed-{v:g}", "speed", speed=v, gyrations=100, core_GPa=0.3, thickness_um=12.34,
           residual_um=0.0) for v in (30.0, 60.0)],
    # Table 4.1 again with the film (binder film from the mix, the stone core of the core study).
    # The binder films are the mixes' own (surface-area method, what thickness_from = "binder-film"
    # computes: 12.34 µm Superpave, 9.49 µm SMA), written out so the runs do not depend on a build.
    case("table41-film-superpave", "table41-film", mix="superpave", cutoff=2.36, gyrations=208,
         inertial=1e-2, core_GPa=0.3, thickness_um=12.34, residual_um=0.0,
         snapshots=[0, 8, 50, 100, 160, 208]),
    case("table41-film-sma", "table41-film", mix="sma", cutoff=2.36, gyrations=208,
         inertial=1e-2, core_GPa=0.3, thickness_um=9.49, residual_um=0.0,
         snapshots=[0, 8, 50, 100, 160, 208]),
    # Size-dependent density scaling (issue 16 item 4): the core-study specimen at the default
    # stone core (1 GPa), without the scaling and with caps 4 and 16, one packing (the settle does
    # not scale by size, so every run starts from the same packing). Criterion, set before the
    # runs: within 0.5 point of air voids of the unscaled run at every gyration from N_ini = 8 on
    # (10 gyrations: what this 2-core machine allowed).
    *[case("size-off" if cap is None else f"size-cap-{cap:g}", "size", gyrations=10,
           thickness_um=12.34, residual_um=0.0, size_cap=cap) for cap in (None, 4.0, 16.0)],
    # Cap 16 with the uniform scale S four times smaller (I_target halved): the smallest stones at
    # about the inertia of the unscaled run, the large ones lighter.
    case("size-cap-16-inertial-0.0025", "size", gyrations=10, inertial=2.5e-3, thickness_um=12.34,
         residual_um=0.0, size_cap=16.0),
    case("smoke", "smoke", gyrations=10),
]


def summary_of(out, name):
    return hmadem_module.load().read_json(os.path.join(out, "runs", name, "summary.json"))


def write_inputs(c, inputs, study_dir):
    with open(os.path.join(ROOT, "examples/mixes", MIX_FILES[c["mix"]])) as f:
        lines = f.read().split("\n")
    out = []
    in_specimen = False
    for line in lines:
        if line.startswith("["):
            in_specimen = line.strip() == "[specimen]"
        if line.startswith("cutoff_mm"):
            line = f"cutoff_mm = {c['cutoff']}"
        if not in_specimen:
            out.append(line)
    out += ["[specimen]", 'shape = "cylinder"', f"diameter_mm = {c['diameter']}",
            f"height_mm = {c['height']}", "air_voids_pct = 4.0", ""]
    mix = os.path.join(inputs, c["name"] + "-mix.toml")
    with open(mix, "w") as f:
        f.write("\n".join(out))
    e1, eta1, e2, eta2 = BURGERS[(c["mix"], c["temperature"])]
    scale_line = ""
    if c["scale_from"]:
        scale = summary_of(study_dir, c["scale_from"])["quasi_static"]["inertial_mass_scale"]
        scale_line = f"inertial_mass_scale = {scale!r}\n"
    film_lines = ""
    if c["film"]:
        film_lines = "[contact.film]\n"
        if c["thickness_um"] is not None:
            film_lines += f"thickness_um = {c['thickness_um']}\n"
        if c["residual_um"] is not None:
            film_lines += f"residual_um = {c['residual_um']}\n"
        if c["core_GPa"] is not None:
            film_lines += f"[contact.core]\nyoungs_modulus_GPa = {c['core_GPa']}\n"
    size_lines = ""
    if c["size_cap"] is not None:
        size_lines = f"size_density_scaling = true\nsize_density_scaling_cap = {c['size_cap']}\n"
    scenario = f"""[scenario]
protocol = "sgc"
seed = {c['seed']}
title = "{c['name']}"
[mold]
diameter_mm = {c['diameter']}
height_mm = {2.2 * c['height']}
[mix]
file = "{os.path.basename(mix)}"
[contact]
law = "burgers"
[contact.burgers]
E1_MPa = {e1}
eta1_MPa_s = {eta1}
E2_MPa = {e2}
eta2_MPa_s = {eta2}
friction_angle_deg = 26.6
{film_lines}[engine]
time_step_safety = {c['safety']}
{scale_line}{size_lines}[settle]
max_time_s = 1.0
min_time_s = 0.05
kinetic_energy_ratio = 1e-4
mass_scale = {c['settle_scale']}
[sgc]
angle_deg = {c['angle']}
speed_rpm = {c['speed']}
kinematics = "{c['kinematics']}"
gyrations = {c['gyrations']}
n_ini = 8
n_des = {min(100, c['gyrations'])}
n_max = {c['gyrations']}
target_inertial_number = {c['inertial']}
snapshot_gyrations = {c['snapshots']}
[output]
record_interval_s = 0.05
"""
    path = os.path.join(inputs, c["name"] + ".toml")
    with open(path, "w") as f:
        f.write(scenario)
    return path


def finished(run_dir):
    path = os.path.join(run_dir, "summary.json")
    if not os.path.isfile(path):
        return False
    try:
        return hmadem_module.load().read_json(path).get("status") == "done"
    except ValueError:  # hmadem.InputError: a half-written file
        return False


def run_dir_of(out, c):
    return os.path.join(out, "runs", c["same_as"] or c["name"])


def run_case(c, args):
    if c["same_as"]:
        return c["name"], f"same run as {c['same_as']}"
    run_dir = run_dir_of(args.out, c)
    if finished(run_dir):
        return c["name"], "kept"
    scenario = write_inputs(c, os.path.join(args.out, "inputs"), args.out)
    shutil.rmtree(run_dir, ignore_errors=True)  # an interrupted run of this script's own
    cmd = [args.hmadem, "run", scenario, "-o", run_dir, "--threads", "1", "--force"]
    with open(os.path.join(args.out, "inputs", c["name"] + ".out"), "w") as log:
        code = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT)
    return c["name"], f"exit {code}"


def levelling_off(curve):
    """How a compaction curve levels off (issue 13): the fall of air voids over gyrations 0..N/2
    against N/2..N at the last gyration N reached, and the slope of %G_mm against log10 N (points
    per decade, least squares over 1 <= N)."""
    n = [float(r["cycle"]) for r in curve]
    gmm = [float(r["gmm_pct"]) for r in curve]
    last = n[-1]
    half = min(range(len(n)), key=lambda k: abs(n[k] - last / 2))
    first_half, second_half = gmm[half] - gmm[0], gmm[-1] - gmm[half]
    slope = slope_per_decade([x for x in n if x >= 1], [g for x, g in zip(n, gmm) if x >= 1])
    return {"gmm_rise_first_half": first_half, "gmm_rise_second_half": second_half,
            "halves_ratio": first_half / second_half if second_half > 0 else None,
            "gmm_slope_per_decade": slope}


def collect(cases, out, partial=False):
    """Rows of finished cases; with `partial`, also the curve so far of a case still running or
    stopped (its summary values are then empty and `status` says so)."""
    rows, curves = [], []
    for c in cases:
        run_dir = run_dir_of(out, c)
        done = finished(run_dir)
        if not done and not (partial and os.path.isfile(os.path.join(run_dir, "curve.csv"))):
            continue
        s = summary_of(out, c["same_as"] or c["name"]) if done else {}
        curve = hmadem_module.load().read_csv_rows(os.path.join(run_dir, "curve.csv"))
        if not curve:
            continue
        for r in curve:
            curves.append({"case": c["name"], **r})
        first, last = curve[0], curve[-1]
        at50 = next((r for r in curve if int(float(r["cycle"])) == 50), last)
        levelling = levelling_off(curve)
        rows.append({
            "case": c["name"], "group": c["group"], "mix": c["mix"], "cutoff_mm": c["cutoff"],
            "angle_deg": c["angle"], "kinematics": c["kinematics"],
            "temperature_C": c["temperature"], "target_inertial_number": c["inertial"],
            "seed": c["seed"], "time_step_safety": c["safety"], "settle_mass_scale": c["settle_scale"],
            "status": "done" if done else "unfinished",
            "particles": s.get("particles"), "gyrations": last["cycle"],
            "mass_scale": s.get("quasi_static", {}).get("inertial_mass_scale"),
            "time_step_s": s.get("time_step_s"),
            "height_0_mm": first["height_mm"], "height_50_mm": at50["height_mm"],
            "height_final_mm": last["height_mm"],
            "air_voids_50_pct": at50["air_voids_pct"], "air_voids_final_pct": last["air_voids_pct"],
            "air_voids_particles_final_pct": last["air_voids_particles_pct"],
            "max_inertial_number": s.get("quasi_static", {}).get("max_inertial_number"),
            "max_kinetic_to_work": s.get("quasi_static", {}).get("max_kinetic_to_work"),
            "quasi_static_warnings": s.get("quasi_static", {}).get("warnings"),
            "wall_seconds": s.get("wall_seconds"),
            "film_um": s.get("film", {}).get("thickness_um"),
            "residual_um": s.get("film", {}).get("residual_um"),
            "core_GPa": s.get("film", {}).get("core_youngs_modulus_GPa"),
            "speed_rpm": c["speed"],
            "size_cap": c["size_cap"],
            "steps": s.get("steps"),
            "time_step_without_size_s": s.get("size_density_scaling", {}).get("time_step_without_s"),
            **levelling,
            "overlap_mean_pct": s.get("overlap", {}).get("mean_pct_of_radii_sum"),
            "overlap_max_pct": s.get("overlap", {}).get("max_pct_of_radii_sum"),
        })
    for name, table in (("results.csv", rows), ("curves.csv", curves)):
        if not table:
            continue
        keys = list(dict.fromkeys(k for r in table for k in r))
        with open(os.path.join(out, name), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys)
            w.writeheader()
            w.writerows(table)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out")
    parser.add_argument("--cases", default="all",
                        help="comma-separated groups or case names (default all)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--hmadem", default=os.path.join(ROOT, "build/release/app/hmadem"))
    parser.add_argument("--collect-only", action="store_true",
                        help="run nothing; tabulate what is there, unfinished curves included")
    args = parser.parse_args()
    wanted = set(args.cases.split(","))
    cases = [c for c in CASES if "all" in wanted or c["group"] in wanted or c["name"] in wanted]
    if not cases:
        sys.exit(f"sgc_validation: no case matches {args.cases!r}")
    os.makedirs(os.path.join(args.out, "inputs"), exist_ok=True)
    if args.collect_only:
        rows = collect(CASES, args.out, partial=True)
        print(f"{len(rows)} cases in {os.path.join(args.out, 'results.csv')}")
        return
    # Cases that borrow another case's mass scale run after it.
    first = [c for c in cases if not c["scale_from"]]
    if any(c["scale_from"] for c in cases) and BASE not in [c["name"] for c in first]:
        first.insert(0, next(c for c in CASES if c["name"] == BASE))
    later = [c for c in cases if c["scale_from"]]
    for batch in (first, later):
        with ThreadPoolExecutor(max_workers=args.jobs) as pool:
            for name, status in pool.map(lambda c: run_case(c, args), batch):
                print(f"{name}: {status}", flush=True)
    rows = collect(CASES, args.out)
    print(f"{len(rows)} finished cases in {os.path.join(args.out, 'results.csv')}")


if __name__ == "__main__":
    main()
