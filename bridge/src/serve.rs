//! The agent side of the step protocol: claim vehicles, assemble their
//! observations, batch the ready ones through the policy, publish actions.
//!
//! Threads: Zenoh's callbacks decode sensor payloads and feed the
//! per-vehicle [`Assembler`]s, each behind its own lock (no queue: latest
//! wins), and ring the batching loop; the loop and the policy run on their
//! own named thread (`batcher.rs`), so inference never stalls the
//! async runtime and at most one batch is in flight. An instant policy
//! ([`Policy::instant`]) is served by the callback that completes its batch.

use std::borrow::Cow;
use std::collections::{BTreeMap, HashSet};
use std::future::Future;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, Instant};

use detrive_protocol::keys::{Key, Pattern};
use detrive_protocol::{
    AgentId, BirdsEyeView, CameraFrame, EgoState, Episode, Event, ExpertLabel, Privileged, Route,
    SharedBuffer, Speed, StepMode, VehicleId, WorldId, codec,
};
use zenoh::Session;
use zenoh::bytes::ZBytes;
use zenoh::pubsub::Publisher;
use zenoh::qos::{CongestionControl, Priority};
use zenoh::sample::Sample;

use crate::assembly::{Assembler, Part, Ready};
use crate::batcher::{Batcher, ServeNow, Server};
use crate::discovery::{VehicleSelection, Withdrawal, claim, find_world, simulator_gone};
use crate::error::{BridgeError, zenoh_err};
use crate::metrics::{Report, VehicleMetrics};
use crate::policy::Policy;
use crate::wake::Wake;

/// The Zenoh encoding Detrive's publishers set, for tools that display it.
pub const ENCODING: &str = "application/x-detrive";

/// [`ServeConfig::spin`]'s default: none. On a 2-core machine the
/// spinning thread takes the core the simulator needs: with MuJoCo
/// rendering there, 250 us of spin made a 400-step evaluation no faster
/// (wall 8.9-9.9 s against 8.8-9.3 s), while the bare bridge loop gained
/// (step p50 0.24-0.35 ms against 0.31-0.39 with shared memory). It pays
/// where the agent has cores to itself: `--spin-us 250` (longer than a
/// 256x256 frame takes to follow its speed and route, 27 us with shared
/// memory and 120-150 us without, and short against a step at 20 Hz).
pub const DEFAULT_SPIN: Duration = Duration::ZERO;

/// How an agent serves a world.
#[derive(Debug, Clone)]
pub struct ServeConfig {
    /// This agent's id (its claims carry it).
    pub agent: AgentId,
    /// The world to serve.
    pub world: WorldId,
    /// Which of its vehicles.
    pub vehicles: VehicleSelection,
    /// How long the first ready observation of a batch waits for the other
    /// vehicles; `None` picks 5 ms in lockstep and 1 ms in real time.
    pub batch_window: Option<Duration>,
    /// How long the policy thread spins for the last part of the one
    /// observation a batch still waits for, once that observation has
    /// started to arrive, before it parks ([`DEFAULT_SPIN`], zero: parks at
    /// once). Spinning saves the wake-up of a parked thread on the step's
    /// path and costs at most this much of a core per batch.
    pub spin: Duration,
    /// Serve an instant policy ([`Policy::instant`]) on the Zenoh callback
    /// that completes its batch rather than on the policy thread: one
    /// wake-up fewer per step (default: on). Off, every policy runs where a
    /// network does, on the policy thread.
    pub inline_instant: bool,
    /// How long to wait for the simulator to appear.
    pub discovery_timeout: Duration,
    /// Log a metrics line this often (`None`: only at the end).
    pub report_interval: Option<Duration>,
    /// Latency percentiles are over this many most recent samples.
    pub metrics_window: usize,
    /// Stop when the simulator's presence token goes away (instead of
    /// waiting for it to come back).
    pub exit_with_world: bool,
    /// With `exit_with_world`: how long the token may stay away before the
    /// agent stops (a link that drops for a moment takes it with it); zero
    /// stops at once.
    pub exit_grace: Duration,
    /// Ground truth every observation waits for (`Bev`, `Ego`, `Expert`), for a
    /// learner or an expert; empty for an agent under evaluation.
    pub ground_truth: Vec<Privileged>,
    /// Deliver each vehicle's events and episode messages with its next
    /// observation ([`crate::policy::GroundTruth::events`]).
    pub events: bool,
}

