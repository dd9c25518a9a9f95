"""Fixtures of the Python module's tests: the auvdive program and the source
tree of this build (ctest sets AUVDIVE_BINARY, AUVDIVE_SOURCE_DIR and
PYTHONPATH; python/CMakeLists.txt), and `auvdive run` of a scenario."""
import csv
import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE_DIR = pathlib.Path(
    os.environ.get("AUVDIVE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("AUVDIVE_BINARY", str(SOURCE_DIR / "build" / "auvdive"))

PAPER = str(SOURCE_DIR / "scenarios" / "paper_depth_keeping.yaml")
MUJOCO = str(SOURCE_DIR / "scenarios" / "dolphin_sea_state_3.yaml")
# the MuJoCo main job, shortened to keep the suite fast
MUJOCO_SETS = {"duration": "3"}


def read_log_csv(path):
    """log.csv as columns: float64 arrays, text columns as lists (csv module,
    independent of auvdive.load_run)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    cols = {}
    for i, name in enumerate(header):
        cells = [r[i] for r in body]
        try:
            cols[name] = np.array([float(c) for c in cells])
        except ValueError:
            cols[name] = cells
    return cols


def cli_run(scenario, out_dir, sets=None):
    """`auvdive run SCENARIO --out DIR --quiet [--set k=v]...` -> its exit status,
    stderr."""
    cmd = [BINARY, "run", scenario, "--out", str(out_dir), "--quiet"]
    for k, v in (sets or {}).items():
        cmd += ["--set", f"{k}={v}"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r.returncode, r.stderr


@pytest.fixture(scope="session")
def paper_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper")
    rc, err = cli_run(PAPER, out)
    assert rc == 0, err
    return out


@pytest.fixture(scope="session")
def mujoco_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("mujoco")
    rc, err = cli_run(MUJOCO, out, MUJOCO_SETS)
    assert rc == 0, err
    return out
