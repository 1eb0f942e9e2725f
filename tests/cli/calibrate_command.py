"""`hmadem calibrate` (issue 18) on a tiny specimen whose answer is known: the laboratory curve is
the program's own run at a friction angle of 22° (a gap-graded 19 mm mix cut at 9.5 mm, 100 mm
mold, 30 mm high, about 170 particles, Burgers contacts, 4 gyrations), and the friction angle is
searched in 10:40° over 3 rounds. Checks the output contract (calibration.json, calibrated.toml,
calibration.csv, calibration.svg), that every run's rms is the misfit of its own curve against
the laboratory readings (recomputed here), that the calibration lands near 22° and fits better
than any run of the first round, that calibrated.toml runs and gives the verification run's
curve, that --resume runs nothing, and that bad input exits 2 naming the option or key."""
import bisect
import csv
import json
import math
import os
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import (GAP_GRADED_MIX, Checks, run_command,  # noqa: E402
                         small_sgc_scenario, write)

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("calibrate_command")

write("mix.toml", GAP_GRADED_MIX)
# N_max beyond the 4 gyrations run, as in examples/lab: a calibration reads the curve to the last
# laboratory reading, so its runs need not reach N_max (they failed for it before session 7).
write("sgc.toml", small_sgc_scenario(seed=3, gyrations=4, n_ini=2, n_des=3, n_max=6))
KEY = "contact.burgers.friction_angle_deg"


def curve_of(folder):
    with open(os.path.join(folder, "curve.csv")) as f:
        rows = list(csv.DictReader(f))
    return [float(r["cycle"]) for r in rows], [float(r["gmm_pct"]) for r in rows]


def gmm_at(cycles, gmm, x):
    """The virtual %G_mm at gyration x as analysis::compactionMisfit reads it."""
    hi = bisect.bisect_right(cycles, x)
    lo = hi - 1
    if cycles[lo] == x or hi == len(cycles):
        return gmm[lo]
    return gmm[lo] + (x - cycles[lo]) / (cycles[hi] - cycles[lo]) * (gmm[hi] - gmm[lo])


r = run_command(hmadem, "run", "sgc.toml", "-o", "lab", "--threads", "1", "--set", f"{KEY}=22")
check(r.returncode == 0, f"the laboratory run exits 0 ({r.stderr[-300:]})")
cycles, gmm = curve_of("lab")
READINGS = [1, 2, 3, 4]
lab = [round(gmm_at(cycles, gmm, n), 4) for n in READINGS]
write("lab.csv", "gyrations,gmm_pct\n" + "".join(f"{n},{g}\n" for n, g in zip(READINGS, lab)))


def calibrate(out, *extra):
    return run_command(hmadem, "calibrate", "sgc.toml", "--lab", "lab.csv", "--parameter",
                       f"{KEY}=10:40", "-o", out, "--jobs", "2", *extra)


r = calibrate("cal")
check(r.returncode == 0, f"calibrate exits 0 (got {r.returncode}: {r.stderr[-800:]})")
for name in ["calibration.json", "calibrated.toml", "calibration.csv", "calibration.svg"]:
    check(os.path.isfile(os.path.join("cal", name)), f"{name} written")
c = json.load(open("cal/calibration.json")) if os.path.isfile("cal/calibration.json") else {}
for key in ["parameters", "rms_gmm_pct", "runs", "uncertainty", "method"]:
    check(key in c, f"calibration.json has {key}")
runs = c.get("runs", [])
check(3 <= len(runs) <= 10, f"3 rounds of 3 runs at most, plus a verification ({len(runs)})")
check({run["round"] for run in runs} >= {1, 2, 3}, "runs of every round")
for run in runs:
    folder = os.path.join("cal", run["specimen"])
    vc, vg = curve_of(folder)
    rms = math.sqrt(sum((gmm_at(vc, vg, n) - g) ** 2 for n, g in zip(READINGS, lab)) / len(lab))
    check(abs(run["rms_gmm_pct"] - rms) < 1e-9, f"{run['name']}: rms {run['rms_gmm_pct']} vs {rms}")
    summary = json.load(open(os.path.join(folder, "summary.json")))
    check(summary.get("status") == "done", f"{run['name']} done")