impl ServeConfig {
    /// Defaults for `agent` serving every vehicle of `world`.
    pub fn new(agent: AgentId, world: WorldId) -> Self {
        Self {
            agent,
            world,
            vehicles: VehicleSelection::All,
            batch_window: None,
            spin: DEFAULT_SPIN,
            inline_instant: true,
            discovery_timeout: Duration::from_secs(30),
            report_interval: Some(Duration::from_secs(10)),
            metrics_window: 8192,
            exit_with_world: false,
            exit_grace: Duration::ZERO,
            ground_truth: Vec::new(),
            events: false,
        }
    }
}

pub(crate) struct VehicleSlot {
    pub(crate) assembler: Assembler,
    pub(crate) metrics: VehicleMetrics,
}

/// State shared between Zenoh callbacks and the batching loop. The set of
/// vehicles is fixed once serving starts; each vehicle has its own lock, so
/// callbacks of different vehicles never wait on each other.
pub(crate) struct Shared {
    world: WorldId,
    pub(crate) vehicles: BTreeMap<VehicleId, Mutex<VehicleSlot>>,
    /// How many vehicles have a ready observation, changed under each
    /// slot's lock by the callbacks and the loop. It decides the heads-up,
    /// whether a callback tries to serve, which completion rings the loop
    /// (the one that finds it at zero) and whether a server gathers again
    /// after serving; a batch itself is always taken under the slots' locks.
    pub(crate) ready: AtomicUsize,
    /// How many batches have been served, by the loop or a callback: the
    /// loop's batch window starts over when a callback serves while it waits.
    pub(crate) batches_served: AtomicU64,
    /// Keys whose bad payloads were already logged (logged once per source).
    logged_bad_sources: Mutex<HashSet<String>>,
}

/// What the arrival of a part tells the batching loop.
#[derive(Debug, PartialEq, Eq)]
pub(crate) enum Signal {
    /// It completed an observation: ring. `first`: the first of the batch
    /// (no other vehicle was ready), which starts the batch window.
    Ring {
        first: bool,
    },
    /// It started (or added to) the one observation the batch still waits
    /// for: a heads-up, so that the loop is awake when the rest arrives.
    HeadsUp,
    Nothing,
}

impl Shared {
    /// The slot of `vehicle`, locked; `None` if it is not served here.
    pub(crate) fn slot(&self, vehicle: &VehicleId) -> Option<MutexGuard<'_, VehicleSlot>> {
        self.vehicles.get(vehicle).map(lock)
    }

    /// Feeds `part` to the assembler of `slot` (one of these vehicles',
    /// locked), keeping the count of ready vehicles.
    pub(crate) fn push(&self, slot: &mut VehicleSlot, part: Part, now: Instant) -> Signal {
        let had_ready = slot.assembler.has_ready();
        if slot.assembler.push(part, now) {
            let first = !had_ready && self.ready.fetch_add(1, Ordering::Relaxed) == 0;
            Signal::Ring { first }
        } else if !had_ready
            && slot.assembler.is_assembling()
            && self.ready.load(Ordering::Relaxed) + 1 == self.vehicles.len()
        {
            Signal::HeadsUp
        } else {
            Signal::Nothing
        }
    }

    /// Every vehicle's ready observation, taken.
    pub(crate) fn take_ready(&self) -> Vec<Ready> {
        self.vehicles
            .values()
            .filter_map(|slot| {
                let mut slot = lock(slot);
                let ready = slot.assembler.take_ready();
                if ready.is_some() {
                    self.ready.fetch_sub(1, Ordering::Relaxed);
                }
                ready
            })
            .collect()
    }
}

