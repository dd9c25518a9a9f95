"""auvdive.Env: replaying the commands `auvdive run` logged reproduces that
run's true state (and the observer's estimate) sample by sample."""
import math

import numpy as np
import pytest

import auvdive
from conftest import MUJOCO, MUJOCO_SETS, PAPER, read_log_csv

STATE_COLUMNS = ["heave_vel", "pitch_rate", "depth", "pitch"]  # SNAME w, q, z, theta
EST_COLUMNS = ["heave_vel_est", "pitch_rate_est", "depth_est", "pitch_est"]


def replay(scenario, run_dir, overrides=None):
    """Steps an Env with the run's bow_cmd/stern_cmd; returns the largest
    differences of the true state and of the estimate, and the end flags."""
    log = read_log_csv(run_dir / "log.csv")
    n = len(log["t"])
    env = auvdive.Env(scenario, overrides)
    assert env.max_episode_steps == n - 1
    obs, info = env.reset()
    worst_state = worst_est = 0.0
    terminated = truncated = False
    for k in range(n):
        x_log = np.array([log[c][k] for c in STATE_COLUMNS])
        est_log = np.array([log[c][k] for c in EST_COLUMNS])
        assert info["t"] == pytest.approx(log["t"][k], abs=1e-12)
        worst_state = max(worst_state, np.max(np.abs(info["state"] - x_log)))
        worst_est = max(worst_est, np.max(np.abs(obs[4:8] - est_log)))
        if k == n - 1:
            break
        assert not (terminated or truncated), f"the episode ended at sample {k}"
        obs, reward, terminated, truncated, info = env.step(
            (log["bow_cmd"][k], log["stern_cmd"][k]))
        assert info["status"] == "ok"
    env.close()
    return worst_state, worst_est, terminated, truncated


def test_replay_reproduces_the_paper_run(paper_run):
    state, est, terminated, truncated = replay(PAPER, paper_run)
    assert state < 1e-9
    assert est < 1e-9
    assert truncated and not terminated


def test_replay_reproduces_the_mujoco_run(mujoco_run):
    state, est, terminated, truncated = replay(MUJOCO, mujoco_run, MUJOCO_SETS)
    assert state < 1e-9
    assert est < 1e-9
    assert truncated and not terminated


def test_a_different_command_gives_a_different_trajectory(paper_run):
    # the comparison above can fail: one command changed moves the state
    log = read_log_csv(paper_run / "log.csv")
    env = auvdive.Env(PAPER)
    env.reset()
    for k in range(20):
        bow = log["bow_cmd"][k] + (0.01 if k == 5 else 0.0)
        _, _, _, _, info = env.step((bow, log["stern_cmd"][k]))
    x_log = np.array([log[c][20] for c in STATE_COLUMNS])
    assert np.max(np.abs(info["state"] - x_log)) > 1e-6


def test_spaces_and_observation_layouts():
    env = auvdive.Env(PAPER)
    assert env.action_space.shape == (2,)
    assert env.action_space.dtype == np.float64
    np.testing.assert_allclose(env.action_space.high, np.radians([30, 25]))
    np.testing.assert_array_equal(env.action_space.low, -env.action_space.high)
    assert env.observation_space.shape == (10,)
    assert len(env.observation_names) == 10
    obs, info = env.reset()
    assert obs.shape == (10,) and obs.dtype == np.float64
    assert env.observation_space.contains(obs)
    # from rest at the surface, the reference 3.5 m, 0 rad
    np.testing.assert_array_equal(obs[:4], [0.0, 0.0, 3.5, 0.0])
    np.testing.assert_array_equal(info["state"], [0.0, 0.0, 0.0, 0.0])
    assert env.period == pytest.approx(0.1)
    assert env.max_episode_steps == 1000

    state_env = auvdive.Env(PAPER, observation="state")
    assert state_env.observation_space.shape == (8,)
    obs, info = state_env.reset()
    for _ in range(30):
        obs, _, _, _, info = state_env.step((0.1, -0.1))
    # the true state and the deflections as info reports them
    np.testing.assert_array_equal(obs[:4], info["state"])
    np.testing.assert_array_equal(obs[4:6], info["fins"])
    # 30 periods at the 5 deg/s rate limit, far from the deflection limit:
    # 3 s at the 5 deg/s rate limit is 0.26 rad of travel: the fins reached the command
    np.testing.assert_allclose(np.abs(obs[4:6]), [0.1, 0.1], atol=1e-12)


