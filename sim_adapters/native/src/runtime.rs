//! One world on Zenoh: the declarations, callbacks and puts of
//! `detrive_sim.runtime.Simulator`, over a Rust session of this process
//! (several worlds may share one, as Python's may).
//!
//! Zenoh's threads run the callbacks (actions, claims, the world-info
//! query) without Python's interpreter lock, and the simulator's thread
//! waits for the step's actions on a condition variable, with the lock
//! released by ctypes: a step's round trip never waits for Python to be
//! scheduled on a Zenoh thread.

use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard, PoisonError};
use std::time::{Duration, Instant};

use detrive_protocol::codec;
use detrive_protocol::{
    Action, AgentId, CameraFrame, Event, EventKind, Header, ImageFormat, Intrinsics, Key, Pattern,
    Pixels, Pose3, Route, SensorId, SensorSpec, Speed, StepMode, VehicleId, WorldId, WorldInfo,
};
use zenoh::Wait;
use zenoh::bytes::Encoding;
use zenoh::liveliness::LivelinessToken;
use zenoh::pubsub::Publisher;
use zenoh::qos::CongestionControl;
use zenoh::sample::SampleKind;
use zenoh::{Session, pubsub::Subscriber, query::Queryable};

use crate::record::Sensors;
use crate::world::{Applied, Arrival, Counters, HolderChange, World, keep};

/// The Zenoh encoding of every payload (`detrive_sim.runtime._ENCODING`).
const ENCODING: &str = detrive_bridge::serve::ENCODING;

/// A failure, with what was being done.
pub type Error = String;

fn zerr(what: &str) -> impl Fn(zenoh::Error) -> Error + '_ {
    move |e| format!("{what}: {e}")
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(PoisonError::into_inner)
}

/// How bad a log line is (Python's logging levels).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// `logging.INFO`.
    Info = 20,
    /// `logging.WARNING`.
    Warning = 30,
    /// `logging.ERROR`.
    Error = 40,
}

/// Log lines from Zenoh's threads, which Python drains and logs on its own
/// thread (no Python is ever called from a Zenoh thread).
#[derive(Default)]
struct Logs {
    lines: Mutex<Vec<(Level, String)>>,
    any: AtomicBool,
}

impl Logs {
    fn push(&self, level: Level, line: String) {
        lock(&self.lines).push((level, line));
        self.any.store(true, Ordering::Release);
    }

    fn take(&self) -> Vec<(Level, String)> {
        if !self.any.swap(false, Ordering::AcqRel) {
            return Vec::new();
        }
        std::mem::take(&mut *lock(&self.lines))
    }
}

/// The holder tokens, one slot per vehicle, changed only under this lock
/// (outside the state's: no Zenoh declaration runs under that).
struct Holders {
    closed: bool,
    tokens: Vec<Option<(AgentId, LivelinessToken)>>,
}

/// What the callbacks share with the simulator's thread.
struct Shared {
    session: Session,
    world: WorldId,
    /// The vehicles' ids, in `WorldInfo` order (fixed for the world's life).
    vehicles: Vec<VehicleId>,
    state: Mutex<World>,
    answered: Condvar,
    holders: Mutex<Holders>,
    logs: Logs,
}

impl Shared {
    /// Makes vehicle `v`'s holder token name its current holder (always
    /// towards the newest, so callbacks that race end in the same state).
    fn sync_holder_token(&self, v: usize) {
        let mut holders = lock(&self.holders);
        let want = lock(&self.state).vehicles[v].holder.clone();
        let have = holders.tokens[v].as_ref().map(|(a, _)| a.clone());
        if want == have || holders.closed {
            return;
        }
        if let Some((_, token)) = holders.tokens[v].take()
            && let Err(e) = token.undeclare().wait()
        {
            self.logs
                .push(Level::Warning, format!("undeclaring a holder token: {e}"));
        }
        if let Some(agent) = want {
            let key = Key::Holder {
                world: self.world.clone(),
                vehicle: self.vehicles[v].clone(),
                agent: agent.clone(),
            };
            match self.session.liveliness().declare_token(key.expr()).wait() {
                Ok(token) => holders.tokens[v] = Some((agent, token)),
                Err(e) => self
                    .logs
                    .push(Level::Error, format!("declaring {}: {e}", key.expr())),
            }
        }
    }

