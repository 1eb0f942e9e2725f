"""The Python module (issue 19) against the command line: the same files read to the same
numbers, the same errors as hmadem.InputError with their file, key, line and range, and a run
made from Python byte-identical to one made by `hmadem run` with the same thread count.

Run by CTest (python.module) with PYTHONPATH at the build's python/ folder and HMADEM_BINARY,
HMADEM_SOURCE_DIR set."""
import json
import os
import subprocess

import numpy as np
import pytest

import hmadem

BINARY = os.environ["HMADEM_BINARY"]
SOURCE = os.environ["HMADEM_SOURCE_DIR"]


def test_version_is_the_command_lines():
    text = subprocess.run([BINARY, "--version"], capture_output=True, text=True).stdout
    assert f"hmadem {hmadem.__version__} (commit {hmadem.commit})" in text


def test_run_gives_the_summary_curve_specimen_and_snapshots(python_run):
    s = python_run.summary
    assert s["status"] == "done" and s["protocol"] == "sgc" and s["threads"] == 1
    curve = python_run.curve
    with open(os.path.join(python_run.directory, "curve.csv")) as f:
        header = f.readline().strip().split(",")
        rows = [list(map(float, line.split(","))) for line in f if line.strip()]
    assert list(curve) == header
    for k, name in enumerate(header):
        assert isinstance(curve[name], np.ndarray)
        np.testing.assert_array_equal(curve[name], [r[k] for r in rows])
    assert curve["gmm_pct"][-1] == s["final"]["gmm_pct"]
    assert curve["cycle"][-1] == 3
    spec = python_run.specimen
    assert spec.positions_mm.shape == (s["particles"], 3) and len(spec) == s["particles"]
    assert np.all(spec.radii_mm > 0) and np.all(spec.bodies == -1)
    # snapshot_gyrations [0, 3], then the run's own snapshot of its end state (gyration 3).
    assert sorted({row["cycle"] for row in python_run.snapshots}) == [0, 3]
    assert all(os.path.exists(row["path"]) for row in python_run.snapshots)
    assert len(hmadem.Specimen(python_run.snapshots[-1]["path"])) == s["particles"]
    assert python_run.settle_curve is not None and len(python_run.settle_curve["time_s"]) > 0


