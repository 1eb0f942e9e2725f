"""What the command-line tests (tests/cli/*.py) share: a counter of named checks that reports the
failed ones and sets the exit code, writing an input file, and running a command."""
import subprocess
import sys


class Checks:
    """`check(condition, what)` counts a check and prints FAIL: what when it does not hold;
    `check.finish()` prints the tally and exits 1 if any failed."""

    def __init__(self, name):
        self.name = name
        self.count = 0
        self.failures = []

    def __call__(self, condition, what):
        self.count += 1
        if not condition:
            self.failures.append(what)
            print("FAIL:", what)

    def finish(self):
        print(f"{self.name}: {self.count - len(self.failures)} of {self.count} checks passed")
        sys.exit(1 if self.failures else 0)


def write(name, text):
    with open(name, "w") as f:
        f.write(text)
    return name


# How much slower than a release build the program under test runs: scripts/test --sanitize sets
# HMADEM_TEST_TIME_FACTOR for its ASan build; the tests' own waiting limits are multiplied by it.
TIME_FACTOR = float(__import__("os").environ.get("HMADEM_TEST_TIME_FACTOR", "1"))


def folder_state(folder):
    """{path relative to `folder`: SHA-256 of its bytes} of every file under `folder`: compare two
    calls to see that nothing in it was written, changed or removed."""
    import hashlib
    import os
    state = {}
    for dirpath, _, files in os.walk(folder):
        for name in files:
            path = os.path.join(dirpath, name)
            with open(path, "rb") as f:
                state[os.path.relpath(path, folder)] = hashlib.sha256(f.read()).hexdigest()
    return state


def run_command(*args, env=None, timeout=600):
    """Runs a command to its end; `timeout` seconds (times TIME_FACTOR) at most."""
    return subprocess.run([*args], capture_output=True, text=True, timeout=timeout * TIME_FACTOR,
                          env=env)


def copy_example_mix(source, name="superpave-19", path="mix.toml"):
    """examples/mixes/<name>.toml copied unchanged to `path`, for a scenario's `[mix] file`. The
    tests vary a mix the way a study does, with the scenario's override keys (`mix_overrides`:
    `[mix] cutoff_mm` and `specimen_height_mm`, the keys `--set` sets; docs/formats/scenario.md),
    never by editing its text; the scenario's mold sets the specimen's diameter."""
    import os
    import shutil
    shutil.copy(os.path.join(source, "examples/mixes", name + ".toml"), path)
    return path


def mix_overrides(cutoff_mm, specimen_height_mm=None):
    """The `[mix]` lines that cut the scenario's mix at `cutoff_mm` and, when given, make its
    specimen `specimen_height_mm` high at the file's design air voids (which sets its mass)."""
    height = "" if specimen_height_mm is None else f"specimen_height_mm = {specimen_height_mm:g}\n"
    return f"cutoff_mm = {cutoff_mm:g}\n{height}"


# superpave-19.toml cut at 9.5 mm, 60 mm high: the small gyratory specimens of the command-line and
# Python tests (about a hundred particles in a 100 mm mold).
SMALL_SUPERPAVE = mix_overrides(9.5, 60.0)


GAP_GRADED_MIX = """
name = "gap-graded test mix"
binder_content_pct = 5.0
gsb = 2.65
gb = 1.03
cutoff_mm = 9.5
[gradation]
sieves_mm   = [25.0, 19.0, 12.5, 9.5, 4.75, 2.36, 0.6, 0.075]
passing_pct = [100.0, 92.0, 45.0, 10.0, 8.0, 7.0, 5.0, 3.0]
[specimen]
shape = "cylinder"
diameter_mm = 100.0
height_mm = 30.0
air_voids_pct = 4.0
"""
"""A 19 mm mix with 10 % passing its 9.5 mm cut-off (G_sb 2.65, G_b 1.03, 5.0 % binder), so that
eq. 4-1's ratios stay small: 169 particles in a 100 mm mold, 30 mm high. For the design and
calibrate tests, which need believable volumetrics from a few seconds of run."""


