"""The commands that run many specimens (`hmadem study`, `hmadem design`, `hmadem calibrate`) and
`hmadem verify-contact`, from Python, and the folders they write (issue 19).

These commands start one child `hmadem run` per specimen, so they are run through the `hmadem`
executable itself: the one named by the environment variable HMADEM_BIN, else the build's
(build/<preset>/app/hmadem beside this package's build/<preset>/python), else `hmadem` on PATH.
Exit code 2 (bad input, before any run) raises hmadem.InputError with the command's message
(file, key and range; `.key` and `.expected` read back from it); any other non-zero exit raises
hmadem.RunFailed with the message and the folder as it was left. Results are read from the files
the commands write, by the module's C++ readers."""
import os
import re
import shutil
import subprocess
import sys

from . import _core
from . import InputError, Run, RunFailed, Study, _toml_value, read_csv, read_json

__all__ = ["hmadem_executable", "study", "design", "open_design", "Design", "calibrate",
           "open_calibration", "Calibration", "verify_contact", "open_verify_contact",
           "ContactVerification", "read_csv_table", "specimen_voids"]


def hmadem_executable():
    """The `hmadem` program the commands run: $HMADEM_BIN, else the build's app/hmadem, else
    `hmadem` on PATH."""
    override = os.environ.get("HMADEM_BIN")
    if override:
        if not (os.path.isfile(override) and os.access(override, os.X_OK)):
            raise FileNotFoundError(f"HMADEM_BIN={override}: not an executable file")
        return override
    package = os.path.dirname(os.path.abspath(__file__))
    built = os.path.normpath(os.path.join(package, "..", "..", "app", "hmadem"))
    if os.path.isfile(built) and os.access(built, os.X_OK):
        return built
    found = shutil.which("hmadem")
    if found:
        return found
    raise FileNotFoundError(f"no hmadem executable: not at {built} nor on PATH; set HMADEM_BIN to "
                            "the program (build/<preset>/app/hmadem)")


def read_csv_table(path):
    """A CSV file of words and numbers (design.csv, calibration.csv) as a dict of columns by the
    C++ reader: numeric columns as numpy arrays (NaN where a cell is empty: unknown), the others
    as lists of strings."""
    return _core.read_csv_table(os.fspath(path))


def _error(message, file="", key="", line=None, expected=""):
    """An hmadem.InputError with the attributes the C++'s carry."""
    error = InputError(message)
    error.file, error.key, error.line, error.expected = file, key, line, expected
    return error


_WHERE_KEY = re.compile(r"(?:(.*?)(?::(\d+))?: )?'([^']+)': ")  # [FILE[:LINE]: ]'KEY': problem
_WHERE = re.compile(r"([^ ']+?)(?::(\d+))?: ")  # FILE[:LINE]: problem, FILE without spaces
_EXPECTED = re.compile(r" \(expected (.*)\)$", re.S)


def _input_error(message):
    """hmadem.InputError of a command's exit-2 message, with the file, line, key and expected
    range read back from it as InputError formats them: [FILE[:LINE]: ]['KEY': ]problem[ (expected
    RANGE)]; FILE may be an option such as --set, and without a KEY it is read only when it has
    no spaces."""
    where = _WHERE_KEY.match(message) or _WHERE.match(message)
    expected = _EXPECTED.search(message)
    return _error(message, file=(where.group(1) or "") if where else "",
                  key=where.group(3) if where and where.re is _WHERE_KEY else "",
                  line=int(where.group(2)) if where and where.group(2) else None,
                  expected=expected.group(1) if expected else "")


def _message(stderr):
    """The command's error line(s) without their `hmadem: error: ` prefix; without one (a command
    line CLI11 refused, an internal failure), whatever it wrote but CLI11's --help hint."""
    prefix = "hmadem: error: "
    errors = [ln[len(prefix):] for ln in stderr.splitlines() if ln.startswith(prefix)]
    return "\n".join(errors or [ln for ln in stderr.splitlines() if ln.strip() and
                                 ln.strip() != "Run with --help for more information."])


def _run_command(arguments, opener, directory):
    """Runs `hmadem ARGUMENTS...` (its progress on this process's stdout) and returns
    opener(directory); exit 2 raises InputError, another failure RunFailed."""
    command = [hmadem_executable(), *arguments]
    sys.stdout.flush()
    done = subprocess.run(command, stdout=None, stderr=subprocess.PIPE, text=True)
    if done.returncode == 0 and done.stderr:
        sys.stderr.write(done.stderr)  # its warnings; a failure's message is the exception's
    if done.returncode == 2:
        raise _input_error(_message(done.stderr) or f"{command[1]}: bad input (exit code 2)")
    if done.returncode != 0:
        try:
            left = opener(directory)
        except (InputError, OSError):
            left = None
        message = _message(done.stderr) or f"see {directory}/logs"
        raise RunFailed(done.returncode, left,
                        f"hmadem {command[1]} ended with exit code {done.returncode}: {message}")
    return opener(directory)


