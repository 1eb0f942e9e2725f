"""`hmadem run` on a small Superpave gyratory compaction (protocol "sgc"): a 100 mm mold with the
Superpave 19 mix cut at 4.75 mm (about a thousand particles), Burgers contacts, heavy density
scaling, 5 gyrations. Checks the output contract, one curve row per gyration, monotone
densification, the servo pressure, eq. 4-1 from the height, the summary's N_ini/N_des/N_max, and
that bad protocol values exit with code 2 before any work. The bare Burgers law packs this specimen
past G_mm in its preload (eq. 4-1 about −1 %), where the mastic's pore pressure would stop it at
once: the test turns the pressure off (`[mix] pore_pressure = false`) to test the gyration and the
servo; run_sgc_pore_pressure tests the pressure."""
import csv
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import Checks, check_refused, check_run_folder, copy_example_mix, mix_overrides, run_command, write  # noqa: E402

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("run_sgc")


def run(*args):
    return run_command(hmadem, *args)



copy_example_mix(source)

SCENARIO = f"""
[scenario]
protocol = "sgc"
seed = 2
[mold]
diameter_mm = 100.0
height_mm = 100.0
[mix]
file = "mix.toml"
{mix_overrides(4.75, 50.0)}pore_pressure = false
[contact]
law = "burgers"
[settle]
max_time_s = 0.5
min_time_s = 0.05
kinetic_energy_ratio = 1e-4
mass_scale = 25.0
[sgc]
angle_deg = 1.25
speed_rpm = 30.0
pressure_kPa = 600.0
gyrations = 5
n_ini = 2
n_des = 4
n_max = 5
target_inertial_number = 2e-2
snapshot_gyrations = [0, 2, 5]
[output]
record_interval_s = 0.05
"""




scenario = write("sgc.toml", SCENARIO)
subprocess.run(["rm", "-rf", "out"])
r = run("run", scenario, "-o", "out", "--threads", "2")
check(r.returncode == 0, f"run exits 0 (got {r.returncode}: {r.stderr[-2000:]})")

rows, summary = check_run_folder(
    check, "out", files=["settle/curve.csv"],
    columns=["air_voids_particles_pct", "inertial_number", "kinetic_to_work"],
    keys=["n_ini", "n_des", "n_max", "quasi_static"])
cycles = [float(row["cycle"]) for row in rows]
check(cycles == [0, 1, 2, 3, 4, 5], f"one row per gyration 0..5 ({cycles})")
heights = [float(row["height_mm"]) for row in rows]
# Monotone densification: the platen never rises by more than 1 µm from one gyration to the next.
check(all(b <= a + 1e-3 for a, b in zip(heights, heights[1:])), f"height falls gyration by gyration {heights}")
check(heights[-1] < heights[0] - 0.05, f"the specimen densifies by more than 0.05 mm ({heights})")
voids = [float(row["air_voids_pct"]) for row in rows]
check(all(b <= a + 1e-3 for a, b in zip(voids, voids[1:])), f"air voids fall ({voids})")
for row in rows[1:]:
    p = float(row["pressure_kPa"])
    check(abs(p - 600.0) < 0.05 * 600.0, f"gyration {row['cycle']}: mean pressure within 5 % of 600 kPa ({p})")
    check(abs(float(row["gmm_pct"]) + float(row["air_voids_pct"]) - 100.0) < 1e-9, "%Gmm = 100 - air voids")
    check(float(row["inertial_number"]) > 0.0, "inertial number reported")

check(summary.get("protocol") == "sgc", "protocol is sgc")
# The ram (the default platen) holds the target's mean: momentum balance, ±2 % (the first gyration's
# transient included).
held = summary.get("sgc", {})
check(held.get("platen") == "ram", f"the ram drives the platen by default ({held.get('platen')})")
check(abs(held.get("mean_pressure_kPa", 0.0) - 600.0) < 12.0,
      f"the gyrations' mean pressure is 600 kPa within 2 % ({held.get('mean_pressure_kPa')})")
