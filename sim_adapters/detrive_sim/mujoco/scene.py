"""MJCF of a driving scene: a ground plane textured with the layout's
static map, buildings, traffic-light heads, ego cars with steered front
wheels, and the kinematic (mocap) bodies of traffic cars and pedestrians.

Collision bits: wheels and ground collide with each other (bit 1); car
bodies collide with every actor and static obstacle (bit 2); actors and
obstacles collide only with car bodies, so kinematic traffic never pushes
itself around. ``contact/exclude`` keeps a car's wheels out of its own body.
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .layout import Layout
from .maps import TEXTURE_PX_PER_M, rasterise, write_png

__all__ = ["CAR", "WEATHERS", "CarGeometry", "Scene", "Weather", "build"]


@dataclass(frozen=True)
class CarGeometry:
    """Dimensions and drive-train of the ego car (a mid-size sedan)."""

    length_m: float = 4.4
    width_m: float = 1.8
    height_m: float = 1.45
    wheelbase_m: float = 2.8
    track_m: float = 1.6
    wheel_radius_m: float = 0.33
    mass_kg: float = 1300.0
    max_steer_rad: float = math.radians(35)
    max_drive_torque_nm: float = 600.0
    """Per driven (rear) wheel at throttle 1."""
    brake_damping: float = 1500.0
    """Per wheel at brake 1: torque = -damping * wheel speed."""
    rolling_damping: float = 6.0
    """Per wheel, always: rolling resistance and drag, sets the top speed."""


CAR = CarGeometry()


@dataclass(frozen=True)
class Weather:
    """Lighting and colours of one weather preset."""

    name: str
    sun_dir: tuple[float, float, float]
    sun_diffuse: float
    ambient: float
    sky_top: tuple[float, float, float]
    sky_bottom: tuple[float, float, float]
    ground_tint: tuple[float, float, float]
    fog_m: float | None = None


WEATHERS = {
    w.name: w
    for w in (
        Weather("noon", (0.3, 0.2, -1.0), 0.75, 0.35, (0.35, 0.55, 0.9), (0.75, 0.85, 0.95), (1.0, 1.0, 1.0)),
        Weather(
            "overcast", (0.0, 0.3, -1.0), 0.45, 0.5, (0.6, 0.62, 0.65), (0.78, 0.8, 0.82), (0.85, 0.87, 0.9)
        ),
        Weather(
            "sunset", (-1.0, 0.3, -0.35), 0.7, 0.25, (0.35, 0.3, 0.55), (0.95, 0.6, 0.35), (1.0, 0.85, 0.7)
        ),
        Weather(
            "fog", (0.2, 0.2, -1.0), 0.4, 0.55, (0.75, 0.76, 0.78), (0.8, 0.81, 0.82), (0.9, 0.9, 0.9), 60.0
        ),
    )
}


@dataclass
class Scene:
    """The MJCF and the names the world looks up in the compiled model."""

    xml: str
    egos: list[str]
    npcs: list[str]
    pedestrians: list[str]
    buildings: list[tuple[np.ndarray, np.ndarray, float]] = field(default_factory=list)
    """(centre [3], half sizes [3], yaw) of each building."""


def _ground_texture(layout: Layout, weather: Weather, cache: Path, seed: int) -> Path:
    key = hashlib.sha1(
        f"{layout.name}{layout.bounds}{weather.name}{seed}{TEXTURE_PX_PER_M}".encode()
    ).hexdigest()
    path = cache / f"ground-{layout.name}-{weather.name}-{key[:10]}.png"
    if path.is_file():
        return path
    m = rasterise(layout, TEXTURE_PX_PER_M)
    rng = np.random.default_rng(seed)
    h, w = m.road.shape
    noise = rng.normal(0.0, 1.0, (h // 4 + 1, w // 4 + 1)).repeat(4, 0).repeat(4, 1)[:h, :w]
    rgb = np.empty((h, w, 3), np.float32)
    rgb[:] = np.array([0.33, 0.42, 0.24]) + 0.04 * noise[..., None]  # grass
    rgb[m.sidewalk] = np.array([0.62, 0.6, 0.56])
    asphalt = np.array([0.27, 0.27, 0.28])
    rgb[m.road] = asphalt + 0.025 * noise[m.road][:, None]
    rgb[m.solid | m.dashed | m.stop] = np.array([0.92, 0.92, 0.88])
    rgb *= np.array(weather.ground_tint)
    cache.mkdir(parents=True, exist_ok=True)
    write_png(path, (np.clip(rgb, 0, 1) * 255).astype(np.uint8))
    return path


def _rgb(values) -> str:
    return " ".join(f"{v:.3f}" for v in values)


def _car_xml(name: str, pos: tuple[float, float], yaw: float, rgba: str, car: CarGeometry) -> str:
    r, hl, hw = car.wheel_radius_m, car.length_m / 2, car.width_m / 2
    x, y = pos
    quat = f"{math.cos(yaw / 2)} 0 0 {math.sin(yaw / 2)}"
    wheels = []
    for tag, wx, wy in (("fl", 1, 1), ("fr", 1, -1), ("rl", -1, 1), ("rr", -1, -1)):
        px, py = wx * car.wheelbase_m / 2, wy * car.track_m / 2
        wheel_geom = (
            f'<geom name="{name}_{tag}_tyre" type="cylinder" size="{r} 0.11" euler="90 0 0" '
            f'friction="1.3 0.01 0.001" rgba=".08 .08 .08 1" mass="18" contype="1" conaffinity="1"/>'
        )
        if wx > 0:
            wheels.append(
                f'<body name="{name}_{tag}" pos="{px} {py} 0">'
                f'<inertial pos="0 0 0" mass="4" diaginertia=".08 .08 .08"/>'
                f'<joint name="{name}_{tag}_steer" axis="0 0 1" range="-{math.degrees(car.max_steer_rad)} '
                f'{math.degrees(car.max_steer_rad)}" damping="20"/>'
                f'<body name="{name}_{tag}_wheel"><joint name="{name}_{tag}_roll" axis="0 1 0" '
                f'damping="{car.rolling_damping}"/>{wheel_geom}</body></body>'
            )
        else:
            wheels.append(
                f'<body name="{name}_{tag}_wheel" pos="{px} {py} 0"><joint name="{name}_{tag}_roll" '
                f'axis="0 1 0" damping="{car.rolling_damping}"/>{wheel_geom}</body>'
            )
    # The body: a low, heavy chassis box and a lighter cabin (visual mass only).
    return (
        f'<body name="{name}" pos="{x} {y} {r + 0.05}" quat="{quat}"><freejoint name="{name}_free"/>'
        f'<geom name="{name}_body" type="box" size="{hl} {hw} 0.33" pos="0 0 0.28" mass="{car.mass_kg}" '
        f'rgba="{rgba}" contype="2" conaffinity="2"/>'
        f'<geom name="{name}_cabin" type="box" size="{hl * 0.55} {hw * 0.9} 0.3" pos="-0.2 0 0.88" '
        f'mass="1" rgba=".15 .18 .22 1" contype="0" conaffinity="0"/>'
        f'<camera name="{name}_front" pos="1.3 0 1.7" xyaxes="0 -1 0 0.17 0 1" fovy="60"/>'
        + "".join(wheels)
        + "</body>"
    )


def _actor_car_xml(name: str, rgba: str) -> str:
    return (
        f'<body name="{name}" mocap="true" pos="0 0 -50">'
        f'<geom name="{name}_body" type="box" size="2.2 0.9 0.45" pos="0 0 0.65" rgba="{rgba}" '
        f'contype="0" conaffinity="2"/>'
        f'<geom name="{name}_cabin" type="box" size="1.2 0.8 0.3" pos="-0.2 0 1.35" rgba=".15 .18 .22 1" '
        f'contype="0" conaffinity="0"/></body>'
    )


def _pedestrian_xml(name: str, rgba: str) -> str:
    return (
        f'<body name="{name}" mocap="true" pos="0 0 -50">'
        f'<geom name="{name}_body" type="capsule" size="0.25 0.55" pos="0 0 0.85" rgba="{rgba}" '
        f'contype="0" conaffinity="2"/>'
        f'<geom name="{name}_head" type="sphere" size="0.13" pos="0 0 1.62" rgba=".85 .7 .6 1" '
        f'contype="0" conaffinity="0"/></body>'
    )


def _buildings(
    layout: Layout, rng: np.random.Generator, count: int
) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """Boxes beside the roads, never on a road or sidewalk."""
    m = rasterise(layout, 1.0)
    free = ~(m.road | m.sidewalk)
    x0, y0, x1, y1 = layout.bounds
    placed: list[tuple[np.ndarray, np.ndarray, float]] = []
    for _ in range(count * 30):
        if len(placed) >= count:
            break
        half = np.array([rng.uniform(3, 8), rng.uniform(3, 8), rng.uniform(3, 12)])
        c = np.array([rng.uniform(x0 + 10, x1 - 10), rng.uniform(y0 + 10, y1 - 10)])
        gx, gy = np.meshgrid(
            np.linspace(c[0] - half[0] - 2, c[0] + half[0] + 2, 9),
            np.linspace(c[1] - half[1] - 2, c[1] + half[1] + 2, 9),
        )
        rows, cols = m.pixel(np.stack([gx.ravel(), gy.ravel()], axis=1))
        inside = (rows >= 0) & (rows < free.shape[0]) & (cols >= 0) & (cols < free.shape[1])
        if not inside.all() or not free[rows, cols].all():
            continue
        if any(np.all(np.abs(c - b[0][:2]) < half[:2] + b[1][:2] + 1.0) for b in placed):
            continue
        placed.append((np.array([c[0], c[1], half[2]]), half, 0.0))
    return placed


def build(
    layout: Layout,
    *,
    egos: list[tuple[float, float, float]],
    npcs: int,
    pedestrians: int,
    weather: Weather,
    seed: int,
    cache: Path,
    width: int,
    height: int,
    car: CarGeometry = CAR,
) -> Scene:
    """The scene's MJCF; `egos` are start poses (x, y, yaw)."""
    rng = np.random.default_rng(seed)
    x0, y0, x1, y1 = layout.bounds
    cx, cy, sx, sy = (x0 + x1) / 2, (y0 + y1) / 2, (x1 - x0) / 2, (y1 - y0) / 2
    ground = _ground_texture(layout, weather, cache, seed)
    extent = max(sx, sy) * 2
    fog_m = weather.fog_m or 1e4
    body_colours = [".75 .1 .1 1", ".1 .3 .7 1", ".85 .85 .85 1", ".1 .1 .12 1", ".8 .6 .1 1", ".2 .55 .3 1"]
    cloth = [".2 .3 .6 1", ".6 .2 .2 1", ".25 .25 .25 1", ".7 .6 .2 1", ".3 .5 .3 1"]
    buildings = _buildings(layout, rng, 40)
    parts = [
        '<mujoco model="detrive">',
        '<compiler angle="degree"/>',
        '<option timestep="0.005" integrator="implicitfast"/>',
        f'<statistic extent="{extent:.1f}" center="{cx:.1f} {cy:.1f} 0"/>',
        f'<visual><quality shadowsize="0" offsamples="0"/><global offwidth="{max(width, 64)}" '
        f'offheight="{max(height, 64)}"/>'
        # Distances here are fractions of the extent: near 5 cm, far 600 m, fog in metres / extent.
        f'<map znear="{0.05 / extent:.6f}" zfar="{600 / extent:.4f}" '
        f'fogstart="{fog_m * 0.1 / extent:.4f}" fogend="{fog_m / extent:.4f}"/>'
        f'<headlight ambient="{_rgb([weather.ambient] * 3)}" diffuse="0.2 0.2 0.2"/>'
        f'<rgba fog="{_rgb(weather.sky_bottom)} 1" haze="{_rgb(weather.sky_bottom)} 1"/>'
        "</visual>",
        "<asset>",
        f'<texture name="sky" type="skybox" builtin="gradient" rgb1="{_rgb(weather.sky_top)}" '
        f'rgb2="{_rgb(weather.sky_bottom)}" width="256" height="256"/>',
        f'<texture name="ground" type="2d" file="{ground}"/>',
        '<material name="ground" texture="ground" texrepeat="1 1" texuniform="false"/>',
    ]
    for i in range(6):
        base = rng.uniform(0.35, 0.85, 3)
        parts.append(
            f'<texture name="facade{i}" type="2d" builtin="checker" rgb1="{_rgb(base)}" '
            f'rgb2="{_rgb(base * 0.55)}" width="64" height="64"/>'
            f'<material name="facade{i}" texture="facade{i}" '
            f'texrepeat="{rng.integers(3, 8)} {rng.integers(3, 8)}"/>'
        )
    parts += ["</asset>", "<worldbody>"]
    d = np.array(weather.sun_dir) / np.linalg.norm(weather.sun_dir)
    parts.append(
        f'<light name="sun" directional="true" castshadow="false" dir="{d[0]:.3f} {d[1]:.3f} {d[2]:.3f}" '
        f'pos="{cx:.0f} {cy:.0f} 200" diffuse="{_rgb([weather.sun_diffuse] * 3)}"/>'
    )
    parts.append(
        f'<geom name="ground" type="plane" size="{sx:.2f} {sy:.2f} 25" pos="{cx:.2f} {cy:.2f} 0" '
        f'material="ground" contype="1" conaffinity="1" friction="1.0 0.01 0.001"/>'
    )
    for i, (centre, half, _yaw) in enumerate(buildings):
        parts.append(
            f'<geom name="building{i}" type="box" size="{half[0]:.2f} {half[1]:.2f} {half[2]:.2f}" '
            f'pos="{centre[0]:.2f} {centre[1]:.2f} {centre[2]:.2f}" material="facade{i % 6}" '
            f'contype="0" conaffinity="2"/>'
        )
    for light in layout.lights:
        x, y = light.position
        yaw = math.degrees(light.heading)
        parts.append(
            f'<body name="light{light.id}" pos="{x:.2f} {y:.2f} 0" euler="0 0 {yaw:.1f}">'
            f'<geom name="light{light.id}_pole" type="cylinder" size="0.12 2.3" pos="0 0 2.3" '
            f'rgba=".3 .3 .3 1" contype="0" conaffinity="2"/>'
            f'<geom name="light{light.id}_head" type="box" size="0.2 0.3 0.75" pos="0 0 5.1" '
            f'rgba=".1 .1 .1 1" contype="0" conaffinity="0"/>'
            + "".join(
                f'<geom name="light{light.id}_{colour}" type="sphere" size="0.2" '
                f'pos="-0.22 0 {5.55 - 0.45 * k:.2f}" rgba=".2 .2 .2 1" contype="0" conaffinity="0"/>'
                for k, colour in enumerate(("red", "yellow", "green"))
            )
            + "</body>"
        )
    ego_names = []
    for i, (x, y, yaw) in enumerate(egos):
        name = f"ego{i}"
        ego_names.append(name)
        parts.append(_car_xml(name, (x, y), yaw, body_colours[i % len(body_colours)], car))
    npc_names = [f"npc{k}" for k in range(npcs)]
    for k, name in enumerate(npc_names):
        parts.append(_actor_car_xml(name, body_colours[(k + 2) % len(body_colours)]))
    ped_names = [f"ped{k}" for k in range(pedestrians)]
    for k, name in enumerate(ped_names):
        parts.append(_pedestrian_xml(name, cloth[k % len(cloth)]))
    parts.append("</worldbody>")
    parts.append("<contact>")
    for name in ego_names:
        for tag in ("fl", "fr"):
            parts.append(f'<exclude body1="{name}" body2="{name}_{tag}"/>')
        for tag in ("fl", "fr", "rl", "rr"):
            parts.append(f'<exclude body1="{name}" body2="{name}_{tag}_wheel"/>')
    parts.append("</contact>")
    parts.append("<actuator>")
    for name in ego_names:
        for tag in ("fl", "fr"):
            parts.append(
                f'<position name="{name}_{tag}_steer" joint="{name}_{tag}_steer" kp="4000" kv="150" '
                f'ctrlrange="-{car.max_steer_rad:.4f} {car.max_steer_rad:.4f}" '
                f'forcerange="-3000 3000"/>'
            )
        for tag in ("rl", "rr"):
            parts.append(
                f'<motor name="{name}_{tag}_drive" joint="{name}_{tag}_roll" '
                f'gear="{car.max_drive_torque_nm}" ctrlrange="0 1"/>'
            )
        for tag in ("fl", "fr", "rl", "rr"):
            parts.append(
                f'<damper name="{name}_{tag}_brake" joint="{name}_{tag}_roll" kv="{car.brake_damping}" '
                f'ctrlrange="0 1"/>'
            )
    parts.append("</actuator>")
    parts.append("</mujoco>")
    return Scene("\n".join(parts), ego_names, npc_names, ped_names, buildings)
