"""The first hour of a new user (issue 15): what the program says when something is wrong.
A settle whose mix is cut so coarse that eq. 4-1 gives negative air voids warns on the console
once, in log.txt every time and in summary.json with a count and the key to change, exits 0, and
exits 1 with --strict; `hmadem voids` explains its undefined HI and names the files it writes;
the plan is told before the work; bad input names the key (a mold narrower than the aggregate, a
unit in a --set value, N_ini above N_des, a binder content as a fraction); a plant mix whose
largest sieve passes 99.8 % and one with G_se but no G_sb are accepted with notes, the mix report
gives the M 323 nominal size; verify-contact --force without a value points at --overwrite."""
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import Checks, run_command, write  # noqa: E402

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("first_hour")


def run(*args):
    return run_command(hmadem, *args)


with open(os.path.join(source, "examples/mixes/superpave-19.toml")) as f:
    mix = f.read()
write("superpave-19.toml", mix)
# The scenario cuts the mix at 9.5 mm: eq. 4-1 then adds 2.1 volumes of fine aggregate and 0.4 of
# binder to each volume of particles, and any packing denser than 0.28 is "denser than G_mm". A
# 40 mm specimen: ~60 particles.
SETTLE = """
[scenario]
protocol = "settle"
seed = 5
[mold]
diameter_mm = 100.0
height_mm = 150.0
[mix]
file = "superpave-19.toml"
cutoff_mm = 9.5
specimen_height_mm = 40.0
[contact]
normal_stiffness_N_per_m = 2.0e4
[settle]
max_time_s = 0.3
min_time_s = 0.1
kinetic_energy_ratio = 1e-6
[output]
record_interval_s = 0.02
"""
scenario = write("settle.toml", SETTLE)

r = run("run", scenario, "-o", "out", "--threads", "1")
check(r.returncode == 0, f"a run with warnings exits 0 without --strict (got {r.returncode}: {r.stderr[-1500:]})")
check(r.stderr.count("warning: impossible density") == 1,
      f"the first impossible density is echoed once:\n{r.stderr[-3000:]}")
check("[change mix.cutoff_mm]" in r.stderr, "the console warning names the key to change")
check("warnings: " in r.stderr and "impossible_density x" in r.stderr,
      "the run ends with the one-line summary of its warnings")
check("plan: " in r.stderr and "particles; settle at most" in r.stderr,
      "the plan is told before the work")
summary = json.load(open("out/summary.json"))
warnings = summary.get("warnings", {})
kinds = warnings.get("kinds", [])
check(warnings.get("count", 0) >= 2, f"summary.json counts the warnings ({warnings})")
check(kinds and kinds[0]["kind"] == "impossible_density" and kinds[0]["key"] == "mix.cutoff_mm",
      f"summary.json names the kind and the key ({kinds})")
check(summary["final"]["air_voids_pct"] < 0, "the final air voids are negative (the case tested)")
check(isinstance(summary["final"]["cycle"], int), "final.cycle is an integer")
log = open("out/log.txt").read()
check(log.count("  warning: ") == warnings.get("count"), "every warning is in log.txt")
check(log.count("warning: impossible density") == kinds[0]["count"] if kinds else False,
      "every impossible density is in log.txt")
check("(protocol settle, seed 5, 1 thread)" in log, "'1 thread', not '1 threads'")

r = run("run", scenario, "-o", "strict", "--strict")
check(r.returncode == 1, f"--strict exits 1 on an impossible density (got {r.returncode})")
check(os.path.isfile("strict/summary.json"), "--strict still writes summary.json")

r = run("voids", "out")
check(r.returncode == 0, f"voids on the run folder (got {r.returncode}: {r.stderr})")
check("nan" not in r.stdout, f"voids prints no bare nan:\n{r.stdout}")
check("note: HI vertical undefined" in r.stdout and "denser than G_mm" in r.stdout,
      f"voids explains the undefined HI:\n{r.stdout}")