pub(crate) fn lock<T>(mutex: &Mutex<T>) -> MutexGuard<'_, T> {
    // A panic while holding a lock leaves counters, never broken invariants.
    mutex
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// The part a payload of `key` holds, if `key` is a part's. A camera frame
/// or a bird's-eye view keeps its pixels in the payload's buffer
/// ([`shared_payload`]): they are not copied out.
fn decode_part(key: &Key, payload: &ZBytes) -> Option<Result<Part, codec::CodecError>> {
    Some(match key {
        Key::Camera { .. } => {
            let buffer = shared_payload(payload);
            codec::decode::<CameraFrame<'_>>((*buffer).as_ref())
                .map(|frame| Part::Camera(frame.into_shared(&buffer)))
        }
        Key::Privileged {
            kind: Privileged::Bev,
            ..
        } => {
            let buffer = shared_payload(payload);
            codec::decode::<BirdsEyeView<'_>>((*buffer).as_ref())
                .map(|bev| Part::Bev(bev.into_shared(&buffer)))
        }
        Key::Speed { .. } => codec::decode::<Speed>(&payload.to_bytes()).map(Part::Speed),
        Key::Route { .. } => codec::decode::<Route>(&payload.to_bytes()).map(Part::Route),
        Key::Privileged {
            kind: Privileged::Ego,
            ..
        } => codec::decode::<EgoState>(&payload.to_bytes()).map(Part::Ego),
        Key::Privileged {
            kind: Privileged::Expert,
            ..
        } => codec::decode::<ExpertLabel>(&payload.to_bytes()).map(Part::Expert),
        _ => return None,
    })
}

/// A payload as one buffer that decoded pixels can share: the bytes Zenoh
/// delivered in one piece (a shared-memory buffer, a frame that fitted one
/// batch), held by a handle to them, or the copy that joined a fragmented
/// one's pieces. Either way the pixels are copied at most once on their
/// way to the policy (bench_bridge: the agent's last part to action put
/// 28 -> 20 us with shared memory, 32 -> 25 us without, against a copy out).
/// A shared-memory buffer goes back to the simulator's pool when the
/// observation is dropped, after the policy; while the pool is short,
/// Zenoh sends the simulator's frames over the socket instead (its implicit
/// optimisation allocates without blocking).
fn shared_payload(payload: &ZBytes) -> SharedBuffer {
    match payload.to_bytes() {
        Cow::Borrowed(_) => Arc::new(OnePiece(payload.clone())),
        Cow::Owned(joined) => Arc::new(joined),
    }
}

/// A payload of at most one slice ([`shared_payload`] checks it): its bytes
/// are its first slice, or none.
struct OnePiece(ZBytes);

impl AsRef<[u8]> for OnePiece {
    fn as_ref(&self) -> &[u8] {
        self.0.slices().next().unwrap_or_default()
    }
}

/// A decoded sample of one of the vehicle's keys.
enum Incoming {
    /// A part of an observation.
    Part(Part),
    /// An event, for the vehicle's next observation.
    Event(Event),
    /// An episode start or end, for the vehicle's next observation.
    Episode(Episode),
}

impl Incoming {
    fn header(&self) -> &detrive_protocol::Header {
        match self {
            Self::Part(p) => p.header(),
            Self::Event(e) => &e.header,
            Self::Episode(e) => &e.header,
        }
    }
}

fn decode_incoming(key: &Key, payload: &ZBytes) -> Option<Result<Incoming, codec::CodecError>> {
    Some(match key {
        Key::Events { .. } => codec::decode::<Event>(&payload.to_bytes()).map(Incoming::Event),
        Key::Episode { .. } => codec::decode::<Episode>(&payload.to_bytes()).map(Incoming::Episode),
        _ => return decode_part(key, payload).map(|part| part.map(Incoming::Part)),
    })
}