    fn on_claim(&self, key: &str, kind: SampleKind) {
        let Ok(Key::Claim { vehicle, agent, .. }) = Key::parse(key) else {
            return;
        };
        let v = {
            let mut state = lock(&self.state);
            let Some(v) = state.vehicles.iter().position(|x| x.id == vehicle) else {
                return;
            };
            if let HolderChange::Changed { before, after } =
                state.claim(v, agent, kind == SampleKind::Put)
            {
                if let Some(before) = before {
                    let line = format!("agent {before} left vehicle {vehicle}");
                    self.logs.push(Level::Warning, line);
                }
                if let Some(after) = after {
                    let line = format!("vehicle {vehicle} claimed by agent {after}");
                    self.logs.push(Level::Info, line);
                }
            }
            self.answered.notify_all();
            v
        };
        self.sync_holder_token(v);
    }

    fn on_action(&self, v: usize, key: &str, payload: &[u8], logged_bad: &Mutex<Vec<bool>>) {
        let now = Instant::now();
        let decoded = codec::decode::<Action>(payload)
            .map_err(|e| e.to_string())
            .and_then(|action| {
                let state = lock(&self.state);
                let ok = action.header.world == self.world
                    && action.header.vehicle == state.vehicles[v].id;
                drop(state);
                if ok {
                    Ok(action)
                } else {
                    let h = &action.header;
                    Err(format!(
                        "header names {}/{}, the key {key}",
                        h.world, h.vehicle
                    ))
                }
            });
        let mut state = lock(&self.state);
        match decoded {
            Err(e) => {
                state.vehicles[v].counters.decode_errors += 1;
                drop(state);
                let first = !std::mem::replace(&mut lock(logged_bad)[v], true);
                if first {
                    let line = format!(
                        "dropping an action that does not decode on {key}: {e} (logged once per key)"
                    );
                    self.logs.push(Level::Error, line);
                }
            }
            Ok(action) => {
                if state.arrive(v, action, now) == Arrival::Kept {
                    self.answered.notify_all();
                }
            }
        }
    }
}

/// The publishers of one vehicle's step, in the order Python names them:
/// speed, route, then the cameras in their `VehicleSpec` order.
struct StepPublishers(Vec<Publisher<'static>>);

/// What a camera's frames carry besides their pixels: its `SensorSpec`.
struct CameraSpec {
    sensor: SensorId,
    format: ImageFormat,
    intrinsics: Intrinsics,
    ego_from_camera: Pose3,
}

/// Why a step was not published.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PublishError {
    /// A message does not validate or encode (nothing was put).
    Invalid(String),
    /// Anything else.
    Failed(String),
}

/// One part of a message's payload, borrowed from the caller.
pub type Part<'a> = &'a [u8];

/// One message of a step: which of the vehicle's publishers, and its payload in parts.
pub struct Message<'a> {
    /// Index into the vehicle's publishers (0 speed, 1 route, 2.. cameras).
    pub publisher: usize,
    /// The payload, whose parts are concatenated.
    pub parts: Vec<Part<'a>>,
}

/// What a world declares, from its announcement to its withdrawal.
#[derive(Default)]
struct Declared {
    step_publishers: Vec<StepPublishers>,
    /// Publishers declared on first use (the privileged keys), by key.
    extra: HashMap<String, Publisher<'static>>,
    subscribers: Vec<Subscriber<()>>,
    queryable: Option<Queryable<()>>,
    tokens: Vec<LivelinessToken>,
}

/// A world on the protocol, served from this process. Every method takes
/// `&self`: calls from several threads are safe (a step's puts and the
/// world's withdrawal are serialised).
pub struct Runtime {
    shared: Arc<Shared>,
    mode: StepMode,
    /// Each vehicle's cameras, in `VehicleSpec` order.
    cameras: Vec<Vec<CameraSpec>>,
    /// None once the world is withdrawn.
    declared: Mutex<Option<Declared>>,
}

