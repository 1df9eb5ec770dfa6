"""Read a Detrive MCAP recording (from `detrive record`) into numpy.

    cd sim_adapters && ../.venv/bin/python examples/read_recording.py run.mcap --vehicle ego0

Each MCAP message is a protocol payload; `detrive_sim.protocol.decode`
turns it into the message. This gathers one vehicle's camera frames,
speeds and applied actions, step by step.
"""

from __future__ import annotations

import argparse

import numpy as np
from mcap.reader import make_reader

from detrive_sim import protocol as p
from detrive_sim.protocol import keys


def load(path: str, vehicle: str) -> dict[str, np.ndarray]:
    """``steps`` [n], ``images`` [n, h, w, 3] uint8, ``speed`` [n], ``controls`` [n, 3]."""
    frames: dict[tuple[int, int], np.ndarray] = {}
    speeds: dict[tuple[int, int], float] = {}
    actions: dict[tuple[int, int], tuple[float, float, float]] = {}
    with open(path, "rb") as f:
        for _schema, channel, message in make_reader(f).iter_messages():
            parsed = keys.parse(channel.topic)
            if parsed.vehicle != vehicle:
                continue
            if parsed.name == "camera":
                cam = p.decode(message.data, p.CameraFrame)
                fmt = cam.format
                rows = np.frombuffer(cam.data, np.uint8).reshape(fmt.height, fmt.stride_bytes)
                img = rows[:, : fmt.width * 3].reshape(fmt.height, fmt.width, 3)
                frames[(cam.header.episode, cam.header.step)] = img.copy()
            elif parsed.name == "speed":
                s = p.decode(message.data, p.Speed)
                speeds[(s.header.episode, s.header.step)] = s.speed_mps
            elif parsed.name == "action":
                a = p.decode(message.data, p.Action)
                c = a.controls
                actions[(a.header.episode, a.header.step)] = (c.steer, c.throttle, c.brake)
    steps = sorted(set(frames) & set(speeds))
    return {
        "steps": np.array([s for _e, s in steps]),
        "images": np.stack([frames[k] for k in steps]) if steps else np.zeros((0, 0, 0, 3), np.uint8),
        "speed": np.array([speeds[k] for k in steps], np.float32),
        "controls": np.array([actions.get(k, (np.nan,) * 3) for k in steps], np.float32).reshape(-1, 3),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("recording")
    ap.add_argument("--vehicle", default="ego0")
    args = ap.parse_args()
    data = load(args.recording, args.vehicle)
    for name, array in data.items():
        print(f"{name:<9} {array.dtype} {array.shape}")


if __name__ == "__main__":
    main()
