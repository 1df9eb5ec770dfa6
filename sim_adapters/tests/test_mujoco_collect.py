"""Imitation data from the MuJoCo collector: a teacher's rollout labels and
the world it puts back, a demonstration that ends at the teacher's first
collision, the shards' image boxes and a route's outcome."""

from __future__ import annotations

import math

import numpy as np
import pytest

from detrive_sim import protocol as p
from detrive_sim.mujoco import collect, expert, suites
from detrive_sim.mujoco.suites import EgoRoute, Scenario
from detrive_sim.mujoco.world import World
from detrive_sim.runtime import Applied


class _ScriptedTeacher:
    """Stands in for the teacher's world (a ``Simulator``) in a unit test:
    answers every step with ``controls``, but falls back at step ``fall_back_at``."""

    world = p.WorldId("teacher")

    def __init__(self, controls: p.Controls, fall_back_at: int | None = None) -> None:
        self.controls, self.fall_back_at = controls, fall_back_at
        self.steps: list[tuple[int, int]] = []
        self.privileged: list[str] = []

    def publish_step(self, *, header, cameras, speed, route) -> None:
        assert not cameras
        self.header = header
        self.steps.append((header.episode, header.step))

    def publish_privileged(self, message) -> None:
        self.privileged.append(type(message).__name__)

    def collect(self) -> dict:
        if self.header.step == self.fall_back_at:
            return {p.VehicleId("ego0"): Applied(p.Controls.BRAKE, None)}
        action = p.Action(self.header, p.AgentId("teacher"), self.controls)
        return {p.VehicleId("ego0"): Applied(self.controls, action)}


def test_a_teacher_rollout_labels_with_its_own_drive_and_puts_the_world_back() -> None:
    sc = suites.scenario("curve-0")
    teacher_drives = p.Controls(-0.3, 0.6, 0.0)  # left, whatever the route does

    def drive_to(world: World, seen=None) -> None:
        for _ in range(30):
            if seen is not None:
                seen.record()
            world.apply(0, expert.decide_for(world, 0).controls)
            world.step()

    world = World(sc)
    seen = world.privileged(("bev", "ego"))
    drive_to(world, seen)
    seen.record()
    before = (world.ego_pose(0)[0].tolist(), world.time_s, world.egos[0].monitor.index)
    history = [a.xy.tolist() for a in seen.bev.history[0]]

    teacher = _ScriptedTeacher(teacher_drives)
    controls, waypoints = collect.teacher_rollout(world, seen, teacher, 7)
    assert controls == (teacher_drives.steer, teacher_drives.throttle, teacher_drives.brake)
    assert teacher.steps == [(7, k) for k in range(40)]
    assert teacher.privileged == ["BirdsEyeView", "EgoState"] * 40
    assert (world.ego_pose(0)[0].tolist(), world.time_s, world.egos[0].monitor.index) == before
    assert [a.xy.tolist() for a in seen.bev.history[0]] == history

    # The labels are where the teacher's own drive went: the same world,
    # driven there without a snapshot, at 0.5, 1, 1.5 and 2 s.
    replay = World(sc)
    drive_to(replay)
    xy0, yaw0 = replay.ego_pose(0)
    c, s = math.cos(yaw0), math.sin(yaw0)
    expected = []
    for k in range(1, 41):
        replay.apply(0, teacher_drives)
        replay.step()
        if k % 10 == 0:
            d = replay.ego_pose(0)[0] - xy0
            expected.append(collect.reference_from_ego(c * d[0] + s * d[1], -s * d[0] + c * d[1]))
    assert np.array_equal(waypoints, np.array(expected, np.float32))
    assert waypoints[-1][0] < -1.0  # x right: the teacher's left turn

    # A rollout that falls back gives no label, and the world is put back all the same.
    assert collect.teacher_rollout(world, seen, _ScriptedTeacher(teacher_drives, fall_back_at=25), 8) is None
    assert (world.ego_pose(0)[0].tolist(), world.time_s, world.egos[0].monitor.index) == before


class _ScriptedDriver(_ScriptedTeacher):
    """The agent over Zenoh of ``collect_student`` with ``teacher=True``, as a
    stand-in: it drives with fixed controls and sees the camera too."""

    world = p.WorldId("collect")

    def publish_step(self, *, header, cameras, speed, route) -> None:
        assert len(cameras) == 1
        self.header = header
        self.steps.append((header.episode, header.step))


