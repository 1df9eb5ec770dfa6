"""A Gymnasium environment over the Detrive protocol: one ego vehicle of a
MuJoCo or SUMO world, driven step by step in lockstep."""

from __future__ import annotations

from typing import ClassVar

import gymnasium as gym

from .. import protocol as p
from .spaces import END_TERMINATES, action_space, controls, observation, observation_space, progress
from .world import Connection, WorldOptions

__all__ = ["DetriveEnv"]


class DetriveEnv(gym.Env):
    """One ego vehicle as a Gymnasium environment.

    Observations: ``image`` (RGB, height x width x 3), ``speed`` (m/s),
    ``command`` (the six navigation commands, 0 = follow lane) and
    ``target_point`` (metres, ego frame: x forward, y left). Actions:
    ``[steer, throttle, brake]``. The reward is the route progress of the
    step in metres; ``info["events"]`` holds the step's leaderboard events,
    ``info["step"]`` and ``info["episode_number"]`` the protocol's step and
    episode (not ``info["episode"]``, which wrappers use for statistics),
    and at the end ``info["route_completion"]`` the share of the route driven.
    ``terminated`` follows the leaderboard's ends (route completed, route
    deviation, blocked), ``truncated`` a timeout or ``max_steps``.

    Keyword arguments are those of :class:`~detrive_sim.envs.world.WorldOptions`:
    ``simulator`` (``mujoco`` | ``sumo``), ``scenario``, ``width``,
    ``height``, ``max_steps``, and ``endpoint`` + ``world`` to drive a
    simulator that is already running instead of starting one per episode.
    """

    metadata: ClassVar[dict] = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(self, render_mode: str | None = None, **world) -> None:
        super().__init__()
        self.options = WorldOptions(**world)
        if self.options.vehicles != 1:
            raise ValueError("DetriveEnv drives one vehicle; use DetriveParallelEnv for several")
        self.render_mode = render_mode
        self.observation_space = observation_space(self.options.width, self.options.height)
        self.action_space = action_space()
        self.connection = Connection(self.options)
        self._obs = None
        self._vehicle = "ego0"
        self._episode: int | None = None
        self._progress = 0.0

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        agent = self.connection.start(seed)
        self._vehicle = str(agent.vehicles[0])
        # A simulator started for this episode numbers it afresh; a running one goes on.
        after = None if self.connection.managed else self._episode
        self._obs = agent.first_step(self._vehicle, after, timeout_s=self.options.timeout_s)
        self._episode = self._obs.header.episode
        self._progress = 0.0
        return observation(self._obs), {"step": 0, "episode_number": self._episode, "events": []}

    def step(self, action):
        if self._obs is None:
            raise RuntimeError("call reset() first")
        agent = self.connection.agent
        assert agent is not None
        current = self._obs
        agent.act(current, controls(action))
        nxt = agent.next_step(self._vehicle, current.header, timeout_s=self.options.timeout_s)
        events = agent.events(self._vehicle, current.header.episode, current.header.step)
        done = progress(events)
        reward = 0.0
        if done is not None:
            reward, self._progress = done - self._progress, done
        info = {"step": current.header.step, "episode_number": current.header.episode, "events": events}
        if isinstance(nxt, p.EpisodeEnd):
            self.connection.episode_over = True
            info["route_completion"] = nxt.route_completion
            info["end"] = nxt.reason.name.lower()
            terminated = nxt.reason in END_TERMINATES
            self._obs = None
            return observation(current), reward, terminated, not terminated, info
        self._obs = nxt
        return observation(nxt), reward, False, False, info

    def render(self):
        if self.render_mode == "rgb_array" and self._obs is not None:
            return self._obs.image
        return None

    def close(self) -> None:
        self.connection.close()
        super().close()
