"""The message set, mirroring ``protocol/src/messages/`` field for field.

Field order is wire order. Unit-only Rust enums are ``IntEnum``s (value =
wire tag); Rust enums with data are :class:`~detrive_sim.protocol.wire.Tagged`
unions whose variants are dataclasses. Each message has ``KIND`` (its
preamble tag) and ``validate()``, which raises :class:`Violation` with the
same rules as the Rust side.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar

from .ids import AgentId, SensorId, VehicleId, WorldId
from .wire import F32, F64, U32, U64, Bytes, Tagged

if TYPE_CHECKING:
    import numpy as np

__all__ = [
    "Action",
    "BirdsEyeView",
    "Box2",
    "Box3",
    "CameraFrame",
    "CameraSensor",
    "Controls",
    "EgoState",
    "Encoding",
    "EndReason",
    "Episode",
    "EpisodeEnd",
    "EpisodePhase",
    "EpisodeStart",
    "ExpertLabel",
    "Fallback",
    "Gnss",
    "GroundTruthObject",
    "GroundTruthObjects",
    "Header",
    "ImageFormat",
    "Intrinsics",
    "Lockstep",
    "MessageKind",
    "NavCommand",
    "ObjectClass",
    "Pose3",
    "RealTime",
    "Route",
    "RouteSensor",
    "SensorSpec",
    "Speed",
    "SpeedSensor",
    "StepMode",
    "TrafficLightState",
    "VehicleSpec",
    "Violation",
    "WorldInfo",
]

Vec2 = tuple[F32, F32]
Vec3 = tuple[F32, F32, F32]


class Violation(ValueError):
    """A message value that breaks a rule of the schema."""


def _finite(name: str, value: float) -> None:
    if not math.isfinite(value):
        raise Violation(f"{name} is {_show(value)}, expected a finite number")


def _all_finite(name: str, values: Any) -> None:
    for v in values:
        _finite(name, v)


def _in_range(name: str, value: float, lo: float, hi: float) -> None:
    _finite(name, value)
    if not lo <= value <= hi:
        raise Violation(f"{name} is {_show(value)}, expected a value in [{_show(lo)}, {_show(hi)}]")


def _show(value: float) -> str:
    if math.isnan(value):
        return "NaN"
    if math.isinf(value):
        return "inf" if value > 0 else "-inf"
    return repr(float(value)).removesuffix(".0")


class MessageKind(enum.IntEnum):
    """The message type tag of every payload's preamble (u16)."""

    WORLD_INFO = 1
    EPISODE = 2
    CAMERA_FRAME = 3
    SPEED = 4
    ROUTE = 5
    ACTION = 6
    EGO_STATE = 7
    GROUND_TRUTH_OBJECTS = 8
    BIRDS_EYE_VIEW = 9
    EXPERT_LABEL = 10
    EVENT = 11

    @property
    def type_name(self) -> str:
        """The Rust type name, as error messages and PROTOCOL.md use it."""
        return "".join(part.capitalize() for part in self.name.split("_"))


# --- geometry ---------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Pose3:
    """A rigid transform: translation in metres, rotation as a unit quaternion (x, y, z, w)."""

    translation_m: tuple[F64, F64, F64]
    rotation_xyzw: tuple[F64, F64, F64, F64]

    @staticmethod
    def identity() -> Pose3:
        return Pose3((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))

    def check(self, name: str) -> None:
        _all_finite(name, (*self.translation_m, *self.rotation_xyzw))
        norm = math.sqrt(sum(v * v for v in self.rotation_xyzw))
        if abs(norm * norm - 1.0) > 1e-3:
            raise Violation(f"{name} is {_show(norm)}, expected a value in [1, 1]")


@dataclass(frozen=True, slots=True)
class Box3:
    """An oriented box in the ego frame: centre, size (length, width, height), yaw."""

    center_m: Vec3
    size_m: Vec3
    yaw_rad: F32

    def check(self, name: str) -> None:
        _all_finite(name, (*self.center_m, *self.size_m, self.yaw_rad))


@dataclass(frozen=True, slots=True)
class Box2:
    """An axis-aligned image box in pixels (x right, y down), min <= max."""

    min_px: Vec2
    max_px: Vec2

    def check(self, name: str) -> None:
        _all_finite(name, (*self.min_px, *self.max_px))
        if self.min_px[0] > self.max_px[0] or self.min_px[1] > self.max_px[1]:
            raise Violation(f"{name} has min {list(self.min_px)} above max {list(self.max_px)}")


