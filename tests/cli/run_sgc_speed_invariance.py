"""Gyration-speed invariance of the gyratory compactor's numerics (issue 13, item 4): the same
specimen gyrated 50 times at 30 and at 60 rpm ends within 1 point of air voids when the mastic's
creep is slow against a gyration.

Why that condition: the program scales the mass to the gyration speed (the automatic mass scale
keeps the inertial number, so 60 rpm runs with a quarter of the mass scale and half the time
step) and every gyration's kinematics follow the speed. If none of that moves the result, a
rate-independent skeleton must compact by gyrations, not by seconds. The document's mastic at
150 °C (table 3.1, η1 = 1031 MPa·s) is not such a skeleton: through a mastic shell it creeps in
real time, and 100 gyrations of this specimen end 5.9 points apart (docs/validation/sgc.md,
"Gyration speed"). With η1 ten times larger the creep over one gyration is a tenth, and what is
left is the skeleton's response to the kinematics: measured 0.06 points apart at N = 50 (9.93 %
at 30 rpm, 9.99 % at 60 rpm), so a speed dependence brought in by the numerics would show here.

Specimen: superpave-19.toml at a 9.5 mm cut-off, 90 mm high (about 160 particles), a mastic
shell holding 0.57 of the mastic (the lab scenarios' film), seed 3; both runs side by side."""
import csv
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import Checks, copy_example_mix, film_sgc_scenario, write  # noqa: E402

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("run_sgc_speed_invariance")
copy_example_mix(source)
GYRATIONS = 50
# table 3.1 at 150 °C x 10: creep slow against a gyration (docstring)
scenario = write("sgc.toml", film_sgc_scenario(
    film='thickness_from = "mastic-shell"\nshell_fraction = 0.57', burgers="eta1_MPa_s = 10308.56",
    gyrations=GYRATIONS, n_ini=8, n_des=GYRATIONS, n_max=GYRATIONS, snapshot_gyrations=None))

runs = {}
for rpm in (30, 60):
    runs[rpm] = subprocess.Popen([hmadem, "run", scenario, "-o", f"rpm{rpm}", "--threads", "1",
                                  "--set", f"sgc.speed_rpm={rpm}"],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
voids = {}
for rpm, p in runs.items():
    stderr = p.communicate()[1]
    check(p.returncode == 0, f"{rpm} rpm: exit 0 ({p.returncode}: {stderr[-300:]})")
    with open(f"rpm{rpm}/curve.csv") as f:
        by_cycle = {float(r["cycle"]): float(r["air_voids_pct"]) for r in csv.DictReader(f)}
    voids[rpm] = by_cycle.get(float(GYRATIONS))
    check(voids[rpm] is not None, f"{rpm} rpm: curve.csv has gyration {GYRATIONS}")
    if voids[rpm] is not None and 0.0 in by_cycle:
        check(by_cycle[0.0] - voids[rpm] > 1.0,
              f"{rpm} rpm compacts ({by_cycle[0.0]:.2f} % -> {voids[rpm]:.2f} %)")

if None not in voids.values():
    gap = abs(voids[30] - voids[60])
    check(gap < 1.0, f"30 and 60 rpm end within 1 point at N = {GYRATIONS}: {voids[30]:.2f} % "
                     f"and {voids[60]:.2f} % ({gap:.2f})")
check.finish()