def test_reward_is_the_documented_one():
    env = auvdive.Env(PAPER, rate_penalty=2.0)
    obs, info = env.reset()
    before = info["u_applied"]
    obs, reward, _, _, info = env.step((0.3, 0.3))
    rate = (info["u_applied"] - before) / env.period
    e = info["state"][2] - obs[2]
    assert reward == pytest.approx(-e * e - 2.0 * float(rate @ rate), rel=1e-12)
    # the servo's rate limit (5 deg/s) caps the applied move of one period
    np.testing.assert_allclose(np.abs(rate), math.radians(5), rtol=1e-12)


def test_truncated_at_the_duration_then_step_raises():
    env = auvdive.Env(PAPER, {"duration": 1})
    env.reset()
    flags = [env.step((0.0, 0.0))[2:4] for _ in range(10)]
    assert flags[:-1] == [(False, False)] * 9
    assert flags[-1] == (False, True)
    with pytest.raises(RuntimeError, match="call reset"):
        env.step((0.0, 0.0))
    env.reset()  # a new episode
    env.step((0.0, 0.0))


def test_terminated_on_a_broach_and_on_a_failure():
    # full rise (bow and stern such that the vehicle climbs) until the hull
    # leaves the water: the depth band's low end is -diameter/2
    env = auvdive.Env(PAPER, {"reference.depth": 0.0, "initial.depth": 1.0})
    low, high = env.depth_band
    assert low == pytest.approx(-0.99 / 2)
    assert high == pytest.approx(5 + 0.99 / 2)
    env.reset()
    terminated = False
    for sign in (1.0, -1.0):
        env.reset()
        for _ in range(env.max_episode_steps):
            _, _, terminated, truncated, info = env.step((sign * 0.5, sign * 0.5))
            if terminated or truncated:
                break
        if terminated:
            break
    assert terminated
    assert not low <= info["state"][2] <= high
    # a non-finite command stops the loop: terminated, with the reason
    env.reset()
    _, _, terminated, truncated, info = env.step((math.nan, 0.0))
    assert terminated and not truncated
    assert "non-finite" in info["status"]


def test_seed_changes_only_the_sensor_noise():
    env = auvdive.Env(MUJOCO, {"duration": 0.2})
    a, _ = env.reset(seed=1)
    b, _ = env.reset(seed=1)
    c, info = env.reset(seed=2)
    np.testing.assert_array_equal(a, b)
    assert a[0] != c[0]  # depth measured with other noise
    np.testing.assert_array_equal(info["state"], [0, 0, 0, 0])


def test_bad_input_raises_with_the_command_line_messages(tmp_path):
    with pytest.raises(auvdive.ScenarioError, match="controller.typo"):
        auvdive.Env(PAPER, {"controller.typo": 1})
    with pytest.raises(ValueError, match="controller.type"):
        auvdive.Env(PAPER, {"controller.type": "fuzzy"})
    missing = str(tmp_path / "missing.yaml")
    with pytest.raises(ValueError, match="missing.yaml: cannot open the scenario file"):
        auvdive.Env(missing)
    with pytest.raises(ValueError, match="observation"):
        auvdive.Env(PAPER, observation="pixels")
    with pytest.raises(TypeError):
        auvdive.Env(PAPER, ["duration=1"])
    env = auvdive.Env(PAPER)
    with pytest.raises(RuntimeError, match="reset"):
        env.step((0.0, 0.0))
    env.reset()
    with pytest.raises(ValueError, match="bow, stern"):
        env.step((0.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="bow, stern"):
        env.step("up")
    with pytest.raises(ValueError, match="unknown option"):
        env.reset(options={"x": 1})
    env.close()
    with pytest.raises(RuntimeError, match="closed"):
        env.reset()
