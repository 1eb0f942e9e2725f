#!/usr/bin/python3
"""The comparisons of docs/validation/sgc.md (angle, with and without gyration, temperature,
kinematics, gyration speed, stone core, cut-off, packing) rerun with the mastic film, on the
calibrated TFHRC 20RAP set at the 4.75 mm cut-off (issue 13 item 3), and tabulated against the
laboratory curve.

    scripts/sgc_film_comparisons.py OUT [--jobs 2] [--cases base,angle-0,...]

The cases run as one `hmadem study` (docs/formats/study.md) of examples/lab/sgc-tfhrc-20rap.toml
with the calibrated set: a factor `case` whose levels are the changes (--set), a packing factor
(`scenario.seed`, 1 unless a case says), `seeds = "replicate"` so that every case shares the base
run's packing, one specimen a case, `--jobs` at a time with one thread each, into the study folder
OUT (OUT/specimens/<case>-1; run again with the same --cases to go on where it stopped:
`--resume`). Prints the
markdown table of the page: %G_mm at N = 0, 1, 6, 10, 20, 30, 50, the gain from N = 1 to 50, the
least-squares slope of %G_mm against log10 N over 1 ≤ N ≤ 50, the air voids lost over N = 25–50
divided by those lost over 0–25 (the issue's levelling-off measure), the mean platen pressure the
platen held over the gyrations (summary.json sgc.mean_pressure_kPa; the target is 600 kPa), the
largest inertial number,
the mass scale S and the largest sphere overlap."""
import argparse
import os

import hmadem_module
from compaction_curves import lab_mean, slope_per_decade
from sweep_plan import sweep_plan

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENARIO = os.path.join(ROOT, "examples/lab/sgc-tfhrc-20rap.toml")
LAB = os.path.join(ROOT, "docs/validation/data/lab/tfhrc-pitc-20rap-sgc.csv")
# The set calibrated on the 20RAP curve (docs/validation/sgc.md, "A slip compaction that flows
# into the air voids"): η1 × 10, the shell fraction set on N = 0, β and m by `hmadem calibrate`.
CALIBRATED = {"mix.cutoff_mm": 4.75, "contact.burgers.eta1_MPa_s": 10308.56,
              "contact.film.shell_fraction": 0.706, "contact.film.slip_compaction": 2.125,
              "contact.film.slip_compaction_air_exponent": 1.9425}
BASE_MASS_SCALE = 23485.867034804607  # the base run's automatic S, for the motion-only angles
# Table 4.2 of the founding document, η1 × 10 as in the calibrated set.
TEMPERATURES = {110: (53.227, 10852.84, 24.711, 5.496), 130: (30.006, 10313.28, 20.505, 4.233)}


def burgers(t):
    e1, eta1, e2, eta2 = TEMPERATURES[t]
    return {"contact.burgers.E1_MPa": e1, "contact.burgers.eta1_MPa_s": eta1,
            "contact.burgers.E2_MPa": e2, "contact.burgers.eta2_MPa_s": eta2}


