"""hmadem.study, design, calibrate and verify_contact (issue 19): the commands run through the
hmadem program, their folders read back to the numbers the commands wrote, exit code 2 as
hmadem.InputError naming the file, key and range, any other failure as hmadem.RunFailed.

The scenarios are tests/cli's small ones (tests/support/cli_support.py): design_command.py's
gap-graded mix (about 170 particles) at 6 gyrations and three binder contents,
calibrate_command.py's at 4 gyrations over one round, and a study of 2 specimens of the latter
(the conftest's superpave-19 cut at 9.5 mm packs denser than its G_mm: its HI are null)."""
import bisect
import csv
import os

import numpy as np
import pytest

import hmadem
from cli_support import GAP_GRADED_MIX, small_sgc_scenario

KEY = "contact.burgers.friction_angle_deg"


@pytest.fixture(scope="module")
def gap_graded(tmp_path_factory):
    """design_command.py's and calibrate_command.py's folder: mix.toml and two scenarios."""
    folder = tmp_path_factory.mktemp("gap")
    (folder / "mix.toml").write_text(GAP_GRADED_MIX)
    (folder / "design.toml").write_text(small_sgc_scenario(seed=3, gyrations=6, n_ini=2, n_des=4, n_max=6))
    (folder / "calibrate.toml").write_text(small_sgc_scenario(seed=3, gyrations=4, n_ini=2, n_des=3, n_max=4))
    return folder


def gmm_at(curve, x):
    """The virtual %G_mm at gyration x as analysis::compactionMisfit reads it (calibrate_command.py's)."""
    cycles, gmm = list(curve["cycle"]), list(curve["gmm_pct"])
    hi = bisect.bisect_right(cycles, x)
    lo = hi - 1
    if cycles[lo] == x or hi == len(cycles):
        return gmm[lo]
    return gmm[lo] + (x - cycles[lo]) / (cycles[hi] - cycles[lo]) * (gmm[hi] - gmm[lo])


def write_plan(folder, scenario, study_lines="replicates = 1\nseed = 7"):
    plan = folder / "plan.toml"
    plan.write_text(f'[study]\nbase = "{scenario}"\n{study_lines}\ntake = "end"\n'
                    '[factors.speed_rpm]\nkey = "sgc.speed_rpm"\n[grid]\nspeed_rpm = [30, 40]\n')
    return plan


def test_study_runs_the_plan_and_returns_its_study(gap_graded, tmp_path):
    plan = write_plan(tmp_path, gap_graded / "calibrate.toml")
    result = hmadem.study(plan, tmp_path / "study", jobs=2)
    assert isinstance(result, hmadem.Study) and result.directory == str(tmp_path / "study")
    with open(tmp_path / "study" / "study.csv") as f:
        assert result.rows == list(csv.DictReader(f))
    cases = hmadem.study_cases(plan)
    assert [row["specimen"] for row in result.rows] == [case["name"] for case in cases]
    assert [row["speed_rpm"] for row in result.rows] == ["30", "40"]
    for row in result.rows:
        assert row["status"] == "done"
        run = result.specimen(row["specimen"])
        assert run.summary["seed"] == int(row["seed"])
        voids = hmadem.read_json(os.path.join(run.directory, "voids.json"))
        # study.csv prints 8 significant digits of voids.json
        assert float(row["air_voids_pct"]) == pytest.approx(voids["air_voids_pct"], rel=1e-7)
    again = hmadem.study(plan, tmp_path / "study", jobs=2, resume=True)
    assert again.rows == result.rows


def test_a_study_of_specimens_without_an_hi(scenario, tmp_path):
    # The conftest's specimens pack denser than their G_mm: voids.json's HI is null (eq. 7.1 is
    # undefined); the study keeps them done, its HI cells empty and its correlations without them.
    result = hmadem.study(write_plan(tmp_path, scenario), tmp_path / "study", jobs=2)
    assert [row["status"] for row in result.rows] == ["done", "done"]
    for row in result.rows:
        voids = hmadem.read_json(os.path.join(result.specimen(row["specimen"]).directory, "voids.json"))
        assert voids["hi_vertical"] is None and row["hi_vertical"] == "" and row["hi_lateral"] == ""
    assert [group["n"] for group in result.correlations] == [0]


def test_a_bad_plan_key_is_an_input_error_naming_file_key_and_range(scenario, tmp_path):
    plan = write_plan(tmp_path, scenario, "replicates = 0")
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.study(plan, tmp_path / "bad")
    error = caught.value
    assert error.key == "study.replicates" and error.expected == "in [1, 1000]"
    assert error.file.endswith("plan.toml") and error.line == 3
    assert str(error).startswith(f"{plan}:3: 'study.replicates':")
    assert not (tmp_path / "bad").exists()
    plan = write_plan(tmp_path, scenario, "replicats = 1")
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.study(plan, tmp_path / "bad")
    assert caught.value.key == "study.replicats" and "study.replicates" in caught.value.expected