def _number(value):
    return repr(float(value))


def _common(out, set, jobs, resume, force):
    arguments = ["-o", os.fspath(out), "--jobs", str(int(jobs))]
    arguments += [a for key, value in (set or {}).items()
                  for a in ("--set", f"{key}={_toml_value(value)}")]
    return arguments + (["--resume"] if resume else []) + (["--force"] if force else [])


def study(plan, out, jobs=1, resume=False, force=False):
    """`hmadem study PLAN -o OUT --jobs N [--resume] [--force]`: runs the plan's specimens and
    returns the Study of the folder (open_study)."""
    arguments = ["study", os.fspath(plan)] + _common(out, None, jobs, resume, force)
    return _run_command(arguments, Study, os.fspath(out))


class Design:
    """A folder written by `hmadem design`: design.json's `rows` (list of dicts, by binder
    content), `design_binder_pct` (None when the target is not bracketed), `design_point`,
    `criteria`, `failed_binder_pct`; `table` is design.csv by column (numpy arrays, NaN for
    unknown); `json` the whole of design.json; `specimen(binder_pct)` the Run of one row."""

    def __init__(self, directory):
        self.directory = os.fspath(directory)
        path = os.path.join(self.directory, "design.json")
        if not os.path.isfile(path):
            raise _error(f"{self.directory}: not a design folder (no design.json)", file=path)
        self.json = read_json(path)
        self.rows = self.json["rows"]
        self.design_binder_pct = self.json["design_binder_pct"]
        self.design_point = self.json["design_point"]
        self.criteria = self.json["criteria"]
        self.failed_binder_pct = self.json["failed_binder_pct"]
        self.table = read_csv_table(os.path.join(self.directory, "design.csv"))
        self.svg = os.path.join(self.directory, "design.svg")

    def specimen(self, binder_pct):
        for row in self.rows:
            if row["binder_pct"] == binder_pct:
                return Run(os.path.join(self.directory, row["specimen"]))
        raise KeyError(f"{self.directory}: no finished specimen at {binder_pct} % binder")

    def __repr__(self):
        return f"Design({self.directory!r}, design_binder_pct={self.design_binder_pct!r})"


def open_design(directory):
    """A finished folder of `hmadem design`."""
    return Design(directory)


def design(mix, scenario, binder_pct, out, n_design=None, target_air_voids_pct=None, set=None,
           jobs=1, resume=False, force=False):
    """`hmadem design MIX --scenario SCENARIO --binder-pct P1,P2,... -o OUT [--n-design N]
    [--target-air-voids-pct V] [--set key=value ...] --jobs N`: one virtual SGC specimen per trial
    binder content; returns the Design of the folder."""
    contents = [binder_pct] if isinstance(binder_pct, (int, float)) else list(binder_pct)
    arguments = ["design", os.fspath(mix), "--scenario", os.fspath(scenario), "--binder-pct",
                 ",".join(_number(p) for p in contents)]
    if n_design is not None:
        arguments += ["--n-design", str(int(n_design))]
    if target_air_voids_pct is not None:
        arguments += ["--target-air-voids-pct", _number(target_air_voids_pct)]
    arguments += _common(out, set, jobs, resume, force)
    return _run_command(arguments, Design, os.fspath(out))


class Calibration:
    """A folder written by `hmadem calibrate`: calibration.json's `parameters` {key: value},
    `uncertainty` {key: standard error or None}, `rms_gmm_pct` (of the run at `parameters`),
    `runs` (list of dicts), `verification_run` (that run; `json["chosen"]` says whether it is the
    surrogate's minimum or the search's best run); `table` is calibration.csv by column (name as
    strings, round, one array per key, rms_gmm_pct with NaN for a failed run); `calibrated_toml`
    the path of the calibrated scenario; `json` the whole of calibration.json."""

    def __init__(self, directory):
        self.directory = os.fspath(directory)
        path = os.path.join(self.directory, "calibration.json")
        if not os.path.isfile(path):
            raise _error(f"{self.directory}: not a calibration folder (no calibration.json)",
                         file=path)
        self.json = read_json(path)
        self.parameters = self.json["parameters"]
        self.uncertainty = self.json["uncertainty"]
        self.rms_gmm_pct = self.json["rms_gmm_pct"]
        self.runs = self.json["runs"]
        self.verification_run = self.json["verification_run"]
        self.table = read_csv_table(os.path.join(self.directory, "calibration.csv"))
        self.calibrated_toml = os.path.join(self.directory, "calibrated.toml")
        self.svg = os.path.join(self.directory, "calibration.svg")

    def run(self, name):
        """The Run of one run of the search (r1-01, ..., final)."""
        for entry in self.runs:
            if entry["name"] == name:
                return Run(os.path.join(self.directory, entry["specimen"]))
        raise KeyError(f"{self.directory}: no run named {name!r}")

    def __repr__(self):
        return f"Calibration({self.directory!r}, parameters={self.parameters!r})"


