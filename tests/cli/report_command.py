"""`hmadem report`: one self-contained HTML page of a run folder (a small SGC run with its
voids.json, compared with a laboratory curve), of a voids folder and of a fit folder. Checks the
sections a laboratory engineer looks for, that the page needs nothing outside itself (no script,
no link, no image file), that the laboratory comparison is the interpolated difference, the
refusals (bad --lab, a user's file in the way: exit 2, nothing written), and that headless
Chromium renders it: a screenshot that is not blank and no console error."""
import json
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import SMALL_SUPERPAVE, Checks, copy_example_mix, run_command, small_sgc_scenario, write  # noqa: E402

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("report_command")

copy_example_mix(source)
write("sgc.toml", small_sgc_scenario(seed=3, gyrations=4, n_ini=2, n_des=3, n_max=4,
                                   mix=SMALL_SUPERPAVE))

r = run_command(hmadem, "run", "sgc.toml", "-o", "run", "--threads", "1")
check(r.returncode == 0, f"the small SGC run ends with 0 (got {r.returncode}: {r.stderr[-400:]})")
r = run_command(hmadem, "voids", "run")
check(r.returncode == 0, f"hmadem voids on the run ends with 0 ({r.stderr[-300:]})")

curve_rows = []
with open("run/curve.csv") as f:
    header = f.readline().strip().split(",")
    for line in f:
        curve_rows.append(dict(zip(header, map(float, line.split(",")))))
# One reading per gyration the run has, 2 points below the virtual curve, and one beyond it.
last_gyration = max(row["cycle"] for row in curve_rows)
gmm_at = {int(row["cycle"]): row["gmm_pct"] for row in curve_rows}
lab_rows = [(n, min(99.0, gmm_at[n] - 2.0)) for n in sorted(gmm_at) if n >= 1]
with open("lab.csv", "w") as f:
    f.write("gyrations,gmm_pct\n")
    for n, g in lab_rows:
        f.write(f"{n},{g:.6f}\n")
    f.write(f"{int(last_gyration) + 50},97.0\n")

r = run_command(hmadem, "report", "run", "--lab", "lab.csv")
check(r.returncode == 0, f"report of the run ends with 0 ({r.stderr[-400:]})")
check(os.path.exists("run/report.html"), "the page goes to RUN/report.html by default")
page = open("run/report.html").read() if os.path.exists("run/report.html") else ""
for section in ["Run", "Results", "Compaction curve", "Against the laboratory curve", "Traces",
                "Quasi-static monitors", "Settle under gravity", "The specimen",
                "Air voids in layers and regions", "Settings", "Program"]:
    check(f">{section}</h" in page, f"the run page has the section '{section}'")
check("<script" not in page.lower(), "no script in the page")
check(not re.search(r"(src|href)\s*=", page), "no link to anything outside the page")
check(page.count("<svg") >= 8, f"curve, traces, monitors, sections and profiles drawn ({page.count('<svg')} svg)")
ids = re.findall(r'<clipPath id="([^"]+)"', page)
check(len(ids) == len(set(ids)) and len(ids) >= 5, f"every chart has its own clip path ({ids})")
for mark in ["N_ini = 2", "N_des = 3", "N_max = 4", "laboratory (lab.csv)"]:
    check(mark in page, f"the compaction curve shows '{mark}'")
check("Vertical section through the axis" in page and "Horizontal section at mid-height" in page,
      "both sections of the specimen are drawn")
# Each reading inside the curve is 2 points under the virtual value (unless capped at 99).
expected_rms = (sum((gmm_at[n] - g) ** 2 for n, g in lab_rows) / len(lab_rows)) ** 0.5
m = re.search(r"Root mean square difference ([0-9.]+) points of %Gmm over (\d+) of (\d+)", page)
check(m is not None, "the page states the rms difference to the laboratory curve")
if m:
    check(abs(float(m.group(1)) - expected_rms) < 0.01 * expected_rms + 1e-3,
          f"rms {m.group(1)} is the interpolated difference {expected_rms:.4f} (1 % tolerance)")
    check(int(m.group(2)) == len(lab_rows) and int(m.group(3)) == len(lab_rows) + 1,
          "the reading beyond the virtual curve is left out and counted")
