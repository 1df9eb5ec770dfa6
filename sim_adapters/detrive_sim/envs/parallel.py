"""A PettingZoo ``ParallelEnv`` over the Detrive protocol: every ego
vehicle of one MuJoCo or SUMO world, stepped together in lockstep."""

from __future__ import annotations

import functools
from typing import ClassVar

from pettingzoo import ParallelEnv

from .. import protocol as p
from .spaces import END_TERMINATES, action_space, controls, observation, observation_space, progress
from .world import Connection, WorldOptions

__all__ = ["DetriveParallelEnv"]


class DetriveParallelEnv(ParallelEnv):
    """The egos of one world (``vehicles`` of them) as PettingZoo agents
    ``ego0`` ...; spaces, rewards and ends as :class:`~detrive_sim.envs.DetriveEnv`.
    An ego whose route ends leaves ``agents``; the others drive on."""

    metadata: ClassVar[dict] = {"name": "detrive_parallel_v0", "render_modes": []}

    def __init__(self, **world) -> None:
        self.options = WorldOptions(**world)
        self.possible_agents = [f"ego{i}" for i in range(self.options.vehicles)]
        self.agents: list[str] = []
        self.connection = Connection(self.options)
        self._obs: dict = {}
        self._progress: dict[str, float] = {}
        self._episode: int | None = None

    @functools.cache  # noqa: B019 - one space per agent, for the env's life
    def observation_space(self, agent: str):
        return observation_space(self.options.width, self.options.height)

    @functools.cache  # noqa: B019
    def action_space(self, agent: str):
        return action_space()

    def reset(self, seed: int | None = None, options: dict | None = None):
        client = self.connection.start(seed)
        self.agents = [str(v) for v in client.vehicles]
        after = None if self.connection.managed else self._episode  # as in DetriveEnv.reset
        self._obs = {a: client.first_step(a, after, timeout_s=self.options.timeout_s) for a in self.agents}
        self._episode = next(iter(self._obs.values())).header.episode
        self._progress = dict.fromkeys(self.agents, 0.0)
        return (
            {a: observation(o) for a, o in self._obs.items()},
            {a: {"step": 0, "episode_number": self._episode, "events": []} for a in self.agents},
        )

    def step(self, actions: dict):
        client = self.connection.agent
        assert client is not None
        for a in self.agents:
            client.act(self._obs[a], controls(actions[a]))
        obs, rewards, terms, truncs, infos = {}, {}, {}, {}, {}
        for a in list(self.agents):
            current = self._obs[a]
            nxt = client.next_step(a, current.header, timeout_s=self.options.timeout_s)
            events = client.events(a, current.header.episode, current.header.step)
            done = progress(events)
            rewards[a] = 0.0
            if done is not None:
                rewards[a], self._progress[a] = done - self._progress[a], done
            infos[a] = {
                "step": current.header.step,
                "episode_number": current.header.episode,
                "events": events,
            }
            if isinstance(nxt, p.EpisodeEnd):
                infos[a]["route_completion"] = nxt.route_completion
                infos[a]["end"] = nxt.reason.name.lower()
                terms[a] = nxt.reason in END_TERMINATES
                truncs[a] = not terms[a]
                obs[a] = observation(current)
                self.agents.remove(a)
                del self._obs[a]
            else:
                terms[a] = truncs[a] = False
                self._obs[a] = nxt
                obs[a] = observation(nxt)
        if not self.agents:
            self.connection.episode_over = True
        return obs, rewards, terms, truncs, infos

    def close(self) -> None:
        self.connection.close()
