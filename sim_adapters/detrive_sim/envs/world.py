"""The connection an environment drives through: a simulator adapter it
starts itself (one process per episode, seeded) or one already running
somewhere (local or remote), and a Python :class:`~detrive_sim.agent.Agent`
that claims the vehicles.
"""

from __future__ import annotations

import logging
import os
import signal
import socket
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from ..agent import Agent
from ..net import ZenohArgs

__all__ = ["Connection", "WorldOptions"]

log = logging.getLogger("detrive_sim.envs")

SIMULATORS = {"mujoco": "detrive_sim.mujoco", "sumo": "detrive_sim.sumo"}
DEFAULT_SCENARIO = {"mujoco": "val-straight-0", "sumo": "sumo-val-grid3-0"}


@dataclass
class WorldOptions:
    """Which world to drive and how to reach it."""

    simulator: str = "mujoco"
    """``mujoco`` or ``sumo`` (when the environment starts the simulator)."""
    scenario: str | None = None
    """A scenario of the simulator's suites (default: a validation route)."""
    vehicles: int = 1
    width: int = 256
    height: int = 256
    max_steps: int | None = None
    """End each episode after this many steps (truncation)."""
    endpoint: str | None = None
    """Connect to a simulator already running there (``tcp/host:port``)
    instead of starting one; ``world`` names its world."""
    world: str = "gym"
    timeout_s: float = 120.0
    extra_args: list[str] = field(default_factory=list)
    """More flags for the simulator's ``run`` command."""


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Connection:
    """A simulator (started here or reached at ``endpoint``) and an agent on it."""

    def __init__(self, options: WorldOptions) -> None:
        if options.simulator not in SIMULATORS:
            raise ValueError(f"simulator {options.simulator!r}: choose from {', '.join(SIMULATORS)}")
        self.options = options
        self.process: subprocess.Popen | None = None
        self.agent: Agent | None = None
        self.session = None
        self.episode_over = False
        """Set by the environments when the simulator reported the episode's end."""
        self._log = tempfile.NamedTemporaryFile(prefix="detrive-env-", suffix=".log", delete=False)  # noqa: SIM115

    @property
    def managed(self) -> bool:
        return self.options.endpoint is None

    def start(self, seed: int | None) -> Agent:
        """A fresh episode: (re)starts a managed simulator with ``seed``; for a
        running one, keeps the agent (the next episode is the simulator's)."""
        o = self.options
        if not self.managed:
            if self.agent is None:
                self.session = ZenohArgs(connect=[o.endpoint]).open()
                self.agent = Agent(self.session, o.world, timeout_s=o.timeout_s)
            return self.agent
        self.stop()
        self.episode_over = False
        port = _free_port()
        endpoint = f"tcp/127.0.0.1:{port}"
        cmd = [
            sys.executable, "-m", SIMULATORS[o.simulator], "run",
            "--scenario", o.scenario or DEFAULT_SCENARIO[o.simulator],
            "--vehicles", str(o.vehicles),
            "--width", str(o.width), "--height", str(o.height),
            "--world", o.world, "--listen", endpoint,
            "--wait-agents-s", str(o.timeout_s),
            "--deadline-ms", str(int(o.timeout_s * 1000)),
        ]  # fmt: skip
        if seed is not None:
            cmd += ["--seed", str(seed)]
        if o.max_steps is not None:
            cmd += ["--max-steps", str(o.max_steps)]
        cmd += o.extra_args
        here = Path(__file__).resolve().parents[2]  # sim_adapters/
        self.process = subprocess.Popen(
            cmd, cwd=here, stdout=subprocess.DEVNULL, stderr=self._log, start_new_session=True
        )
        self.session = ZenohArgs(connect=[endpoint]).open()
        try:
            self.agent = Agent(self.session, o.world, timeout_s=o.timeout_s)
        except Exception:
            self.stop()
            raise RuntimeError(f"the simulator did not come up; its log: {self._log.name}") from None
        return self.agent

    def stop(self) -> None:
        if self.agent is not None:
            self.agent.close()
            self.agent = None
        if self.session is not None:
            self.session.close()
            self.session = None
        if self.process is not None:
            if self.episode_over:
                # Its episode is over: let it write its summary and exit by itself.
                try:
                    self.process.wait(15)
                except subprocess.TimeoutExpired:
                    log.warning("the simulator did not exit after its episode; stopping it")
            if self.process.poll() is None:
                os.killpg(self.process.pid, signal.SIGTERM)
                try:
                    self.process.wait(10)
                except subprocess.TimeoutExpired:
                    os.killpg(self.process.pid, signal.SIGKILL)
                    self.process.wait()
            self.process = None

    def close(self) -> None:
        self.stop()
        self._log.close()