/// The sensor callback: decode, check, feed the vehicle's assembler; with
/// `inline` (an instant policy), serve the batch this sample completes.
fn on_sensor(shared: &Shared, wake: &Wake, inline: Option<&dyn ServeNow>, sample: &Sample) {
    let key_str = sample.key_expr().as_str();
    let Ok(key) = Key::parse(key_str) else { return };
    let Some(vehicle) = key.vehicle() else { return };
    if !shared.vehicles.contains_key(vehicle) {
        return; // not one of ours
    }
    let now = Instant::now();
    let Some(decoded) = decode_incoming(&key, sample.payload()) else {
        return;
    };
    let result = decoded.map_err(|e| e.to_string()).and_then(|item| {
        let h = item.header();
        if h.world != shared.world || h.vehicle != *vehicle {
            Err(format!(
                "header names world {:?} vehicle {:?}, the key names {:?} {:?}",
                h.world.as_str(),
                h.vehicle.as_str(),
                shared.world.as_str(),
                vehicle.as_str()
            ))
        } else {
            Ok(item)
        }
    });
    let Some(mut slot) = shared.slot(vehicle) else {
        return;
    };
    match result {
        Ok(Incoming::Part(part)) => {
            let signal = shared.push(&mut slot, part, now);
            drop(slot);
            dispatch(shared, wake, inline, signal);
        }
        Ok(Incoming::Event(event)) => slot.assembler.push_event(event),
        Ok(Incoming::Episode(episode)) => slot.assembler.push_episode(episode),
        Err(reason) => {
            slot.metrics.decode_errors += 1;
            drop(slot);
            if lock(&shared.logged_bad_sources).insert(key_str.to_owned()) {
                tracing::error!(
                    key = key_str,
                    %reason,
                    "dropping a sensor payload that does not decode (logged once per key)"
                );
            }
        }
    }
}

/// Acts on what a part's arrival told ([`Shared::push`]), with the
/// vehicle's lock released.
///
/// Without `inline`, every completed observation rings the loop. With it, a
/// part that completes the batch (every vehicle ready) is served here and
/// the loop is not woken; of the others, only the one that finds no other
/// vehicle ready rings, to start the loop's batch window (the loop serves
/// the batch if the window ends first); a callback that finds the server
/// busy rings, and so does one that leaves an observation ready after
/// serving ([`ServeNow::serve_now`]), so that the loop serves what is left.
pub(crate) fn dispatch(
    shared: &Shared,
    wake: &Wake,
    inline: Option<&dyn ServeNow>,
    signal: Signal,
) {
    match (signal, inline) {
        (Signal::Ring { first }, Some(server)) => {
            let complete = shared.ready.load(Ordering::Relaxed) == shared.vehicles.len();
            if complete {
                if !server.serve_now(wake) {
                    wake.ring();
                }
            } else if first {
                wake.ring();
            }
        }
        (Signal::Ring { .. }, None) => wake.ring(),
        (Signal::HeadsUp, None) => wake.heads_up(),
        // The callback serves: the loop need not be awake for it.
        (Signal::HeadsUp, Some(_)) | (Signal::Nothing, _) => {}
    }
}

