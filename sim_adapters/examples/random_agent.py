"""A random agent in the Detrive Gymnasium environment.

    cd sim_adapters && ../.venv/bin/python examples/random_agent.py --env detrive/SUMO-v0 --steps 200

Prints the return and the leaderboard events the episode produced.
"""

from __future__ import annotations

import argparse

import gymnasium as gym

import detrive_sim.envs


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--env", default="detrive/MuJoCo-Town-v0", choices=sorted(detrive_sim.envs.ENV_IDS))
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    env = gym.make(args.env, max_steps=args.steps)
    env.action_space.seed(args.seed)
    try:
        env.reset(seed=args.seed)
        total, events = 0.0, []
        while True:
            _obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
            total += reward
            events += [
                e for e in info["events"] if type(e).__name__ not in ("RouteProgress", "OutsideRouteLanes")
            ]
            if terminated or truncated:
                break
        print(f"return {total:.1f} m of progress, end: {info.get('end')}, events: {events or 'none'}")
    finally:
        env.close()


if __name__ == "__main__":
    main()
