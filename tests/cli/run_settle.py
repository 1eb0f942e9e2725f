"""`hmadem run` on a small settling scenario: the output contract of DESIGN.md, VTK files read
back by VTK's own reader, --set overrides, and every kind of scenario error (exit code 2, message
naming the file, key and expected range, nothing written)."""
import csv
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import (Checks, check_refused, check_run_folder, run_command,  # noqa: E402
                         small_settle_scenario, write)

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("run_settle")


def run(*args):
    return run_command(hmadem, *args)



SCENARIO = small_settle_scenario(kinetic_energy_ratio=1e-6, record_interval_s=0.02,
                                 snapshot_interval_s=0.2)




scenario = write("settle.toml", SCENARIO)
subprocess.run(["rm", "-rf", "out", "bad"])
r = run("run", scenario, "-o", "out", "--threads", "2", "--set", "scenario.seed=4")
check(r.returncode == 0, f"run exits 0 (got {r.returncode}: {r.stderr})")

# Output contract.
rows, summary = check_run_folder(check, "out")
check(len(rows) >= 5, "curve.csv has rows")
times = [float(row["time_s"]) for row in rows]
check(times == sorted(times), "curve.csv time increases")
heights = [float(row["height_mm"]) for row in rows]
check(heights[-1] < heights[0], "the column settles (height falls)")
check(summary.get("protocol") == "settle", "protocol is settle")
check(summary.get("particles") == 300, "300 particles")
check(summary.get("seed") == 4, "--set scenario.seed=4 applied")
solid = summary.get("solid_fraction", 0)
check(0.35 < solid < 0.66, f"solid fraction plausible ({solid})")
with open("out/specimen.csv") as f:
    specimen = list(csv.DictReader(f))
check(list(specimen[0].keys()) == ["x_mm", "y_mm", "z_mm", "radius_mm", "body"], "specimen.csv columns")
check(len(specimen) == 300, "specimen.csv has every particle")
check(all(float(p["z_mm"]) > 0 for p in specimen), "no particle below the bottom")
check(all((float(p["x_mm"]) ** 2 + float(p["y_mm"]) ** 2) ** 0.5 < 40.0 for p in specimen),
      "no particle outside the mold")

# VTK's own reader opens the snapshots.
try:
    import vtk  # python3-vtk9
    with open("out/snapshots/index.csv") as f:
        index = list(csv.DictReader(f))
    check(len(index) >= 2, "several snapshots")
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join("out/snapshots", index[-1]["vtp"]))
    reader.Update()
    poly = reader.GetOutput()
    check(poly.GetNumberOfPoints() == 300, "vtp has 300 points")
    names = [poly.GetPointData().GetArrayName(i) for i in range(poly.GetPointData().GetNumberOfArrays())]
    for name in ["radius", "velocity", "body"]:
        check(name in names, f"vtp has array {name}")
    radius = poly.GetPointData().GetArray("radius")
    check(abs(radius.GetValue(0) * 1000 - float(specimen[0]["radius_mm"])) < 1e-6, "radius agrees (m vs mm)")
except ImportError:
    check(False, "python3-vtk9 is installed (scripts/setup)")

# At rest by height (settle.rest_height_change_mm): this settle's kinetic-energy criterion (1e-6)
# is not reached within its 0.4 s; with the height rule it stops once the top has moved by less
# than 0.5 mm over 0.04 s (two rows), earlier, at nearly the same height, and says why.
full = summary
r = run("run", scenario, "-o", "by-height", "--threads", "2", "--set", "scenario.seed=4", "--set",
        "settle.rest_height_change_mm=0.5", "--set", "settle.rest_window_s=0.04")
check(r.returncode == 0, f"the height rule's run exits 0 (got {r.returncode}: {r.stderr[-500:]})")
by_rows, by_height = check_run_folder(check, "by-height")
settle = by_height.get("settle", {})
check(full.get("settle", {}).get("settled") is False and "at_rest_by" not in full.get("settle", {}),
      f"without the rule the settle runs to its limit ({full.get('settle')})")