def test_exit_codes_of_the_program_become_exceptions(scenario, tmp_path, monkeypatch):
    fake = tmp_path / "hmadem"
    fake.write_text("#!/bin/sh\necho 'hmadem: internal failure: disk on fire' >&2\nexit 1\n")
    fake.chmod(0o755)
    monkeypatch.setenv("HMADEM_BIN", str(fake))
    assert hmadem.hmadem_executable() == str(fake)
    with pytest.raises(hmadem.RunFailed) as caught:
        hmadem.study(write_plan(tmp_path, scenario), tmp_path / "study")
    assert caught.value.exit_code == 1 and "disk on fire" in str(caught.value)
    assert caught.value.run is None  # nothing was written
    # Exit 2: the error line alone, a warning before it left out, parsed as InputError formats it.
    fake.write_text("#!/bin/sh\necho 'hmadem: warning: settle did not reach' >&2\n"
                    "echo \"hmadem: error: /a b/plan.toml:7: 'study.seed': too big (expected in [0, 9])\" >&2\n"
                    "exit 2\n")
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.study(write_plan(tmp_path, scenario), tmp_path / "study")
    error = caught.value
    assert str(error) == "/a b/plan.toml:7: 'study.seed': too big (expected in [0, 9])"
    assert (error.key, error.expected, error.line) == ("study.seed", "in [0, 9]", 7)
    monkeypatch.setenv("HMADEM_BIN", str(tmp_path / "none"))
    with pytest.raises(FileNotFoundError, match="HMADEM_BIN"):
        hmadem.hmadem_executable()


def test_design_returns_what_design_writes(gap_graded, tmp_path):
    binder = [3.0, 6.0, 9.0]
    d = hmadem.design(gap_graded / "mix.toml", gap_graded / "design.toml", binder, tmp_path / "d",
                      jobs=2)
    assert isinstance(d, hmadem.Design)
    assert [row["binder_pct"] for row in d.rows] == binder and d.failed_binder_pct == []
    same = hmadem.open_design(tmp_path / "d")
    assert same.json == d.json == hmadem.read_json(tmp_path / "d" / "design.json")
    for k, row in enumerate(d.rows):
        summary = d.specimen(row["binder_pct"]).summary
        assert row["gmm_pct_n_des"] == summary["n_des"]["gmm_pct"]
        assert row["air_voids_pct"] == pytest.approx(100.0 - summary["n_des"]["gmm_pct"], abs=1e-12)
        # design.csv: 10 significant digits of design.json's numbers
        for name in ["binder_pct", "gmm", "air_voids_pct", "vma_pct", "vfa_pct", "dust_to_binder"]:
            assert d.table[name][k] == pytest.approx(row[name], rel=1e-9), name
    assert set(d.criteria) >= {"vma_min", "vfa_range", "gmm_pct_n_max"}
    voids = [row["air_voids_pct"] for row in d.rows]
    assert (d.design_binder_pct is None) == (not min(voids) <= 4.0 <= max(voids))
    page = hmadem.report(tmp_path / "d")
    assert page == str(tmp_path / "d" / "report.html") and "design binder content" in open(page).read()


def test_design_bad_key_is_an_input_error(gap_graded, tmp_path):
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.design(gap_graded / "mix.toml", gap_graded / "design.toml", [4, 5], tmp_path / "d",
                      set={"sgc.gyratons": 3})
    error = caught.value
    assert error.key == "sgc.gyratons" and error.file == "--set" and "sgc.gyrations" in error.expected
    assert str(error).startswith("--set: 'sgc.gyratons': unknown key")
    assert not (tmp_path / "d" / "specimens").exists()
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.design(gap_graded / "mix.toml", gap_graded / "design.toml", [4, 16], tmp_path / "e")
    assert caught.value.file == "--binder-pct" and "(0, 15]" in caught.value.expected
    assert "16" in str(caught.value)


def test_calibrate_returns_what_calibrate_writes(gap_graded, tmp_path):
    scenario = gap_graded / "calibrate.toml"
    lab_run = hmadem.run(scenario, tmp_path / "lab", set={KEY: 22.0})
    readings = [1, 2, 3, 4]
    lab = [float(f"{gmm_at(lab_run.curve, n):.6f}") for n in readings]
    (tmp_path / "lab.csv").write_text("gyrations,gmm_pct\n" +
                                      "".join(f"{n},{g:.6f}\n" for n, g in zip(readings, lab)))
    c = hmadem.calibrate(scenario, tmp_path / "lab.csv", {KEY: (10, 40)}, tmp_path / "cal",
                         rounds=1, jobs=2)
    assert isinstance(c, hmadem.Calibration)
    assert c.json == hmadem.open_calibration(tmp_path / "cal").json
    assert c.json["ranges"] == {KEY: [10.0, 40.0]} and c.json["rounds"] == 1
    assert 10.0 <= c.parameters[KEY] <= 40.0
    assert c.table["name"] == [r["name"] for r in c.runs]
    np.testing.assert_allclose(c.table[KEY], [r["parameters"][KEY] for r in c.runs], rtol=1e-9)
    np.testing.assert_allclose(c.table["rms_gmm_pct"], [r["rms_gmm_pct"] for r in c.runs], rtol=1e-9)
    for entry in c.runs:  # each rms is its own curve's misfit against the readings
        curve = c.run(entry["name"]).curve
        misfit = np.array([gmm_at(curve, n) for n in readings]) - lab
        assert entry["rms_gmm_pct"] == pytest.approx(np.sqrt(np.mean(misfit ** 2)), rel=1e-9, abs=1e-12)
    verified = [r for r in c.runs if r["name"] == c.verification_run]
    assert c.rms_gmm_pct == verified[0]["rms_gmm_pct"]
    text = open(c.calibrated_toml).read()
    assert f"friction_angle_deg = {c.parameters[KEY]:.10g}" in text