# --- header -----------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Header:
    """World, vehicle, episode, step and times: the first field of every per-vehicle message."""

    world: WorldId
    vehicle: VehicleId
    episode: U64
    step: U64
    sim_time_s: F64
    wall_time_ns: U64

    def check(self) -> None:
        _finite("header.sim_time_s", self.sim_time_s)


# --- sensors ----------------------------------------------------------------


class Encoding(enum.IntEnum):
    """Raw pixel encodings."""

    RGB8 = 0
    BGR8 = 1
    RGBA8 = 2
    MONO8 = 3

    @property
    def bytes_per_pixel(self) -> int:
        return (3, 3, 4, 1)[self.value]


@dataclass(frozen=True, slots=True)
class ImageFormat:
    """Rows top to bottom, ``stride_bytes`` apart."""

    width: U32
    height: U32
    stride_bytes: U32
    encoding: Encoding

    @staticmethod
    def packed(width: int, height: int, encoding: Encoding) -> ImageFormat:
        return ImageFormat(width, height, width * encoding.bytes_per_pixel, encoding)

    @property
    def buffer_len(self) -> int:
        return self.stride_bytes * self.height

    def check_stride(self) -> None:
        bpp = self.encoding.bytes_per_pixel
        if self.stride_bytes < self.width * bpp:
            raise Violation(
                f"row stride of {self.stride_bytes} bytes is shorter than one row: "
                f"{self.width} pixels x {bpp} bytes"
            )

    def check_buffer(self, name: str, length: int) -> None:
        self.check_stride()
        if length != self.buffer_len:
            raise Violation(
                f"{name} holds {length} bytes, but {self.width}x{self.height} with a row stride "
                f"of {self.stride_bytes} bytes needs {self.buffer_len}"
            )


@dataclass(frozen=True, slots=True)
class Intrinsics:
    """Pinhole intrinsics in pixels."""

    fx: F32
    fy: F32
    cx: F32
    cy: F32

    @staticmethod
    def from_hfov(width: int, height: int, hfov_rad: float) -> Intrinsics:
        f = width / (2.0 * math.tan(hfov_rad / 2.0))
        return Intrinsics(f, f, width / 2.0, height / 2.0)

    def check(self, name: str) -> None:
        _all_finite(name, (self.fx, self.fy, self.cx, self.cy))
        for f in (self.fx, self.fy):
            if f <= 0.0:
                raise Violation(f"{name} has a focal length of {_show(f)}, expected > 0")


@dataclass(frozen=True, slots=True)
class CameraFrame:
    """One camera image; decoding gives ``data`` as a memoryview into the payload."""

    KIND: ClassVar[MessageKind] = MessageKind.CAMERA_FRAME
    header: Header
    sensor: SensorId
    format: ImageFormat
    intrinsics: Intrinsics
    ego_from_camera: Pose3
    data: Bytes

    def validate(self) -> None:
        self.header.check()
        self.intrinsics.check("intrinsics")
        self.ego_from_camera.check("ego_from_camera")
        self.format.check_buffer("data", memoryview(self.data).nbytes)

    def pixels(self) -> np.ndarray:
        """The image as a read-only ``[height, width, channels]`` uint8 view (no copy)."""
        import numpy as np

        fmt = self.format
        flat = np.frombuffer(self.data, dtype=np.uint8)
        rows = flat.reshape(fmt.height, fmt.stride_bytes)
        bpp = fmt.encoding.bytes_per_pixel
        return rows[:, : fmt.width * bpp].reshape(fmt.height, fmt.width, bpp)


@dataclass(frozen=True, slots=True)
class Speed:
    """Signed forward speed in m/s."""

    KIND: ClassVar[MessageKind] = MessageKind.SPEED
    header: Header
    speed_mps: F32

    def validate(self) -> None:
        self.header.check()
        _finite("speed_mps", self.speed_mps)


class NavCommand(enum.IntEnum):
    """The paper's six navigation commands; the value is the wire tag and one-hot index."""

    FOLLOW_LANE = 0
    CHANGE_LANE_LEFT = 1
    CHANGE_LANE_RIGHT = 2
    TURN_LEFT = 3
    TURN_RIGHT = 4
    GO_STRAIGHT = 5


@dataclass(frozen=True, slots=True)
class Gnss:
    """A WGS 84 position fix."""

    latitude_deg: F64
    longitude_deg: F64
    altitude_m: F64


@dataclass(frozen=True, slots=True)
class Route:
    """The command and the next target point (x forward, y left) in the ego frame, metres."""

    KIND: ClassVar[MessageKind] = MessageKind.ROUTE
    header: Header
    command: NavCommand
    target_in_ego_m: Vec2
    gnss: Gnss | None = None

    def validate(self) -> None:
        self.header.check()
        _all_finite("target_in_ego_m", self.target_in_ego_m)
        if self.gnss is not None:
            _in_range("gnss.latitude_deg", self.gnss.latitude_deg, -90.0, 90.0)
            _in_range("gnss.longitude_deg", self.gnss.longitude_deg, -180.0, 180.0)
            _finite("gnss.altitude_m", self.gnss.altitude_m)


