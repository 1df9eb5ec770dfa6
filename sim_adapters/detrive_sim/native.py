"""The step protocol's simulator side in Rust, behind the Python API.

:class:`NativeSimulator` has the methods of :class:`detrive_sim.runtime.Simulator`
and follows its rules (the same tests run on both), but the Zenoh side of a
world runs in ``libdetrive_sim_native.so`` (``sim_adapters/native``, loaded
with ctypes), on a :class:`NativeSession`: a Rust Zenoh session of this
process, opened with the flags every Detrive command takes. The adapters
use it unless ``--runtime python`` says otherwise
(:func:`detrive_sim.runtime.open_session`).

* :meth:`NativeSimulator.publish_step` hands the library the step's fields
  and each frame's pixel buffer, and the library makes, validates and
  encodes the messages with the Rust codec (the pixels copied once,
  straight from the caller's array) and puts them. A step it cannot take as
  fields (a message whose header is not the step's, a frame whose format,
  intrinsics or pose are not its camera's ``SensorSpec``) is encoded here,
  with the Python codec, and the library puts the bytes;
* the actions arrive, decode and are checked on Zenoh's threads without the
  interpreter lock, and :meth:`NativeSimulator.collect` waits for them with
  the lock released, so a step never waits for Python to be scheduled on a
  Zenoh thread (the Python runtime's time over a raw ping-pong; ``make
  bench`` times both runtimes);
* log lines from Zenoh's threads are kept by the library and logged here on
  the caller's thread, under ``detrive_sim.native``.

The library is ``target/release/libdetrive_sim_native.so`` of this checkout
(``make setup`` builds it), or the file ``DETRIVE_SIM_NATIVE`` names.
"""

from __future__ import annotations

import ctypes
import dataclasses
import json
import logging
import os
import struct
import time
import weakref
from pathlib import Path

import numpy as np

from . import protocol as p
from .net import ZenohArgs
from .protocol import keys
from .runtime import Applied, VehicleCounters, not_in_spec, not_in_world

__all__ = ["LIBRARY_ENV", "NativeError", "NativeSession", "NativeSimulator", "library_path"]

log = logging.getLogger("detrive_sim.native")

LIBRARY_ENV = "DETRIVE_SIM_NATIVE"
_DEFAULT = Path(__file__).resolve().parents[2] / "target/release/libdetrive_sim_native.so"

# dsn_put's flags and dsn_collect's, as sim_adapters/native/src/ffi.rs defines them.
_PUT_EXPRESS, _PUT_BLOCK, _PUT_DECLARED = 1, 2, 4
_APPLIED_ACTION, _APPLIED_MISSED_DEADLINE = 1, 2
# dsn_publish_sensors' record (sim_adapters/native/src/record.rs says the fields): the step, then per frame.
_SENSORS = struct.Struct("<QQdQfBffBddd")
_FRAME = struct.Struct("<IQQ")
_NO_FIX = (0, 0.0, 0.0, 0.0)
_INVALID = -2  # dsn_publish_sensors: a message does not validate
_WAYPOINT = struct.Struct("<ff")


class NativeError(RuntimeError):
    """A failure inside the native runtime, with its message."""


class _Bytes(ctypes.Structure):
    _fields_ = [("ptr", ctypes.c_void_p), ("len", ctypes.c_size_t)]


class _Header(ctypes.Structure):
    _fields_ = [
        ("episode", ctypes.c_uint64),
        ("step", ctypes.c_uint64),
        ("sim_time_s", ctypes.c_double),
        ("wall_time_ns", ctypes.c_uint64),
    ]


class _Part(ctypes.Structure):
    _fields_ = [("ptr", ctypes.c_void_p), ("len", ctypes.c_size_t)]


class _Message(ctypes.Structure):
    _fields_ = [("publisher", ctypes.c_uint32), ("first_part", ctypes.c_uint32), ("parts", ctypes.c_uint32)]


class _Applied(ctypes.Structure):
    _fields_ = [
        ("steer", ctypes.c_float),
        ("throttle", ctypes.c_float),
        ("brake", ctypes.c_float),
        ("flags", ctypes.c_uint32),
        ("episode", ctypes.c_uint64),
        ("step", ctypes.c_uint64),
        ("sim_time_s", ctypes.c_double),
        ("wall_time_ns", ctypes.c_uint64),
        ("agent_offset", ctypes.c_uint32),
        ("agent_len", ctypes.c_uint32),
        ("waypoints_offset", ctypes.c_uint32),
        ("waypoints", ctypes.c_uint32),
    ]


