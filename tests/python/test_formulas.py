"""The formulas the Python module gives the scripts (issue 19: "scripts/ no longer re-implements any
formula of the C++"), each against what the C++ commands write: the master curve and its shifts
against `hmadem fit-burgers`'s fit.json, the voids layers and regions against `hmadem voids`'s
voids.json, the study cases against a `hmadem study` folder, and scripts/make_mastic_example.py
against the data file it made before it used the module.

Run by CTest (python.module) with PYTHONPATH at the build's python/ folder and HMADEM_BINARY,
HMADEM_SOURCE_DIR set."""
import csv
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import hmadem

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import write_study_base, write_study_plan  # noqa: E402

BINARY = os.environ["HMADEM_BINARY"]
SOURCE = os.environ["HMADEM_SOURCE_DIR"]
MASTIC = os.path.join(SOURCE, "examples", "mastic", "superpave-mastic-synthetic.csv")


@pytest.mark.parametrize("shift", ["wlf", "arrhenius", "polynomial"])
def test_master_curve_is_the_fitters(shift, tmp_path):
    fit = hmadem.fit_burgers(MASTIC, 20.0, tmp_path / shift, shift=shift)
    curve = hmadem.MasterCurve.from_fit(fit)
    m = fit["master_curve"]
    assert curve.shift == shift == m["shift"]["form"]
    assert len(m["residuals"]) == 27
    for p in m["residuals"]:
        f, t = p["frequency_Hz"], p["temperature_C"]
        assert math.log10(f) + curve.log10_shift(t) == pytest.approx(
            p["log10_reduced_frequency_Hz"], rel=1e-12, abs=1e-12)
        assert curve.log10_modulus_MPa(f, t) == pytest.approx(p["log10_modulus_fitted_MPa"],
                                                              rel=1e-12)
    assert curve.log10_shift(20.0) == m["shift"]["log10_shift_factor_at_target"] == 0.0
    assert curve.log10_shift(m["reference_temperature_C"]) == 0.0
    # Arrays broadcast, element by element the same numbers.
    f = np.array([p["frequency_Hz"] for p in m["residuals"]])
    t = np.array([p["temperature_C"] for p in m["residuals"]])
    np.testing.assert_allclose(curve.log10_modulus_MPa(f, t),
                               [p["log10_modulus_fitted_MPa"] for p in m["residuals"]], rtol=1e-12)
    np.testing.assert_allclose(curve.modulus_MPa(f, t), 10.0 ** curve.log10_modulus_MPa(f, t))


def test_shift_at_another_target_is_the_fitters(tmp_path):
    fit = hmadem.fit_burgers(MASTIC, 30.0, tmp_path / "fit", shift="arrhenius",
                             reference_temperature_C=5.0)
    m = fit["master_curve"]
    assert m["reference_temperature_C"] == 5.0
    at = m["shift"]["log10_shift_factor_at_target"]
    assert at != 0.0
    assert hmadem.MasterCurve.from_fit(fit).log10_shift(30.0) == pytest.approx(at, rel=1e-14)
    assert hmadem.log10_shift_factor("arrhenius", [m["shift"]["activation_energy_kJ_per_mol"]], 30.0,
                                     reference_temperature_C=5.0) == pytest.approx(at, rel=1e-14)


def test_bad_master_curves_are_input_errors():
    with pytest.raises(hmadem.InputError) as error:
        hmadem.MasterCurve(0.9, 3.1, -0.7, -0.4, shift="linear")
    assert error.value.key == "shift" and "arrhenius" in error.value.expected
    with pytest.raises(hmadem.InputError) as error:
        hmadem.log10_shift_factor("wlf", [10.0], 30.0)
    assert error.value.key == "coefficients" and error.value.expected.startswith("2")
    with pytest.raises(hmadem.InputError) as error:
        hmadem.MasterCurve(0.9, 3.1, -0.7, -0.4).log10_modulus_MPa(0.0, 20.0)
    assert error.value.key == "frequency_Hz"


