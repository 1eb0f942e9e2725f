"""`hmadem study` on a tiny 2 × 2 grid (mold diameter × specimen height, two replicates: eight
specimens of about 100–200 particles, a 9.5 mm cut-off, 3 gyrations): study.csv (one row per
specimen, distinct seeds, factor codes), the correlation tables recomputed here from study.csv,
resume (finished specimens skipped, a broken one rerun), refusal to overwrite, a changed plan on
resume, bad plans exiting 2 before any run, and the same study across two MPI ranks when mpirun
is installed."""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import Checks, run_command, write, write_study_base, write_study_plan  # noqa: E402

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("study_grid")
run = run_command



write_study_base(source, [
    ("gyrations = 12", "gyrations = 3"), ("n_ini = 2", "n_ini = 1"), ("n_des = 8", "n_des = 2"),
    ("n_max = 12", "n_max = 3"),
    ("snapshot_gyrations = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]",
     "snapshot_gyrations = [0, 1, 2, 3]"),
    ("max_time_s = 1.0", "max_time_s = 0.3")])

PLAN = open(write_study_plan(replicates=2, seed=100)).read()



r = run(hmadem, "study", "plan.toml", "-o", "study", "--jobs", "2")
check(r.returncode == 0, f"study exits 0 (got {r.returncode}: {r.stdout[-1500:]} {r.stderr[-1500:]})")
check("[8/8]" in r.stdout, "progress lines count the specimens")
for name in ["study.csv", "correlations.csv", "correlations.json", "correlations.md", "plan.toml", "base.toml"]:
    check(os.path.isfile(os.path.join("study", name)), f"{name} written")
rows = list(csv.DictReader(open("study/study.csv"))) if os.path.isfile("study/study.csv") else []
check(len(rows) == 8, f"one row per specimen ({len(rows)})")
check(len({row["seed"] for row in rows}) == 8, "distinct seeds")
check(all(row["status"] == "done" for row in rows), "every specimen done")
check(sorted({(row["diameter_mm_code"], row["height_mm_code"]) for row in rows}) ==
      [("100", "60"), ("100", "80"), ("125", "60"), ("125", "80")], "every grid cell")
for row in rows:
    n = int(row["particles"] or 0)
    check(50 <= n <= 300, f"{row['specimen']}: a tiny specimen ({n} particles)")
    v = json.load(open(f"study/specimens/{row['specimen']}/voids.json"))
    check(abs(float(row["hi_vertical"]) - v["hi_vertical"]) < 1e-6 * max(1, v["hi_vertical"]), "study.csv carries voids.json")
    # eq. 7.1 from the profile in study.csv: HI = mean |V_i - V_avg| / V_avg over the layers
    layers = [float(row[f"vertical_pct_{i}"]) for i in range(10)]
    avg = sum(layers) / 10
    hi = sum(abs(x - avg) for x in layers) / 10 / avg
    check(abs(hi - float(row["hi_vertical"])) < 1e-5, f"HI vertical by eq. 7.1 ({hi} vs {row['hi_vertical']})")
    check(abs(avg - float(row["air_voids_pct"])) < 1e-4, "equal layers average to the specimen's air voids")
    summary = json.load(open(f"study/specimens/{row['specimen']}/summary.json"))
    check(summary.get("seed") == int(row["seed"]), "the run used the specimen's seed")
    check(summary.get("threads") == 1, "one thread per specimen")

# Correlations recomputed from study.csv (Pearson r, covariance: 1e-6, the CSV's 8 digits; the
# factor's sum of squares exactly).
table = json.load(open("study/correlations.json")) if os.path.isfile("study/correlations.json") else []
check([g["factor"] for g in table] == ["diameter_mm", "height_mm"], "one table per factor when the plan names no group")
for g in table:
    x = [float(row[g["factor"] + "_code"]) for row in rows]
    for j, name in [(1, "hi_vertical"), (2, "hi_lateral")]:
        y = [float(row[name]) for row in rows]
        mx, my = sum(x) / len(x), sum(y) / len(y)
        sxy = sum((a - mx) * (b - my) for a, b in zip(x, y))
        sxx = sum((a - mx) ** 2 for a in x)
        syy = sum((b - my) ** 2 for b in y)
        cell = g["table"][0][j]
        check(abs(cell["pearson_r"] - sxy / math.sqrt(sxx * syy)) < 1e-6, f"{g['factor']} vs {name}: r")
        # study.csv prints 8 significant digits: 1e-6 relative covers that rounding
        check(abs(cell["covariance"] - sxy / 7) < 1e-6 * math.sqrt(sxx * syy) / 7, f"covariance ({cell['covariance']} vs {sxy / 7})")
        check(cell["n"] == 8 and 0 <= cell["p_two_tailed"] <= 1, "N and p")
    ss = g["table"][0][0]["sum_of_squares_and_cross_products"]
    expected = 8 * 12.5 ** 2 if g["factor"] == "diameter_mm" else 8 * 10.0 ** 2
    check(abs(ss - expected) < 1e-9, f"sum of squares of {g['factor']} ({ss} vs {expected})")

