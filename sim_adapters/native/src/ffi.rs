//! The C functions `detrive_sim/native.py` calls through ctypes.
//!
//! A [`Runtime`] lives behind an opaque pointer from [`dsn_open`] to
//! [`dsn_free`]. Every function catches panics, returns 0 (or a count) on
//! success and -1 on failure, and leaves the failure's message for
//! [`dsn_last_error`] on the calling thread. Bytes handed out
//! ([`DsnBytes`]) belong to the caller, who frees them with
//! [`dsn_free_bytes`]; structured answers are JSON.
#![allow(unsafe_code)]

use std::cell::RefCell;
use std::ffi::{CStr, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;
use std::time::Duration;

use detrive_bridge::session::{Mode, ZenohArgs};
use detrive_protocol::codec;
use detrive_protocol::{Header, WorldInfo};
use serde_json::{Value, json};
use zenoh::{Session, Wait};

use crate::record;
use crate::runtime::{Message, PublishError, PutOptions, Runtime};

thread_local! {
    static LAST_ERROR: RefCell<String> = const { RefCell::new(String::new()) };
}

/// Bytes owned by whoever holds them; free with [`dsn_free_bytes`].
#[repr(C)]
#[derive(Debug)]
pub struct DsnBytes {
    /// The first byte (null when `len` is 0).
    pub ptr: *mut u8,
    /// How many.
    pub len: usize,
}

impl DsnBytes {
    const EMPTY: Self = Self {
        ptr: std::ptr::null_mut(),
        len: 0,
    };

    fn from_vec(bytes: Vec<u8>) -> Self {
        if bytes.is_empty() {
            return Self::EMPTY;
        }
        let boxed = bytes.into_boxed_slice();
        let len = boxed.len();
        Self {
            ptr: Box::into_raw(boxed).cast::<u8>(),
            len,
        }
    }
}

/// The header fields of a step that are not the world's and vehicle's ids.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct DsnHeader {
    /// Episode number.
    pub episode: u64,
    /// Control step within the episode.
    pub step: u64,
    /// Simulation time, seconds.
    pub sim_time_s: f64,
    /// Wall-clock time the step was made, nanoseconds since the Unix epoch.
    pub wall_time_ns: u64,
}

/// A borrowed run of bytes.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct DsnPart {
    /// The first byte.
    pub ptr: *const u8,
    /// How many.
    pub len: usize,
}

/// One message of a step: its publisher and its parts, `parts` of them
/// from `first_part` on in the step's part array.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct DsnMessage {
    /// 0 speed, 1 route, 2.. the cameras in `VehicleSpec` order.
    pub publisher: u32,
    /// Index of its first part.
    pub first_part: u32,
    /// How many parts.
    pub parts: u32,
}

/// What [`dsn_collect`] says of one vehicle: the controls applied and,
/// with [`APPLIED_ACTION`], the action's other fields (its world and vehicle
/// are the vehicle's: checked on arrival), its agent and waypoints in the
/// collect's bytes.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct DsnApplied {
    /// The controls applied.
    pub steer: f32,
    /// The controls applied.
    pub throttle: f32,
    /// The controls applied.
    pub brake: f32,
    /// [`APPLIED_ACTION`] and [`APPLIED_MISSED_DEADLINE`].
    pub flags: u32,
    /// The action's header: episode.
    pub episode: u64,
    /// The action's header: step.
    pub step: u64,
    /// The action's header: simulation time, seconds.
    pub sim_time_s: f64,
    /// The action's header: wall-clock time, nanoseconds since the Unix epoch.
    pub wall_time_ns: u64,
    /// Where the agent's id (UTF-8) starts in the collect's bytes.
    pub agent_offset: u32,
    /// Its length in bytes.
    pub agent_len: u32,
    /// Where the waypoints (little-endian f32 pairs) start in the collect's bytes.
    pub waypoints_offset: u32,
    /// How many waypoints.
    pub waypoints: u32,
}

/// [`DsnApplied::flags`]: an agent's action was applied.
pub const APPLIED_ACTION: u32 = 1;
/// [`DsnApplied::flags`]: lockstep, the holder missed the deadline.
pub const APPLIED_MISSED_DEADLINE: u32 = 2;

/// [`dsn_put`] flags: send at once.
pub const PUT_EXPRESS: u32 = 1;
/// [`dsn_put`] flags: wait under congestion.
pub const PUT_BLOCK: u32 = 2;
/// [`dsn_put`] flags: through a publisher kept for the key.
pub const PUT_DECLARED: u32 = 4;

