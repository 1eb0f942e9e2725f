"""hmadem from Python: compact virtual asphalt specimens and read what the runs wrote.

    import hmadem
    run = hmadem.run("examples/sgc-small.toml", "out", set={"sgc.gyrations": 20}, threads=1)
    run.summary["final"]["air_voids_pct"]      # summary.json as a dict
    run.curve["gmm_pct"]                       # curve.csv, one numpy array per column
    run.specimen.positions_mm                  # specimen.csv: (N, 3) centres, radii, bodies
    run.report()                               # out/report.html, as `hmadem report out`

    hmadem.study("plan.toml", "study", jobs=2).rows             # study.csv
    hmadem.design("mix.toml", "sgc.toml", [4.5, 5, 5.5], "design").design_binder_pct
    hmadem.calibrate("sgc.toml", "lab.csv", {"contact.burgers.friction_angle_deg": (10, 40)},
                     "cal").parameters
    hmadem.verify_contact("creep", "vc", Km=1.2e8, Cm=3e8, Kk=1.2e8, Ck=3e8).analytic

Every file is read by the same C++ readers the command line uses. Bad input raises
hmadem.InputError (a ValueError) naming .file, .key, .line and .expected, as the command line
prints them before it exits with code 2. study, design, calibrate and verify_contact run the
hmadem program (HMADEM_BIN, else the build's app/hmadem, else PATH; see commands.py).
"""
import json
import math
import os

import numpy as np

from . import _core
from ._core import InputError
from .formulas import (MasterCurve, apa_cycle_period_s, burgers_contact_element,
                       log10_shift_factor, study_cases, vibration_force_N, voids_geometry,
                       voids_profile_positions)

__all__ = ["InputError", "RunFailed", "Run", "Specimen", "Study", "run", "open_run", "open_study",
           "read_csv", "read_csv_rows", "read_json", "mix", "voids", "fit_burgers",
           "burgers_dynamic_modulus", "MasterCurve", "log10_shift_factor", "voids_geometry",
           "voids_profile_positions", "study_cases", "vibration_force_N", "apa_cycle_period_s",
           "burgers_contact_element", "report", "hmadem_executable", "study", "design",
           "open_design", "Design", "calibrate", "open_calibration", "Calibration",
           "verify_contact", "open_verify_contact", "ContactVerification", "read_csv_table",
           "specimen_voids"]
__version__ = _core.version
commit = _core.commit


class RunFailed(RuntimeError):
    """A run or command that ended with a non-zero exit code other than 2: it went unstable (1),
    or, with strict=True, gave a warning, or some specimens of a study, design or calibration
    failed. `.run` is the folder as it was left (a Run, Study, Design, ...; None when it cannot be
    read), everything written is kept."""

    def __init__(self, exit_code, run_, message=None):
        super().__init__(message or
                         f"hmadem run ended with exit code {exit_code}; see {run_.directory}/log.txt")
        self.exit_code = exit_code
        self.run = run_


class Specimen:
    """The particles of specimen.csv: centres (mm), radii (mm) and the clump body of each
    sphere (-1 for a lone sphere)."""

    def __init__(self, path):
        columns = _core.read_csv_columns(os.fspath(path))
        self.path = os.fspath(path)
        self.positions_mm = np.column_stack([columns["x_mm"], columns["y_mm"], columns["z_mm"]])
        self.radii_mm = columns["radius_mm"]
        self.bodies = columns["body"].astype(int) if "body" in columns else np.full(len(self.radii_mm), -1)

    def __len__(self):
        return len(self.radii_mm)