# --- control ----------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Controls:
    """Steer in [-1, 1] (positive right), throttle and brake in [0, 1]."""

    BRAKE: ClassVar[Controls]
    ZERO: ClassVar[Controls]
    steer: F32
    throttle: F32
    brake: F32

    def check(self, prefix: str) -> None:
        _in_range(f"{prefix}.steer", self.steer, -1.0, 1.0)
        _in_range(f"{prefix}.throttle", self.throttle, 0.0, 1.0)
        _in_range(f"{prefix}.brake", self.brake, 0.0, 1.0)


Controls.BRAKE = Controls(0.0, 0.0, 1.0)
Controls.ZERO = Controls(0.0, 0.0, 0.0)


@dataclass(frozen=True, slots=True)
class Action:
    """An agent's answer; ``header`` is the header of the observation it answers."""

    KIND: ClassVar[MessageKind] = MessageKind.ACTION
    header: Header
    agent: AgentId
    controls: Controls
    waypoints_in_ego_m: list[Vec2] = field(default_factory=list)

    def validate(self) -> None:
        self.header.check()
        self.controls.check("controls")
        for wp in self.waypoints_in_ego_m:
            _all_finite("waypoints_in_ego_m", wp)


# --- world and episode control ----------------------------------------------


class Fallback(enum.IntEnum):
    """What the simulator applies when no valid action arrived in time."""

    BRAKE = 0
    HOLD = 1
    ZERO = 2


class StepMode(Tagged):
    """Lockstep or real time."""


@dataclass(frozen=True, slots=True)
class Lockstep(StepMode):
    variant: ClassVar[str] = "Lockstep"
    deadline_ms: U32
    fallback: Fallback


@dataclass(frozen=True, slots=True)
class RealTime(StepMode):
    variant: ClassVar[str] = "RealTime"


StepMode.register(Lockstep, RealTime)


class SensorSpec(Tagged):
    """A sensor a vehicle carries."""


@dataclass(frozen=True, slots=True)
class CameraSensor(SensorSpec):
    variant: ClassVar[str] = "Camera"
    sensor: SensorId
    format: ImageFormat
    intrinsics: Intrinsics
    ego_from_camera: Pose3


@dataclass(frozen=True, slots=True)
class SpeedSensor(SensorSpec):
    variant: ClassVar[str] = "Speed"


@dataclass(frozen=True, slots=True)
class RouteSensor(SensorSpec):
    variant: ClassVar[str] = "Route"


SensorSpec.register(CameraSensor, SpeedSensor, RouteSensor)


@dataclass(frozen=True, slots=True)
class VehicleSpec:
    """One vehicle and its sensors."""

    vehicle: VehicleId
    sensors: list[SensorSpec]


@dataclass(frozen=True, slots=True)
class WorldInfo:
    """What a simulator announces about its world (world-level: no vehicle header)."""

    KIND: ClassVar[MessageKind] = MessageKind.WORLD_INFO
    world: WorldId
    wall_time_ns: U64
    simulator: str
    control_rate_hz: F32
    mode: StepMode
    vehicles: list[VehicleSpec]

    def validate(self) -> None:
        _in_range("control_rate_hz", self.control_rate_hz, 1e-3, 1e4)
        for v in self.vehicles:
            for s in v.sensors:
                if isinstance(s, CameraSensor):
                    s.format.check_stride()
                    s.intrinsics.check("vehicles.sensors.intrinsics")
                    s.ego_from_camera.check("vehicles.sensors.ego_from_camera")


class EndReason(enum.IntEnum):
    """Why an episode ended."""

    ROUTE_COMPLETED = 0
    ROUTE_DEVIATION = 1
    AGENT_BLOCKED = 2
    ROUTE_TIMEOUT = 3
    ABORTED = 4
    SIMULATOR_SHUTDOWN = 5


class EpisodePhase(Tagged):
    """Start or end of an episode."""


@dataclass(frozen=True, slots=True)
class EpisodeStart(EpisodePhase):
    variant: ClassVar[str] = "Start"
    scenario: str
    route_length_m: F32
    seed: U64


@dataclass(frozen=True, slots=True)
class EpisodeEnd(EpisodePhase):
    variant: ClassVar[str] = "End"
    reason: EndReason
    route_completion: F32