/// The version of these C functions and their layouts; `native.py` refuses
/// a library of another (one built from another checkout).
pub const ABI_VERSION: u32 = 1;

/// Writes up to `n` of: [`ABI_VERSION`], then the sizes of [`DsnApplied`],
/// [`DsnHeader`], [`DsnPart`], [`DsnMessage`] and of [`dsn_publish_sensors`]'
/// record's head and frames, so that the caller can check its own layouts.
/// Returns how many it wrote.
///
/// # Safety
/// `out` points to `n` writable elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_layout(out: *mut u32, n: usize) -> i32 {
    let layout = [
        ABI_VERSION,
        size_of::<DsnApplied>() as u32,
        size_of::<DsnHeader>() as u32,
        size_of::<DsnPart>() as u32,
        size_of::<DsnMessage>() as u32,
        record::HEAD as u32,
        record::FRAME as u32,
    ];
    let k = n.min(layout.len());
    if k > 0 && !out.is_null() {
        // SAFETY: the caller's promise: `n` (>= k) writable elements.
        unsafe { std::ptr::copy_nonoverlapping(layout.as_ptr(), out, k) };
    }
    k as i32
}

/// Runs `f`, turning an error or a panic into -1 and the thread's last error.
fn guard(f: impl FnOnce() -> Result<i32, String>) -> i32 {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(n)) => n,
        Ok(Err(e)) => fail(e),
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| (*s).to_owned())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic".into());
            fail(format!("detrive_sim_native panicked: {what}"))
        }
    }
}

fn fail(e: String) -> i32 {
    LAST_ERROR.with(|last| *last.borrow_mut() = e);
    -1
}

/// # Safety
/// `rt` is null or came from [`dsn_open`] and was not freed.
unsafe fn runtime<'a>(rt: *mut Runtime) -> Result<&'a Runtime, String> {
    // SAFETY: the caller's promise above; null is refused. Shared: every
    // method of Runtime takes &self, so calls from several threads are sound.
    unsafe { rt.as_ref() }.ok_or_else(|| "the runtime is null".into())
}

/// # Safety
/// `ptr` is null or points to `len` readable bytes.
unsafe fn slice<'a, T>(ptr: *const T, len: usize) -> Result<&'a [T], String> {
    if len == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err("a null pointer with a non-zero length".into());
    }
    // SAFETY: the caller's promise above.
    Ok(unsafe { std::slice::from_raw_parts(ptr, len) })
}

/// # Safety
/// `s` is null or a NUL-terminated string.
unsafe fn c_str<'a>(s: *const c_char) -> Result<&'a str, String> {
    if s.is_null() {
        return Err("a null string".into());
    }
    // SAFETY: the caller's promise.
    unsafe { CStr::from_ptr(s) }
        .to_str()
        .map_err(|e| format!("not UTF-8: {e}"))
}

/// # Safety
/// `out` is null or writable.
unsafe fn hand_out(out: *mut DsnBytes, bytes: Vec<u8>) -> Result<(), String> {
    // SAFETY: the caller's promise above; null is refused.
    let out = unsafe { out.as_mut() }.ok_or("the output pointer is null")?;
    *out = DsnBytes::from_vec(bytes);
    Ok(())
}

/// The Zenoh flags of `detrive_sim.net.ZenohArgs`, from its JSON.
fn zenoh_args(json: &str) -> Result<ZenohArgs, String> {
    let v: Value = serde_json::from_str(json).map_err(|e| format!("the Zenoh arguments: {e}"))?;
    let strings = |key: &str| -> Vec<String> {
        let list = v[key].as_array().into_iter().flatten();
        list.filter_map(|s| s.as_str().map(str::to_owned)).collect()
    };
    let mode = match v["mode"].as_str() {
        None => None,
        Some("peer") => Some(Mode::Peer),
        Some("client") => Some(Mode::Client),
        Some("router") => Some(Mode::Router),
        Some(other) => return Err(format!("mode {other:?} is not peer, client or router")),
    };
    Ok(ZenohArgs {
        mode,
        connect: strings("connect"),
        listen: strings("listen"),
        zenoh_config: v["zenoh_config"].as_str().map(PathBuf::from),
        scouting: v["scouting"].as_bool().unwrap_or(false),
        connect_only: false,
    })
}