# Resume: nothing reruns; then a broken specimen (summary not done) reruns alone.
mtime = os.path.getmtime("study/specimens/1-1/summary.json")
r = run(hmadem, "study", "plan.toml", "-o", "study", "--resume", "--jobs", "2")
check(r.returncode == 0 and "8 already finished), 0 to run" in r.stdout, f"resume skips finished specimens: {r.stdout[-800:]}")
check(os.path.getmtime("study/specimens/1-1/summary.json") == mtime, "finished specimen untouched")
s = json.load(open("study/specimens/2-2/summary.json"))
s["status"] = "running"
json.dump(s, open("study/specimens/2-2/summary.json", "w"))
r = run(hmadem, "study", "plan.toml", "-o", "study", "--resume", "--jobs", "2")
check(r.returncode == 0 and "7 already finished), 1 to run" in r.stdout and "2-2 done" in r.stdout,
      f"resume reruns the broken specimen: {r.stdout[-800:]}")
check(json.load(open("study/specimens/2-2/summary.json")).get("status") == "done", "rerun specimen done")

# Never overwritten silently; a changed plan cannot resume.
r = run(hmadem, "study", "plan.toml", "-o", "study")
check(r.returncode == 2 and "--resume" in r.stderr, f"existing folder refused: {r.returncode} {r.stderr}")
with open("plan2.toml", "w") as f:
    f.write(PLAN.replace("replicates = 2", "replicates = 3"))
r = run(hmadem, "study", "plan2.toml", "-o", "study", "--resume")
check(r.returncode == 2 and "plan differs" in r.stderr, f"changed plan refused on resume: {r.stderr}")

# Bad plans: exit 2 naming the key, before any run (no folder made).
bad = [
    (PLAN.replace("[grid]", "[grid]\nangle_deg = [1, 2]"), "grid.angle_deg"),
    (PLAN.replace("replicates = 2", "replicates = 0"), "study.replicates"),
    (PLAN.replace('base = "base.toml"', 'base = "none.toml"'), "study.base"),
    (PLAN.replace('"mold.height_mm=250"', '"mold.height_mm"'), "study.set"),
    (PLAN.replace('key = "mold.diameter_mm"', 'key = "mold.diameter_mm"\nunits = "mm"'), "factors.diameter_mm.units"),
]
for k, (text, key) in enumerate(bad):
    with open(f"bad{k}.toml", "w") as f:
        f.write(text)
    r = run(hmadem, "study", f"bad{k}.toml", "-o", f"bad{k}")
    check(r.returncode == 2 and key in r.stderr, f"bad plan {k}: exit 2 naming {key} (got {r.returncode}: {r.stderr.strip()})")
    check(not os.path.exists(f"bad{k}"), f"bad plan {k}: nothing written")

# Two MPI ranks (one specimen per rank at a time): the same specimens, split between ranks.
mpirun = shutil.which("mpirun")
if mpirun:
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_btl="self,vader", OMPI_MCA_rmaps_base_oversubscribe="1")
    r = run(mpirun, "-np", "2", "--oversubscribe", hmadem, "study", "plan.toml", "-o", "mpi", env=env)
    if "rank 0/2" not in r.stdout:
        print("mpirun present but hmadem was built without MPI: MPI part skipped")
    else:
        check(r.returncode == 0, f"mpirun study exits 0 ({r.returncode}: {r.stderr[-800:]})")
        check("rank 0/2: 4 specimens" in r.stdout and "rank 1/2: 4 specimens" in r.stdout, "specimens split 4 + 4")
        mrows = list(csv.DictReader(open("mpi/study.csv"))) if os.path.isfile("mpi/study.csv") else []
        check(len(mrows) == 8 and all(m["status"] == "done" for m in mrows), "all eight done under MPI")
        # The same seeds give the same specimens whichever rank ran them (1 thread each).
        same = all(abs(float(a["hi_vertical"]) - float(b["hi_vertical"])) < 1e-9 for a, b in zip(rows, mrows))
        check(same, "MPI results equal the single-machine results")
else:
    print("mpirun not installed: MPI part skipped")

check.finish()
