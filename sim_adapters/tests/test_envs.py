"""The Gymnasium and PettingZoo environments over real Zenoh and a real
simulator process: the libraries' own checkers, and an episode through
the environment against the same actions sent by the Rust bridge."""

from __future__ import annotations

import json
import socket
import subprocess
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import parallel_api_test

import detrive_sim.envs
from detrive_sim import protocol as p
from detrive_sim.envs import DetriveEnv, DetriveParallelEnv

ROOT = Path(__file__).resolve().parents[2]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


DETRIVE = ROOT / "target" / "release" / "detrive"


def test_the_registered_ids_make_environments() -> None:
    assert set(detrive_sim.envs.ENV_IDS) <= set(gym.registry)
    env = gym.make("detrive/MuJoCo-Town-v0", width=128, height=128)
    try:
        assert env.observation_space["image"].shape == (128, 128, 3)
        assert env.action_space.shape == (3,)
    finally:
        env.close()


def test_gymnasium_env_checker_passes() -> None:
    env = DetriveEnv(simulator="mujoco", scenario="val-straight-0", width=64, height=64, max_steps=15)
    try:
        check_env(env, skip_render_check=True)
    finally:
        env.close()


def test_pettingzoo_parallel_api_test_passes() -> None:
    env = DetriveParallelEnv(
        simulator="mujoco", scenario="val-town-0", vehicles=2, width=64, height=64, max_steps=12
    )
    try:
        parallel_api_test(env, num_cycles=20)
    finally:
        env.close()


def _summary(path: Path) -> dict:
    data = json.loads(path.read_text())
    route = data["routes"][0]
    return {
        "steps": data["steps"],
        "route": {k: route[k] for k in ("driving_score", "route_completion", "infractions", "status")},
        "events": data["episodes"][0]["events"],
    }


def test_an_episode_through_gymnasium_scores_as_the_same_actions_through_the_rust_bridge(tmp_path) -> None:
    assert DETRIVE.exists(), f"{DETRIVE} is missing: `make build` first"
    steps, seed, scenario = 120, 11, "val-town-0"
    # Through the environment: the constant controls of `detrive serve --policy constant`.
    gym_summary = tmp_path / "gym.json"
    env = DetriveEnv(
        simulator="mujoco",
        scenario=scenario,
        max_steps=steps,
        extra_args=["--summary-json", str(gym_summary)],
    )
    try:
        env.reset(seed=seed)
        rewards, events = [], []
        for _ in range(steps + 5):
            _obs, reward, terminated, truncated, info = env.step(np.array([0.0, 0.5, 0.0], np.float32))
            rewards.append(reward)
            events += info["events"]
            if terminated or truncated:
                break
        assert truncated
        assert not terminated
    finally:
        env.close()
    # The same scenario and seed, driven by the Rust bridge.
    rust_summary = tmp_path / "rust.json"
    sim_at = f"tcp/127.0.0.1:{free_port()}"
    sim = subprocess.Popen(
        [
            sys.executable, "-m", "detrive_sim.mujoco", "run", "--scenario", scenario, "--seed", str(seed),
            "--max-steps", str(steps), "--world", "gym", "--listen", sim_at,
            "--summary-json", str(rust_summary), "--deadline-ms", "60000",
        ],
        cwd=ROOT / "sim_adapters", stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
    )  # fmt: skip
    agent = subprocess.run(
        [str(DETRIVE), "serve", "--policy", "constant", "--world", "gym", "--exit-with-world",
         "--connect", sim_at, "--report-every-s", "0", "--wait-s", "60"],
        capture_output=True, text=True, timeout=300, check=False,
    )  # fmt: skip
    assert agent.returncode == 0, agent.stderr
    assert sim.wait(60) == 0, sim.stderr.read() if sim.stderr else ""
    assert _summary(gym_summary) == _summary(rust_summary)
    # The environment's rewards add up to the route progress the simulator scored.
    driven = json.loads(gym_summary.read_text())["routes"][0]
    assert sum(rewards) == pytest.approx(driven["route_completion"] / 100 * driven["route_length_m"], abs=0.6)


def test_a_short_ppo_run_learns_through_the_environment(tmp_path) -> None:
    out = tmp_path / "ppo.zip"
    done = subprocess.run(
        [sys.executable, str(ROOT / "sim_adapters" / "examples" / "train_ppo.py"), "--timesteps", "128",
         "--episode-steps", "64", "--out", str(out)],
        cwd=ROOT / "sim_adapters", capture_output=True, text=True, timeout=600, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "2 episodes" in done.stdout, done.stdout
    assert out.stat().st_size > 10_000


def test_the_examples_run_and_a_recording_reads_into_numpy(tmp_path) -> None:
    assert DETRIVE.exists(), f"{DETRIVE} is missing: `make build` first"
    examples = ROOT / "sim_adapters" / "examples"
    done = subprocess.run(
        [sys.executable, str(examples / "random_agent.py"), "--env", "detrive/MuJoCo-v0", "--steps", "20"],
        cwd=ROOT / "sim_adapters", capture_output=True, text=True, timeout=300, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "return" in done.stdout
    # Record 30 steps of a MuJoCo drive served by the Rust bridge, then read it back.
    mcap_file = tmp_path / "run.mcap"
    rec_at, sim_at = f"tcp/127.0.0.1:{free_port()}", f"tcp/127.0.0.1:{free_port()}"
    recorder = subprocess.Popen(
        [str(DETRIVE), "record", "--listen", rec_at, "--world", "rec", "--out", str(mcap_file),
         "--exit-with-world"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    assert "recording" in (recorder.stderr.readline() if recorder.stderr else "")
    sim = subprocess.Popen(
        [sys.executable, "-m", "detrive_sim.mujoco", "run", "--scenario", "val-straight-0",
         "--max-steps", "30", "--world", "rec", "--listen", sim_at,
         "--connect", rec_at],
        cwd=ROOT / "sim_adapters", stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )  # fmt: skip
    agent = subprocess.run(
        [str(DETRIVE), "serve", "--policy", "constant", "--world", "rec", "--exit-with-world", "--connect",
         sim_at, "--connect", rec_at, "--report-every-s", "0", "--wait-s", "60"],
        capture_output=True, text=True, timeout=300, check=False,
    )  # fmt: skip
    assert agent.returncode == 0, agent.stderr
    assert sim.wait(60) == 0
    assert recorder.wait(30) == 0
    sys.path.insert(0, str(examples))
    try:
        from read_recording import load
    finally:
        sys.path.pop(0)
    data = load(str(mcap_file), "ego0")
    assert data["steps"].tolist() == list(range(30))
    assert data["images"].shape == (30, 256, 256, 3)
    assert np.allclose(data["controls"], [[0.0, 0.5, 0.0]] * 30)


def test_the_agent_keeps_the_events_of_a_bounded_number_of_steps(monkeypatch) -> None:
    from detrive_sim import agent

    monkeypatch.setattr(agent, "EVENT_STEPS_KEPT", 3)
    state = agent._Vehicle()
    for step in range(5):
        state.remember(0, step, p.RedLight(step))
    state.remember(0, 4, p.RedLight(9))
    assert list(state.events) == [(0, 2), (0, 3), (0, 4)], "the oldest steps go first"
    assert state.events[(0, 4)] == [p.RedLight(4), p.RedLight(9)]
