"""Helpers shared by the simulator tests: drive a world's first ego with
a controller until its route ends, and pick events of one kind."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from detrive_sim import protocol as p


def drive(world: Any, controls: Callable[[Any], p.Controls], steps: int) -> list[p.EventKind]:
    """Up to ``steps`` steps of ego 0 (any world of the ``EpisodeWorld`` shape); its events."""
    events: list[p.EventKind] = []
    for _ in range(steps):
        if world.egos[0].monitor.ended is not None:
            break
        world.apply(0, controls(world))
        events += world.step()[0]
    return events


def only(events: list[p.EventKind], kind: type) -> list:
    return [e for e in events if isinstance(e, kind)]
