"""`hmadem run` on a small vibratory compaction (protocol "vibratory", chapter 5 of the founding
document): the SMA 19 mix cut at 12.5 mm in the 150 mm mold (a few hundred particles), Burgers
contacts, no density scaling, 0.25 s of vibration at 3600 vpm with eccentric setting 3 on two
vibrators. Checks the output contract, one curve row per vibration cycle, densification, the mean
head pressure against the static pressure, eq. 4-1 from the height, the summary, the beam (box)
mold, and that bad values exit with code 2 naming the key before any work."""
import csv
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import Checks, check_refused, check_run_folder, copy_example_mix, run_command, write  # noqa: E402

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("run_vibratory")


def run(*args):
    return run_command(hmadem, *args)



copy_example_mix(source, "sma-19")

SCENARIO = """
[scenario]
protocol = "vibratory"
seed = 3
[mold]
shape = "cylinder"
diameter_mm = 150.0
height_mm = 200.0
[mix]
file = "mix.toml"
cutoff_mm = 12.5
[contact]
law = "burgers"
[settle]
max_time_s = 0.4
min_time_s = 0.05
kinetic_energy_ratio = 1e-4
[vibratory]
static_pressure_kPa = 413.64
eccentric_setting = 3
vibrators = 2
speed_vpm = 3600.0
time_s = 0.25
record_cycles = 1
"""




scenario = write("vib.toml", SCENARIO)
subprocess.run(["rm", "-rf", "out"])
r = run("run", scenario, "-o", "out", "--threads", "2")
check(r.returncode == 0, f"run exits 0 (got {r.returncode}: {r.stderr[-2000:]})")

rows, summary = check_run_folder(
    check, "out", files=["settle/curve.csv"],
    columns=["max_pressure_kPa", "head_amplitude_mm", "lift_off_fraction"], keys=["vibratory"])
cycles = [float(row["cycle"]) for row in rows]
check(cycles == list(range(16)), f"one row per vibration cycle 0..15 ({cycles})")
times = [float(row["time_s"]) for row in rows]
# Each row one vibration period (1/60 s) after the last, within one time step.
dt = summary.get("time_step_s", 1.0)
check(all(abs((b - a) - 1.0 / 60.0) <= dt + 1e-12 for a, b in zip(times[1:], times[2:])),
      f"rows 1/60 s apart ({times[:4]})")
heights = [float(row["height_mm"]) for row in rows]
check(len(heights) > 2 and heights[-1] < heights[0] - 0.2,
      f"the specimen densifies by more than 0.2 mm ({heights[:1]} -> {heights[-1:]})")