def test_calibrate_bad_key_and_range_are_input_errors(gap_graded, tmp_path):
    (tmp_path / "lab.csv").write_text("gyrations,gmm_pct\n1,80\n4,85\n")
    scenario = gap_graded / "calibrate.toml"
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.calibrate(scenario, tmp_path / "lab.csv", {"contact.burgers.friction_angel_deg": (10, 40)},
                         tmp_path / "a")
    assert caught.value.key == "contact.burgers.friction_angel_deg"
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.calibrate(scenario, tmp_path / "lab.csv", {KEY: (10, 95)}, tmp_path / "b")
    assert caught.value.key == KEY and caught.value.expected == "in [0, 90)" and "95" in str(caught.value)
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.calibrate(scenario, tmp_path / "lab.csv", {KEY: (40, 10)}, tmp_path / "c")
    assert caught.value.file == "--parameter" and "LO < HI" in caught.value.expected
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.calibrate(scenario, tmp_path / "lab.csv", {KEY: 10}, tmp_path / "d")
    assert caught.value.key == KEY
    assert not any((tmp_path / name / "specimens").exists() for name in "abcd")


def test_verify_contact_creep_is_eq_3_5(tmp_path):
    F, Km, Cm, Kk, Ck = 1000.0, 1.2e8, 3e8, 1.2e8, 3e8
    v = hmadem.verify_contact("creep", tmp_path / "creep", Km=Km, Cm=Cm, Kk=Kk, Ck=Ck, force=F,
                              duration=5.0)
    assert list(v.columns) == ["time_s", "simulated", "analytic"]
    assert v.summary["test"] == "creep" and v.summary["force_N"] == F
    assert v.time_s[-1] == pytest.approx(5.0, rel=2e-3) and len(v.time_s) > 100
    # Eq. 3.5, the Burgers creep under a fixed force, written out here; verify.csv prints time to
    # 9 significant digits, hence 1e-8.
    t = v.time_s
    creep = F * (1 / Km + t / Cm + (1 - np.exp(-Kk * t / Ck)) / Kk)
    np.testing.assert_allclose(v.analytic, creep, rtol=1e-8)
    np.testing.assert_allclose(v.simulated, v.analytic, rtol=5e-3)
    error = np.max(np.abs(v.simulated - v.analytic) / v.analytic)
    assert error == pytest.approx(v.summary["max_relative_error"], rel=1e-6)
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.verify_contact("creep", tmp_path / "creep", Km=Km, Cm=Cm, Kk=Kk, Ck=Ck)
    assert caught.value.key == "-o" and "--overwrite" in caught.value.expected
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.verify_contact("creep", tmp_path / "bad", Km=-1.0, Cm=Cm, Kk=Kk, Ck=Ck)
    assert caught.value.key == "--Km" and caught.value.expected == "> 0"
    again = hmadem.verify_contact("creep", tmp_path / "creep", Km=Km, Cm=Cm, Kk=Kk, Ck=Ck,
                                  force=F, duration=1.0, overwrite=True)
    assert again.time_s[-1] == pytest.approx(1.0, rel=1e-2)


def test_specimen_voids_is_the_run_folders_voids_in_the_same_bounds(python_run, tmp_path):
    import shutil
    copy = tmp_path / "run"
    shutil.copytree(python_run.directory, copy)
    of_run = hmadem.voids(copy, layers=4, regions=3, force=True)
    spec = of_run["specimen"]
    bare = hmadem.specimen_voids(copy / "specimen.csv", tmp_path / "bare", height_mm=spec["height_mm"],
                                 diameter_mm=python_run.summary["specimen"]["diameter_mm"],
                                 bottom_mm=spec["bottom_mm"], fine_to_coarse=of_run["fine_to_coarse"],
                                 binder_to_coarse=of_run["binder_to_coarse"], layers=4, regions=3)
    for key in ["air_voids_pct", "vertical_pct", "lateral_pct", "particles_inside"]:
        assert bare[key] == pytest.approx(of_run[key], rel=1e-12), key
    assert bare["specimen_csv"] == str(copy / "specimen.csv") and of_run["fine_to_coarse"] > 0
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.specimen_voids(copy / "specimen.csv", tmp_path / "bad", height_mm=30.0)
    assert caught.value.key == "--diameter-mm" and "--width-mm" in caught.value.expected