class Run:
    """A run folder written by `hmadem run` (or hmadem.run): its files are read when first asked
    for."""

    def __init__(self, directory):
        self.directory = os.fspath(directory)
        if not os.path.isfile(os.path.join(self.directory, "summary.json")):
            raise InputError(f"{self.directory}: not a run folder (no summary.json)")
        self._cache = {}

    def _path(self, *parts):
        return os.path.join(self.directory, *parts)

    def _once(self, key, load):
        if key not in self._cache:
            self._cache[key] = load()
        return self._cache[key]

    @property
    def summary(self):
        """summary.json as a dict."""
        return self._once("summary", lambda: json.loads(_core.read_json_text(self._path("summary.json"))))

    @property
    def curve(self):
        """curve.csv: a dict of numpy arrays, one per column (time_s, cycle, height_mm, gmm_pct, ...)."""
        return self._once("curve", lambda: _core.read_csv_columns(self._path("curve.csv")))

    @property
    def settle_curve(self):
        """settle/curve.csv of a compaction run, or None."""
        path = self._path("settle", "curve.csv")
        return self._once("settle", lambda: _core.read_csv_columns(path) if os.path.exists(path) else None)

    @property
    def specimen(self):
        """The final particles (specimen.csv) as a Specimen."""
        return self._once("specimen", lambda: Specimen(self._path("specimen.csv")))

    @property
    def snapshots(self):
        """snapshots/index.csv as a list of dicts (index, cycle, height_mm, specimen), each with
        `path` to its specimen CSV; Specimen(row["path"]) reads one."""
        def load():
            index = self._path("snapshots", "index.csv")
            if not os.path.exists(index):
                return []
            rows = _core.read_snapshot_index(index)
            for row in rows:
                row["path"] = self._path("snapshots", row["specimen"])
            return rows
        return self._once("snapshots", load)

    def voids(self, snapshot=None, layers=10, regions=6, force=False):
        """Air voids in layers and regions, as `hmadem voids RUN_DIR [--snapshot K]`: writes
        voids.json, voids.csv, voids.svg where the command does and returns voids.json as a dict."""
        return voids(self.directory, snapshot=snapshot, layers=layers, regions=regions, force=force)

    def report(self, out=None, lab=None, force=False):
        """Writes the HTML page of `hmadem report` (default: report.html in the run folder) and
        returns its path; `lab` is a laboratory curve CSV (gyrations,gmm_pct)."""
        return report(self.directory, out=out, lab=lab, force=force)

    def __repr__(self):
        s = self.summary
        return f"Run({self.directory!r}, protocol={s.get('protocol')!r}, status={s.get('status')!r})"


def _toml_value(value):
    """A Python value as the TOML text of a --set override."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise InputError(f"--set value {value!r}: expected a bool, number, string or list")


def report(directory, out=None, lab=None, force=False):
    """`hmadem report DIR [-o OUT] [--lab LAB.csv] [--force]` for any folder the commands write
    (run, study, design, calibration, voids, fit-burgers): writes the self-contained HTML page
    (default DIR/report.html) and returns its path; `lab` is a laboratory curve CSV
    (gyrations,gmm_pct) drawn beside a run's."""
    directory = os.fspath(directory)
    out = os.fspath(out) if out is not None else os.path.join(directory, "report.html")
    _core.write_report(directory, out, os.fspath(lab) if lab else "", bool(force))
    return out


def open_run(directory):
    """A finished (or stopped) run folder."""
    return Run(directory)


def read_csv(path):
    """A numeric CSV file of the program (curve.csv, specimen.csv, voids.csv's numbers,
    verify.csv, ...) as a dict of numpy arrays, one per column, by the C++ reader."""
    return _core.read_csv_columns(os.fspath(path))


def read_csv_rows(path):
    """A CSV file with text cells (study.csv, or any file whose cells must stay as written) as a
    list of dicts of strings, by the C++ reader of `hmadem report`."""
    return _core.read_csv_rows(os.fspath(path))


def read_json(path):
    """A JSON file of the program (summary.json, voids.json, fit.json, correlations.json)."""
    return json.loads(_core.read_json_text(os.fspath(path)))