# Cycle-end heights (same phase of the force) fall on the whole: the last third below the first.
third = max(1, len(heights) // 3)
check(sum(heights[-third:]) / third < sum(heights[:third]) / third,
      "the head ends lower than it began")
voids = [float(row["air_voids_pct"]) for row in rows]
check(voids[-1] < voids[0], f"air voids fall ({voids[0]} -> {voids[-1]})")
for row in rows[4:]:
    p = float(row["pressure_kPa"])
    # Over a whole cycle the sine averages out: the mean contact pressure is the static pressure
    # when the head's momentum returns (±20 %: the head still settles and may lift off).
    check(abs(p - 413.64) < 0.20 * 413.64, f"cycle {row['cycle']}: mean head pressure near 413.64 kPa ({p})")
    check(float(row["max_pressure_kPa"]) > p, "peak pressure above the mean")
    check(float(row["head_amplitude_mm"]) > 0.0, "the head vibrates")
    check(abs(float(row["gmm_pct"]) + float(row["air_voids_pct"]) - 100.0) < 1e-9, "%Gmm = 100 - air voids")

check(summary.get("protocol") == "vibratory", "protocol is vibratory")
check(summary.get("final", {}).get("cycle") == 15, "final at cycle 15")
check(100 < summary.get("particles", 0) <= 600, f"a small specimen ({summary.get('particles')} particles)")
v = summary.get("vibratory", {})
check(abs(v.get("vibration_force_N", 0) - 2 * 4227.5) < 1e-9, f"two vibrators at setting 3 (table 5.1): {v.get('vibration_force_N')}")
check(abs(v.get("static_force_N", 0) - 413.64e3 * math.pi * 0.075 ** 2) < 1e-6, "static force = 413.64 kPa x area")
check(abs(v.get("frequency_Hz", 0) - 60.0) < 1e-12, "3600 vpm = 60 Hz")
check(summary.get("inertial_mass_scale") == 1.0, "no density scaling by default")

with open("out/specimen.csv") as f:
    specimen = list(csv.DictReader(f))
v_ca = sum(4.0 / 3.0 * math.pi * float(p["radius_mm"]) ** 3 for p in specimen)
s = summary.get("specimen", {})
area = math.pi * 75.0 ** 2
expected = 100.0 * (1.0 - v_ca / (area * heights[-1]) * (1.0 + s.get("fine_to_coarse", 0) + s.get("binder_to_coarse", 0)))
check(abs(expected - voids[-1]) < 1e-6, f"air voids by eq. 4-1 from the height ({expected} vs {voids[-1]})")

# The beam mold (box 300 x 125 mm) with the force given in newtons: a short run.
beam = (SCENARIO.replace('shape = "cylinder"\ndiameter_mm = 150.0', 'shape = "box"\nlength_mm = 300.0\nwidth_mm = 125.0')
        .replace("eccentric_setting = 3", "vibration_force_N = 5000.0").replace("time_s = 0.25", "time_s = 0.05"))
r = run("run", write("beam.toml", beam), "-o", "beam", "--threads", "2")
check(r.returncode == 0, f"beam run exits 0 (got {r.returncode}: {r.stderr[-1000:]})")
if r.returncode == 0:
    b = json.load(open("beam/summary.json"))
    check(abs(b["vibratory"]["static_force_N"] - 413.64e3 * 0.300 * 0.125) < 1e-6, "beam static force on 300 x 125 mm")
    check(b["vibratory"]["vibration_force_N"] == 5000.0, "force in newtons taken as given")
    check(b["final"]["cycle"] == 3, f"0.05 s = 3 cycles ({b['final']['cycle']})")

# Stop at a height: the head passes 0.5 mm below its seated height within 0.25 s (it reached
# about 2.5 mm below in the run above), so the run stops there, before the time is up.
if len(heights) > 2:
    stop = heights[0] - 0.5
    r = run("run", write("stop.toml", SCENARIO.replace("[vibratory]", f"[vibratory]\nstop_height_mm = {stop:.4f}")),
            "-o", "stop", "--threads", "2")
    check(r.returncode == 0, f"height-stop run exits 0 (got {r.returncode})")
    if r.returncode == 0:
        st = json.load(open("stop/summary.json"))
        check(st.get("stop_reason") == "height", f"stops at the height ({st.get('stop_reason')})")
        check(st["final"]["height_mm"] <= stop + 1e-9, f"final height {st['final']['height_mm']} <= {stop}")
        check(st["final"]["cycle"] < 15, f"before the time is up (cycle {st['final']['cycle']})")

# Bad values: exit 2, the key named, nothing written.
cases = [
    (SCENARIO.replace("eccentric_setting = 3", "eccentric_setting = 7"), ["vibratory.eccentric_setting", "[1, 6]"]),
    (SCENARIO.replace("eccentric_setting = 3", "eccentric_setting = 0"), ["vibratory.eccentric_setting"]),
    (SCENARIO.replace("speed_vpm = 3600.0", "speed_vpm = 0.0"), ["vibratory.speed_vpm"]),
    (SCENARIO.replace("static_pressure_kPa = 413.64", "static_pressure_kPa = -5.0"), ["vibratory.static_pressure_kPa"]),
    (SCENARIO.replace("time_s = 0.25", "time_s = 0.0"), ["vibratory.time_s"]),
    (SCENARIO.replace("vibrators = 2", "vibrators = 0"), ["vibratory.vibrators"]),
    (SCENARIO.replace("speed_vpm = 3600.0", "speed_rpm = 3600.0"), ["vibratory.speed_rpm"]),
    (SCENARIO.replace("[vibratory]", "[vibratory]\nhead_mass_kg = 0.0"), ["vibratory.head_mass_kg"]),
    # The film's outflow into the air voids needs the pores' air share, which only the SGC hands it.
    (SCENARIO.replace("[settle]", "[contact.film]\nslip_compaction = 1.0\n"
                                  "slip_compaction_air_exponent = 2.0\n[settle]"),
     ["contact.film.slip_compaction_air_exponent", "vibratory head"]),
]
check_refused(check, hmadem, cases)

check.finish()