def library_path() -> Path:
    """Where the native runtime is loaded from."""
    return Path(os.environ.get(LIBRARY_ENV) or _DEFAULT)


_LIB: ctypes.CDLL | None = None


def _lib() -> ctypes.CDLL:
    """The library, loaded once (ctypes.CDLL: every call releases the interpreter lock)."""
    global _LIB
    if _LIB is None:
        path = library_path()
        if not path.is_file():
            raise NativeError(
                f"{path}: no native runtime (build it with `cargo build --release --workspace`, "
                f"or `make setup`; {LIBRARY_ENV} names another file)"
            )
        lib = ctypes.CDLL(str(path))
        rt, i32, size, bytes_out = ctypes.c_void_p, ctypes.c_int32, ctypes.c_size_t, ctypes.POINTER(_Bytes)
        parts = [ctypes.POINTER(_Part), size, ctypes.c_double]
        signatures = {
            "dsn_session_open": ([ctypes.c_char_p], rt),
            "dsn_session_put": ([rt, ctypes.c_char_p, ctypes.c_char_p, size], i32),
            "dsn_session_close": ([rt], i32),
            "dsn_session_free": ([rt], None),
            "dsn_open": ([rt, ctypes.c_char_p, size], rt),
            "dsn_close": ([rt], i32),
            "dsn_free": ([rt], None),
            "dsn_wait_for_claims": ([rt, ctypes.c_double], i32),
            "dsn_claimed": ([rt, bytes_out], i32),
            "dsn_publish_step": (
                [rt, ctypes.c_uint32, ctypes.POINTER(_Header), ctypes.POINTER(_Message), size, *parts],
                i32,
            ),
            "dsn_publish_sensors": ([rt, ctypes.c_uint32, ctypes.c_char_p, size], i32),
            "dsn_collect": ([rt, ctypes.POINTER(_Applied), size, bytes_out], i32),
            "dsn_put": ([rt, ctypes.c_char_p, ctypes.c_char_p, size, ctypes.c_uint32], i32),
            "dsn_counters": ([rt, bytes_out], i32),
            "dsn_take_logs": ([rt, bytes_out], i32),
            "dsn_last_error": ([bytes_out], i32),
            "dsn_free_bytes": ([_Bytes], None),
        }
        for name, (args, res) in signatures.items():
            fn = getattr(lib, name, None)
            if fn is None:
                raise NativeError(f"{path} has no {name}: {_STALE}")
            fn.argtypes, fn.restype = args, res
        _check_layout(lib, path)
        _LIB = lib
    return _LIB


_ABI_VERSION = 1  # ffi.rs's ABI_VERSION
_STALE = (
    "the library is from another version of this checkout (rebuild it: cargo build --release --workspace)"
)


def _check_layout(lib: ctypes.CDLL, path: Path) -> None:
    """Refuses a library whose C functions or layouts are not these."""
    ours = [
        _ABI_VERSION,
        ctypes.sizeof(_Applied),
        ctypes.sizeof(_Header),
        ctypes.sizeof(_Part),
        ctypes.sizeof(_Message),
        _SENSORS.size,
        _FRAME.size,
    ]
    layout = getattr(lib, "dsn_layout", None)
    if layout is None:
        raise NativeError(f"{path} has no dsn_layout: {_STALE}")
    layout.argtypes, layout.restype = [ctypes.POINTER(ctypes.c_uint32), ctypes.c_size_t], ctypes.c_int32
    theirs = (ctypes.c_uint32 * len(ours))()
    n = layout(theirs, len(ours))
    if list(theirs)[:n] != ours:
        raise NativeError(f"{path}: layout {list(theirs)[:n]}, expected {ours}: {_STALE}")


def _take(lib: ctypes.CDLL, out: _Bytes) -> bytes:
    """The bytes the library handed out, copied, and theirs freed."""
    if not out.ptr:
        return b""
    try:
        return ctypes.string_at(out.ptr, out.len)
    finally:
        lib.dsn_free_bytes(out)


def _check(lib: ctypes.CDLL, rc: int, what: str) -> int:
    if rc < 0:
        out = _Bytes()
        lib.dsn_last_error(ctypes.byref(out))
        raise NativeError(f"{what}: {_take(lib, out).decode(errors='replace')}")
    return rc


