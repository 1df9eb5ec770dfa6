"""A short reinforcement-learning run with Stable-Baselines3 (PPO) in the
Detrive Gymnasium environment: the camera, speed, command and target
point in, steer / throttle / brake out, route progress as the reward.

    cd sim_adapters && ../.venv/bin/python examples/train_ppo.py --timesteps 2048 --out ppo-detrive.zip

This shows the wiring, not a driving policy: a useful one needs far more
steps (and a faster simulator loop) than a 2-core machine gives in minutes.
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
from stable_baselines3 import PPO

import detrive_sim.envs


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--env", default="detrive/MuJoCo-v0", choices=sorted(detrive_sim.envs.ENV_IDS))
    ap.add_argument("--timesteps", type=int, default=2048)
    ap.add_argument("--episode-steps", type=int, default=200, help="truncate episodes after this many steps")
    ap.add_argument("--size", type=int, default=64, help="camera width and height")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default="ppo-detrive.zip")
    args = ap.parse_args()
    env = gym.make(args.env, width=args.size, height=args.size, max_steps=args.episode_steps)
    try:
        model = PPO(
            "MultiInputPolicy",
            env,
            n_steps=min(256, args.timesteps),
            batch_size=min(64, args.timesteps),
            n_epochs=2,
            seed=args.seed,
            verbose=0,
        )
        start = time.perf_counter()
        model.learn(total_timesteps=args.timesteps)
        elapsed = time.perf_counter() - start
        model.save(args.out)
        returns = [ep["r"] for ep in model.ep_info_buffer]
        mean = sum(returns) / len(returns) if returns else float("nan")
        print(
            f"PPO: {args.timesteps} steps in {elapsed:.0f} s ({args.timesteps / elapsed:.1f} steps/s), "
            f"{len(returns)} episodes, mean return {mean:.1f} m of progress; saved {args.out}"
        )
    finally:
        env.close()


if __name__ == "__main__":
    main()