class Study:
    """A folder written by `hmadem study`: `rows` is study.csv (a list of dicts of strings, one per
    specimen), `correlations` correlations.json, `plan` the plan's copy (plan.toml), and
    `specimen(name)` the Run of one specimen."""

    def __init__(self, directory):
        self.directory = os.fspath(directory)
        if not os.path.isfile(os.path.join(self.directory, "study.csv")):
            raise InputError(f"{self.directory}: not a study folder (no study.csv)")
        self.rows = read_csv_rows(os.path.join(self.directory, "study.csv"))
        path = os.path.join(self.directory, "correlations.json")
        self.correlations = read_json(path) if os.path.exists(path) else []
        self.plan = os.path.join(self.directory, "plan.toml")

    def specimen(self, name):
        return Run(os.path.join(self.directory, "specimens", name))


def open_study(directory):
    """A finished (or stopped) study folder."""
    return Study(directory)


def run(scenario, out, set=None, threads=1, force=False, strict=False):
    """Runs a scenario file as `hmadem run SCENARIO -o OUT --threads N --set key=value ...` does
    and returns the Run. `set` maps dotted scenario keys to values ({"sgc.gyrations": 20}).
    Raises InputError before any work for bad input, RunFailed when the run ends with a
    non-zero exit code (its files are kept)."""
    overrides = [f"{key}={_toml_value(value)}" for key, value in (set or {}).items()]
    code = _core.run_scenario(os.fspath(scenario), os.fspath(out), overrides, int(threads),
                              bool(force), bool(strict))
    result = Run(out)
    if code != 0:
        raise RunFailed(code, result)
    return result


def mix(path):
    """The report of `hmadem mix PATH --json` as a dict: gradation, sieve bands, Bailey ratios,
    volumetrics (eq. 4-1), the M 323 criteria and the cut-off study."""
    return json.loads(_core.mix_report_text(os.fspath(path)))


def voids(run_dir, snapshot=None, layers=10, regions=6, force=False):
    """`hmadem voids RUN_DIR [--snapshot K] [--layers L] [--regions R] [--force]`: returns the
    voids.json it writes, as a dict."""
    path = _core.write_run_voids(os.fspath(run_dir), -1 if snapshot is None else int(snapshot),
                                 int(layers), int(regions), bool(force))
    return json.loads(_core.read_json_text(path))


def fit_burgers(data, temperature_C, out, reference_temperature_C=20.0, shift=None,
                frequency_window_Hz=None, points_per_decade=10, force=False):
    """`hmadem fit-burgers DATA --temperature-C T -o OUT`: fits the sigmoidal master curve and the
    Burgers parameters (E1, eta1, E2, eta2) at T to dynamic modulus data, writes fit.json,
    burgers.toml and fit.svg into `out`, and returns fit.json as a dict. `shift` is "wlf",
    "arrhenius" or "polynomial" (default: chosen from the number of temperatures);
    `frequency_window_Hz` is (LO, HI). What the fit cannot tell is in the dict's "warnings"."""
    window = [] if frequency_window_Hz is None else [float(f) for f in frequency_window_Hz]
    if len(window) not in (0, 2):
        raise InputError(f"frequency_window_Hz {frequency_window_Hz!r}: expected (LO, HI)")
    path, _ = _core.fit_burgers(os.fspath(data), float(temperature_C), os.fspath(out),
                                float(reference_temperature_C), shift or "", window,
                                int(points_per_decade), bool(force))
    return json.loads(_core.read_json_text(path))


def burgers_dynamic_modulus(E1, eta1, E2, eta2, frequency_Hz):
    """|E*| and the phase angle in degrees of a Burgers element (eq. 3.16 and 3.13 of the founding
    document), as the contact law and `hmadem fit-burgers` compute them, in the units of E1 and E2
    (MPa and MPa·s for the mastic; N/m and N·s/m for a contact)."""
    return _core.burgers_dynamic_modulus(float(E1), float(eta1), float(E2), float(eta2),
                                         float(frequency_Hz))


# The commands that start child `hmadem run` processes (study, design, calibrate) and
# verify-contact run through the hmadem executable (commands.py); imported last, as they build on
# the classes above.
from .commands import (Calibration, ContactVerification, Design, calibrate, design,  # noqa: E402
                       hmadem_executable, open_calibration, open_design, open_verify_contact,
                       read_csv_table, specimen_voids, study, verify_contact)