CASES = {
    "base": {},
    **{f"angle-{a:g}": {"sgc.angle_deg": a} for a in (0.0, 0.25, 1.0, 2.0, 3.0)},
    **{f"angleS-{a:g}": {"sgc.angle_deg": a, "engine.inertial_mass_scale": BASE_MASS_SCALE}
       for a in (0.25, 1.0, 2.0, 3.0)},
    **{f"temp-{t}": burgers(t) for t in TEMPERATURES},
    "kin-seed": {"sgc.kinematics": "seed"},
    "speed-60": {"sgc.speed_rpm": 60.0},
    **{f"seed-{s}": {"scenario.seed": s} for s in (2, 3)},
    **{f"core-{e:g}": {"contact.core.youngs_modulus_GPa": e} for e in (0.3, 3.0, 10.0)},
    "core-3-seed-2": {"contact.core.youngs_modulus_GPa": 3.0, "scenario.seed": 2},
    **{f"cutoff-{c:g}": {"mix.cutoff_mm": c} for c in (9.5, 2.36)},
    # The 1 GPa core at the time step of the 3 GPa one (0.2 × 1.2308e-4 / 2.1188e-4): whether the
    # core's stiffness or its time step moves the curve.
    "dt-of-core-3": {"engine.time_step_safety": 0.1162},
    # The 1 GPa core under the mean pressure the servo held on the 3 GPa core (728 kPa over
    # gyrations 1-50): whether the core moves the curve by itself or through the platen's pressure.
    "pressure-728": {"sgc.pressure_kPa": 728.0},
    # The stone core's study again with the ram (sgc.platen = "ram"): a platen under the target
    # force instead of the servo.
    **{f"ram-{e:g}": {"sgc.platen": "ram", "contact.core.youngs_modulus_GPa": e}
       for e in (0.3, 1.0, 3.0, 10.0)},
    **{f"ram-mass-{m:g}": {"sgc.platen": "ram", "sgc.ram_mass_kg": m} for m in (1.0, 25.0)},
    **{f"ram-mass-1-core-{e:g}": {"sgc.platen": "ram", "sgc.ram_mass_kg": 1.0,
                                  "contact.core.youngs_modulus_GPa": e} for e in (3.0, 10.0)},
    # What a run can save with the ram (issue 16): a softer core, a larger inertial number, both.
    **{f"core-{e:g}-ram": {"contact.core.youngs_modulus_GPa": e} for e in (0.1, 0.3)},
    **{f"core-{e:g}-ram-seed-2": {"contact.core.youngs_modulus_GPa": e, "scenario.seed": 2}
       for e in (0.1, 0.3, 10.0)},
    **{f"inertial-{i:g}": {"sgc.target_inertial_number": i} for i in (1e-2, 2e-2)},
    "core-0.3-inertial-0.01": {"contact.core.youngs_modulus_GPa": 0.3,
                               "sgc.target_inertial_number": 1e-2},
}


def study_plan(names):
    """The study plan of the cases `names`: each case a level of `case` (its --set changes but
    the seed) and of `packing` (its scenario.seed, default 1)."""
    cases = {n: ([f"{k}={v}" for k, v in CASES[n].items() if k != "scenario.seed"], None)
             for n in names}
    packing = {n: CASES[n].get("scenario.seed", 1) for n in names}
    return sweep_plan(SCENARIO, [f"{k}={v}" for k, v in CALIBRATED.items()], cases, "case", packing)


def gmm_by_gyration(curve):
    by = {}
    for cycle, gmm in zip(curve["cycle"], curve["gmm_pct"]):
        by[int(cycle)] = float(gmm)  # the last row of a gyration
    return by


def row(label, by, extra):
    levels = (by[50] - by[25]) / (by[25] - by[0])
    cells = [f"{by[n]:.2f}" for n in (0, 1, 6, 10, 20, 30, 50)]
    decade = sorted(n for n in by if 1 <= n <= 50)
    slope = slope_per_decade(decade, [by[n] for n in decade])
    cells += [f"{by[50] - by[1]:.2f}", f"{slope:.2f}", f"{levels:.2f}"] + extra
    return f"| {label} | " + " | ".join(cells) + " |"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--cases", default=",".join(CASES))
    args = parser.parse_args()
    names = args.cases.split(",")
    unknown = [n for n in names if n not in CASES]
    if unknown:
        parser.error(f"unknown case(s) {unknown}; known: {', '.join(CASES)}")
    hmadem = hmadem_module.load()
    plan = os.path.abspath(args.out.rstrip("/") + ".plan.toml")
    with open(plan, "w") as f:
        f.write(study_plan(names))
    study = hmadem.study(plan, args.out, jobs=args.jobs, resume=os.path.isdir(args.out))
    print("| run | N = 0 | 1 | 6 | 10 | 20 | 30 | 50 | gain 1→50 | per decade | lost 25–50 / 0–25 "
          "| mean p (kPa) | max I | S | max overlap (% of R_a + R_b) |")
    print("|" + "---|" * 15)
    for name in names:
        result = study.specimen(f"{name}-1")
        summary = result.summary
        print(row(name, gmm_by_gyration(result.curve),
                  [f"{summary['sgc']['mean_pressure_kPa']:.0f}",
                   f"{summary['quasi_static']['max_inertial_number']:.4f}",
                   f"{summary['inertial_mass_scale']:.3g}",
                   f"{summary['overlap']['max_pct_of_radii_sum']:.2f}"]))
    ns, gmm = lab_mean(hmadem, LAB)
    print(row("laboratory (mean of 3)", dict(zip(ns, gmm)), ["600", "", "", ""]))


if __name__ == "__main__":
    main()
