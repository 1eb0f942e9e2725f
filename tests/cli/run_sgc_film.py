"""`hmadem run` of a small gyratory compaction with the mastic film (issue 13): a 100 mm mold with
the Superpave 19 mix cut at 9.5 mm, 90 mm high (about 160 particles), the coated-stone contact with its
defaults from the mix, 2 gyrations. Checks that the film's thickness is the mix's binder film
(surface-area method, recomputed here from the mix file), that log.txt and summary.json say so,
that the stones overlap no more than the stone core's elastic give allows, and that bad film
values exit with code 2 before any work. The binder film does not hold these stones apart
(docs/validation/sgc.md): the preload packs them past G_mm, where the mastic's pore pressure would
carry the platen before the stones bear; the stone core's give is what is tested here, so the
pressure is off (`[mix] pore_pressure = false`; run_sgc_pore_pressure tests it)."""
import json
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import Checks, copy_example_mix, film_sgc_scenario, run_command, write  # noqa: E402

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("run_sgc_film")

with open(copy_example_mix(source)) as f:
    mix = f.read()

# The binder film of the mix by the surface-area method (../shared/reference/film-thickness.md):
# no G_mm in the file, so no absorption and P_be = P_b.
sieves = [float(x) for x in re.search(r"sieves_mm\s*=\s*\[([^\]]*)\]", mix).group(1).split(",")]
passing = [float(x) for x in re.search(r"passing_pct\s*=\s*\[([^\]]*)\]", mix).group(1).split(",")]
pb = float(re.search(r"binder_content_pct\s*=\s*([0-9.]+)", mix).group(1))
factors = {4.75: 0.41, 2.36: 0.82, 1.18: 1.64, 0.6: 2.87, 0.3: 6.14, 0.15: 12.29, 0.075: 32.77}
area = 0.41 + sum(factors[s] * p / 100.0 for s, p in zip(sieves, passing) if s in factors)
check(all(s in sieves for s in factors), "the example mix has every surface-area sieve")
binder_film_um = 1000.0 * pb / ((100.0 - pb) * 1.03 * area)


scenario = write("sgc.toml", film_sgc_scenario(mix="pore_pressure = false"))
subprocess.run(["rm", "-rf", "out"])
r = run_command(hmadem, "run", scenario, "-o", "out", "--threads", "2")
check(r.returncode == 0, f"run exits 0 (got {r.returncode}: {r.stderr[-2000:]})")
summary = json.load(open("out/summary.json")) if os.path.isfile("out/summary.json") else {}
film = summary.get("film", {})
check(film.get("enabled") is True, f"summary.json film.enabled ({film})")
check(math.isclose(film.get("thickness_um", 0.0), binder_film_um, rel_tol=1e-9),
      f"film thickness {film.get('thickness_um')} µm is the mix's binder film {binder_film_um:.6g}")
check("binder film" in film.get("thickness_source", ""), f"thickness source ({film})")
check(film.get("residual_um") == 0.0, f"no residual film under a binder film ({film})")
check(film.get("core_youngs_modulus_GPa") == 0.3, f"default stone core 0.3 GPa ({film})")
log = open("out/log.txt").read() if os.path.isfile("out/log.txt") else ""
check("contact: mastic film" in log, "log.txt names the film")
overlap = summary.get("overlap", {})
for key in ("pair_contacts", "mean_pct_of_radii_sum", "max_pct_of_radii_sum", "stones_bearing_pct"):
    check(key in overlap, f"summary.json overlap.{key}")
# 600 kPa through a few contacts per stone on 9.5–25 mm stones: hundreds of newtons against
# K_c = 1 GPa × D, tens of micrometres, 0.1 % of R_a + R_b; the unlimited creep of the bare law
# reached 6–8 % on average and 47–49 % at most (docs/validation/sgc.md). Bounds: mean 0.5 %,
# max 3 %, the gyration's dynamics included.
check(overlap.get("pair_contacts", 0) > 50, f"the specimen has contacts ({overlap})")
check(overlap.get("mean_pct_of_radii_sum", 100.0) < 0.5, f"mean stone overlap < 0.5 % ({overlap})")
check(overlap.get("max_pct_of_radii_sum", 100.0) < 3.0, f"max stone overlap < 3 % ({overlap})")


def expect2(film_lines, what, key):
    path = write("bad.toml", film_sgc_scenario(film=film_lines))
    subprocess.run(["rm", "-rf", "bad"])
    r = run_command(hmadem, "run", path, "-o", "bad")
    check(r.returncode == 2, f"{what}: exit 2 (got {r.returncode})")
    check(key in r.stderr, f"{what}: the message names {key} ({r.stderr.strip()[:300]})")
    check(not os.path.exists("bad/curve.csv"), f"{what}: nothing written")


expect2("thickness_um = 10.0\nresidual_um = 10.0", "residual as thick as the film",
        "contact.film.residual_um")
expect2("thickness_um = -1.0", "negative film", "contact.film.thickness_um")
expect2('thickness_from = "mastic-shel"', "a typo in thickness_from", "mastic-shell")
expect2("[contact.core]\nyoungs_modulus_GPa = 0.0", "a core without stiffness",
        "contact.core.youngs_modulus_GPa")
linear = film_sgc_scenario(law="linear").replace("[contact.burgers]\n", "")
r = run_command(hmadem, "run", write("linear.toml", linear), "-o", "bad-linear")
check(r.returncode == 2 and "contact.law" in r.stderr, f"film with the linear law: exit 2 ({r.stderr[:200]})")
check.finish()