check(settle.get("settled") is True and settle.get("at_rest_by") == "height",
      f"with it the settle ends at rest by height ({settle})")
check(settle.get("time_s", 1.0) < full["settle"]["time_s"] - 0.02,
      f"and earlier ({settle.get('time_s')} s against {full['settle']['time_s']} s)")
by_heights = [float(row["height_mm"]) for row in by_rows]
check(len(by_heights) >= 3 and abs(by_heights[-1] - by_heights[-3]) < 0.5,
      f"the top moved < 0.5 mm over the last two rows ({by_heights[-3:]})")
check(abs(by_height["final"]["height_mm"] - full["final"]["height_mm"]) < 1.0,
      f"within 1 mm of the full settle's height ({by_height['final']['height_mm']} against "
      f"{full['final']['height_mm']})")
with open("by-height/log.txt") as f:
    check("by height: the top moved < 0.5 mm in 0.04 s" in f.read(), "log.txt says it")

# Nothing is overwritten without --force.
r = run("run", scenario, "-o", "out")
check(r.returncode == 2 and "--force" in r.stderr, f"existing folder refused ({r.returncode}: {r.stderr})")

# Scenario errors: exit 2, message names the key (and line), nothing written.
cases = [
    (SCENARIO.replace("diameter_mm = 80.0", "diamter_mm = 80.0"), ["diamter_mm", "diameter_mm", ":6"]),
    (SCENARIO.replace("count = 300", "count = -5"), ["particles.count", "[1, 10000000]"]),
    (SCENARIO.replace("count = 300", 'count = "many"'), ["particles.count"]),
    (SCENARIO.replace("diameter_min_mm = 6.0\n", ""), ["particles.diameter_min_mm", "missing"]),
    (SCENARIO.replace("diameter_max_mm = 10.0", "diameter_max_mm = 90.0"), ["diameter_max_mm", "mold"]),
    (SCENARIO.replace('protocol = "settle"', 'protocol = "setle"'), ["scenario.protocol", "settle"]),
    (SCENARIO.replace("[contact]", "[contact]\nrestitution = 1.5"), ["contact.restitution", "(0, 1]"]),
    (SCENARIO.replace("max_time_s = 0.4", "max_time_s = 0"), ["settle.max_time_s", "> 0"]),
    (SCENARIO.replace("[settle]", "[settle]\nrest_height_change_mm = -1.0"),
     ["settle.rest_height_change_mm", "[0, 100]"]),
    (SCENARIO.replace("[settle]", "[settle]\nrest_window_s = 0.1"),
     ["settle.rest_window_s", "settle.rest_height_change_mm > 0"]),
    (SCENARIO.replace("[settle]", "[settle]\nrest_height_change_mm = 0.5\nrest_window_s = 0.4"),
     ["settle.rest_window_s", "(0, 0.4)"]),
    # A film compacting into the air voids needs a platen to give it their share: the SGC only.
    (SCENARIO.replace("[contact]\nnormal_stiffness_N_per_m = 2.0e4",
                      '[contact]\nlaw = "burgers"\n[contact.film]\nthickness_um = 100.0\n'
                      "slip_compaction = 1.0\nslip_compaction_air_exponent = 2.0"),
     ["contact.film.slip_compaction_air_exponent", "settle has no platen"]),
]
check_refused(check, hmadem, cases)
r = run("run", scenario, "-o", "bad-set", "--set", "mold.diameter_mm=-3")
check(r.returncode == 2 and "mold.diameter_mm" in r.stderr and "--set" in r.stderr,
      f"bad --set rejected: {r.stderr.strip()}")
r = run("run", "missing.toml", "-o", "x")
check(r.returncode == 2, "missing scenario file: exit 2")
r = run("run", "--help")
check(r.returncode == 0 and "--set" in r.stdout and "--threads" in r.stdout, "run --help explains options")

check.finish()