def small_settle_scenario(kinetic_energy_ratio, record_interval_s, snapshot_interval_s):
    """The text of a short settle: 300 spheres of 6-10 mm poured into an 80 mm mold, linear
    contacts, at most 0.4 s."""
    return f"""
[scenario]
protocol = "settle"
seed = 3
[mold]
diameter_mm = 80.0
height_mm = 200.0
[particles]
count = 300
diameter_min_mm = 6.0
diameter_max_mm = 10.0
[contact]
normal_stiffness_N_per_m = 2.0e4
[settle]
max_time_s = 0.4
min_time_s = 0.1
kinetic_energy_ratio = {kinetic_energy_ratio:g}
[output]
record_interval_s = {record_interval_s:g}
snapshot_interval_s = {snapshot_interval_s:g}
"""


def _short_sgc(settle_s, gyrations, n_ini, n_des, n_max, inertial_number):
    """The [settle] (at most `settle_s`, mass scale 25) and [sgc] tables of a short gyratory run."""
    return f"""[settle]
max_time_s = {settle_s:g}
min_time_s = 0.05
kinetic_energy_ratio = 1e-4
mass_scale = 25.0
[sgc]
gyrations = {gyrations}
n_ini = {n_ini}
n_des = {n_des}
n_max = {n_max}
target_inertial_number = {inertial_number:g}"""


def small_sgc_scenario(seed, gyrations, n_ini, n_des, n_max, snapshot_gyrations=None, mix=""):
    """The text of a short gyratory run on the mix in mix.toml: a 100 mm mold, Burgers contacts
    without the film, a half-second settle at mass scale 25, `gyrations` gyrations; `mix` lines go
    under [mix] (SMALL_SUPERPAVE for a copy of superpave-19.toml)."""
    snapshots = f"snapshot_gyrations = {list(snapshot_gyrations)}\n" if snapshot_gyrations else ""
    return f"""
[scenario]
protocol = "sgc"
seed = {seed}
[mold]
diameter_mm = 100.0
height_mm = 150.0
[mix]
file = "mix.toml"
{mix}[contact]
law = "burgers"
{_short_sgc(0.5, gyrations, n_ini, n_des, n_max, 2e-2)}
{snapshots}[output]
record_interval_s = 0.05
"""


def film_sgc_scenario(film="", burgers="", gyrations=2, n_ini=1, n_des=2, n_max=2,
                      snapshot_gyrations=(0, 2), law="burgers", mix=""):
    """The text of a short gyratory run with the mastic film on a copy of superpave-19.toml in
    mix.toml (`copy_example_mix`), cut at 9.5 mm, 90 mm high: about 160 particles; a 100 mm mold,
    seed 3, a 0.4 s settle at mass scale 25, I = 1e-2. `film` and `burgers` are lines put under
    [contact.film] and [contact.burgers], `mix` lines under [mix]."""
    snapshots = f"snapshot_gyrations = {list(snapshot_gyrations)}\n" if snapshot_gyrations else ""
    return f"""
[scenario]
protocol = "sgc"
seed = 3
[mold]
diameter_mm = 100.0
height_mm = 250.0
[mix]
file = "mix.toml"
{mix_overrides(9.5, 90.0)}{mix}
[contact]
law = "{law}"
[contact.burgers]
{burgers}
[contact.film]
{film}
{_short_sgc(0.4, gyrations, n_ini, n_des, n_max, 1e-2)}
{snapshots}"""