/// Opens a Zenoh session with the arguments `args_json` (a NUL-terminated
/// JSON object of `ZenohArgs`' fields), every Detrive command's flags. Null
/// on failure.
///
/// # Safety
/// `args_json` is a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_session_open(args_json: *const c_char) -> *mut Session {
    let mut opened = None;
    let status = guard(|| {
        if args_json.is_null() {
            return Err("the Zenoh arguments are null".into());
        }
        // SAFETY: the caller's promise: a NUL-terminated string.
        let args = unsafe { CStr::from_ptr(args_json) }
            .to_str()
            .map_err(|e| format!("the Zenoh arguments: {e}"))?;
        let config = zenoh_args(args)?.config().map_err(|e| e.to_string())?;
        let session = zenoh::open(config)
            .wait()
            .map_err(|e| format!("opening the zenoh session: {e}"))?;
        opened = Some(session);
        Ok(0)
    });
    match opened {
        Some(session) if status == 0 => Box::into_raw(Box::new(session)),
        _ => std::ptr::null_mut(),
    }
}

/// Puts `payload[..len]` on `key` (NUL-terminated) through the session, as
/// `zenoh.Session.put` does: the default QoS, no encoding.
///
/// # Safety
/// `session` came from [`dsn_session_open`] and was not freed; `key` is a
/// NUL-terminated string; `payload` points to `len` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_session_put(
    session: *mut Session,
    key: *const c_char,
    payload: *const u8,
    len: usize,
) -> i32 {
    guard(|| {
        // SAFETY: the caller's promises, for each of these.
        let session = unsafe { session.as_ref() }.ok_or("the session is null")?;
        let key = unsafe { c_str(key) }?;
        let payload = unsafe { slice(payload, len) }?.to_vec();
        session
            .put(key, payload)
            .wait()
            .map(|()| 0)
            .map_err(|e| format!("{key}: {e}"))
    })
}

/// Closes the session (its worlds should be closed first); it stays to be freed.
///
/// # Safety
/// `session` came from [`dsn_session_open`] and was not freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_session_close(session: *mut Session) -> i32 {
    guard(|| {
        // SAFETY: the caller's promise.
        let session = unsafe { session.as_ref() }.ok_or("the session is null")?;
        session
            .close()
            .wait()
            .map(|()| 0)
            .map_err(|e| format!("closing the zenoh session: {e}"))
    })
}

/// Frees the session (closing it first if it is open).
///
/// # Safety
/// `session` is null or came from [`dsn_session_open`] and was not freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_session_free(session: *mut Session) {
    if !session.is_null() {
        // SAFETY: the caller's promise: from Box::into_raw in dsn_session_open, once.
        let session = unsafe { Box::from_raw(session) };
        let _ = catch_unwind(AssertUnwindSafe(move || {
            let _ = session.close().wait();
        }));
    }
}

/// Announces the world whose encoded `WorldInfo` is `info[..info_len]` on
/// `session`. Null on failure.
///
/// # Safety
/// `session` came from [`dsn_session_open`] and was not freed, and outlives
/// the runtime; `info` points to `info_len` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_open(
    session: *mut Session,
    info: *const u8,
    info_len: usize,
) -> *mut Runtime {
    let mut opened = None;
    let status = guard(|| {
        // SAFETY: the caller's promises, for each of these.
        let session = unsafe { session.as_ref() }.ok_or("the session is null")?;
        let info = unsafe { slice(info, info_len) }?;
        let info: WorldInfo = codec::decode(info).map_err(|e| format!("the world info: {e}"))?;
        opened = Some(Runtime::open(session, info)?);
        Ok(0)
    });
    match opened {
        Some(rt) if status == 0 => Box::into_raw(Box::new(rt)),
        _ => std::ptr::null_mut(),
    }
}

/// Withdraws the world; the runtime stays to be freed.
///
/// # Safety
/// `rt` came from [`dsn_open`] and was not freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_close(rt: *mut Runtime) -> i32 {
    // SAFETY: the caller's promise.
    guard(|| unsafe { runtime(rt) }?.close().map(|()| 0))
}

/// Frees the runtime (withdrawing its world first if it is open).
///
/// # Safety
/// `rt` is null or came from [`dsn_open`] and was not freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_free(rt: *mut Runtime) {
    if !rt.is_null() {
        // SAFETY: the caller's promise: from Box::into_raw in dsn_open, once.
        let rt = unsafe { Box::from_raw(rt) };
        let _ = catch_unwind(AssertUnwindSafe(move || drop(rt)));
    }
}

