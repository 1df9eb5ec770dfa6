"""The leaderboard scorer against hand-computed cases, one per rule."""

from __future__ import annotations

import pytest

from detrive_sim import protocol as p
from detrive_sim import scoring

COMPLETED = p.EndReason.ROUTE_COMPLETED


def steps(n: int, total: float = 300.0, start: float = 0.0, every: float = 1.0) -> list[p.EventKind]:
    return [p.RouteProgress(start + every * (k + 1), total) for k in range(n)]


def score(events, end=COMPLETED, length=300.0, driven=300.0) -> scoring.RouteScore:
    return scoring.score_route("r", events, route_length_m=length, driven_m=driven, end=end)


def test_a_clean_completed_route_scores_100() -> None:
    s = score(steps(300))
    assert (s.driving_score, s.completion, s.penalty) == (100.0, 1.0, 1.0)
    assert s.end == "route_completed"


@pytest.mark.parametrize(
    ("kind", "key", "factor"),
    [
        (p.Collision(p.CollisionTarget.PEDESTRIAN, 7, 1.0), "collisions_pedestrian", 0.50),
        (p.Collision(p.CollisionTarget.VEHICLE, 8, 1.0), "collisions_vehicle", 0.60),
        (p.Collision(p.CollisionTarget.STATIC, None, 1.0), "collisions_layout", 0.65),
        (p.RedLight(3), "red_light", 0.70),
        (p.StopSign(4), "stop_sign", 0.80),
    ],
)
def test_each_infraction_multiplies_its_factor_once_per_occurrence(kind, key, factor) -> None:
    once = score([*steps(10), kind, *steps(290, start=10)])
    assert once.infractions[key] == 1
    assert once.penalty == pytest.approx(factor)
    assert once.driving_score == pytest.approx(100 * factor)
    twice = score([kind, *steps(10), kind, *steps(290, start=10)])
    assert twice.penalty == pytest.approx(factor * factor)


def test_infractions_multiply_together() -> None:
    events = [p.Collision(p.CollisionTarget.VEHICLE, 1, 1.0), p.RedLight(0), *steps(300)]
    assert score(events).penalty == pytest.approx(0.6 * 0.7)


def test_driving_outside_the_lanes_multiplies_by_one_minus_its_share() -> None:
    # 30 m outside a 300 m route in two excursions: steps 3-5 (3 x 5 m) and step 9 (15 m).
    events: list[p.EventKind] = []
    for k in range(300):
        if 3 <= k <= 5:
            events.append(p.OutsideRouteLanes(5.0))
        if k == 9:
            events.append(p.OutsideRouteLanes(15.0))
        events.append(p.RouteProgress(k + 1.0, 300.0))
    s = score(events)
    assert s.outside_lanes_m == pytest.approx(30.0)
    assert s.penalty == pytest.approx(0.9)
    assert s.infractions["outside_route_lanes"] == 2


@pytest.mark.parametrize(
    ("kind", "end", "key"),
    [
        (p.RouteDeviation(31.0), p.EndReason.ROUTE_DEVIATION, "route_deviation"),
        (p.AgentBlocked(180.0), p.EndReason.AGENT_BLOCKED, "agent_blocked"),
        (p.RouteTimeout(245.0, 245.0), p.EndReason.ROUTE_TIMEOUT, "route_timeout"),
    ],
)
def test_ending_early_keeps_the_completion_reached(kind, end, key) -> None:
    s = score([*steps(120), kind], end=end)
    assert s.completion == pytest.approx(0.4)
    assert s.penalty == 1.0
    assert s.driving_score == pytest.approx(40.0)
    assert s.infractions[key] == 1
    assert s.end == end.name.lower()


def test_global_figures_average_routes_and_count_infractions_per_km_driven() -> None:
    a = scoring.score_route(
        "a",
        [p.Collision(p.CollisionTarget.VEHICLE, 1, 1.0), *steps(500, 500.0)],
        route_length_m=500.0,
        driven_m=500.0,
        end=COMPLETED,
    )
    b = scoring.score_route(
        "b",
        [*steps(750, 1500.0), p.Collision(p.CollisionTarget.PEDESTRIAN, 2, 1.0), p.RouteTimeout(1, 1)],
        route_length_m=1500.0,
        driven_m=1500.0,
        end=p.EndReason.ROUTE_TIMEOUT,
    )
    total = scoring.summarise([a, b])
    assert total["driving_score"] == pytest.approx((60.0 + 50.0 * 0.5) / 2)
    assert total["route_completion"] == pytest.approx((100.0 + 50.0) / 2)
    assert total["km_driven"] == pytest.approx(2.0)
    assert total["infractions_per_km"]["collisions_vehicle"] == pytest.approx(0.5)
    assert total["infractions_per_km"]["collisions_pedestrian"] == pytest.approx(0.5)
    assert total["infractions_per_km"]["route_timeout"] == pytest.approx(0.5)
    out = scoring.results([a, b])
    assert set(out) == {"global", "routes"}
    assert out["routes"][1]["status"] == "route_timeout"
    assert out["routes"][1]["route_completion"] == pytest.approx(50.0)