def test_a_teachers_demonstration_ends_at_its_first_collision() -> None:
    # Steering right with the throttle on, the car leaves the road and hits
    # a building on the straight: the first collision is at step 123
    # (measured), and it stays against the wall.
    sc = suites.scenario("straight-lanes-0")
    into_the_wall = p.Controls(0.35, 0.6, 0.0)
    kwargs = {"world_id": "collect", "every": 2, "factor": 2, "max_steps": 400, "teacher": True}
    stopped, ended = collect.collect_student(
        _ScriptedDriver(into_the_wall), sc, 0, stop_at_collision=True, **kwargs
    )
    kept, drove_on = collect.collect_student(_ScriptedDriver(into_the_wall), sc, 0, **kwargs)
    assert (ended["end"], ended["collisions"]) == ("collision", 1), ended
    hit = ended["steps"] - 1  # the drive ends with the step of the collision
    assert (drove_on["steps"], drove_on["end"]) == (400, "aborted")
    assert drove_on["collisions"] >= 1
    # The same drive up to the collision; then no sample whose 2 s of future
    # reaches past it (the last one's ends with the collision's step), where
    # the drive on labels the standing against the wall.
    last = collect.LABEL_STEPS[-1]
    assert [x.step for x in stopped] == list(range(0, hit + 1 - last + 1, 2))
    assert [x.step for x in kept[: len(stopped)]] == [x.step for x in stopped]
    for a, b in zip(stopped, kept, strict=False):
        assert np.array_equal(a.waypoints, b.waypoints)
        assert a.controls == b.controls
    standing = [x for x in kept if x.step > hit + 20]
    assert standing
    assert all(np.abs(x.waypoints).max() < 0.5 for x in standing)  # "stand", throttle on
    assert all(x.controls[1] > 0.5 for x in standing)


def test_keeping_the_drive_after_a_collision_is_only_for_the_rl_experts_collection(tmp_path) -> None:
    for argv in (["--keep-after-collision"], ["--student", "--keep-after-collision"]):
        with pytest.raises(SystemExit) as refused:
            collect.main([*argv, "--out", str(tmp_path)])
        assert refused.value.code == 2
    assert not any(tmp_path.iterdir())  # refused before anything was written


def test_collected_shards_hold_the_visible_boxes_of_each_sample(tmp_path) -> None:
    from safetensors.numpy import load_file

    sc = Scenario("t-collect", "straight", (EgoRoute(("a", "b"), lane=1),), seed=6, npcs=3)
    samples, steps = collect.collect_scenario(
        sc, every=5, factor=2, noise_rate=0.0, rng=np.random.default_rng(0), max_steps=80
    )
    assert samples
    assert steps == 80, "the scenario outlasts max_steps"
    collect.write_shard(tmp_path / "s.safetensors", samples, {"scenario": sc.name})
    t = load_file(str(tmp_path / "s.safetensors"))
    n = len(samples)
    assert t["images"].shape == (n, 3, 128, 128)
    assert t["boxes"].shape == (n, collect.MAX_BOXES, 4)
    assert t["boxes"].dtype == np.float32
    assert t["box_classes"].shape == (n, collect.MAX_BOXES)
    assert t["box_classes"].dtype == np.int64
    valid = t["box_classes"] >= 0
    assert valid.any(), "traffic ahead on a straight road is in view"
    # Padding only after the boxes, every box inside the image with a positive size.
    assert (valid[:, :-1] >= valid[:, 1:]).all()
    b = t["boxes"][valid]
    assert ((b[:, 2:] > 0) & (b[:, :2] - b[:, 2:] / 2 >= -1e-6) & (b[:, :2] + b[:, 2:] / 2 <= 1 + 1e-6)).all()


def test_a_route_outcome_names_how_the_route_ended() -> None:
    world = World(Scenario("t-outcome", "straight", (EgoRoute(("a", "b"), lane=1),), seed=6, npcs=0))
    assert collect.route_outcome(world, "t", 0)["end"] == "aborted", "not ended yet"
    # Every reason by its own name, the first (0) included.
    for reason in p.EndReason:
        world.egos[0].monitor.ended = reason
        outcome = collect.route_outcome(world, "t", 2)
        assert outcome["end"] == reason.name.lower()
        assert (outcome["completion"] == 1.0) == (reason == p.EndReason.ROUTE_COMPLETED)
        assert outcome["collisions"] == 2
    world.close()