impl Runtime {
    /// Announces the world `info` describes on `session`: subscriptions
    /// first, presence last, so that an agent that sees the presence token
    /// can rely on the routes back.
    pub fn open(session: &Session, info: WorldInfo) -> Result<Self, Error> {
        let session = session.clone();
        let w = info.world.clone();
        let ids: Vec<VehicleId> = info.vehicles.iter().map(|v| v.vehicle.clone()).collect();
        let shared = Arc::new(Shared {
            session: session.clone(),
            world: w.clone(),
            vehicles: ids.clone(),
            state: Mutex::new(World::new(info.mode, ids.clone())),
            answered: Condvar::new(),
            holders: Mutex::new(Holders {
                closed: false,
                tokens: ids.iter().map(|_| None).collect(),
            }),
            logs: Logs::default(),
        });
        let info_payload = codec::encode(&info).map_err(|e| format!("encoding WorldInfo: {e}"))?;
        let mut cameras_of = Vec::new();
        let mut declared = Declared::default();
        let pattern = Pattern::world(&w);

        let action_keys: HashMap<String, usize> = ids
            .iter()
            .enumerate()
            .map(|(i, vehicle)| {
                let key = Key::Action {
                    world: w.clone(),
                    vehicle: vehicle.clone(),
                };
                (key.expr(), i)
            })
            .collect();
        let logged_bad = Mutex::new(vec![false; ids.len()]);
        let s = shared.clone();
        declared.subscribers.push(
            session
                .declare_subscriber(pattern.actions())
                .callback(move |sample| {
                    let key = sample.key_expr().as_str();
                    // The subscription matches every action key of this world;
                    // one that is not a declared vehicle's is not ours.
                    if let Some(&v) = action_keys.get(key) {
                        s.on_action(v, key, &sample.payload().to_bytes(), &logged_bad);
                    }
                })
                .wait()
                .map_err(zerr("subscribing to the actions"))?,
        );
        let s = shared.clone();
        declared.subscribers.push(
            session
                .liveliness()
                .declare_subscriber(pattern.claims())
                .history(true)
                .callback(move |sample| s.on_claim(sample.key_expr().as_str(), sample.kind()))
                .wait()
                .map_err(zerr("subscribing to the claims"))?,
        );
        let info_key = Key::WorldInfo { world: w.clone() }.expr();
        let (key, payload, s) = (info_key.clone(), info_payload.clone(), shared.clone());
        declared.queryable = Some(
            session
                .declare_queryable(&info_key)
                .callback(move |query| {
                    let reply = query
                        .reply(key.clone(), payload.clone())
                        .encoding(Encoding::from(ENCODING));
                    if let Err(e) = reply.wait() {
                        let line = format!("replying to a world-info query: {e}");
                        s.logs.push(Level::Warning, line);
                    }
                })
                .wait()
                .map_err(zerr("declaring the world-info queryable"))?,
        );
        let lockstep = matches!(info.mode, StepMode::Lockstep { .. });
        for spec in &info.vehicles {
            let (world, vehicle) = (w.clone(), spec.vehicle.clone());
            let mut publishers = vec![
                declare(&session, Key::Speed { world, vehicle }, false, false)?,
                declare(
                    &session,
                    Key::Route {
                        world: w.clone(),
                        vehicle: spec.vehicle.clone(),
                    },
                    false,
                    false,
                )?,
            ];
            let mut cameras = Vec::new();
            for sensor in &spec.sensors {
                if let SensorSpec::Camera {
                    sensor,
                    format,
                    intrinsics,
                    ego_from_camera,
                } = sensor
                {
                    cameras.push(CameraSpec {
                        sensor: sensor.clone(),
                        format: *format,
                        intrinsics: *intrinsics,
                        ego_from_camera: *ego_from_camera,
                    });
                    let key = Key::Camera {
                        world: w.clone(),
                        vehicle: spec.vehicle.clone(),
                        sensor: sensor.clone(),
                    };
                    // Real time: a late frame is worthless, drop under congestion.
                    // Lockstep: the simulator waits anyway, and a dropped frame
                    // costs the step. Express: the frame, published last, sends
                    // its step's batch at once (runtime.py says what it measured).
                    publishers.push(declare(&session, key, !lockstep, true)?);
                }
            }
            declared.step_publishers.push(StepPublishers(publishers));
            cameras_of.push(cameras);
        }
        session
            .put(&info_key, info_payload)
            .encoding(Encoding::from(ENCODING))
            .wait()
            .map_err(zerr("putting the world info"))?;
        for vehicle in &ids {
            let key = Key::VehiclePresence {
                world: w.clone(),
                vehicle: vehicle.clone(),
            };
            declared.tokens.push(token(&session, &key)?);
        }
        let presence = Key::WorldPresence { world: w };
        declared.tokens.push(token(&session, &presence)?);
        Ok(Self {
            shared,
            mode: info.mode,
            cameras: cameras_of,
            declared: Mutex::new(Some(declared)),
        })
    }