/// Serves `config.world` with `policy` until `shutdown` resolves (or the
/// policy thread dies), then returns the final metrics.
///
/// Takes the session and the shutdown signal as arguments, so that tests
/// inject both.
pub async fn serve<P: Policy>(
    session: &Session,
    config: ServeConfig,
    policy: P,
    shutdown: impl Future<Output = ()>,
) -> Result<Report, BridgeError> {
    let started = Instant::now();
    let policy_name = policy.name().to_owned();
    let info = find_world(session, &config.world, config.discovery_timeout).await?;
    let chosen = config.vehicles.select(&info)?;
    let window = config.batch_window.unwrap_or(match info.mode {
        StepMode::Lockstep { .. } => Duration::from_millis(5),
        StepMode::RealTime => Duration::from_millis(1),
    });

    let vehicles = chosen
        .iter()
        .map(|id| {
            let sensors = info
                .vehicles
                .iter()
                .find(|v| v.vehicle == *id)
                .map(|v| v.sensors.as_slice())
                .unwrap_or_default();
            let slot = VehicleSlot {
                assembler: Assembler::new(sensors).requiring(&config.ground_truth),
                metrics: VehicleMetrics::new(config.metrics_window),
            };
            (id.clone(), Mutex::new(slot))
        })
        .collect();
    let shared = Arc::new(Shared {
        world: config.world.clone(),
        vehicles,
        ready: AtomicUsize::new(0),
        batches_served: AtomicU64::new(0),
        logged_bad_sources: Mutex::new(HashSet::new()),
    });
    let wake = Arc::new(Wake::new(config.spin));
    let inline = config.inline_instant && policy.instant();
    let publishers = declare_publishers(session, &config, &chosen).await?;
    let server = Arc::new(Mutex::new(Server::new(
        config.clone(),
        shared.clone(),
        publishers,
        policy,
        started,
    )));
    let on_callback = inline.then(|| server.clone() as Arc<dyn ServeNow>);
    let io = Io::declare(session, &config, &chosen, &shared, &wake, on_callback).await?;
    tracing::info!(
        world = %config.world,
        agent = %config.agent,
        policy = %policy_name,
        vehicles = chosen.len(),
        on = if inline { "the callbacks" } else { "the policy thread" },
        "serving"
    );

    let presence = session
        .liveliness()
        .declare_subscriber(Pattern::world(&config.world).world_presence())
        .await
        .map_err(zenoh_err("following simulator presence"))?;
    let exit = if config.exit_with_world {
        Some((
            config.exit_grace,
            Withdrawal::follow(session, &config.world).await?,
        ))
    } else {
        None
    };
    let world_gone = simulator_gone(&presence, &config.world, exit);

    let (done_tx, done_rx) = tokio::sync::oneshot::channel();
    let batcher = Batcher::new(config.clone(), shared.clone(), wake.clone(), server, window);
    let thread = std::thread::Builder::new()
        .name("detrive-policy".into())
        .spawn(move || {
            let _ = done_tx.send(batcher.run());
        })
        .map_err(|e| BridgeError::PolicyThread {
            reason: format!("could not start it: {e}"),
        })?;
    let outcome = until_done(shutdown, world_gone, done_rx, &wake).await;
    if thread.join().is_err() {
        tracing::error!("the policy thread panicked");
    }
    drop(io);
    if let Ok(report) = &outcome {
        tracing::info!("final: {}", report.line());
    }
    outcome
}

/// Waits for `shutdown`, the world's departure or the loop's own end
/// (an error), whichever comes first; stops the loop and returns its result.
async fn until_done(
    shutdown: impl Future<Output = ()>,
    world_gone: impl Future<Output = ()>,
    mut done: tokio::sync::oneshot::Receiver<Result<Report, BridgeError>>,
    wake: &Wake,
) -> Result<Report, BridgeError> {
    // A oneshot receiver must not be polled again once it has answered.
    let ended = tokio::select! {
        () = shutdown => None,
        () = world_gone => None,
        result = &mut done => Some(result),
    };
    wake.stop();
    let result = match ended {
        Some(result) => result,
        None => done.await,
    };
    result.unwrap_or_else(|_| {
        Err(BridgeError::PolicyThread {
            reason: "it panicked".into(),
        })
    })
}

/// What an agent declares on the session while it serves; dropping it
/// undeclares everything, claims included.
struct Io {
    _subscribers: Vec<zenoh::pubsub::Subscriber<()>>,
    _claims: Vec<zenoh::liveliness::LivelinessToken>,
}

impl Io {
    /// Subscribers first, claims last: a simulator that sees a claim token
    /// can rely on the routes to this agent being in place (the action
    /// publishers, [`declare_publishers`], come before both).
    async fn declare(
        session: &Session,
        config: &ServeConfig,
        vehicles: &[VehicleId],
        shared: &Arc<Shared>,
        wake: &Arc<Wake>,
        inline: Option<Arc<dyn ServeNow>>,
    ) -> Result<Self, BridgeError> {
        let pattern = Pattern::world(&config.world);
        let mut subscribers = Vec::new();
        let mut exprs = vec![pattern.cameras(), pattern.speed(), pattern.route()];
        for kind in &config.ground_truth {
            exprs.push(pattern.privileged_kind(*kind));
        }
        if config.events {
            exprs.push(pattern.events());
            exprs.push(pattern.episodes());
        }
        for expr in exprs {
            let (shared, wake, inline) = (shared.clone(), wake.clone(), inline.clone());
            let subscriber = session
                .declare_subscriber(expr)
                .callback(move |sample| on_sensor(&shared, &wake, inline.as_deref(), &sample))
                .await
                .map_err(zenoh_err("subscribing to sensors"))?;
            subscribers.push(subscriber);
        }
        let mut claims = Vec::new();
        for vehicle in vehicles {
            claims.push(claim(session, &config.world, vehicle, &config.agent).await?);
        }
        Ok(Self {
            _subscribers: subscribers,
            _claims: claims,
        })
    }
}