/// Waits up to `timeout_s` for every vehicle to be claimed: 1 if they are, 0 if not.
///
/// # Safety
/// `rt` came from [`dsn_open`] and was not freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_wait_for_claims(rt: *mut Runtime, timeout_s: f64) -> i32 {
    guard(|| {
        let timeout = Duration::try_from_secs_f64(timeout_s.max(0.0))
            .map_err(|e| format!("timeout {timeout_s} s: {e}"))?;
        // SAFETY: the caller's promise.
        Ok(i32::from(unsafe { runtime(rt) }?.wait_for_claims(timeout)))
    })
}

/// Each vehicle and its claimants in the order they were seen (the first
/// holds), as JSON `[[vehicle, [agent, ...]], ...]`.
///
/// # Safety
/// `rt` came from [`dsn_open`] and was not freed; `out` is writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_claimed(rt: *mut Runtime, out: *mut DsnBytes) -> i32 {
    guard(|| {
        // SAFETY: the caller's promise.
        let claimants = unsafe { runtime(rt) }?.claimants();
        let list: Vec<Value> = claimants
            .iter()
            .map(|(v, agents)| {
                let agents: Vec<&str> = agents.iter().map(|a| a.as_str()).collect();
                json!([v.as_str(), agents])
            })
            .collect();
        // SAFETY: the caller's promise.
        unsafe { hand_out(out, Value::from(list).to_string().into_bytes()) }.map(|()| 0)
    })
}

/// Publishes one step of vehicle `vehicle` (its index in `WorldInfo`):
/// each of the `n_messages` messages is the concatenation of its parts.
/// `encoded_s`, the time the caller spent encoding them, starts the step's
/// round trip that much earlier (the Python runtime's starts before its encoding).
///
/// # Safety
/// `rt` came from [`dsn_open`] and was not freed; `header` is readable;
/// `messages` and `parts` point to that many elements, and each part to
/// its bytes, until the call returns.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_publish_step(
    rt: *mut Runtime,
    vehicle: u32,
    header: *const DsnHeader,
    messages: *const DsnMessage,
    n_messages: usize,
    parts: *const DsnPart,
    n_parts: usize,
    encoded_s: f64,
) -> i32 {
    guard(|| {
        // SAFETY: the caller's promises, for each of these.
        let rt = unsafe { runtime(rt) }?;
        let h = unsafe { header.as_ref() }.ok_or("the header is null")?;
        let messages = unsafe { slice(messages, n_messages) }?;
        let parts = unsafe { slice(parts, n_parts) }?;
        let v = vehicle as usize;
        let (world, vehicle_id) = rt
            .ids(v)
            .ok_or_else(|| format!("vehicle index {v} is out of range"))?;
        let header = Header {
            world,
            vehicle: vehicle_id,
            episode: h.episode,
            step: h.step,
            sim_time_s: h.sim_time_s,
            wall_time_ns: h.wall_time_ns,
        };
        let mut borrowed = Vec::with_capacity(messages.len());
        for m in messages {
            let (first, n) = (m.first_part as usize, m.parts as usize);
            let range = parts
                .get(first..first + n)
                .ok_or_else(|| format!("parts {first}..{} of {}", first + n, parts.len()))?;
            let mut payload = Vec::with_capacity(range.len());
            for p in range {
                // SAFETY: the caller's promise: each part's bytes are readable.
                payload.push(unsafe { slice(p.ptr, p.len) }?);
            }
            borrowed.push(Message {
                publisher: m.publisher as usize,
                parts: payload,
            });
        }
        let encoded = Duration::try_from_secs_f64(encoded_s.max(0.0)).unwrap_or_default();
        rt.publish_step(v, header, &borrowed, encoded).map(|_| 0)
    })
}

/// Makes, encodes and publishes one step of vehicle `vehicle` (its index in
/// `WorldInfo`) from `record[..len]` (laid out as [`crate::record`] says).
/// Returns -2 when a message does not validate (nothing was put).
///
/// # Safety
/// `rt` came from [`dsn_open`] and was not freed; `record` points to `len`
/// bytes; each frame's address points to its length of readable bytes
/// until the call returns.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_publish_sensors(
    rt: *mut Runtime,
    vehicle: u32,
    record: *const u8,
    len: usize,
) -> i32 {
    let mut invalid = false;
    let status = guard(|| {
        // SAFETY: the caller's promises, for each of these.
        let rt = unsafe { runtime(rt) }?;
        let bytes = unsafe { slice(record, len) }?;
        let sensors = record::parse(bytes)?.try_map_frames(|(address, n)| {
            // SAFETY: the caller's promise: each address holds its length of readable bytes.
            unsafe { slice(address as *const u8, n) }
        })?;
        match rt.publish_sensors(vehicle as usize, &sensors) {
            Ok(_) => Ok(0),
            Err(PublishError::Invalid(e)) => {
                invalid = true;
                Err(e)
            }
            Err(PublishError::Failed(e)) => Err(e),
        }
    });
    if invalid { -2 } else { status }
}

