#!/usr/bin/env python3
"""`hmadem fit-burgers` end to end: table 3.1's Superpave Burgers parameters at 150 °C (founding
document) → |E*| and phase angle (eq. 3.16, 3.13) at the document's nine test frequencies →
DATA.csv → fit-burgers → fit.json returns the table within 2 % (the sigmoid's misfit carries
over, see tests/unit/test_rheology_burgers_fit.cpp); fit.json has the keys issue 9 names;
burgers.toml is valid TOML with the same numbers; fit.svg is an SVG.
argv: hmadem binary, source dir. Runs in a scratch folder."""
import json
import math
import os
import subprocess
import sys
import tomllib

hmadem = sys.argv[1]
E1, ETA1, E2, ETA2 = 19.960, 1030.856, 19.255, 3.717
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


with open("table31.csv", "w") as out:
    out.write("temperature_C,frequency_Hz,dynamic_modulus_MPa,phase_angle_deg\n")
    for f in [0.01, 0.1, 0.2, 0.5, 1, 2.5, 10, 20, 25]:
        w = 2 * math.pi * f
        d1 = 1 / E1 + E2 / (E2**2 + w**2 * ETA2**2)
        d2 = 1 / (w * ETA1) + w * ETA2 / (E2**2 + w**2 * ETA2**2)
        out.write(f"150,{f},{1 / math.hypot(d1, d2):.8g},{math.degrees(math.atan2(d2, d1)):.8g}\n")

run = subprocess.run([hmadem, "fit-burgers", "table31.csv", "--temperature-C", "150", "-o", "out"],
                     capture_output=True, text=True)
print(run.stdout, run.stderr)
check(run.returncode == 0, f"exit code 0 (got {run.returncode})")
fit = json.load(open(os.path.join("out", "fit.json")))
b, m = fit["burgers"], fit["master_curve"]
for key, want in [("E1_MPa", E1), ("eta1_MPa_s", ETA1), ("E2_MPa", E2), ("eta2_MPa_s", ETA2)]:
    check(abs(b[key] / want - 1) < 0.02, f"burgers.{key} = {b[key]:.5g}, table 3.1 {want} (2 %)")
    check(b["standard_errors"][key] is not None, f"burgers.standard_errors.{key} present")
for key in ["delta", "alpha", "beta", "gamma", "reference_temperature_C", "shift", "r_squared",
            "standard_errors", "residuals"]:
    check(key in m, f"master_curve.{key} present")
check(m["shift"]["form"] == "none", "single temperature: shift form none")
check(len(m["residuals"]) == 9, "one master-curve residual per data point")
check(b["phase_points"] == 9, "all nine phase angles used by the Burgers fit")
check(fit["frequency_window_Hz"] == [0.01, 25], "default window = data frequency range")
check(b["r_squared"] > 0.999, f"Burgers R² {b['r_squared']:.6f} > 0.999")
toml = tomllib.load(open(os.path.join("out", "burgers.toml"), "rb"))
for key in ["E1_MPa", "eta1_MPa_s", "E2_MPa", "eta2_MPa_s"]:
    check(abs(toml["contact"]["burgers"][key] / b[key] - 1) < 1e-5, f"burgers.toml {key} = fit.json")
svg = open(os.path.join("out", "fit.svg")).read()
check(svg.startswith("<svg") and svg.rstrip().endswith("</svg>"), "fit.svg is an SVG document")
check("Burgers fit 150" in svg, "fit.svg has the Burgers fit series")
print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
