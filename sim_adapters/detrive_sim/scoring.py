"""CARLA leaderboard 1.0 scores from a route's events (DESIGN.md, Evaluation).

Per route: driving score = route completion x infraction penalty. Penalty
factors: pedestrian 0.50, vehicle 0.60, static 0.65, red light 0.70, stop
sign 0.80, one factor per infraction; driving outside the route's lanes
multiplies by (1 - the share of the route driven outside). Infractions per
km: total count over total km driven, across routes.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from . import protocol as p

__all__ = ["PENALTIES", "RouteScore", "results", "score_route", "summarise", "table"]

PENALTIES = {
    "collisions_pedestrian": 0.50,
    "collisions_vehicle": 0.60,
    "collisions_layout": 0.65,
    "red_light": 0.70,
    "stop_sign": 0.80,
}
COLLISION_KEYS = {
    p.CollisionTarget.PEDESTRIAN: "collisions_pedestrian",
    p.CollisionTarget.VEHICLE: "collisions_vehicle",
    p.CollisionTarget.STATIC: "collisions_layout",
}


@dataclass
class RouteScore:
    """One route's result."""

    name: str
    route_length_m: float
    completion: float
    """0..1."""
    penalty: float
    driving_score: float
    driven_m: float
    outside_lanes_m: float
    end: str
    infractions: dict[str, int] = field(default_factory=dict)


def score_route(
    name: str, events: list[p.EventKind], *, route_length_m: float, driven_m: float, end: p.EndReason
) -> RouteScore:
    """Scores one route from its events, in order."""
    counts = dict.fromkeys(
        (*PENALTIES, "outside_route_lanes", "route_deviation", "agent_blocked", "route_timeout"), 0
    )
    completed = 0.0
    outside = 0.0
    # Steps end with their RouteProgress; an excursion outside the lanes is a run of steps outside.
    outside_this_step = outside_last_step = False
    for kind in events:
        if isinstance(kind, p.OutsideRouteLanes):
            if not (outside_this_step or outside_last_step):
                counts["outside_route_lanes"] += 1
            outside_this_step = True
        elif isinstance(kind, p.RouteProgress):
            outside_last_step, outside_this_step = outside_this_step, False
        if isinstance(kind, p.Collision):
            counts[COLLISION_KEYS[kind.target]] += 1
        elif isinstance(kind, p.RedLight):
            counts["red_light"] += 1
        elif isinstance(kind, p.StopSign):
            counts["stop_sign"] += 1
        elif isinstance(kind, p.OutsideRouteLanes):
            outside += kind.distance_m
        elif isinstance(kind, p.RouteProgress):
            completed = max(completed, kind.completed_m)
        elif isinstance(kind, p.RouteDeviation):
            counts["route_deviation"] += 1
        elif isinstance(kind, p.AgentBlocked):
            counts["agent_blocked"] += 1
        elif isinstance(kind, p.RouteTimeout):
            counts["route_timeout"] += 1
    completion = (
        1.0 if end == p.EndReason.ROUTE_COMPLETED else min(1.0, completed / max(route_length_m, 1e-9))
    )
    penalty = 1.0
    for key, factor in PENALTIES.items():
        penalty *= factor ** counts[key]
    penalty *= max(0.0, 1.0 - outside / max(route_length_m, 1e-9))
    return RouteScore(
        name,
        route_length_m,
        completion,
        penalty,
        100.0 * completion * penalty,
        driven_m,
        outside,
        end.name.lower(),
        counts,
    )


def summarise(scores: list[RouteScore]) -> dict:
    """The leaderboard's global figures: mean scores and infractions per km."""
    n = max(len(scores), 1)
    km = max(sum(s.driven_m for s in scores) / 1000.0, 1e-9)
    keys = scores[0].infractions.keys() if scores else []
    return {
        "routes": len(scores),
        "driving_score": sum(s.driving_score for s in scores) / n,
        "route_completion": 100.0 * sum(s.completion for s in scores) / n,
        "infraction_penalty": sum(s.penalty for s in scores) / n,
        "km_driven": km,
        "infractions_per_km": {k: sum(s.infractions[k] for s in scores) / km for k in keys},
        "outside_lanes_per_km": sum(s.outside_lanes_m for s in scores) / 1000.0 / km,
    }


def results(scores: list[RouteScore]) -> dict:
    """The results file: ``global`` figures and one entry per route (DS and RC in 0-100)."""
    total = summarise(scores)
    return {
        "global": {
            "driving_score": total["driving_score"],
            "route_completion": total["route_completion"],
            "infraction_penalty": total["infraction_penalty"],
            "km_driven": total["km_driven"],
            "infractions_per_km": total["infractions_per_km"],
        },
        "routes": [
            {
                "route": s.name,
                "route_length_m": s.route_length_m,
                "driving_score": s.driving_score,
                "route_completion": 100.0 * s.completion,
                "infraction_penalty": s.penalty,
                "status": s.end,
                "driven_m": s.driven_m,
                "outside_lanes_m": s.outside_lanes_m,
                "infractions": s.infractions,
            }
            for s in scores
        ],
    }


def table(scores: list[RouteScore]) -> str:
    """A printable leaderboard table: one row per route, then the totals."""
    head = f"{'route':<28} {'DS':>6} {'RC %':>6} {'IP':>5} "
    head += f"{'ped':>4} {'veh':>4} {'stat':>4} {'red':>4} {'out m':>6}  end"
    lines = [head, "-" * len(head)]
    for s in scores:
        i = s.infractions
        lines.append(
            f"{s.name:<28} {s.driving_score:>6.1f} {100 * s.completion:>6.1f} {s.penalty:>5.2f} "
            f"{i['collisions_pedestrian']:>4} {i['collisions_vehicle']:>4} {i['collisions_layout']:>4} "
            f"{i['red_light']:>4} {s.outside_lanes_m:>6.1f}  {s.end}"
        )
    total = summarise(scores)
    lines.append("-" * len(head))
    lines.append(
        f"{'mean':<28} {total['driving_score']:>6.1f} {total['route_completion']:>6.1f} "
        f"{total['infraction_penalty']:>5.2f}   ({total['km_driven']:.2f} km driven)"
    )
    per_km = ", ".join(f"{k} {v:.2f}" for k, v in total["infractions_per_km"].items() if v)
    lines.append(f"infractions per km: {per_km or 'none'}")
    return "\n".join(lines)