def write_study_base(source, replacements=()):
    """The chapter 7 study base (examples/study-base-sgc.toml and its ca-0.7 mix) for a study test,
    in the working folder as base.toml and mixes/ca-0.7.toml, with `replacements` (old, new) made
    in the scenario's text. The study's mechanics are under test, not the contact physics: the
    film is turned off (the bare Burgers law's time step is 7x longer than the film's stone core
    allows; tests/cli/run_sgc_film.py tests the film)."""
    import os
    import shutil
    os.makedirs("mixes", exist_ok=True)
    shutil.copy(os.path.join(source, "examples/mixes/ca-0.7.toml"), "mixes/ca-0.7.toml")
    with open(os.path.join(source, "examples/study-base-sgc.toml")) as f:
        base = f.read()
    for old, new in [*replacements, ("[contact.film]\n", "[contact.film]\nenabled = false\n")]:
        if old not in base:
            raise ValueError(f"study base has no {old!r}")
        base = base.replace(old, new)
    return write("base.toml", base)


def write_study_plan(replicates, seed):
    """plan.toml for the study CLI tests: a 2 x 2 grid of mold diameter and specimen height on
    write_study_base's base.toml, cut at 9.5 mm, each specimen taken at 38 % skeleton air voids."""
    return write("plan.toml", f"""
[study]
base = "base.toml"
replicates = {replicates}
seed = {seed}
set = ["mix.cutoff_mm=9.5", "mold.height_mm=250"]
air_voids = "skeleton"
target_air_voids_pct = 38.0

[factors.diameter_mm]
key = "mold.diameter_mm"

[factors.height_mm]
key = "mix.specimen_height_mm"

[grid]
diameter_mm = [100, 125]
height_mm = [60, 80]
""")


# The output contract of a run folder (DESIGN.md "Interfaces", docs/formats/outputs.md): the files
# every run writes, the columns every curve.csv has and the keys every summary.json has.
RUN_FILES = ["curve.csv", "summary.json", "specimen.csv", "log.txt", "snapshots/index.csv"]
CURVE_COLUMNS = ["time_s", "step", "cycle", "height_mm", "air_voids_pct", "gmm_pct", "pressure_kPa",
                 "kinetic_energy_J"]
SUMMARY_KEYS = ["protocol", "particles", "steps", "wall_seconds", "particle_steps_per_second",
                "final", "specimen"]
FINAL_KEYS = ["height_mm", "air_voids_pct", "gmm_pct", "cycle"]


def check_run_folder(check, folder, files=(), columns=(), keys=()):
    """Checks that `folder` holds the run folder contract, plus the protocol's own `files`,
    curve.csv `columns` and summary.json `keys`; returns curve.csv's rows (dicts) and summary.json
    (both empty where missing)."""
    import csv
    import json
    import os
    for name in [*RUN_FILES, *files]:
        check(os.path.isfile(os.path.join(folder, name)), f"{name} written")
    rows = []
    if os.path.isfile(os.path.join(folder, "curve.csv")):
        with open(os.path.join(folder, "curve.csv")) as f:
            rows = list(csv.DictReader(f))
    for column in [*CURVE_COLUMNS, *columns]:
        check(column in (rows[0] if rows else {}), f"curve.csv has {column}")
    path = os.path.join(folder, "summary.json")
    summary = json.load(open(path)) if os.path.isfile(path) else {}
    for key in [*SUMMARY_KEYS, *keys]:
        check(key in summary, f"summary.json has {key}")
    for key in FINAL_KEYS:
        check(key in summary.get("final", {}), f"summary.final has {key}")
    return rows, summary


def check_refused(check, hmadem, cases, prefix="bad"):
    """Runs `hmadem run` on each (scenario text, words) of `cases` and checks that it is refused
    before any work: exit code 2, a message that has every one of `words` (the key, the expected
    range), and no output folder."""
    import os
    for k, (text, words) in enumerate(cases):
        name = write(f"{prefix}{k}.toml", text)
        r = run_command(hmadem, "run", name, "-o", f"{prefix}{k}")
        message = r.stderr.strip()[-300:]
        check(r.returncode == 2, f"{prefix} case {k}: exit 2 (got {r.returncode}: {message})")
        for word in words:
            check(word in r.stderr, f"{prefix} case {k}: message mentions '{word}': {message}")
        check(not os.path.exists(f"{prefix}{k}"), f"{prefix} case {k}: nothing written")
