"""Trajectory plots: what a trace keeps, and the PNG it makes."""

from __future__ import annotations

import numpy as np
import pytest

from detrive_sim import plots, scoring
from detrive_sim import protocol as p

GO = p.Controls(0.1, 0.5, 0.0)


def test_a_trace_marks_infractions_but_not_progress_or_lane_keeping() -> None:
    trace = plots.Trace()
    red = (12.5, p.TrafficLightState.RED)
    trace.add(
        np.array([1.0, 2.0]),
        3.0,
        [p.RouteProgress(0.1, 1.0), p.OutsideRouteLanes(0.5)],
        time_s=0.05,
        controls=GO,
        stop=red,
    )
    kinds = [p.Collision(p.CollisionTarget.PEDESTRIAN, 7, 100.0)]
    trace.add(np.array([2.0, 2.0]), 4.0, kinds, time_s=0.1, controls=p.Controls.BRAKE, stop=None)
    assert trace.xy == [(1.0, 2.0), (2.0, 2.0)]
    assert trace.speed_mps == [3.0, 4.0]
    assert trace.time_s == [0.05, 0.1]
    assert trace.controls == [(0.1, 0.5, 0.0), (0.0, 0.0, 1.0)]
    assert trace.stop_m[0] == 12.5
    assert np.isnan(trace.stop_m[1])
    assert trace.light == ["red", ""]
    assert trace.events == [(0.1, 2.0, 2.0, "collision (pedestrian)")]


def test_the_csv_has_a_row_per_step_with_its_events(tmp_path) -> None:
    trace = plots.Trace()
    for k in range(3):
        stop = (30.0 - 10 * k, p.TrafficLightState.YELLOW) if k < 2 else None
        kinds = [p.RedLight(3), p.Collision(p.CollisionTarget.STATIC, None, 5.0)] if k == 1 else []
        teacher = p.Controls(-0.2, 0.0, 0.8) if k < 2 else None
        trace.add(
            np.array([k, 0.0]), 2.0 * k, kinds, time_s=0.05 * (k + 1), controls=GO, stop=stop, teacher=teacher
        )
    path = tmp_path / "r.csv"
    trace.write_csv(path)
    lines = path.read_text().splitlines()
    assert lines[0] == (
        "time_s,x_m,y_m,speed_mps,steer,throttle,brake,stop_line_m,light,"
        "expert_steer,expert_throttle,expert_brake,events"
    )
    assert lines[1] == "0.05,0.000,0.000,0.000,0.1000,0.5000,0.0000,30.00,yellow,-0.2000,0.0000,0.8000,"
    assert lines[2].endswith(",20.00,yellow,-0.2000,0.0000,0.8000,red light; collision (static)")
    assert lines[3].endswith(",0.0000,,,,,,")
    assert [f.name for f in tmp_path.iterdir()] == ["r.csv"], "no partial file left"


def _driven(with_stop: bool) -> tuple[plots.Trace, scoring.RouteScore]:
    trace = plots.Trace()
    for k in range(20):
        stop = (20.0 - k, p.TrafficLightState.RED if k > 5 else p.TrafficLightState.GREEN)
        trace.add(
            np.array([k * 0.5, 0.0]),
            5.0,
            [p.RedLight(3)] if k == 10 else [],
            time_s=0.05 * (k + 1),
            controls=GO,
            stop=stop if with_stop else None,
        )
    score = scoring.score_route(
        "r", [p.RedLight(3)], route_length_m=15.0, driven_m=9.5, end=p.EndReason.ROUTE_COMPLETED
    )
    return trace, score


def test_the_plot_is_a_png_over_the_map(tmp_path) -> None:
    road = plots.RoadMap(np.full((40, 60, 3), 90, np.uint8), (-10.0, 10.0), 2.0)
    assert road.extent() == (-10.0, 20.0, -10.0, 10.0)
    trace, score = _driven(True)
    route = np.stack([np.linspace(0, 15, 30), np.zeros(30)], axis=1)
    path = tmp_path / "deep" / "r.png"
    plots.trajectory_png(path, road, route, trace, score)
    assert path.read_bytes().startswith(b"\x89PNG\r\n\x1a\n")
    assert [f.name for f in path.parent.iterdir()] == ["r.png"], "no partial file left"


