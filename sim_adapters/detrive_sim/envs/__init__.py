"""Gymnasium and PettingZoo environments over the Detrive protocol.

Any Detrive world (MuJoCo or SUMO, started here per episode or running
elsewhere) as a standard environment, with the step-exact lockstep
protocol underneath::

    import gymnasium as gym
    import detrive_sim.envs  # registers the ids below

    env = gym.make("detrive/MuJoCo-Town-v0")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Registered ids (keyword arguments of :class:`DetriveEnv` override them):
``detrive/MuJoCo-v0`` (a straight validation road), ``detrive/MuJoCo-Town-v0``
(a town route with traffic), ``detrive/SUMO-v0`` (a SUMO city route).
:class:`DetriveParallelEnv` is the PettingZoo environment of several egos.
"""

from __future__ import annotations

import gymnasium as gym

from .gym_env import DetriveEnv
from .parallel import DetriveParallelEnv
from .world import WorldOptions

__all__ = ["ENV_IDS", "DetriveEnv", "DetriveParallelEnv", "WorldOptions"]

ENV_IDS = {
    "detrive/MuJoCo-v0": {"simulator": "mujoco", "scenario": "val-straight-0"},
    "detrive/MuJoCo-Town-v0": {"simulator": "mujoco", "scenario": "val-town-0"},
    "detrive/SUMO-v0": {"simulator": "sumo", "scenario": "sumo-val-grid3-0"},
}

for _id, _kwargs in ENV_IDS.items():
    if _id not in gym.registry:
        gym.register(_id, entry_point="detrive_sim.envs:DetriveEnv", kwargs=_kwargs)