with open("run/summary.json") as f:
    summary = json.load(f)
final = summary["final"]["gmm_pct"]
check(f"{final:.4g}" in page, f"the final %Gmm {final:.4g} of summary.json is printed")

# A second report replaces the first (it is the program's own); a user's file is refused.
r = run_command(hmadem, "report", "run")
check(r.returncode == 0, "a report replaces an earlier report")
write("mine.html", "<html>my notes</html>")
r = run_command(hmadem, "report", "run", "-o", "mine.html")
check(r.returncode == 2 and "mine.html" in r.stderr and "--force" in r.stderr,
      f"a user's file in the way: exit 2 naming it and --force ({r.returncode}, {r.stderr.strip()})")
check(open("mine.html").read() == "<html>my notes</html>", "the user's file is untouched")
write("bad_lab.csv", "gyrations,gmm_pct\n8,87.0\n20,101.5\n")
r = run_command(hmadem, "report", "run", "--lab", "bad_lab.csv", "-o", "bad.html")
check(r.returncode == 2 and "bad_lab.csv:3" in r.stderr and "gmm_pct" in r.stderr,
      f"a %Gmm above 100 is refused naming file, line and column ({r.stderr.strip()})")
check(not os.path.exists("bad.html"), "nothing is written on exit 2")
r = run_command(hmadem, "report", ".")
check(r.returncode == 2 and "summary.json" in r.stderr, "a folder hmadem did not write: exit 2")

# A voids folder and a fit folder.
r = run_command(hmadem, "voids", "--specimen", "run/specimen.csv", "--diameter-mm", "100",
                "--height-mm", str(summary["final"]["height_mm"]), "-o", "voids")
r = run_command(hmadem, "report", "voids", "-o", "voids.html")
check(r.returncode == 0 and "Air voids in horizontal layers" in open("voids.html").read(),
      "a voids folder gets its profiles")
r = run_command(hmadem, "fit-burgers", os.path.join(source, "examples/mastic/superpave-mastic-synthetic.csv"),
                "--temperature-C", "150", "--shift", "arrhenius", "-o", "fit")
if r.returncode == 0:
    r = run_command(hmadem, "report", "fit", "-o", "fit.html")
    fit_page = open("fit.html").read() if os.path.exists("fit.html") else ""
    check(r.returncode == 0 and "eta1_MPa_s" in fit_page and "<svg" in fit_page,
          "a fit folder gets its parameters and figure")
else:
    check(False, f"fit-burgers on the mastic example ran ({r.stderr[-300:]})")

# Headless Chromium (Debian's chromium): the page renders, is not blank, logs no console error.
browser = shutil.which("chromium") or shutil.which("chromium-browser")
check(browser is not None, "chromium is installed (scripts/setup installs it)")
if browser:
    url = "file://" + os.path.abspath("run/report.html")
    proc = subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu",
                           "--hide-scrollbars", "--enable-logging=stderr", "--v=0",
                           "--screenshot=" + os.path.abspath("shot.png"), "--window-size=1100,4000",
                           url], capture_output=True, text=True, timeout=180)
    check(proc.returncode == 0 and os.path.exists("shot.png"),
          f"chromium took a screenshot ({proc.returncode}, {proc.stderr[-300:]})")
    console = [line for line in proc.stderr.splitlines() if "CONSOLE" in line]
    check(not console, f"no console message from the page ({console[:3]})")
    if os.path.exists("shot.png"):
        import matplotlib.image
        pixels = matplotlib.image.imread("shot.png")
        grey = pixels[..., :3].mean(axis=2)
        dark = float((grey < 0.5).mean())
        check(grey.std() > 0.05 and 0.005 < dark < 0.6,
              f"the screenshot is not blank (std {grey.std():.3f}, dark share {dark:.3f})")
check.finish()