def test_the_timeline_draws_the_stop_line_and_its_light(tmp_path) -> None:
    with_stop, without = tmp_path / "deep" / "stop.png", tmp_path / "deep" / "none.png"
    plots.timeline_png(with_stop, *_driven(True))
    plots.timeline_png(without, *_driven(False))
    for path in (with_stop, without):
        assert path.read_bytes().startswith(b"\x89PNG\r\n\x1a\n")
    assert sorted(f.name for f in with_stop.parent.iterdir()) == ["none.png", "stop.png"]
    assert with_stop.read_bytes() != without.read_bytes()
    # Where another driver drove, the rule-based expert's line is drawn too.
    trace, score = _driven(True)
    trace.teacher = [(0.0, 0.0, 1.0)] * len(trace.time_s)
    taught = tmp_path / "deep" / "taught.png"
    plots.timeline_png(taught, trace, score)
    assert taught.read_bytes() != with_stop.read_bytes()


def test_the_reward_curves_add_the_imitation_panel_for_a_run_that_imitates(tmp_path) -> None:
    def entry(update: int, labelled: int) -> dict:
        return {
            "total_steps": 1024 * update,
            "mean_reward": 0.1 * update,
            "trajectory_returns": [-5.0, 3.0 * update],
            "terminations": [1, 0, 0, 2, 1],
            "deviations": 1,
            "approx_kl": 0.01,
            "entropy": -1.0,
            "imitation_loss": 1.0 / update if labelled else 0.0,
            "labelled": labelled,
        }

    def height(path) -> int:  # the PNG's IHDR
        return int.from_bytes(path.read_bytes()[20:24], "big")

    plain, imitating = tmp_path / "plain.png", tmp_path / "imitating.png"
    plots.reward_curves_png([entry(k, 0) for k in (1, 2, 3)], plain)
    plots.reward_curves_png([entry(k, 1024) for k in (1, 2, 3)], imitating)
    # Three panels of 3 inches at 90 dpi, or four.
    assert (height(plain), height(imitating)) == (810, 1080)

    # With a memory of past rollouts, the panel gains its line.
    def remembering(update: int) -> dict:
        held = 1024 * (update - 1)
        return entry(update, 1024) | {"memory_states": held, "memory_imitation_loss": 0.5 if held else 0.0}

    memory = tmp_path / "memory.png"
    plots.reward_curves_png([remembering(k) for k in (1, 2, 3)], memory)
    assert height(memory) == 1080
    assert memory.read_bytes() != imitating.read_bytes()

    # Mode episodes draw their own line; a rollout of them only (update 2:
    # no sampled step, so no reward, KL or entropy of PPO's) is left out of
    # PPO's curves: whatever those fields hold, the figure is the same.
    def moded(update: int, samples: int) -> dict:
        return entry(update, samples) | {
            "samples": samples,
            "mode_steps": 512,
            "mode_imitation_loss": 0.3,
        }

    with_mode, zeros = tmp_path / "mode.png", tmp_path / "zeros.png"
    log = [moded(1, 512), moded(2, 0), moded(3, 512)]
    plots.reward_curves_png(log, with_mode)
    assert height(with_mode) == 1080
    log[1] |= {"mean_reward": 0.0, "approx_kl": 0.0, "entropy": 0.0}
    plots.reward_curves_png(log, zeros)
    assert with_mode.read_bytes() == zeros.read_bytes()
    assert with_mode.read_bytes() != memory.read_bytes()