    /// The world's id and that of vehicle `v` (its index in `WorldInfo`).
    pub fn ids(&self, v: usize) -> Option<(WorldId, VehicleId)> {
        let vehicle = self.shared.vehicles.get(v)?.clone();
        Some((self.shared.world.clone(), vehicle))
    }

    /// Each vehicle's agents with a claim, in the order they were seen (the
    /// first holds), in `WorldInfo` order.
    pub fn claimants(&self) -> Vec<(VehicleId, Vec<AgentId>)> {
        let state = lock(&self.shared.state);
        let each = state.vehicles.iter();
        each.map(|v| (v.id.clone(), v.claimants.clone())).collect()
    }

    /// Waits until every vehicle is claimed; false if `timeout` passed first.
    pub fn wait_for_claims(&self, timeout: Duration) -> bool {
        let all = |w: &World| w.vehicles.iter().all(|v| v.holder.is_some());
        let state = lock(&self.shared.state);
        let (state, _) = self
            .shared
            .answered
            .wait_timeout_while(state, timeout, |w| !all(w))
            .unwrap_or_else(PoisonError::into_inner);
        all(&state)
    }

    /// Makes, encodes and publishes vehicle `v`'s step: speed, route, then
    /// the frames. Every message is encoded (and so validated) before the
    /// first is put: an invalid one publishes nothing. Returns the time the
    /// encoding and the puts took.
    pub fn publish_sensors(
        &self,
        v: usize,
        sensors: &Sensors<&[u8]>,
    ) -> Result<(Duration, Duration), PublishError> {
        let start = Instant::now();
        let failed = PublishError::Failed;
        let declared = lock(&self.declared);
        let declared = declared.as_ref().ok_or_else(|| failed(self.withdrawn()))?;
        let (publishers, cameras) = match (declared.step_publishers.get(v), self.cameras.get(v)) {
            (Some(p), Some(c)) => (p, c),
            _ => return Err(failed(format!("vehicle index {v} is out of range"))),
        };
        let (world, vehicle) = self
            .ids(v)
            .ok_or_else(|| PublishError::Failed(format!("vehicle index {v} is out of range")))?;
        let header = Header {
            world,
            vehicle,
            episode: sensors.episode,
            step: sensors.step,
            sim_time_s: sensors.sim_time_s,
            wall_time_ns: sensors.wall_time_ns,
        };
        let invalid = |e: codec::CodecError| PublishError::Invalid(e.to_string());
        let mut payloads = Vec::with_capacity(2 + sensors.frames.len());
        let speed = Speed {
            header: header.clone(),
            speed_mps: sensors.speed_mps,
        };
        payloads.push((0, codec::encode(&speed).map_err(invalid)?));
        let route = Route {
            header: header.clone(),
            command: sensors.command,
            target_in_ego_m: sensors.target_in_ego_m,
            gnss: sensors.gnss,
        };
        payloads.push((1, codec::encode(&route).map_err(invalid)?));
        for &(camera, pixels) in &sensors.frames {
            let spec = cameras.get(camera).ok_or_else(|| {
                PublishError::Failed(format!("camera index {camera} is out of range"))
            })?;
            let frame = CameraFrame {
                header: header.clone(),
                sensor: spec.sensor.clone(),
                format: spec.format,
                intrinsics: spec.intrinsics,
                ego_from_camera: spec.ego_from_camera,
                data: Pixels::borrowed(pixels),
            };
            payloads.push((2 + camera, codec::encode(&frame).map_err(invalid)?));
        }
        let encoded = start.elapsed();
        lock(&self.shared.state).begin_step(v, header, start);
        for (publisher, payload) in payloads {
            publishers.0[publisher]
                .put(payload)
                .wait()
                .map_err(|e| PublishError::Failed(format!("putting a step's message: {e}")))?;
        }
        let put = start.elapsed() - encoded;
        let mut state = lock(&self.shared.state);
        let counters = &mut state.vehicles[v].counters;
        keep(&mut counters.encode_ms, encoded.as_secs_f64() * 1e3);
        keep(&mut counters.put_ms, put.as_secs_f64() * 1e3);
        Ok((encoded, put))
    }