/// One action publisher per served vehicle.
async fn declare_publishers(
    session: &Session,
    config: &ServeConfig,
    vehicles: &[VehicleId],
) -> Result<BTreeMap<VehicleId, Publisher<'static>>, BridgeError> {
    let mut publishers = BTreeMap::new();
    for vehicle in vehicles {
        let key = Key::Action {
            world: config.world.clone(),
            vehicle: vehicle.clone(),
        };
        let publisher = session
            .declare_publisher(key.expr())
            .encoding(zenoh::bytes::Encoding::from(ENCODING))
            .congestion_control(CongestionControl::Block)
            .priority(Priority::RealTime)
            .express(true)
            .await
            .map_err(zenoh_err("declaring an action publisher"))?;
        publishers.insert(vehicle.clone(), publisher);
    }
    Ok(publishers)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use detrive_protocol::SensorId;

    use crate::assembly::tests::{camera, route, sensors, speed};

    /// The state of an agent serving `vehicles` of world `w`, each with one
    /// front camera.
    pub(crate) fn shared(vehicles: &[&str]) -> Shared {
        let vehicles = vehicles
            .iter()
            .map(|v| {
                let slot = VehicleSlot {
                    assembler: Assembler::new(&sensors()),
                    metrics: VehicleMetrics::new(16),
                };
                (VehicleId::new(*v).unwrap(), Mutex::new(slot))
            })
            .collect();
        Shared {
            world: WorldId::new("w").unwrap(),
            vehicles,
            ready: AtomicUsize::new(0),
            batches_served: AtomicU64::new(0),
            logged_bad_sources: Mutex::new(HashSet::new()),
        }
    }

    /// A camera frame's payload, whole and in two pieces (as Zenoh hands
    /// over a fragmented one).
    fn camera_payloads() -> (CameraFrame<'static>, [ZBytes; 2]) {
        let Part::Camera(frame) = camera(0, 7, "front") else {
            unreachable!("camera() makes a camera part")
        };
        let bytes = codec::encode(&frame).unwrap();
        let (head, tail) = bytes.split_at(bytes.len() / 2);
        let mut writer = ZBytes::writer();
        writer.append(ZBytes::from(head.to_vec()));
        writer.append(ZBytes::from(tail.to_vec()));
        let pieces = writer.finish();
        assert_eq!(pieces.slices().count(), 2);
        (frame, [ZBytes::from(bytes), pieces])
    }

    #[test]
    fn a_decoded_frame_shares_its_payload_instead_of_copying_the_pixels() {
        let key = Key::Camera {
            world: WorldId::new("w").unwrap(),
            vehicle: VehicleId::new("a").unwrap(),
            sensor: SensorId::new("front").unwrap(),
        };
        let (sent, payloads) = camera_payloads();
        for payload in payloads {
            let Some(Ok(Part::Camera(got))) = decode_part(&key, &payload) else {
                panic!("the payload decodes to a camera part")
            };
            assert!(got.data.is_shared(), "{:?}", got.data);
            assert_eq!(got, sent);
        }
        // The payload in one piece is kept, not joined: the pixels point into it.
        let (_, [whole, _]) = camera_payloads();
        let Some(Ok(Part::Camera(got))) = decode_part(&key, &whole) else {
            panic!("the payload decodes to a camera part")
        };
        let slice = whole.slices().next().unwrap();
        let inside = slice.as_ptr_range();
        assert!(inside.contains(&got.data.as_ptr()));
    }

    #[test]
    fn a_loop_that_ends_by_itself_hands_back_its_error() {
        let runtime = tokio::runtime::Builder::new_current_thread()
            .build()
            .unwrap();
        let until = |done| {
            let wake = Wake::default();
            let pending = std::future::pending::<()>;
            let result = runtime.block_on(until_done(pending(), pending(), done, &wake));
            assert!(wake.is_stopped());
            result
        };
        let (tx, rx) = tokio::sync::oneshot::channel();
        tx.send(Err(BridgeError::PolicyThread {
            reason: "publishing failed".into(),
        }))
        .unwrap();
        let result = until(rx);
        assert!(
            matches!(&result, Err(BridgeError::PolicyThread { reason }) if reason == "publishing failed"),
            "{result:?}"
        );
        // The loop's thread died: its sender went with it.
        let (tx, rx) = tokio::sync::oneshot::channel();
        drop(tx);
        let result = until(rx);
        assert!(
            matches!(&result, Err(BridgeError::PolicyThread { reason }) if reason == "it panicked"),
            "{result:?}"
        );
    }

    fn push(shared: &Shared, vehicle: &str, part: Part) -> Signal {
        let mut slot = shared.slot(&VehicleId::new(vehicle).unwrap()).unwrap();
        shared.push(&mut slot, part, Instant::now())
    }

    #[test]
    fn one_vehicle_gets_a_heads_up_with_its_first_part_and_a_ring_with_its_last() {
        let s = shared(&["a"]);
        assert_eq!(push(&s, "a", speed(0, 1)), Signal::HeadsUp);
        assert_eq!(push(&s, "a", route(0, 1)), Signal::HeadsUp);
        assert_eq!(
            push(&s, "a", camera(0, 1, "front")),
            Signal::Ring { first: true }
        );
        // The next step starts while this one is ready: nothing to say.
        assert_eq!(push(&s, "a", speed(0, 2)), Signal::Nothing);
        assert_eq!(s.take_ready().len(), 1);
        assert_eq!(s.ready.load(Ordering::Relaxed), 0);
        assert_eq!(push(&s, "a", route(0, 2)), Signal::HeadsUp);
    }

    #[test]
    fn a_fleet_gets_its_heads_up_only_from_the_last_vehicle_it_waits_for() {
        let s = shared(&["a", "b", "c"]);
        assert_eq!(push(&s, "a", speed(0, 1)), Signal::Nothing);
        assert_eq!(push(&s, "b", speed(0, 1)), Signal::Nothing);
        assert_eq!(push(&s, "a", route(0, 1)), Signal::Nothing);
        assert_eq!(
            push(&s, "a", camera(0, 1, "front")),
            Signal::Ring { first: true }
        );
        assert_eq!(push(&s, "c", speed(0, 1)), Signal::Nothing);
        assert_eq!(push(&s, "c", route(0, 1)), Signal::Nothing);
        assert_eq!(
            push(&s, "c", camera(0, 1, "front")),
            Signal::Ring { first: false }
        );
        assert_eq!(s.ready.load(Ordering::Relaxed), 2);
        // b is the one left.
        assert_eq!(push(&s, "b", route(0, 1)), Signal::HeadsUp);
        assert_eq!(
            push(&s, "b", camera(0, 1, "front")),
            Signal::Ring { first: false }
        );
        // A newer step replacing a ready one counts once, and is not the
        // batch's first.
        push(&s, "a", speed(0, 2));
        push(&s, "a", route(0, 2));
        assert_eq!(
            push(&s, "a", camera(0, 2, "front")),
            Signal::Ring { first: false }
        );
        assert_eq!(s.ready.load(Ordering::Relaxed), 3);
        assert_eq!(s.take_ready().len(), 3);
        assert_eq!(s.ready.load(Ordering::Relaxed), 0);
        assert!(s.take_ready().is_empty());
        assert_eq!(s.ready.load(Ordering::Relaxed), 0);
        // Taken: the next observation is the next batch's first.
        push(&s, "c", speed(0, 2));
        push(&s, "c", route(0, 2));
        assert_eq!(
            push(&s, "c", camera(0, 2, "front")),
            Signal::Ring { first: true }
        );
    }
}