def test_the_training_summary_sums_and_means_each_block_of_updates() -> None:
    def entry(update: int, memory: int) -> dict:
        return {
            "update": update,
            "total_steps": 1024 * update,
            "mean_reward": 0.1 * update,
            "trajectory_returns": [1.0] * update,
            "terminations": [1, 0, update, 2, 1],
            "deviations": 1,
            "imitation_loss": 0.2 * update,
            "labelled": 1024,
            "memory_imitation_loss": 0.5 if memory else 0.0,
            "memory_states": memory,
            "update_s": 2.0 * update,
        }

    log = [entry(1, 0), entry(2, 1024), entry(3, 2048)]
    first, second = plots.training_summary(log, 2)
    assert (first["updates"], second["updates"]) == ((1, 2), (3, 3))
    assert first["steps"] == 2048
    assert abs(first["reward_per_step"] - 0.15) < 1e-12
    assert (first["ended"], first["collisions"], first["blocked"], first["off_route"]) == (3, 2, 3, 2)
    assert (first["completed"], first["red_lights"]) == (2, 0)
    assert abs(first["imitation_l1"] - 0.3) < 1e-12
    # The first update had no memory yet: only the second's term counts.
    assert first["memory_l1"] == 0.5
    table = plots.summary_table([first, second]).splitlines()
    assert len(table) == 4
    assert table[2] == "| 1-2 | 2048 | 0.150 | 3 | 2 | 0 | 3 | 2 | 2 | 0.300 | 0.500 | 0 | - | 3.0 |"
    # A PPO-only run learnt no imitation term.
    plain = [entry(1, 0) | {"labelled": 0, "imitation_loss": 0.0}]
    (row,) = plots.training_summary(plain, 10)
    assert (row["imitation_l1"], row["memory_l1"], row["mode_l1"]) == (None, None, None)
    assert plots.summary_table([row]).endswith("| - | - | 0 | - | 2.0 |")
    # Mode episodes: their steps are summed and their term averaged over the
    # updates that had some; a rollout of mode episodes only (no sampled
    # step) has no reward per step to average.
    moded = [
        entry(1, 0) | {"samples": 512, "mode_steps": 512, "mode_imitation_loss": 0.4},
        entry(2, 0) | {"samples": 0, "mode_steps": 1024, "mode_imitation_loss": 0.2},
        entry(3, 0) | {"samples": 1024, "mode_steps": 0, "mode_imitation_loss": 0.0},
    ]
    (row,) = plots.training_summary(moded, 3)
    assert row["mode_steps"] == 1536
    assert abs(row["mode_l1"] - 0.3) < 1e-12
    assert abs(row["reward_per_step"] - 0.2) < 1e-12  # updates 1 and 3
    (alone,) = plots.training_summary(moded[1:2], 1)
    assert alone["reward_per_step"] is None


def test_red_approaches_average_the_driver_and_the_expert_per_band(tmp_path) -> None:
    trace = plots.Trace()
    red, green = p.TrafficLightState.RED, p.TrafficLightState.GREEN
    # 25 m and 15 m before a red line (two steps each), one step 12 m before
    # a green one, then the line crossed on red.
    steps = [(25.0, red, 0.2), (24.0, red, 0.4), (15.0, red, 0.0), (14.0, red, 0.1), (12.0, green, 0.9)]
    for k, (d, light, throttle) in enumerate(steps):
        teacher = p.Controls(0.0, 0.0, 0.5)
        trace.add(
            np.array([k, 0.0]),
            5.0 - k,
            [],
            time_s=0.05 * k,
            controls=p.Controls(0.0, throttle, 0.0),
            stop=(d, light),
            teacher=teacher,
        )
    trace.add(np.array([9.0, 0.0]), 1.0, [p.RedLight(2)], time_s=1.0, controls=GO, stop=None)
    path = tmp_path / "r.csv"
    trace.write_csv(path)
    far, near = plots.red_approaches(path)
    assert far["band_m"] == (20.0, 30.0)
    assert far["steps"] == 2
    assert abs(far["speed_mps"] - 4.5) < 1e-9
    assert abs(far["throttle"] - 0.3) < 1e-9
    assert far["brake"] == 0.0
    assert far["expert"] == -0.5
    assert (near["band_m"], near["steps"], near["throttle"]) == ((10.0, 20.0), 2, 0.05)
    table = plots.red_approach_table([path]).splitlines()
    assert len(table) == 4
    assert table[2] == "| r | 1 | 20-30 | 2 | 4.5 | 0.30 | 0.00 | -0.50 |"
    # Where the expert drove there is no teacher to compare with.
    alone = plots.Trace()
    alone.add(np.array([0.0, 0.0]), 3.0, [], time_s=0.05, controls=GO, stop=(3.0, red))
    alone.write_csv(tmp_path / "alone.csv")
    (only,) = plots.red_approaches(tmp_path / "alone.csv")
    assert only["expert"] is None
    assert plots.red_approach_table([tmp_path / "alone.csv"]).splitlines()[2].endswith("| - |")