/// The controls of the current step of every vehicle, into `out[..n]` (`n`
/// must be the number of vehicles); the applied actions' agents and
/// waypoints into `actions`. Returns 1 when log lines wait for
/// [`dsn_take_logs`], 0 when none do.
///
/// # Safety
/// `rt` came from [`dsn_open`] and was not freed; `out` points to `n`
/// writable elements; `actions` is writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_collect(
    rt: *mut Runtime,
    out: *mut DsnApplied,
    n: usize,
    actions: *mut DsnBytes,
) -> i32 {
    guard(|| {
        // SAFETY: the caller's promise.
        let rt = unsafe { runtime(rt) }?;
        if out.is_null() {
            return Err("the output array is null".into());
        }
        // SAFETY: the caller's promise: `n` writable elements.
        let out = unsafe { std::slice::from_raw_parts_mut(out, n) };
        let applied = rt.collect()?;
        if applied.len() != n {
            return Err(format!("{n} outputs for {} vehicles", applied.len()));
        }
        let mut bytes = Vec::new();
        for (slot, a) in out.iter_mut().zip(&applied) {
            let mut flags = 0;
            if a.missed_deadline {
                flags |= APPLIED_MISSED_DEADLINE;
            }
            *slot = DsnApplied {
                steer: a.controls.steer,
                throttle: a.controls.throttle,
                brake: a.controls.brake,
                flags,
                ..DsnApplied::default()
            };
            if let Some(action) = &a.action {
                let agent = action.agent.as_str().as_bytes();
                let offset =
                    |bytes: &Vec<u8>| u32::try_from(bytes.len()).map_err(|e| e.to_string());
                slot.flags |= APPLIED_ACTION;
                slot.episode = action.header.episode;
                slot.step = action.header.step;
                slot.sim_time_s = action.header.sim_time_s;
                slot.wall_time_ns = action.header.wall_time_ns;
                slot.agent_offset = offset(&bytes)?;
                slot.agent_len = u32::try_from(agent.len()).map_err(|e| e.to_string())?;
                bytes.extend_from_slice(agent);
                slot.waypoints_offset = offset(&bytes)?;
                let waypoints = &action.waypoints_in_ego_m;
                slot.waypoints = u32::try_from(waypoints.len()).map_err(|e| e.to_string())?;
                for xy in waypoints.iter().flatten() {
                    bytes.extend_from_slice(&xy.to_le_bytes());
                }
            }
        }
        // SAFETY: the caller's promise.
        unsafe { hand_out(actions, bytes) }?;
        Ok(i32::from(rt.has_logs()))
    })
}

/// Puts `payload[..len]` on `key` (a NUL-terminated key expression) with
/// the [`PUT_EXPRESS`], [`PUT_BLOCK`] and [`PUT_DECLARED`] `flags`.
///
/// # Safety
/// `rt` came from [`dsn_open`] and was not freed; `key` is a NUL-terminated
/// string; `payload` points to `len` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_put(
    rt: *mut Runtime,
    key: *const c_char,
    payload: *const u8,
    len: usize,
    flags: u32,
) -> i32 {
    guard(|| {
        // SAFETY: the caller's promises, for each of these.
        let rt = unsafe { runtime(rt) }?;
        let key = unsafe { c_str(key) }?;
        let payload = unsafe { slice(payload, len) }?.to_vec();
        let options = PutOptions {
            express: flags & PUT_EXPRESS != 0,
            block: flags & PUT_BLOCK != 0,
            declared: flags & PUT_DECLARED != 0,
        };
        rt.put(key, payload, options).map(|()| 0)
    })
}

