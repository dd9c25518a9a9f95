"""auvdive.run and auvdive.load_run: the run directory of `auvdive run`, a
Python controller in the loop, its exceptions, and reading runs back."""
import json
import math

import numpy as np
import pytest

import auvdive
from conftest import PAPER, read_log_csv


def test_run_writes_the_run_directory_of_the_command_line(paper_run, tmp_path):
    out = tmp_path / "run"
    summary, log = auvdive.run(PAPER, out=str(out))
    assert (out / "log.csv").read_bytes() == (paper_run / "log.csv").read_bytes()
    assert (out / "scenario.yaml").read_bytes() == (paper_run / "scenario.yaml").read_bytes()
    for name in ["timing.csv", "summary.json", "figures/depth_pitch.png"]:
        assert (out / name).is_file(), name
    cli = json.loads((paper_run / "summary.json").read_text())
    on_disk = json.loads((out / "summary.json").read_text())
    assert on_disk == summary
    for s in (cli, summary):
        s.pop("wall_time_s", None)
        s.pop("solve_time", None)
    assert summary.keys() == cli.keys()
    for key in summary:
        if "time" not in key:  # wall-clock figures differ run to run
            assert summary[key] == cli[key], key
    # the returned log is log.csv's columns at full precision
    assert list(log) == auvdive.LOG_COLUMNS
    csv_log = read_log_csv(paper_run / "log.csv")
    for name in auvdive.LOG_COLUMNS:
        if name == "qp_status":
            assert list(log[name]) == csv_log[name]
        else:
            np.testing.assert_allclose(log[name], csv_log[name], rtol=1e-9, atol=1e-12,
                                       err_msg=name)


def test_load_run_reads_back_log_csv_and_summary_json(paper_run):
    summary, log = auvdive.load_run(str(paper_run))
    assert summary == json.loads((paper_run / "summary.json").read_text())
    csv_log = read_log_csv(paper_run / "log.csv")
    assert list(log) == list(csv_log)
    for name, column in csv_log.items():
        if isinstance(column, list):
            assert list(log[name]) == column, name
        else:
            assert log[name].dtype == np.float64
            np.testing.assert_array_equal(log[name], column, err_msg=name)


def test_load_run_refuses_a_directory_that_is_not_a_run(tmp_path):
    with pytest.raises(auvdive.ScenarioError, match="not a run directory"):
        auvdive.load_run(str(tmp_path))


class DepthPid:
    """A Python PID on the controller observation: the depth error (its
    integral near the reference, the depth rate w - U theta from the
    estimate) sets a pitch demand (nose-down to dive), a PD pitch loop turns
    it into opposite bow and stern deflections (bow up, stern down: nose up).
    Gains tuned by hand on the paper plant."""

    def __init__(self, period, speed=1.832):
        self.period, self.speed, self.integral = period, speed, 0.0

    def __call__(self, obs):
        depth_ref, pitch_ref = obs[2], obs[3]
        w, q, z, theta = obs[4:8]  # the observer's estimate
        e = depth_ref - z
        if abs(e) < 0.2:
            self.integral += e * self.period
        depth_rate = w - self.speed * theta
        demand = 0.3 * e + 0.02 * self.integral - 0.3 * depth_rate
        theta_d = pitch_ref - max(-0.085, min(0.085, demand))
        a = 4.0 * (theta_d - theta) - 6.0 * q
        return (a, -a)  # (bow, stern) [rad]


def test_a_python_pid_settles_the_paper_plant(tmp_path):
    paper, _ = auvdive.run(PAPER)  # the paper's PC-NMOL on the same scenario
    summary, log = auvdive.run(PAPER, controller=DepthPid(0.1), out=str(tmp_path / "pid"))
    assert summary["status"] == "ok"
    assert set(log["qp_status"]) == {"external"}
    # settled within the 5 cm band (metrics.settling_band) no later than
    # 1.25 times the paper's controller (27.8 s), without a constraint
    # violation (the pitch within 5 deg), and held there to 1 cm
    t_s = summary["settling_time"]
    assert t_s <= 1.25 * paper["settling_time"]
    assert summary["constraint_violations"] == 0
    assert summary["max_abs_pitch"] <= math.radians(5)
    assert summary["depth_rmse_settled"] < 0.01
    # the band check from the log itself
    after = log["t"] >= t_s
    assert np.all(np.abs(log["depth"][after] - 3.5) <= 0.05)
    assert np.any(np.abs(log["depth"][log["t"] < t_s - 0.05] - 3.5) > 0.05)
    # written like `auvdive run`
    assert (tmp_path / "pid" / "log.csv").is_file()


def test_an_exception_in_the_controller_propagates_after_the_files(tmp_path):
    calls = []

    def controller(obs):
        calls.append(obs)
        if len(calls) == 12:
            raise ZeroDivisionError("the controller divided by zero")
        return (0.0, 0.0)

    out = tmp_path / "failed"
    with pytest.raises(ZeroDivisionError, match="divided by zero"):
        auvdive.run(PAPER, controller=controller, out=str(out))
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"].startswith(
        "controller failed: ZeroDivisionError: the controller divided by zero at t = 1.1")
    assert len(read_log_csv(out / "log.csv")["t"]) == 12


def test_a_controller_returning_garbage_raises_value_error():
    with pytest.raises(ValueError, match="controller\\(obs\\)"):
        auvdive.run(PAPER, {"duration": 1}, controller=lambda obs: "dive")
    with pytest.raises(TypeError):
        auvdive.run(PAPER, controller=42)


def test_run_bad_input_names_the_key(tmp_path):
    with pytest.raises(auvdive.ScenarioError, match="reference.depthh"):
        auvdive.run(PAPER, {"reference.depthh": 2})
    with pytest.raises(ValueError, match="cannot open the scenario file"):
        auvdive.run(str(tmp_path / "none.yaml"))