EpisodePhase.register(EpisodeStart, EpisodeEnd)


@dataclass(frozen=True, slots=True)
class Episode:
    """Episode control for one vehicle."""

    KIND: ClassVar[MessageKind] = MessageKind.EPISODE
    header: Header
    phase: EpisodePhase

    def validate(self) -> None:
        self.header.check()
        if isinstance(self.phase, EpisodeStart):
            _finite("phase.route_length_m", self.phase.route_length_m)
        elif isinstance(self.phase, EpisodeEnd):
            _in_range("phase.route_completion", self.phase.route_completion, 0.0, 1.0)


# --- privileged ---------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class EgoState:
    """The ego vehicle's true state."""

    KIND: ClassVar[MessageKind] = MessageKind.EGO_STATE
    header: Header
    world_from_ego: Pose3
    velocity_in_ego_mps: Vec3
    acceleration_in_ego_mps2: Vec3
    yaw_rate_rps: F32
    applied: Controls

    def validate(self) -> None:
        self.header.check()
        self.world_from_ego.check("world_from_ego")
        _all_finite("velocity_in_ego_mps", self.velocity_in_ego_mps)
        _all_finite("acceleration_in_ego_mps2", self.acceleration_in_ego_mps2)
        _finite("yaw_rate_rps", self.yaw_rate_rps)
        self.applied.check("applied")


class ObjectClass(enum.IntEnum):
    """Detection classes; the value is the wire tag and the detector's class index."""

    VEHICLE = 0
    PEDESTRIAN = 1
    CYCLIST = 2
    TRAFFIC_LIGHT = 3
    STOP_SIGN = 4
    STATIC = 5


class TrafficLightState(enum.IntEnum):
    """State of a traffic light."""

    RED = 0
    YELLOW = 1
    GREEN = 2
    OFF = 3


@dataclass(frozen=True, slots=True)
class GroundTruthObject:
    """One object of the ground truth."""

    id: U64
    # `class` on the wire and in JSON; a keyword in Python.
    object_class: ObjectClass = field(metadata={"json": "class"})
    box_in_ego: Box3
    velocity_in_ego_mps: Vec2
    box_in_image: Box2 | None
    light_state: TrafficLightState | None


@dataclass(frozen=True, slots=True)
class GroundTruthObjects:
    """Every relevant object around the ego vehicle at one step."""

    KIND: ClassVar[MessageKind] = MessageKind.GROUND_TRUTH_OBJECTS
    header: Header
    camera: SensorId
    objects: list[GroundTruthObject]

    def validate(self) -> None:
        self.header.check()
        for o in self.objects:
            o.box_in_ego.check("objects.box_in_ego")
            _all_finite("objects.velocity_in_ego_mps", o.velocity_in_ego_mps)
            if o.box_in_image is not None:
                o.box_in_image.check("objects.box_in_image")


@dataclass(frozen=True, slots=True)
class BirdsEyeView:
    """A planar bird's-eye-view raster: ``len(channels)`` planes of height x width bytes."""

    KIND: ClassVar[MessageKind] = MessageKind.BIRDS_EYE_VIEW
    header: Header
    width: U32
    height: U32
    pixels_per_m: F32
    ego_px: Vec2
    channels: list[str]
    data: Bytes

    def validate(self) -> None:
        self.header.check()
        _finite("pixels_per_m", self.pixels_per_m)
        _all_finite("ego_px", self.ego_px)
        expected = self.width * self.height * len(self.channels)
        got = memoryview(self.data).nbytes
        if got != expected:
            raise Violation(
                f"data holds {got} bytes, but {len(self.channels)} planes of "
                f"{self.width}x{self.height} need {expected}"
            )

    def planes(self) -> np.ndarray:
        """The raster as a read-only ``[channels, height, width]`` uint8 view (no copy)."""
        import numpy as np

        flat = np.frombuffer(self.data, dtype=np.uint8)
        return flat.reshape(len(self.channels), self.height, self.width)


@dataclass(frozen=True, slots=True)
class ExpertLabel:
    """What the privileged expert would do in the state of this step."""

    KIND: ClassVar[MessageKind] = MessageKind.EXPERT_LABEL
    header: Header
    expert: str
    controls: Controls
    waypoints_in_ego_m: list[Vec2]
    waypoint_spacing_s: F32
    target_speed_mps: F32

    def validate(self) -> None:
        self.header.check()
        self.controls.check("controls")
        for wp in self.waypoints_in_ego_m:
            _all_finite("waypoints_in_ego_m", wp)
        _finite("waypoint_spacing_s", self.waypoint_spacing_s)
        _finite("target_speed_mps", self.target_speed_mps)