/// Each vehicle's counters, as JSON `{vehicle: {applied: ..., round_trip_ms: [...], ...}}`.
///
/// # Safety
/// `rt` came from [`dsn_open`] and was not freed; `out` is writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_counters(rt: *mut Runtime, out: *mut DsnBytes) -> i32 {
    guard(|| {
        // SAFETY: the caller's promise.
        let counters = unsafe { runtime(rt) }?.counters();
        let mut map = serde_json::Map::new();
        for (vehicle, c) in counters {
            let value = json!({
                "applied": c.applied,
                "fallbacks": c.fallbacks,
                "missed_deadlines": c.missed_deadlines,
                "stale": c.stale,
                "wrong_episode": c.wrong_episode,
                "not_claimed": c.not_claimed,
                "decode_errors": c.decode_errors,
                "round_trip_ms": c.round_trip_ms,
                "encode_ms": c.encode_ms,
                "put_ms": c.put_ms,
            });
            map.insert(vehicle.as_str().to_owned(), value);
        }
        // SAFETY: the caller's promise.
        unsafe { hand_out(out, Value::from(map).to_string().into_bytes()) }.map(|()| 0)
    })
}

/// The log lines since the last call, as JSON `[[level, line], ...]`
/// (Python's logging levels); nothing (`len` 0) when there are none.
///
/// # Safety
/// `rt` came from [`dsn_open`] and was not freed; `out` is writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_take_logs(rt: *mut Runtime, out: *mut DsnBytes) -> i32 {
    guard(|| {
        // SAFETY: the caller's promise.
        let lines = unsafe { runtime(rt) }?.take_logs();
        let bytes = if lines.is_empty() {
            Vec::new()
        } else {
            let list: Vec<Value> = lines.iter().map(|(l, s)| json!([*l as i32, s])).collect();
            Value::from(list).to_string().into_bytes()
        };
        // SAFETY: the caller's promise.
        unsafe { hand_out(out, bytes) }.map(|()| 0)
    })
}

/// The message of this thread's last failure.
///
/// # Safety
/// `out` is writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_last_error(out: *mut DsnBytes) -> i32 {
    let message = LAST_ERROR.with(|last| std::mem::take(&mut *last.borrow_mut()));
    // SAFETY: the caller's promise.
    guard(|| unsafe { hand_out(out, message.into_bytes()) }.map(|()| 0))
}

/// Frees bytes this library handed out.
///
/// # Safety
/// `bytes` came from this library and was not freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn dsn_free_bytes(bytes: DsnBytes) {
    if !bytes.ptr.is_null() {
        // SAFETY: the caller's promise: from DsnBytes::from_vec, once.
        drop(unsafe { Box::from_raw(std::ptr::slice_from_raw_parts_mut(bytes.ptr, bytes.len)) });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zenoh_arguments_are_read_as_python_writes_them() {
        let args = zenoh_args(
            r#"{"mode": "client", "connect": ["tcp/127.0.0.1:7447"], "listen": [],
                "zenoh_config": null, "scouting": false}"#,
        )
        .unwrap();
        assert_eq!(args.mode, Some(Mode::Client));
        assert_eq!(args.connect, ["tcp/127.0.0.1:7447"]);
        assert!(args.listen.is_empty() && args.zenoh_config.is_none() && !args.scouting);
        let err = zenoh_args(r#"{"mode": "relay"}"#).unwrap_err();
        assert!(err.contains("relay"), "{err}");
        assert!(zenoh_args("not json").is_err());
    }

    #[test]
    fn failures_leave_their_message_and_panics_are_caught() {
        assert_eq!(guard(|| Err("no such thing".into())), -1);
        let mut out = DsnBytes::EMPTY;
        // SAFETY: `out` is a local.
        assert_eq!(unsafe { dsn_last_error(&mut out) }, 0);
        // SAFETY: from dsn_last_error, `len` bytes.
        let message = unsafe { slice(out.ptr, out.len) }.unwrap().to_vec();
        // SAFETY: handed out above, freed once.
        unsafe { dsn_free_bytes(out) };
        assert_eq!(message, b"no such thing");
        assert_eq!(guard(|| panic!("boom")), -1);
        LAST_ERROR.with(|last| assert!(last.borrow().contains("boom")));
    }

    #[test]
    fn a_null_runtime_is_an_error_not_a_crash() {
        // SAFETY: null is what is being tested.
        assert_eq!(
            unsafe { dsn_wait_for_claims(std::ptr::null_mut(), 0.0) },
            -1
        );
        // SAFETY: as above.
        assert_eq!(unsafe { dsn_close(std::ptr::null_mut()) }, -1);
        // SAFETY: null is a no-op.
        unsafe { dsn_free(std::ptr::null_mut()) };
    }
}
