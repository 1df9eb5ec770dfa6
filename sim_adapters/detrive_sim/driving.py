"""Car-following shared by the adapters' traffic and experts."""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["Idm"]


@dataclass(frozen=True)
class Idm:
    """The intelligent driver model with its parameters."""

    a_max: float
    """Maximum acceleration, m/s^2."""
    b: float
    """Comfortable deceleration, m/s^2."""
    s0: float
    """Gap kept at standstill, m."""
    headway_s: float

    def acceleration(self, v: float, v0: float, gap_m: float | None, v_lead: float) -> float:
        """At speed ``v`` with desired speed ``v0``, ``gap_m`` behind a leader
        at ``v_lead`` (``None``: free road), m/s^2."""
        free = 1.0 - (v / max(v0, 0.1)) ** 4
        if gap_m is None:
            return self.a_max * free
        s_star = self.s0 + max(
            0.0, v * self.headway_s + v * (v - v_lead) / (2 * math.sqrt(self.a_max * self.b))
        )
        return self.a_max * (free - (s_star / max(gap_m, 0.1)) ** 2)