def test_make_mastic_example_writes_the_same_file(tmp_path):
    # The data file was made by the script's own copy of eq. 3.23 and the Arrhenius shift; made
    # again through the module it is byte for byte the same.
    out = tmp_path / "mastic.csv"
    env = dict(os.environ)
    done = subprocess.run([sys.executable, os.path.join(SOURCE, "scripts", "make_mastic_example.py"),
                           "--out", str(out)], capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    with open(MASTIC, "rb") as a, open(out, "rb") as b:
        assert a.read() == b.read()


def test_voids_geometry_is_the_voids_commands(python_run, tmp_path):
    import shutil
    copy = tmp_path / "copy"
    shutil.copytree(python_run.directory, copy)
    cli = subprocess.run([BINARY, "voids", str(copy), "--layers", "7", "--regions", "5"],
                         capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    v = hmadem.read_json(copy / "voids.json")
    s = v["specimen"]
    assert s["shape"] == "cylinder"
    g = hmadem.voids_geometry(7, 5, diameter_mm=2 * v["region_radii_mm"][-1],
                              height_mm=s["height_mm"], bottom_mm=s["bottom_mm"])
    bounds = [g["layers"][0]["lower_mm"]] + [p["upper_mm"] for p in g["layers"]]
    np.testing.assert_allclose(bounds, v["layer_bounds_mm"], rtol=1e-12)
    radii = [0.0] + [p["upper_mm"] for p in g["regions"]]
    np.testing.assert_allclose(radii, v["region_radii_mm"], rtol=1e-12)
    # voids.csv's pieces (6 digits) and their volumes (10 digits).
    rows = hmadem.read_csv_rows(copy / "voids.csv")
    for kind, pieces in (("layer", g["layers"]), ("region", g["regions"])):
        mine = [r for r in rows if r["kind"] == kind]
        assert len(mine) == len(pieces)
        for r, p in zip(mine, pieces):
            assert float(r["lower_mm"]) == pytest.approx(p["lower_mm"], rel=1e-5, abs=1e-9)
            assert float(r["upper_mm"]) == pytest.approx(p["upper_mm"], rel=1e-5)
            assert float(r["volume_mm3"]) == pytest.approx(p["volume_mm3"], rel=1e-9)


def test_voids_geometry_of_a_box_and_the_profile_positions():
    g = hmadem.voids_geometry(4, 3, shape="box", length_mm=120.0, width_mm=60.0, height_mm=50.0)
    areas = [4 * (p["upper_mm"] * p["upper_y_mm"] - p["lower_mm"] * p["lower_y_mm"])
             for p in g["regions"]]
    np.testing.assert_allclose(areas, 120.0 * 60.0 / 3, rtol=1e-12)  # equal areas
    assert g["regions"][-1]["upper_mm"] == pytest.approx(60.0)
    assert g["regions"][-1]["upper_y_mm"] == pytest.approx(30.0)
    z, rho = hmadem.voids_profile_positions(4, 3)
    np.testing.assert_allclose(z, [0.125, 0.375, 0.625, 0.875], rtol=1e-12)
    unit = hmadem.voids_geometry(4, 3)["regions"]
    np.testing.assert_allclose(rho, [0.5 * (p["lower_mm"] + p["upper_mm"]) for p in unit])
    with pytest.raises(hmadem.InputError) as error:
        hmadem.voids_geometry(0, 3)
    assert error.value.key == "layers"
    with pytest.raises(hmadem.InputError) as error:
        hmadem.voids_geometry(4, 3, shape="sphere")
    assert error.value.key == "shape"


def test_study_cases_are_the_studys(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    write_study_base(SOURCE, [
        ("gyrations = 12", "gyrations = 2"), ("n_ini = 2", "n_ini = 1"), ("n_des = 8", "n_des = 2"),
        ("n_max = 12", "n_max = 2"),
        ("snapshot_gyrations = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]",
         "snapshot_gyrations = [0, 1, 2]"),
        ("max_time_s = 1.0", "max_time_s = 0.3")])
    plan = write_study_plan(replicates=1, seed=40)
    cases = hmadem.study_cases(plan)
    assert [c["name"] for c in cases] == ["1-1", "2-1", "3-1", "4-1"]
    done = subprocess.run([BINARY, "study", plan, "-o", "study", "--jobs", "2"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    study = hmadem.open_study("study")
    assert len(study.rows) == len(cases)
    for c, row in zip(cases, study.rows):
        assert (row["specimen"], row["row"], int(row["replicate"]), int(row["seed"])) == \
            (c["name"], c["row"], c["replicate"], c["seed"])
        for factor in ("diameter_mm", "height_mm"):
            assert row[factor] == c["levels"][factor]
            assert float(row[factor + "_code"]) == c["codes"][factor]
        assert c["overrides"][-1] == f"scenario.seed={c['seed']}"
        assert study.specimen(c["name"]).summary["seed"] == c["seed"]
    # The overrides of a case, given to `hmadem run`, make the study's run of that specimen.
    c = cases[3]
    args = [BINARY, "run", c["base_scenario"], "-o", "again", "--threads", "1", "--force"]
    for o in c["overrides"]:
        args += ["--set", o]
    done = subprocess.run(args, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with open(os.path.join("study", "specimens", c["name"], "curve.csv"), "rb") as a, \
            open(os.path.join("again", "curve.csv"), "rb") as b:
        assert a.read() == b.read()
    with pytest.raises(hmadem.InputError) as error:
        hmadem.study_cases(tmp_path / "no-such-plan.toml")
    assert error.value.file.endswith("no-such-plan.toml")


def test_read_csv_rows_keeps_the_text(python_run):
    rows = hmadem.read_csv_rows(os.path.join(python_run.directory, "curve.csv"))
    with open(os.path.join(python_run.directory, "curve.csv")) as f:
        expected = list(csv.DictReader(f))
    assert rows == expected
    assert hmadem.read_json(os.path.join(python_run.directory, "summary.json")) == \
        json.load(open(os.path.join(python_run.directory, "summary.json")))


SHORT = {"mix.cutoff_mm": 12.5, "settle.max_time_s": 0.05, "settle.min_time_s": 0.01}


def test_vibration_force_is_the_vibratory_runs(tmp_path):
    # A vibratory run of one vibration cycle (about 250 particles, 1 s): summary.json's F_vib.
    run = hmadem.run(os.path.join(SOURCE, "examples", "vibratory-sma.toml"), tmp_path / "vib",
                     set={**SHORT, "vibratory.time_s": 0.01, "vibratory.eccentric_setting": 5,
                          "vibratory.preload_max_time_s": 0.05})
    v = run.summary["vibratory"]
    assert v["eccentric_setting"] == 5 and v["vibrators"] == 2
    assert hmadem.vibration_force_N(5) == v["vibration_force_N"]
    assert hmadem.vibration_force_N(5, vibrators=1) == v["vibration_force_N"] / 2
    with pytest.raises(hmadem.InputError) as error:
        hmadem.vibration_force_N(7)
    assert error.value.key == "eccentric_setting"


def test_apa_cycle_period_is_the_kneading_runs(tmp_path):
    # A kneading run of one pass at speed setting 50 (about 3 s): summary.json's period.
    run = hmadem.run(os.path.join(SOURCE, "examples", "kneading-sma.toml"), tmp_path / "knead",
                     set={**SHORT, "kneading.passes": 1, "kneading.speed_setting": 50})
    assert hmadem.apa_cycle_period_s(50) == run.summary["kneading"]["cycle_period_s"]
    assert [hmadem.apa_cycle_period_s(s) for s in (10, 30)] == [3.0, 1.0]
    with pytest.raises(hmadem.InputError) as error:
        hmadem.apa_cycle_period_s(25)
    assert error.value.key == "speed_setting"


def test_burgers_contact_element_is_the_laws():
    # Appendix A2: the contact form is the continuum one (MPa, MPa·s) times D = R_a + R_b; the
    # shear element divides it by 2(1 + ν), ν = 0.35. Its |E*| over the contact's D is the
    # material's (eq. 3.16 is linear in the four parameters).
    D = 2.36e-3
    n = hmadem.burgers_contact_element(19.960, 1030.856, 19.255, 3.717, D)
    assert n == pytest.approx({"Km": 19.960e6 * D, "Cm": 1030.856e6 * D, "Kk": 19.255e6 * D,
                               "Ck": 3.717e6 * D}, rel=1e-15)
    s = hmadem.burgers_contact_element(19.960, 1030.856, 19.255, 3.717, D, shear=True)
    for key in n:
        assert s[key] == pytest.approx(n[key] / 2.7, rel=1e-15)
    material = hmadem.burgers_dynamic_modulus(19.960, 1030.856, 19.255, 3.717, 1.0)[0]
    contact = hmadem.burgers_dynamic_modulus(n["Km"], n["Cm"], n["Kk"], n["Ck"], 1.0)[0]
    assert contact / D == pytest.approx(material * 1e6, rel=1e-12)
    with pytest.raises(hmadem.InputError):
        hmadem.burgers_contact_element(-1.0, 1030.856, 19.255, 3.717, D)