def test_red_lights_refuses_a_file_that_is_no_trace(tmp_path, capsys) -> None:
    bad = tmp_path / "results.json"
    bad.write_text('{"global": {}}\n')
    with pytest.raises(SystemExit):
        plots.main(["red-lights", str(bad)])
    assert "not a route trace" in capsys.readouterr().err


def test_waits_sum_the_standing_time_near_a_stop_line_by_its_light(tmp_path, capsys) -> None:
    trace = plots.Trace()
    red, yellow, green = p.TrafficLightState.RED, p.TrafficLightState.YELLOW, p.TrafficLightState.GREEN
    # 0.05 s steps: driving up (no wait), 3 steps standing at red, 4 standing at
    # green, one rolling at green, 2 standing at green and 2 at yellow (a green
    # stood through), one standing 12 m before a green line (too far to count),
    # one standing with no line ahead.
    steps = [(20.0, red, 5.0)] + [(6.0, red, 0.0)] * 3 + [(6.0, green, 0.05)] * 4 + [(5.5, green, 0.5)]
    steps += [(4.0, green, 0.0)] * 2 + [(4.0, yellow, 0.0)] * 2 + [(12.0, green, 0.0), None]
    for k, step in enumerate(steps):
        stop = None if step is None else step[:2]
        speed = 0.0 if step is None else step[2]
        trace.add(np.array([k, 0.0]), speed, [], time_s=0.05 * (k + 1), controls=GO, stop=stop)
    path = tmp_path / "r.csv"
    trace.write_csv(path)
    w = plots.light_waits(path)
    assert w["by_light_s"]["red"] == pytest.approx(0.15)
    assert w["by_light_s"]["green"] == pytest.approx(0.30)
    assert w["by_light_s"]["yellow"] == pytest.approx(0.10)
    assert w["longest_s"] == pytest.approx(0.35)  # red then green, until it rolled
    assert w["greens_missed"] == 1  # green to yellow standing; the first stand rolled off at green
    assert w["route_s"] == pytest.approx(0.05 * len(steps))
    table = plots.wait_table([path, path]).splitlines()
    assert table[2] == "| r | 0.15 | 0.10 | 0.30 | 0.35 | 1 | 0.75 |"
    assert table[4] == "| all 2 | 0.30 | 0.20 | 0.60 | 0.35 | 2 | 1.50 |"
    # --within 14 counts the stand 12 m before the green line too, as part of the stand before it.
    wide = plots.light_waits(path, within_m=14.0)
    assert wide["by_light_s"]["green"] == pytest.approx(0.35)
    assert (wide["longest_s"], wide["greens_missed"]) == (pytest.approx(0.35), 1)
    assert plots.main(["waits", "--within", "14", str(path)]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("| route | standing within 14 m of a stop line")
    assert out[2] == "| r | 0.15 | 0.10 | 0.35 | 0.35 | 1 | 0.75 |"
    with pytest.raises(SystemExit):
        plots.main(["waits", "--within", "0", str(path)])
    assert "--within 0.0: give a distance above 0 m" in capsys.readouterr().err
    bad = tmp_path / "results.json"
    bad.write_text('{"global": {}}\n')
    with pytest.raises(SystemExit):
        plots.main(["waits", str(bad)])
    assert "not a route trace" in capsys.readouterr().err
