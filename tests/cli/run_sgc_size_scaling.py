"""`hmadem run` with the size-dependent density scaling ([engine] size_density_scaling): the small
SGC of run_sgc.py for 2 gyrations with cap 4. Checks that the step grows by at most √cap over the
unscaled one and that log.txt and summary.json say so; that the keys are checked (exit 2, the key
named, nothing written); and that a run without the key says nothing about it."""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import Checks, check_refused, copy_example_mix, run_command, write  # noqa: E402

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("run_sgc_size_scaling")

copy_example_mix(source)

SCENARIO = """
[scenario]
protocol = "sgc"
seed = 2
[mold]
diameter_mm = 100.0
height_mm = 100.0
[mix]
file = "mix.toml"
cutoff_mm = 4.75
specimen_height_mm = 50.0
[contact]
law = "burgers"
[engine]
size_density_scaling = true
size_density_scaling_cap = 4.0
[settle]
max_time_s = 0.2
min_time_s = 0.05
kinetic_energy_ratio = 1e-4
mass_scale = 25.0
[sgc]
gyrations = 2
n_ini = 1
n_des = 2
n_max = 2
target_inertial_number = 2e-2
[output]
record_interval_s = 0.05
"""

scenario = write("sgc.toml", SCENARIO)
subprocess.run(["rm", "-rf", "out"])
r = run_command(hmadem, "run", scenario, "-o", "out", "--threads", "1")
check(r.returncode == 0, f"run exits 0 (got {r.returncode}: {r.stderr[-2000:]})")
with open("out/summary.json") as f:
    summary = json.load(f)
size = summary.get("size_density_scaling", {})
check(size.get("enabled") is True and size.get("cap") == 4.0, f"summary reports it ({size})")
dt, plain = summary.get("time_step_s", 0.0), size.get("time_step_without_s", 1.0)
check(abs(size.get("time_step_s", 0.0) - dt) < 1e-15, "its step is the run's")
# The smallest stones are capped at 4 here, so the step is √4 = 2 times the unscaled one.
check(abs(dt / plain - 2.0) < 1e-9, f"step x sqrt(cap) over the unscaled one ({dt} / {plain})")
check(size.get("min_factor") == 1.0 and size.get("max_factor") == 4.0, f"factors in [1, 4] ({size})")
check(1.0 < size.get("diameter_ratio", 0.0) <= 2.0, f"inertial diameter ratio in (1, 2] ({size})")
with open("out/log.txt") as f:
    log = f.read()
check("size-dependent density scaling (engine.size_density_scaling, cap 4)" in log, "log.txt says so")
with open("out/curve.csv") as f:
    rows = f.read().strip().split("\n")
check(len(rows) == 4, f"rows for gyrations 0..2 ({len(rows) - 1})")

# Without the key: nothing about it in summary.json (the determinism hashes stay those of main).
plain_scenario = write("plain.toml", SCENARIO.replace(
    "[engine]\nsize_density_scaling = true\nsize_density_scaling_cap = 4.0\n", "").replace(
    "gyrations = 2", "gyrations = 1").replace("n_des = 2", "n_des = 1").replace("n_max = 2", "n_max = 1"))
r = run_command(hmadem, "run", plain_scenario, "-o", "plain", "--threads", "1")
check(r.returncode == 0, f"plain run exits 0 (got {r.returncode})")
with open("plain/summary.json") as f:
    check("size_density_scaling" not in json.load(f), "no size_density_scaling key when off")

cases = [
    (SCENARIO.replace("size_density_scaling = true", "size_density_scaling = false"),
     ["engine.size_density_scaling_cap", "size_density_scaling = true"]),
    (SCENARIO.replace("size_density_scaling_cap = 4.0", "size_density_scaling_cap = 0.5"),
     ["engine.size_density_scaling_cap", "[1, "]),
    (SCENARIO.replace("size_density_scaling = true", 'size_density_scaling = "yes"'),
     ["engine.size_density_scaling"]),
    (SCENARIO.replace('protocol = "sgc"', 'protocol = "settle"').split("[sgc]")[0]
     .replace("size_density_scaling_cap = 4.0\n", ""), ["engine.size_density_scaling", "settle"]),
]
check_refused(check, hmadem, cases)

check.finish()