    /// Publishes vehicle `v`'s step `header`: its messages, in order. The
    /// step's round trip starts `encoded` (the caller's encoding) before
    /// this call. Returns the time the copies and puts took.
    pub fn publish_step(
        &self,
        v: usize,
        header: Header,
        messages: &[Message<'_>],
        encoded: Duration,
    ) -> Result<Duration, Error> {
        let declared = lock(&self.declared);
        let declared = declared.as_ref().ok_or_else(|| self.withdrawn())?;
        let publishers = declared
            .step_publishers
            .get(v)
            .ok_or_else(|| format!("vehicle index {v} is out of range"))?;
        for m in messages {
            if m.publisher >= publishers.0.len() {
                return Err(format!(
                    "publisher index {} is out of range for vehicle index {v}",
                    m.publisher
                ));
            }
        }
        let start = Instant::now();
        let sent_at = start.checked_sub(encoded).unwrap_or(start);
        lock(&self.shared.state).begin_step(v, header, sent_at);
        for m in messages {
            let mut payload = Vec::with_capacity(m.parts.iter().map(|p| p.len()).sum());
            m.parts.iter().for_each(|p| payload.extend_from_slice(p));
            publishers.0[m.publisher]
                .put(payload)
                .wait()
                .map_err(zerr("putting a step's message"))?;
        }
        let took = start.elapsed();
        let mut state = lock(&self.shared.state);
        let counters = &mut state.vehicles[v].counters;
        keep(&mut counters.encode_ms, encoded.as_secs_f64() * 1e3);
        keep(&mut counters.put_ms, took.as_secs_f64() * 1e3);
        Ok(took)
    }

    /// The controls for the current step of every vehicle (lockstep: waits
    /// for every claimed one up to the deadline; real time: takes what has
    /// arrived), then the step's events: rejections, missed deadlines, and
    /// in real time each applied action's latency.
    pub fn collect(&self) -> Result<Vec<Applied>, Error> {
        let mut state = lock(&self.shared.state);
        if let StepMode::Lockstep { deadline_ms, .. } = self.mode {
            let deadline = Duration::from_millis(u64::from(deadline_ms));
            state = self
                .shared
                .answered
                .wait_timeout_while(state, deadline, |w| !w.all_answered())
                .unwrap_or_else(PoisonError::into_inner)
                .0;
        }
        let applied: Vec<Applied> = (0..state.vehicles.len()).map(|v| state.apply(v)).collect();
        // The step's events, gathered under the lock and put after it:
        // rejections, then per vehicle a missed deadline (lockstep) or the
        // applied action's latency (real time).
        let mut events = std::mem::take(&mut state.rejections);
        for (a, v) in applied.iter().zip(&state.vehicles) {
            let Some(header) = &v.header else { continue };
            let kind = match (self.mode, &a.action) {
                (
                    StepMode::Lockstep {
                        deadline_ms,
                        fallback,
                    },
                    _,
                ) if a.missed_deadline => EventKind::MissedDeadline {
                    deadline_ms,
                    fallback,
                },
                (StepMode::RealTime, Some(action)) => EventKind::ActionLatency {
                    latency_ms: ((header.sim_time_s - action.header.sim_time_s) * 1e3) as f32,
                },
                _ => continue,
            };
            events.push((header.clone(), kind));
        }
        drop(state);
        for (header, kind) in events {
            self.publish_event(header, kind)?;
        }
        Ok(applied)
    }

    fn publish_event(&self, header: Header, kind: EventKind) -> Result<(), Error> {
        let key = Key::Events {
            world: header.world.clone(),
            vehicle: header.vehicle.clone(),
        };
        let payload = codec::encode(&Event { header, kind }).map_err(|e| e.to_string())?;
        self.put(&key.expr(), payload, PutOptions::default())
    }

    /// Puts `payload` on `key`; with `declared`, through a publisher kept
    /// for the key (express and blocking as asked, on the first use).
    pub fn put(&self, key: &str, payload: Vec<u8>, options: PutOptions) -> Result<(), Error> {
        let session = &self.shared.session;
        if !options.declared {
            let congestion = if options.block {
                CongestionControl::Block
            } else {
                CongestionControl::Drop
            };
            return session
                .put(key, payload)
                .encoding(Encoding::from(ENCODING))
                .congestion_control(congestion)
                .express(options.express)
                .wait()
                .map_err(zerr(key));
        }
        let mut declared = lock(&self.declared);
        let extra = &mut declared.as_mut().ok_or_else(|| self.withdrawn())?.extra;
        if !extra.contains_key(key) {
            let publisher = session
                .declare_publisher(key.to_owned())
                .encoding(Encoding::from(ENCODING))
                .congestion_control(if options.block {
                    CongestionControl::Block
                } else {
                    CongestionControl::Drop
                })
                .express(options.express)
                .wait()
                .map_err(zerr(key))?;
            extra.insert(key.to_owned(), publisher);
        }
        extra[key].put(payload).wait().map_err(zerr(key))
    }

    /// A snapshot of each vehicle's counters, in `WorldInfo` order.
    pub fn counters(&self) -> Vec<(VehicleId, Counters)> {
        let state = lock(&self.shared.state);
        let each = state.vehicles.iter();
        each.map(|v| (v.id.clone(), v.counters.clone())).collect()
    }

    /// Whether log lines wait for [`Runtime::take_logs`].
    pub fn has_logs(&self) -> bool {
        self.shared.logs.any.load(Ordering::Acquire)
    }

    /// The log lines gathered since the last call.
    pub fn take_logs(&self) -> Vec<(Level, String)> {
        self.shared.logs.take()
    }

    /// Withdraws the world: deletes its info (an exit, not a dropped link,
    /// PROTOCOL.md section 3), then tokens, subscribers, publishers. The
    /// session stays open (its owner closes it). A second call does nothing.
    pub fn close(&self) -> Result<(), Error> {
        let Some(declared) = lock(&self.declared).take() else {
            return Ok(());
        };
        let info_key = Key::WorldInfo {
            world: self.shared.world.clone(),
        };
        let deleted = self
            .shared
            .session
            .delete(info_key.expr())
            .congestion_control(CongestionControl::Block)
            .wait()
            .map_err(zerr("deleting the world info"));
        {
            let mut holders = lock(&self.shared.holders);
            holders.closed = true;
            for (_, token) in holders.tokens.iter_mut().filter_map(Option::take) {
                let _ = token.undeclare().wait();
            }
        }
        let Declared {
            step_publishers,
            extra,
            subscribers,
            queryable,
            tokens,
        } = declared;
        for token in tokens.into_iter().rev() {
            let _ = token.undeclare().wait();
        }
        if let Some(queryable) = queryable {
            let _ = queryable.undeclare().wait();
        }
        for subscriber in subscribers.into_iter().rev() {
            let _ = subscriber.undeclare().wait();
        }
        for publisher in step_publishers.into_iter().flat_map(|p| p.0) {
            let _ = publisher.undeclare().wait();
        }
        for publisher in extra.into_values() {
            let _ = publisher.undeclare().wait();
        }
        deleted
    }

    fn withdrawn(&self) -> Error {
        format!("world {} is withdrawn (closed)", self.shared.world)
    }
}

/// A world never closed is withdrawn when Python frees it; a failure then
/// has no caller left to raise in, so it goes to stderr.
impl Drop for Runtime {
    fn drop(&mut self) {
        if let Err(e) = self.close() {
            eprintln!(
                "detrive_sim_native: withdrawing world {}: {e}",
                self.shared.world
            );
        }
    }
}

/// How [`Runtime::put`] puts.
#[derive(Debug, Clone, Copy, Default)]
pub struct PutOptions {
    /// Send at once, not batched.
    pub express: bool,
    /// Wait under congestion rather than drop.
    pub block: bool,
    /// Through a publisher declared for the key on its first use.
    pub declared: bool,
}

fn declare(
    session: &Session,
    key: Key,
    drop: bool,
    express: bool,
) -> Result<Publisher<'static>, Error> {
    let congestion = if drop {
        CongestionControl::Drop
    } else {
        CongestionControl::Block
    };
    session
        .declare_publisher(key.expr())
        .encoding(Encoding::from(ENCODING))
        .congestion_control(congestion)
        .express(express)
        .wait()
        .map_err(zerr(&key.expr()))
}

fn token(session: &Session, key: &Key) -> Result<LivelinessToken, Error> {
    session
        .liveliness()
        .declare_token(key.expr())
        .wait()
        .map_err(|e| format!("declaring {}: {e}", key.expr()))
}