def _address(part: object) -> int:
    """The address of a contiguous buffer's first byte (valid while ``part`` lives)."""
    if isinstance(part, bytes):
        return ctypes.cast(ctypes.c_char_p(part), ctypes.c_void_p).value or 0
    if isinstance(part, np.ndarray):
        return part.ctypes.data
    return np.frombuffer(part, dtype=np.uint8).ctypes.data  # type: ignore[call-overload]


def _pixels(data: object) -> tuple[int, int] | None:
    """A frame's pixel buffer as (address, bytes), or None if it is not contiguous."""
    if isinstance(data, np.ndarray):
        return (data.ctypes.data, data.nbytes) if data.flags.c_contiguous else None
    view = memoryview(data)  # type: ignore[arg-type]
    return (_address(data), view.nbytes) if view.contiguous else None


def _args_json(zenoh: ZenohArgs) -> bytes:
    fields = {
        "mode": zenoh.mode,
        "connect": list(zenoh.connect),
        "listen": list(zenoh.listen),
        "zenoh_config": zenoh.zenoh_config,
        "scouting": zenoh.scouting,
    }
    return json.dumps(fields).encode()


class NativeSession:
    """A Zenoh session in the native runtime (Rust, this process), opened
    with ``zenoh``'s flags: the worlds of :class:`NativeSimulator` live on
    one, as :class:`~detrive_sim.runtime.Simulator`'s on a ``zenoh.Session``.
    Close it (or use it as a context manager) after its worlds."""

    def __init__(self, zenoh: ZenohArgs) -> None:
        self._lib = lib = _lib()
        self._closed = False
        self._ptr = lib.dsn_session_open(_args_json(zenoh))
        if not self._ptr:
            _check(lib, -1, "opening the native runtime's Zenoh session")
        self._finalizer = weakref.finalize(self, lib.dsn_session_free, ctypes.c_void_p(self._ptr))

    def _live(self) -> int:
        if self._closed:
            raise NativeError("the native Zenoh session is closed")
        return self._ptr

    def put(self, key: str, payload: bytes) -> None:
        """Puts raw bytes on ``key``, as ``zenoh.Session.put`` (the conformance kit's garbage)."""
        _check(self._lib, self._lib.dsn_session_put(self._live(), key.encode(), payload, len(payload)), key)

    def close(self) -> None:
        """Closes the session; a second call does nothing."""
        if self._closed:
            return
        self._closed = True
        try:
            _check(self._lib, self._lib.dsn_session_close(self._ptr), "closing the native Zenoh session")
        finally:
            self._finalizer()

    def __enter__(self) -> NativeSession:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class NativeSimulator:
    """One world on the protocol, served by the native runtime on
    ``session``. The methods are :class:`~detrive_sim.runtime.Simulator`'s."""

    def __init__(
        self,
        session: NativeSession,
        *,
        world: p.WorldId | str,
        vehicles: list[p.VehicleSpec],
        mode: p.StepMode,
        control_rate_hz: float,
        simulator: str,
    ) -> None:
        self._lib = lib = _lib()
        self.world = p.WorldId(world)
        self.mode = mode
        self.info = p.WorldInfo(self.world, time.time_ns(), simulator, control_rate_hz, mode, list(vehicles))
        payload = p.encode(self.info)
        self._index = {p.VehicleId(v.vehicle): i for i, v in enumerate(vehicles)}
        # Each vehicle's cameras by sensor id: their index (the library's
        # publishers: speed 0, route 1, cameras 2...) and their spec.
        self._cameras: list[dict[str, tuple[int, p.CameraSensor]]] = []
        for v in vehicles:
            cams = [s for s in v.sensors if isinstance(s, p.CameraSensor)]
            self._cameras.append({str(c.sensor): (i, c) for i, c in enumerate(cams)})
        self._agents: dict[str, p.AgentId] = {}  # the ids of the actions' agents, made once each
        self._applied = (_Applied * len(vehicles))()
        self._closed = False
        self.session = session
        self._rt = lib.dsn_open(session._live(), payload, len(payload))
        if not self._rt:
            _check(lib, -1, f"announcing world {self.world}")
        # Frees the runtime (withdrawing its world if close was never
        # called) with this object; it holds its own handle on the session.
        self._finalizer = weakref.finalize(self, lib.dsn_free, ctypes.c_void_p(self._rt))

    # --- set-up -------------------------------------------------------------

    def close(self) -> None:
        """Withdraws the world: deletes its info, then tokens, subscriptions,
        publishers. The session stays open. A second call does nothing."""
        if self._closed:
            return
        self._closed = True
        try:
            _check(self._lib, self._lib.dsn_close(self._rt), "closing the world")
        finally:
            self._drain_logs()
        # The runtime itself is freed with this object: its counters and
        # claims can still be read, as the Python runtime's can.

    def __enter__(self) -> NativeSimulator:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _live(self) -> int:
        if self._closed:
            raise NativeError(f"world {self.world} is closed")
        return self._rt

    def _drain_logs(self) -> None:
        out = _Bytes()
        _check(self._lib, self._lib.dsn_take_logs(self._rt, out), "taking the log lines")
        raw = _take(self._lib, out)
        if raw:
            for level, line in json.loads(raw):
                log.log(level, "%s", line)

    # --- stepping -----------------------------------------------------------

    def _claims(self) -> list[tuple[p.VehicleId, list[p.AgentId]]]:
        out = _Bytes()
        _check(self._lib, self._lib.dsn_claimed(self._rt, out), "reading the claims")
        each = json.loads(_take(self._lib, out))
        self._drain_logs()
        return [(p.VehicleId(v), [p.AgentId(a) for a in agents]) for v, agents in each]

    def claimed(self) -> dict[p.VehicleId, p.AgentId | None]:
        """Each vehicle and the agent holding its claim (None: unclaimed)."""
        return {v: (agents[0] if agents else None) for v, agents in self._claims()}

    def claimants(self) -> dict[p.VehicleId, list[p.AgentId]]:
        """Each vehicle's agents with a claim, in the order they were seen (the first holds)."""
        return dict(self._claims())

    def wait_for_claims(self, timeout_s: float) -> bool:
        """Waits until every vehicle is claimed; False if the timeout passed first."""
        rc = self._lib.dsn_wait_for_claims(self._live(), float(timeout_s))
        self._drain_logs()
        return _check(self._lib, rc, "waiting for the claims") == 1

    def publish_step(
        self,
        *,
        header: p.Header,
        cameras: list[p.CameraFrame],
        speed: p.Speed,
        route: p.Route,
    ) -> None:
        """Publishes the sensors of one vehicle for one step (all with ``header``)."""
        vid = header.vehicle
        index = self._index.get(vid)
        if index is None:
            raise not_in_world(self.world, vid, self._index)
        specs = []
        for frame in cameras:
            camera = self._cameras[index].get(str(frame.sensor))
            if camera is None:
                raise not_in_spec(frame.sensor, vid)
            specs.append(camera)
        record = self._record(header, cameras, specs, speed, route)
        live = self._live()
        if record is not None:
            rc = self._lib.dsn_publish_sensors(live, index, record, len(record))
            if rc != _INVALID:
                _check(self._lib, rc, f"publishing step {header.step} of {vid}")
                return
            # The Rust codec refused a message: the Python codec says why.
            for message in (speed, route, *cameras):
                p.encode(message)
            _check(
                self._lib,
                rc,
                f"the native codec refused step {header.step} of {vid}, the Python codec took it",
            )
        self._publish_encoded(index, header, [0, 1] + [2 + i for i, _ in specs], [speed, route, *cameras])

    def _record(
        self,
        header: p.Header,
        cameras: list[p.CameraFrame],
        specs: list[tuple[int, p.CameraSensor]],
        speed: p.Speed,
        route: p.Route,
    ) -> bytes | None:
        """The step as dsn_publish_sensors' record, or None when the library
        cannot make its messages from fields alone (see the module's doc)."""
        # `in` tests identity before equality: the usual case, one header
        # object for the whole step, costs no field comparison.
        step = (header,)
        if speed.header not in step or route.header not in step:
            return None
        fix = (
            _NO_FIX
            if route.gnss is None
            else (1, *(route.gnss.latitude_deg, route.gnss.longitude_deg, route.gnss.altitude_m))
        )
        try:
            record = [
                _SENSORS.pack(
                    header.episode,
                    header.step,
                    header.sim_time_s,
                    header.wall_time_ns,
                    speed.speed_mps,
                    route.command,
                    *route.target_in_ego_m,
                    *fix,
                )
            ]
            for frame, (camera, spec) in zip(cameras, specs, strict=True):
                mount = (frame.format, frame.intrinsics, frame.ego_from_camera)
                if frame.header not in step or mount != (spec.format, spec.intrinsics, spec.ego_from_camera):
                    return None
                pixels = _pixels(frame.data)
                if pixels is None:
                    return None
                record.append(_FRAME.pack(camera, *pixels))
        except (struct.error, OverflowError, TypeError, ValueError):
            return None  # out of range for its field: the Python codec says how
        # The record holds addresses: `cameras` keeps their buffers alive until the call returns.
        return b"".join(record)

    def _publish_encoded(self, index: int, header: p.Header, publishers: list[int], messages: list) -> None:
        """The step encoded here, with the Python codec, and put by the library."""
        t0 = time.perf_counter()
        encoded = [p.encode_parts(m) for m in messages]
        encode_s = time.perf_counter() - t0
        parts_of = (_Message * len(encoded))()
        parts = (_Part * sum(len(e) for e in encoded))()
        k = 0
        for i, (pub, message_parts) in enumerate(zip(publishers, encoded, strict=True)):
            parts_of[i].publisher, parts_of[i].first_part, parts_of[i].parts = pub, k, len(message_parts)
            for part in message_parts:
                parts[k].ptr, parts[k].len = _address(part), len(part)
                k += 1
        h = _Header(header.episode, header.step, header.sim_time_s, header.wall_time_ns)
        # `encoded` holds every part's buffer until the call returns.
        rc = self._lib.dsn_publish_step(self._live(), index, h, parts_of, len(encoded), parts, k, encode_s)
        _check(self._lib, rc, f"publishing step {header.step} of {header.vehicle}")

    def collect(self) -> dict[p.VehicleId, Applied]:
        """The controls to apply for the current step of every vehicle.

        Lockstep: waits for every claimed vehicle up to the deadline. Real
        time: takes what has arrived.
        """
        out, blob = self._applied, _Bytes()
        rc = _check(
            self._lib, self._lib.dsn_collect(self._live(), out, len(out), blob), "collecting the actions"
        )
        data = _take(self._lib, blob)
        applied = {}
        for vid, i in self._index.items():
            a = out[i]
            controls = p.Controls(a.steer, a.throttle, a.brake)
            if not a.flags & _APPLIED_ACTION:
                applied[vid] = Applied(controls, None, bool(a.flags & _APPLIED_MISSED_DEADLINE))
                continue
            start = a.agent_offset
            name = data[start : start + a.agent_len].decode()
            agent = self._agents.get(name)
            if agent is None:
                agent = self._agents[name] = p.AgentId(name)
            start = a.waypoints_offset
            waypoints = list(_WAYPOINT.iter_unpack(data[start : start + 8 * a.waypoints]))
            h = p.Header(self.world, vid, a.episode, a.step, a.sim_time_s, a.wall_time_ns)
            applied[vid] = Applied(controls, p.Action(h, agent, controls, waypoints))
        if rc == 1:  # log lines wait
            self._drain_logs()
        return applied

    def counters(self) -> dict[p.VehicleId, VehicleCounters]:
        out = _Bytes()
        _check(self._lib, self._lib.dsn_counters(self._rt, out), "reading the counters")
        each = json.loads(_take(self._lib, out))
        result = {}
        for vid in self._index:
            c = each[str(vid)]
            counters = VehicleCounters()
            # dsn_counters names every field as VehicleCounters does: counts, and timings' lists.
            for f in dataclasses.fields(counters):
                if isinstance(c[f.name], list):
                    getattr(counters, f.name).extend(c[f.name])
                else:
                    setattr(counters, f.name, c[f.name])
            result[vid] = counters
        return result

    # --- other keys ---------------------------------------------------------

    def _put(self, key: str, payload: bytes, flags: int) -> None:
        rc = self._lib.dsn_put(self._live(), key.encode(), payload, len(payload), flags)
        _check(self._lib, rc, f"putting on {key}")

    def publish_event(self, header: p.Header, kind: p.EventKind) -> None:
        self._put(keys.events(self.world, header.vehicle), p.encode(p.Event(header, kind)), 0)

    def publish_privileged(
        self, message: p.GroundTruthObjects | p.BirdsEyeView | p.ExpertLabel | p.EgoState
    ) -> None:
        """Publishes ground truth on the vehicle's ``privileged/*`` key (as
        :meth:`Simulator.publish_privileged`: express, never dropped)."""
        from .runtime import Simulator

        topic = Simulator._PRIVILEGED_TOPICS[type(message)]
        key = keys.privileged(self.world, message.header.vehicle, topic)
        self._put(key, p.encode(message), _PUT_EXPRESS | _PUT_BLOCK | _PUT_DECLARED)

    def publish_episode(self, header: p.Header, phase: p.EpisodePhase) -> None:
        self._put(keys.episode(self.world, header.vehicle), p.encode(p.Episode(header, phase)), 0)