def test_a_run_from_python_is_the_command_lines_run(python_run, scenario, tmp_path):
    out = tmp_path / "cli"
    done = subprocess.run([BINARY, "run", str(scenario), "-o", str(out), "--threads", "1",
                           "--set", "sgc.speed_rpm=30.0"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    for name in ["curve.csv", "specimen.csv"]:
        with open(out / name, "rb") as a, open(os.path.join(python_run.directory, name), "rb") as b:
            assert a.read() == b.read(), name
    cli = hmadem.open_run(out).summary
    for key in ["final", "n_ini", "n_des", "n_max", "steps", "specimen", "sgc"]:
        assert cli[key] == python_run.summary[key], key


def test_bad_input_is_an_input_error_naming_file_key_and_range(scenario, tmp_path):
    out = tmp_path / "bad"
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.run(scenario, out, set={"mold.diameter_mm": -5})
    error = caught.value
    assert isinstance(error, ValueError)
    assert error.key == "mold.diameter_mm" and error.expected
    cli = subprocess.run([BINARY, "run", str(scenario), "-o", str(tmp_path / "bad-cli"), "--set",
                          "mold.diameter_mm=-5"], capture_output=True, text=True)
    assert cli.returncode == 2
    assert str(error) in cli.stderr
    assert not out.exists() or not any(out.iterdir())
    with pytest.raises(hmadem.InputError):
        hmadem.open_run(tmp_path)
    with pytest.raises(hmadem.InputError) as missing:
        hmadem.Specimen(tmp_path / "none.csv")
    assert missing.value.file.endswith("none.csv")


def test_report_writes_the_page_of_hmadem_report(python_run, tmp_path):
    lab = tmp_path / "lab.csv"
    lab.write_text("gyrations,gmm_pct\n1,90\n3,95\n")
    page = python_run.report(tmp_path / "page.html", lab=lab)
    text = open(page).read()
    assert "Against the laboratory curve" in text and "<svg" in text
    lab.write_text("gyrations,gmm_pct\n1,190\n")
    with pytest.raises(hmadem.InputError) as caught:
        python_run.report(tmp_path / "bad.html", lab=lab)
    assert caught.value.line == 2 and caught.value.key == "gmm_pct"


def test_set_values_become_toml():
    assert hmadem._toml_value(True) == "true"
    assert hmadem._toml_value(20) == "20"
    assert hmadem._toml_value(2.5e-5) == "2.5e-05"
    assert hmadem._toml_value("sgc") == '"sgc"'
    assert hmadem._toml_value([1, 2.5]) == "[1, 2.5]"
    with pytest.raises(hmadem.InputError):
        hmadem._toml_value({"a": 1})


def test_mix_is_the_mix_commands_json():
    path = os.path.join(SOURCE, "examples/mixes/superpave-19.toml")
    cli = subprocess.run([BINARY, "mix", path, "--json"], capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    assert hmadem.mix(path) == json.loads(cli.stdout)
    with pytest.raises(hmadem.InputError) as caught:
        hmadem.mix(os.path.join(SOURCE, "no-such-mix.toml"))
    assert caught.value.file.endswith("no-such-mix.toml")


def test_voids_is_the_voids_commands(python_run, tmp_path):
    import shutil
    copy = tmp_path / "copy"
    shutil.copytree(python_run.directory, copy)
    from_python = hmadem.voids(python_run.directory, layers=5, regions=3)
    cli = subprocess.run([BINARY, "voids", str(copy), "--layers", "5", "--regions", "3"],
                         capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    with open(copy / "voids.json") as f:
        from_cli = json.load(f)
    for key in ["air_voids_pct", "vertical_pct", "lateral_pct", "hi_vertical", "hi_lateral", "layers"]:
        assert from_python[key] == from_cli[key], key
    assert len(from_python["vertical_pct"]) == 5
    with pytest.raises(hmadem.InputError):
        python_run.voids(layers=5, regions=3)  # voids.json is there: --force needed
    assert python_run.voids(layers=5, regions=3, force=True)["layers"] == 5


def test_fit_burgers_is_the_command_lines_fit(tmp_path):
    data = os.path.join(SOURCE, "examples", "mastic", "fd-mix-1.csv")
    cli = tmp_path / "cli"
    subprocess.run([BINARY, "fit-burgers", data, "--temperature-C", "150", "-o", str(cli)],
                   check=True, capture_output=True)
    fit = hmadem.fit_burgers(data, 150.0, tmp_path / "python")
    expected = json.loads((cli / "fit.json").read_text())
    for key in ("E1_MPa", "eta1_MPa_s", "E2_MPa", "eta2_MPa_s"):
        assert fit["burgers"][key] == expected["burgers"][key]
    assert fit["master_curve"]["shift"] == expected["master_curve"]["shift"]
    assert fit["warnings"] == expected["warnings"]
    assert (tmp_path / "python" / "burgers.toml").exists()
    assert (tmp_path / "python" / "fit.svg").exists()


def test_fit_burgers_bad_input_is_an_input_error(tmp_path):
    data = os.path.join(SOURCE, "examples", "mastic", "fd-mix-1.csv")
    with pytest.raises(hmadem.InputError) as error:
        hmadem.fit_burgers(data, 150.0, tmp_path / "a", shift="linear")
    assert error.value.key == "--shift"
    assert "arrhenius" in error.value.expected
    with pytest.raises(hmadem.InputError) as error:
        hmadem.fit_burgers(data, 150.0, tmp_path / "b", frequency_window_Hz=(10.0, 1.0))
    assert error.value.key == "--frequency-window-Hz"
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def test_burgers_dynamic_modulus_is_eq_3_16():
    # Table 3.1, Superpave at 150 °C; eq. 3.16 and 3.13 written out here as the document prints them.
    E1, eta1, E2, eta2 = 19.960, 1030.856, 19.255, 3.717
    for f in (0.01, 1.0, 25.0):
        w = 2 * np.pi * f
        d1 = 1 / E1 + E2 / (E2 ** 2 + w ** 2 * eta2 ** 2)
        d2 = 1 / (w * eta1) + w * eta2 / (E2 ** 2 + w ** 2 * eta2 ** 2)
        modulus, phase = hmadem.burgers_dynamic_modulus(E1, eta1, E2, eta2, f)
        assert modulus == pytest.approx(1 / np.hypot(d1, d2), rel=1e-12)
        assert phase == pytest.approx(np.degrees(np.arctan2(d2, d1)), rel=1e-12)