value = c.get("parameters", {}).get(KEY, 0.0)
check(abs(value - 22.0) < 5.0, f"calibrated friction angle {value} near the 22° of the lab curve")
first = [run["rms_gmm_pct"] for run in runs if run["round"] == 1]
check(c.get("rms_gmm_pct", 99) < min(first), f"the calibration {c.get('rms_gmm_pct')} beats round 1 {first}")
verified = [run for run in runs if run["name"] == c.get("verification_run")]
check(len(verified) == 1 and verified[0]["parameters"][KEY] == value,
      f"the verification run is at the calibrated value ({c.get('verification_run')})")
check(c.get("rms_gmm_pct") == (verified[0]["rms_gmm_pct"] if verified else None), "rms of that run")
se = c.get("uncertainty", {}).get(KEY, "missing")
check(se is None or (isinstance(se, float) and se > 0), f"uncertainty is a positive number or null ({se})")

with open("cal/calibration.csv") as f:
    table = list(csv.DictReader(f))
check(len(table) == len(runs) and all(KEY in t and "rms_gmm_pct" in t for t in table),
      "calibration.csv: one line per run with the key and rms")
svg = open("cal/calibration.svg").read() if os.path.isfile("cal/calibration.svg") else ""
check("laboratory" in svg and "virtual specimen" in svg, "calibration.svg has both curves")

# calibrated.toml runs from its own folder and reproduces the verification run.
text = open("cal/calibrated.toml").read() if os.path.isfile("cal/calibrated.toml") else ""
check(f"friction_angle_deg = {value:.10g}" in text, "calibrated.toml holds the value")
check("[sgc]" in text and "# hmadem calibrate" in text, "calibrated.toml is the scenario, edited")
r = run_command(hmadem, "run", "cal/calibrated.toml", "-o", "again", "--threads", "1")
check(r.returncode == 0, f"calibrated.toml runs ({r.stderr[-300:]})")
if verified and os.path.isfile("again/curve.csv"):
    check(curve_of("again") == curve_of(os.path.join("cal", verified[0]["specimen"])),
          "calibrated.toml gives the verification run's curve")

r = run_command(hmadem, "report", "cal")
page = open("cal/report.html").read() if os.path.isfile("cal/report.html") else ""
check(r.returncode == 0 and KEY in page and "laboratory" in page and "r1-01" in page,
      f"hmadem report of the calibration folder ({r.stderr[-300:]})")

r = calibrate("cal", "--resume")
check(r.returncode == 0 and "to run" not in r.stdout, f"--resume runs nothing ({r.stdout[-300:]})")
check(json.load(open("cal/calibration.json"))["parameters"] == c.get("parameters"), "--resume: same answer")


def expect2(what, key, *args):
    shutil.rmtree("bad", ignore_errors=True)
    r = run_command(hmadem, "calibrate", "sgc.toml", "--lab", "lab.csv", *args, "-o", "bad")
    check(r.returncode == 2, f"{what}: exit 2 (got {r.returncode}: {r.stderr[-300:]})")
    check(key in r.stderr, f"{what}: the message names {key} ({r.stderr.strip()[:300]})")
    check(not os.path.exists("bad/specimens"), f"{what}: no run started")


expect2("malformed range", "--parameter", "--parameter", f"{KEY}=40")
expect2("LO above HI", "--parameter", "--parameter", f"{KEY}=40:10")
expect2("unknown key", "contact.burgers.friction_angel_deg", "--parameter",
        "contact.burgers.friction_angel_deg=10:40")
expect2("range the key refuses", KEY, "--parameter", f"{KEY}=10:95")
write("late.csv", "gyrations,gmm_pct\n1,80\n9,85\n")
r = run_command(hmadem, "calibrate", "sgc.toml", "--lab", "late.csv", "--parameter", f"{KEY}=10:40",
                "-o", "bad2")
check(r.returncode == 2 and "sgc.gyrations" in r.stderr, f"lab beyond the run: exit 2 ({r.stderr[:200]})")
write("badlab.csv", "gyrations,gmm\n1,80\n")
r = run_command(hmadem, "calibrate", "sgc.toml", "--lab", "badlab.csv", "--parameter", f"{KEY}=10:40",
                "-o", "bad3")
check(r.returncode == 2 and "badlab.csv" in r.stderr, f"bad lab file: exit 2 ({r.stderr[:200]})")
check.finish()
