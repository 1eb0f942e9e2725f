"""`hmadem run` on a small APA linear kneading compaction (protocol "kneading", chapter 6 of the
founding document): the SMA 19 mix cut at 12.5 mm in the 305 x 100 mm box (a few hundred
particles), Burgers contacts, density scaling 25, wheel speed setting 50 (0.6 s per cycle) at
600 kPa under the plate, 4 passes. Checks the output contract, one curve row per pass at the
table 6.1 pass period, densification, the wheel load carried by the plates, eq. 4-1 from the
mean plate height, the summary, and that bad values exit with code 2 naming the key."""
import csv
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import Checks, check_refused, check_run_folder, copy_example_mix, run_command, write  # noqa: E402

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("run_kneading")


def run(*args):
    return run_command(hmadem, *args)



copy_example_mix(source, "sma-19")

SCENARIO = """
[scenario]
protocol = "kneading"
seed = 4
[mold]
shape = "box"
length_mm = 305.0
width_mm = 100.0
height_mm = 75.0
[mix]
file = "mix.toml"
cutoff_mm = 12.5
[contact]
law = "burgers"
[engine]
inertial_mass_scale = 25.0
[settle]
max_time_s = 0.4
min_time_s = 0.05
kinetic_energy_ratio = 1e-4
[kneading]
speed_setting = 50
plate_pressure_kPa = 600.0
passes = 4
seat_time_s = 0.05
"""




scenario = write("knead.toml", SCENARIO)
subprocess.run(["rm", "-rf", "out"])
r = run("run", scenario, "-o", "out", "--threads", "2")
check(r.returncode == 0, f"run exits 0 (got {r.returncode}: {r.stderr[-2000:]})")

rows, summary = check_run_folder(
    check, "out", files=["settle/curve.csv"],
    columns=["height_min_mm", "height_max_mm", "wheel_load_N", "loaded_plate", "height_loaded_mm"],
    keys=["kneading"])
passes = [float(row["cycle"]) for row in rows]
check(passes == [0, 1, 2, 3, 4], f"one row per pass 0..4 ({passes})")
dt = summary.get("time_step_s", 1.0)
times = [float(row["time_s"]) for row in rows]
# Speed setting 50: 0.6 s per cycle (table 6.1), a pass is half of it.
check(all(abs((b - a) - 0.3) <= dt + 1e-9 for a, b in zip(times, times[1:])), f"rows 0.3 s apart ({times})")
heights = [float(row["height_mm"]) for row in rows]
check(len(heights) == 5 and heights[-1] < heights[0] - 0.2,
      f"the specimen densifies by more than 0.2 mm ({heights})")
check(all(b <= a + 0.5 for a, b in zip(heights, heights[1:])), f"mean plate height never rises by more than 0.5 mm ({heights})")
voids = [float(row["air_voids_pct"]) for row in rows]
check(voids[-1] < voids[0], f"air voids fall ({voids})")
for row in rows[1:]:
    p = float(row["pressure_kPa"])
    # The servo brings each plate to the wheel load in a fraction of its 19 ms under the wheel.
    check(abs(p - 600.0) < 0.25 * 600.0, f"pass {row['cycle']}: mean pressure under the wheel within 25 % of 600 kPa ({p})")
    check(abs(float(row["wheel_load_N"]) - p * 1e3 * 0.01905 * 0.1) < 1e-6 * p, "wheel load = pressure x plate area")
    check(float(row["height_min_mm"]) <= float(row["height_mm"]) <= float(row["height_max_mm"]), "mean between lowest and highest plate")

check(summary.get("protocol") == "kneading", "protocol is kneading")
check(summary.get("final", {}).get("cycle") == 4, "final at pass 4")
check(100 < summary.get("particles", 0) <= 600, f"a small specimen ({summary.get('particles')} particles)")
k = summary.get("kneading", {})
check(k.get("plates") == 16, f"16 plates of 19.05 mm in 305 mm ({k.get('plates')})")
check(abs(k.get("wheel_load_N", 0) - 600e3 * 0.01905 * 0.1) < 1e-6, "wheel load 600 kPa x 19.05 x 100 mm")
check(k.get("cycle_period_s") == 0.6, "table 6.1: setting 50 = 0.6 s")
check(k.get("servo_gain") == 0.5 and k.get("servo_max_speed_mm_s") == 2000.0,
      f"summary: the plates' servo at its defaults (gain {k.get('servo_gain')}, cap {k.get('servo_max_speed_mm_s')} mm/s)")
# height_loaded_mm is the mean of each plate's height at its last step under the wheel: at pass 0
# every plate is seated under its seating load, so it is the plates' mean height then; later the
# plate under the wheel sinks below the unloaded surface, so the mean of those heights is lower.
check(abs(float(rows[0]["height_mm"]) - float(rows[0]["height_loaded_mm"])) < 1e-9,
      f"pass 0: loaded heights = heights now ({rows[0]['height_mm']}, {rows[0]['height_loaded_mm']})")
check(all(float(row["height_loaded_mm"]) < float(row["height_mm"]) for row in rows[1:]),
      "passes 1..4: the plates sink under the wheel below the mean height")

with open("out/specimen.csv") as f:
    specimen = list(csv.DictReader(f))
v_ca = sum(4.0 / 3.0 * math.pi * float(p["radius_mm"]) ** 3 for p in specimen)
s = summary.get("specimen", {})
expected = 100.0 * (1.0 - v_ca / (305.0 * 100.0 * heights[-1]) * (1.0 + s.get("fine_to_coarse", 0) + s.get("binder_to_coarse", 0)))
check(abs(expected - voids[-1]) < 1e-6, f"air voids by eq. 4-1 from the mean plate height ({expected} vs {voids[-1]})")

cases = [
    (SCENARIO.replace("speed_setting = 50", "speed_setting = 35"), ["kneading.speed_setting", "10, 20, 30, 40, 50"]),
    (SCENARIO.replace("plate_pressure_kPa = 600.0", "wheel_load_N = 1500.0"), ["kneading.wheel_load_N", "1178"]),
    (SCENARIO.replace("width_mm = 100.0", "width_mm = 200.0"), ["kneading.plate_pressure_kPa", "1178"]),
    (SCENARIO.replace("plate_pressure_kPa = 600.0", "plate_pressure_kPa = 600.0\nwheel_load_N = 500.0"), ["kneading.plate_pressure_kPa"]),
    (SCENARIO.replace('shape = "box"\nlength_mm = 305.0\nwidth_mm = 100.0', 'shape = "cylinder"\ndiameter_mm = 150.0'), ["mold.shape", "box"]),
    (SCENARIO.replace("passes = 4", "passes = 0"), ["kneading.passes"]),
    (SCENARIO.replace("passes = 4", "pases = 4"), ["kneading.pases", "kneading.passes"]),
]
check_refused(check, hmadem, cases)

check.finish()