check(summary.get("final", {}).get("cycle") == 5, "final at gyration 5")
check(300 < summary.get("particles", 0) <= 2500, f"a small specimen ({summary.get('particles')} particles)")
for key, n in [("n_ini", 2), ("n_des", 4), ("n_max", 5)]:
    entry = summary.get(key) or {}
    check(entry.get("cycle") == n, f"{key} at gyration {n}")
    if rows and entry:
        check(abs(entry.get("height_mm", 0) - heights[n]) < 1e-9, f"{key} height agrees with curve.csv")

# Eq. 4-1 from the height: V_CA / (A h) (1 + FA/CA + binder/CA) is the solid fraction.
with open("out/specimen.csv") as f:
    specimen = list(csv.DictReader(f))
v_ca = sum(4.0 / 3.0 * math.pi * float(p["radius_mm"]) ** 3 for p in specimen)
s = summary.get("specimen", {})
area = math.pi * 50.0 ** 2
expected = 100.0 * (1.0 - v_ca / (area * heights[-1]) * (1.0 + s.get("fine_to_coarse", 0) + s.get("binder_to_coarse", 0)))
check(abs(expected - voids[-1]) < 1e-6, f"air voids by eq. 4-1 from the height ({expected} vs {voids[-1]})")
check(s.get("fine_to_coarse", 0) > 0.3, "mix ratios carried into the summary")
with open("out/snapshots/index.csv") as f:
    index = list(csv.DictReader(f))
check(len(index) >= 3, f"snapshots at the chosen gyrations ({len(index)})")

# The first version's platen, the servo, in the gyrations too (sgc.platen = "servo"): it runs and
# holds the target's mean on this soft specimen within 2 %.
name = write("servo.toml", SCENARIO.replace('[sgc]', '[sgc]\nplaten = "servo"'))
r = run("run", name, "-o", "out-servo", "--threads", "2")
check(r.returncode == 0, f"the servo's run exits 0 ({r.returncode}: {r.stderr.strip()[-300:]})")
if r.returncode == 0:
    with open("out-servo/summary.json") as f:
        servo = json.load(f).get("sgc", {})
    check(servo.get("platen") == "servo" and "ram_mass_kg" not in servo, "the summary names the servo")
    check(abs(servo.get("mean_pressure_kPa", 0.0) - 600.0) < 12.0,
          f"the servo's mean pressure is 600 kPa within 2 % ({servo.get('mean_pressure_kPa')})")

# Bad protocol values: exit 2, the key named, nothing written.
cases = [
    (SCENARIO.replace("angle_deg = 1.25", "angle_deg = -0.5"), ["sgc.angle_deg"]),
    (SCENARIO.replace("angle_deg = 1.25", "angle_deg = 5.0"), ["sgc.angle_deg", "[0, 5)"]),
    (SCENARIO.replace("pressure_kPa = 600.0", "pressure_kPa = 0.0"), ["sgc.pressure_kPa"]),
    (SCENARIO.replace("speed_rpm = 30.0", "speed_rpm = 0.0"), ["sgc.speed_rpm"]),
    (SCENARIO.replace('[mix]\nfile = "mix.toml"', "[particles]\ncount = 50\ndiameter_min_mm = 6.0\ndiameter_max_mm = 30.0")
     .replace("diameter_mm = 100.0", "diameter_mm = 25.0"), ["diameter_max_mm", "mold"]),
    (SCENARIO.replace('[sgc]', '[sgc]\nkinematics = "spin"'), ["sgc.kinematics", "real"]),
    (SCENARIO.replace("mass_scale = 25.0", "mass_scale = 0.5"), ["settle.mass_scale", "[1, "]),
    (SCENARIO.replace('[sgc]', '[sgc]\nservo_max_strain_rate_1_s = -1.0'),
     ["sgc.servo_max_strain_rate_1_s"]),
    (SCENARIO.replace('[sgc]', '[sgc]\nplaten = "piston"'), ["sgc.platen", "ram"]),
    (SCENARIO.replace('[sgc]', '[sgc]\nplaten = "servo"\nram_mass_kg = 2.0'),
     ["sgc.ram_mass_kg", 'platen = "ram"']),
    (SCENARIO.replace('[sgc]', '[sgc]\nram_mass_kg = 0.0'), ["sgc.ram_mass_kg"]),
]
check_refused(check, hmadem, cases)

check.finish()