check(all(f"out/voids.{ext}" in r.stdout for ext in ["json", "csv", "svg"]),
      "voids names every file it writes")
check(len(json.load(open("out/voids.json")).get("notes", [])) == 2, "voids.json has the notes")

# Bad input: exit 2 before any work, naming the key.
r = run("run", scenario, "-o", "narrow", "--set", "mold.diameter_mm=20")
check(r.returncode == 2 and "'mold.diameter_mm'" in r.stderr and "25 mm" in r.stderr,
      f"a mold narrower than the aggregate is bad input ({r.returncode}: {r.stderr})")
check(not os.path.exists("narrow"), "nothing written for bad input")
r = run("run", scenario, "-o", "unit", "--set", "mold.diameter_mm=150mm")
check(r.returncode == 2 and "the unit belongs in the key name" in r.stderr and "write 150" in r.stderr,
      f"a unit in the value says where it goes ({r.stderr})")
SGC = SETTLE.replace('protocol = "settle"', 'protocol = "sgc"') + "[sgc]\nn_des = 2\nn_max = 3\n"
sgc = write("sgc.toml", SGC)
r = run("run", sgc, "-o", "pair", "--set", "sgc.n_ini=30")
check(r.returncode == 2 and "'sgc.n_ini'" in r.stderr and "n_ini 30 must not exceed n_des 2" in r.stderr,
      f"N_ini above N_des names the pair ({r.stderr})")

# The small gyratory example reads (every key up to [sgc]) without running: its n_des is 8.
r = run("run", os.path.join(source, "examples/sgc-small.toml"), "-o", "small", "--set", "sgc.n_ini=11")
check(r.returncode == 2 and "n_ini 11 must not exceed n_des 8" in r.stderr,
      f"examples/sgc-small.toml reads up to its [sgc] table ({r.stderr})")

# Mix files as laboratories have them.
plant = mix.replace("passing_pct = [100.0, 95.0", "passing_pct = [99.8, 95.0")
r = run("mix", write("plant.toml", plant))
check(r.returncode == 0, f"a largest sieve passing 99.8 % is accepted ({r.stderr})")
check("Note: the largest sieve, 25 mm, passes 99.8 %" in r.stdout, "and the report says so")
check("nominal maximum aggregate size 19 mm (Bailey NMPS 19 mm)" in r.stdout, "M 323 nominal size")
check("VMA" in r.stdout and "dust proportion" in r.stdout, "M 323 criteria")
r = run("mix", write("fraction.toml", mix.replace("binder_content_pct = 5.1", "binder_content_pct = 0.051")))
check(r.returncode == 2 and "binder_content_pct" in r.stderr and "write 5.1" in r.stderr,
      f"a binder content as a fraction points at binder_content_pct ({r.stderr})")
r = run("mix", write("gse.toml", mix.replace("gsb = 2.65", "gse = 2.70")), "--json")
report = json.loads(r.stdout) if r.returncode == 0 else {}
check(r.returncode == 0, f"G_se without G_sb is accepted ({r.stderr})")
check(report.get("design", {}).get("gsb") is None and report.get("superpave", {}).get("vma_pct") is None,
      "VMA is not computed without G_sb")
check(any("G_sb not given" in n for n in report.get("notes", [])), "a note says what is assumed")
spec = report.get("specimen", {})
check(spec.get("air_voids_requested_pct") == 4.0 and "whole particles" in spec.get("air_voids_note", ""),
      "the specimen's air voids are explained against the requested ones")

r = run("verify-contact", "--test", "creep", "--Km", "1e4", "--Cm", "1e2", "--Kk", "1e4", "--Ck", "1e2",
        "--force", "-o", "vc")
check(r.returncode == 2 and "--overwrite" in r.stderr and "newtons" in r.stderr,
      f"--force without a value says what it is and points at --overwrite ({r.stderr})")
check.finish()
