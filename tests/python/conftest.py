"""Fixtures of the Python module's tests: one small SGC run made from Python (3 gyrations, a few
hundred particles), shared by every test file of the session."""
import os
import sys

import pytest

import hmadem

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import SMALL_SUPERPAVE, copy_example_mix, small_sgc_scenario  # noqa: E402

SCENARIO = small_sgc_scenario(seed=5, gyrations=3, n_ini=1, n_des=2, n_max=3,
                              snapshot_gyrations=[0, 3], mix=SMALL_SUPERPAVE)


@pytest.fixture(scope="session")
def scenario(tmp_path_factory):
    folder = tmp_path_factory.mktemp("scenario")
    copy_example_mix(os.environ["HMADEM_SOURCE_DIR"], path=str(folder / "mix.toml"))
    (folder / "sgc.toml").write_text(SCENARIO)
    return folder / "sgc.toml"


@pytest.fixture(scope="session")
def python_run(scenario, tmp_path_factory):
    out = tmp_path_factory.mktemp("runs") / "python"
    return hmadem.run(scenario, out, set={"sgc.speed_rpm": 30.0}, threads=1)