def open_calibration(directory):
    """A finished folder of `hmadem calibrate`."""
    return Calibration(directory)


def calibrate(scenario, lab, parameters, out, set=None, rounds=3, jobs=1, resume=False,
              force=False):
    """`hmadem calibrate SCENARIO --lab LAB.csv --parameter KEY=LO:HI ... --rounds R -o OUT`:
    `parameters` maps 1 to 3 scenario keys to their search range (lo, hi); returns the
    Calibration of the folder."""
    arguments = ["calibrate", os.fspath(scenario), "--lab", os.fspath(lab)]
    for key, bounds in parameters.items():
        if not isinstance(bounds, (tuple, list)) or len(bounds) != 2:
            raise _error(f"parameters[{key!r}] = {bounds!r}: expected a range (lo, hi)",
                         key=key, expected="(lo, hi)")
        arguments += ["--parameter", f"{key}={_number(bounds[0])}:{_number(bounds[1])}"]
    arguments += ["--rounds", str(int(rounds))] + _common(out, set, jobs, resume, force)
    return _run_command(arguments, Calibration, os.fspath(out))


def specimen_voids(specimen, out, height_mm, diameter_mm=None, width_mm=None, length_mm=None,
                   bottom_mm=None, fine_to_coarse=None, binder_to_coarse=None, layers=10,
                   regions=6, force=False):
    """`hmadem voids --specimen CSV -o OUT --height-mm H (--diameter-mm D | --width-mm W
    --length-mm L) [--bottom-mm B] [--fine-to-coarse F] [--binder-to-coarse B] ...`: air voids
    of a bare specimen CSV (x_mm, y_mm, z_mm, radius_mm, body) in bounds given here; writes
    voids.json, voids.csv and voids.svg into `out` and returns voids.json as a dict. (A run
    folder's specimen: hmadem.voids.)"""
    arguments = ["voids", "--specimen", os.fspath(specimen), "-o", os.fspath(out)]
    for flag, value in [("--height-mm", height_mm), ("--diameter-mm", diameter_mm),
                        ("--width-mm", width_mm), ("--length-mm", length_mm),
                        ("--bottom-mm", bottom_mm), ("--fine-to-coarse", fine_to_coarse),
                        ("--binder-to-coarse", binder_to_coarse)]:
        if value is not None:
            arguments += [flag, _number(value)]
    arguments += ["--layers", str(int(layers)), "--regions", str(int(regions))]
    arguments += ["--force"] if force else []
    return _run_command(arguments, lambda d: read_json(os.path.join(d, "voids.json")),
                        os.fspath(out))


class ContactVerification:
    """A folder written by `hmadem verify-contact`: verify.csv's columns `time_s`, `simulated`
    and `analytic` (numpy arrays; force in N for relaxation, overlap in m for creep, ...) and
    `summary` (summary.json as a dict: the test, settings, max_relative_error, ...)."""

    def __init__(self, directory):
        self.directory = os.fspath(directory)
        self.summary = read_json(os.path.join(self.directory, "summary.json"))
        self.columns = read_csv(os.path.join(self.directory, "verify.csv"))
        self.time_s = self.columns["time_s"]
        self.simulated = self.columns["simulated"]
        self.analytic = self.columns["analytic"]

    def __repr__(self):
        return (f"ContactVerification({self.directory!r}, test={self.summary.get('test')!r}, "
                f"max_relative_error={self.summary.get('max_relative_error')!r})")


def open_verify_contact(directory):
    """A folder written by `hmadem verify-contact`."""
    return ContactVerification(directory)


def verify_contact(test, out, **options):
    """`hmadem verify-contact --test TEST -o OUT --Km .. --Cm .. --Kk .. --Ck .. [...]`: each
    keyword is the command's option of that name, `_` for `-` (Km=1.2e8, force=1000.0,
    film_thickness_um=2000, overwrite=True for a flag); returns the ContactVerification."""
    arguments = ["verify-contact", "--test", str(test), "-o", os.fspath(out)]
    for name, value in options.items():
        flag = "--" + name.replace("_", "-")
        if isinstance(value, bool):
            arguments += [flag] if value else []
        elif value is not None:
            arguments += [flag, _number(value) if isinstance(value, (int, float)) else str(value)]
    return _run_command(arguments, ContactVerification, os.fspath(out))
