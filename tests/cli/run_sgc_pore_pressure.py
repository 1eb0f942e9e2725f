"""`hmadem run` of a small gyratory compaction whose mastic fills its pores (issue 13, "nothing
stops the film at zero air voids"): the 160-particle specimen of run_sgc_speed_invariance with a
mastic shell (0.57 of the mastic) and a slippery film (friction 5.7°, η1 × 10), which without the
pore pressure passes G_mm in the first gyration (−5.1 % air voids at N = 1, −10.7 % at N = 50,
docs/validation/sgc.md). With `[mix] pore_pressure` (the default) the mastic's pressure carries the
platen once the eq. 4-1 air voids reach their floor (src/hmadem/mix/mastic_pores.hpp), so no row
goes below it by more than the mastic's own compression (600 kPa / 2 GPa of the mastic: about 0.02
points) and the servo's band: tolerance 0.1 point. Also: the curve's mastic_pressure_kPa column and
summary.json's mastic_pores, a floor of 3 %, the same run with the pressure off going negative
(the case tested), the film's slip compaction into the air voids (`slip_compaction_air_exponent`)
slower than without it, and bad values exiting 2 before any work."""
import csv
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import Checks, copy_example_mix, film_sgc_scenario, run_command, write  # noqa: E402

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("run_sgc_pore_pressure")
copy_example_mix(source)
scenario = write("sgc.toml", film_sgc_scenario(
    film='thickness_from = "mastic-shell"\nshell_fraction = 0.57',
    burgers="eta1_MPa_s = 10308.56\nfriction_angle_deg = 5.7",
    gyrations=6, n_ini=2, n_des=6, n_max=6, snapshot_gyrations=None))


def run(name, *sets):
    subprocess.run(["rm", "-rf", name])
    args = [a for s in sets for a in ("--set", s)]
    r = run_command(hmadem, "run", scenario, "-o", name, "--threads", "2", *args)
    check(r.returncode == 0, f"{name}: exit 0 (got {r.returncode}: {r.stderr[-1500:]})")
    rows = list(csv.DictReader(open(f"{name}/curve.csv"))) if r.returncode == 0 else []
    summary = json.load(open(f"{name}/summary.json")) if r.returncode == 0 else {}
    return rows, summary


TOLERANCE = 0.1  # points of air voids
for floor in (0.0, 3.0):
    name = f"floor-{floor:g}"
    rows, summary = run(name, f"mix.air_voids_floor_pct={floor}")
    voids = [float(r["air_voids_pct"]) for r in rows]
    check(len(rows) == 7, f"{name}: rows for gyrations 0-6 ({len(rows)})")
    check(voids and min(voids) >= floor - TOLERANCE,
          f"{name}: no row below the floor {floor} % by more than {TOLERANCE} ({voids})")
    check(voids and voids[-1] <= floor + 1.0,
          f"{name}: the slippery specimen does reach its floor ({voids[-1] if voids else None})")
    pressure = [float(r["mastic_pressure_kPa"]) for r in rows if "mastic_pressure_kPa" in r]
    check(len(pressure) == len(rows), f"{name}: curve.csv has mastic_pressure_kPa")
    check(pressure and pressure[-1] > 0.0 and max(pressure) < 1.1 * 600.0,
          f"{name}: the mastic carries part of the 600 kPa at the end, never more ({pressure})")
    total = [float(r["pressure_kPa"]) for r in rows[1:]]
    check(all(abs(p - 600.0) < 60.0 for p in total),
          f"{name}: the servo still holds the total pressure within 10 % ({total})")
    pores = summary.get("mastic_pores", {})
    check(pores.get("enabled") is True and pores.get("air_voids_floor_pct") == floor
          and pores.get("bulk_modulus_GPa") == 2.0 and pores.get("max_pressure_kPa", 0.0) > 0.0,
          f"{name}: summary.json mastic_pores ({pores})")
    log = open(f"{name}/log.txt").read() if os.path.isfile(f"{name}/log.txt") else ""
    check("pore pressure" in log, f"{name}: log.txt names the pore pressure")
    kinds = [k["kind"] for k in summary.get("warnings", {}).get("kinds", [])]
    check("impossible_density" not in kinds,
          f"{name}: at the floor the mastic's compression is no impossible density ({kinds})")

rows, summary = run("off", "mix.pore_pressure=false")
voids = [float(r["air_voids_pct"]) for r in rows]
check(voids and min(voids) < -1.0,
      f"without the pore pressure the same specimen passes G_mm (the case tested: {voids})")
check(summary.get("mastic_pores", {}).get("enabled") is False, "summary.json says it was off")
check("impossible_density" in [k["kind"] for k in summary.get("warnings", {}).get("kinds", [])],
      "without it, the impossible density is warned")

# The film's slip compaction flowing into the air voids (`slip_compaction_air_exponent` m): the
# platen hands the law the pores' air share φ < 1 each step, so the rate β·φ^m lies below β's
# alone. With the film's usual friction (26.6°) the specimen stays far from its floor in two
# gyrations: the air voids at N = 2 must order as β alone < β with m < no slip compaction.
usual = "contact.burgers.friction_angle_deg=26.565", "sgc.gyrations=2"
at2 = {}
for name, sets in (("no-slip", ()), ("slip", ("contact.film.slip_compaction=3",)),
                   ("slip-air", ("contact.film.slip_compaction=3",
                                 "contact.film.slip_compaction_air_exponent=2"))):
    rows, summary = run(name, *usual, *sets)
    at2[name] = float(rows[-1]["air_voids_pct"]) if len(rows) == 3 else None
    if name == "slip-air":
        film = summary.get("film", {})
        check(film.get("slip_compaction_air_exponent") == 2.0,
              f"summary.json film has the air exponent ({film})")
        log = open(f"{name}/log.txt").read() if os.path.isfile(f"{name}/log.txt") else ""
        check("pore air share" in log, "log.txt names the film's outflow into the air voids")
check(None not in at2.values() and at2["slip"] < at2["slip-air"] < at2["no-slip"],
      f"air voids at N = 2: slip compaction < with the air exponent < none ({at2})")


def expect2(setting, key, *more):
    subprocess.run(["rm", "-rf", "bad"])
    args = [a for s in (setting, *more) for a in ("--set", s)]
    r = run_command(hmadem, "run", scenario, "-o", "bad", *args)
    check(r.returncode == 2, f"{setting}: exit 2 (got {r.returncode})")
    check(key in r.stderr, f"{setting}: the message names {key} ({r.stderr.strip()[:300]})")
    check(not os.path.exists("bad/curve.csv"), f"{setting}: nothing written")


expect2("mix.mastic_bulk_modulus_GPa=0", "mix.mastic_bulk_modulus_GPa")
expect2("mix.air_voids_floor_pct=40", "mix.air_voids_floor_pct")
expect2("mix.air_voids_floor_pct=-1", "mix.air_voids_floor_pct")
AIR = "contact.film.slip_compaction_air_exponent"
expect2(f"{AIR}=2", AIR)  # without a slip compaction
expect2(f"{AIR}=2", AIR, "contact.film.slip_compaction=1", "mix.pore_pressure=false")  # no pores
expect2(f"{AIR}=0", AIR, "contact.film.slip_compaction=1")
check.finish()
