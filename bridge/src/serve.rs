//! The agent side of the step protocol: claim vehicles, assemble their
//! observations, batch the ready ones through the policy, publish actions.
//!
//! Threads: Zenoh's callbacks decode sensor payloads and feed the
//! per-vehicle [`Assembler`]s, each behind its own lock (no queue: latest
//! wins); the
//! async batching loop waits on a [`Notify`]; the policy runs on its own
//! named thread behind a channel of depth 1, so inference never stalls the
//! async runtime and at most one batch is in flight.

use std::collections::{BTreeMap, HashSet};
use std::future::Future;
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, Instant};

use detrive_protocol::keys::{Key, Pattern};
use detrive_protocol::{
    Action, AgentId, CameraFrame, Controls, Route, Speed, StepMode, VehicleId, WorldId, codec,
};
use tokio::sync::{Notify, mpsc};
use zenoh::Session;
use zenoh::pubsub::Publisher;
use zenoh::qos::{CongestionControl, Priority};
use zenoh::sample::Sample;

use crate::assembly::{Assembler, Part, Ready};
use crate::discovery::{VehicleSelection, claim, find_world};
use crate::error::BridgeError;
use crate::metrics::{LatencyWindow, Report, VehicleMetrics, VehicleReport};
use crate::policy::{Decision, Observation, Policy, PolicyError};

/// The Zenoh encoding Detrive's publishers set, for tools that display it.
pub const ENCODING: &str = "application/x-detrive";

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
    /// How long to wait for the simulator to appear.
    pub discovery_timeout: Duration,
    /// Log a metrics line this often (`None`: only at the end).
    pub report_interval: Option<Duration>,
    /// Latency percentiles are over this many most recent samples.
    pub metrics_window: usize,
    /// Stop when the simulator's presence token goes away (instead of
    /// waiting for it to come back).
    pub exit_with_world: bool,
}

impl ServeConfig {
    /// Defaults for `agent` serving every vehicle of `world`.
    pub fn new(agent: AgentId, world: WorldId) -> Self {
        Self {
            agent,
            world,
            vehicles: VehicleSelection::All,
            batch_window: None,
            discovery_timeout: Duration::from_secs(30),
            report_interval: Some(Duration::from_secs(10)),
            metrics_window: 8192,
            exit_with_world: false,
        }
    }
}

struct VehicleSlot {
    assembler: Assembler,
    metrics: VehicleMetrics,
}

/// State shared between Zenoh callbacks and the batching loop. The set of
/// vehicles is fixed once serving starts; each vehicle has its own lock, so
/// callbacks of different vehicles never wait on each other.
struct Shared {
    world: WorldId,
    vehicles: BTreeMap<VehicleId, Mutex<VehicleSlot>>,
    /// Keys whose bad payloads were already logged (logged once per source).
    logged_bad_sources: Mutex<HashSet<String>>,
}

impl Shared {
    /// The slot of `vehicle`, locked; `None` if it is not served here.
    fn slot(&self, vehicle: &VehicleId) -> Option<MutexGuard<'_, VehicleSlot>> {
        self.vehicles.get(vehicle).map(lock)
    }
}

fn lock<T>(mutex: &Mutex<T>) -> MutexGuard<'_, T> {
    // A panic while holding a lock leaves counters, never broken invariants.
    mutex
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn decode_part(key: &Key, payload: &[u8]) -> Option<Result<Part, codec::CodecError>> {
    Some(match key {
        Key::Camera { .. } => {
            codec::decode::<CameraFrame<'_>>(payload).map(|f| Part::Camera(f.into_owned()))
        }
        Key::Speed { .. } => codec::decode::<Speed>(payload).map(Part::Speed),
        Key::Route { .. } => codec::decode::<Route>(payload).map(Part::Route),
        _ => return None,
    })
}

fn part_header(part: &Part) -> &detrive_protocol::Header {
    match part {
        Part::Camera(m) => &m.header,
        Part::Speed(m) => &m.header,
        Part::Route(m) => &m.header,
    }
}

/// The sensor callback: decode, check, feed the vehicle's assembler.
fn on_sensor(shared: &Shared, notify: &Notify, sample: &Sample) {
    let key_str = sample.key_expr().as_str();
    let Ok(key) = Key::parse(key_str) else { return };
    let Some(vehicle) = key.vehicle() else { return };
    if !shared.vehicles.contains_key(vehicle) {
        return; // not one of ours
    }
    let now = Instant::now();
    let payload = sample.payload().to_bytes();
    let Some(decoded) = decode_part(&key, &payload) else {
        return;
    };
    let result = decoded.map_err(|e| e.to_string()).and_then(|part| {
        let h = part_header(&part);
        if h.world != shared.world || h.vehicle != *vehicle {
            Err(format!(
                "header names world {:?} vehicle {:?}, the key names {:?} {:?}",
                h.world.as_str(),
                h.vehicle.as_str(),
                shared.world.as_str(),
                vehicle.as_str()
            ))
        } else {
            Ok(part)
        }
    });
    let Some(mut slot) = shared.slot(vehicle) else {
        return;
    };
    match result {
        Ok(part) => {
            if slot.assembler.push(part, now) {
                notify.notify_one();
            }
        }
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

/// What the policy thread sends back.
struct PolicyOutput {
    batch: Vec<Observation>,
    result: Result<Vec<Decision>, PolicyError>,
    elapsed: Duration,
}

type PolicyChannels = (
    mpsc::Sender<Vec<Observation>>,
    mpsc::Receiver<PolicyOutput>,
    std::thread::JoinHandle<()>,
);

fn spawn_policy<P: Policy>(mut policy: P) -> Result<PolicyChannels, BridgeError> {
    let (request_tx, mut request_rx) = mpsc::channel::<Vec<Observation>>(1);
    let (response_tx, response_rx) = mpsc::channel::<PolicyOutput>(1);
    let handle = std::thread::Builder::new()
        .name("detrive-policy".into())
        .spawn(move || {
            while let Some(batch) = request_rx.blocking_recv() {
                let start = Instant::now();
                let result =
                    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| policy.act(&batch)))
                        .unwrap_or_else(|_| Err(PolicyError("the policy panicked".into())));
                let output = PolicyOutput {
                    batch,
                    result,
                    elapsed: start.elapsed(),
                };
                if response_tx.blocking_send(output).is_err() {
                    break;
                }
            }
        })
        .map_err(|e| BridgeError::PolicyThread {
            reason: format!("could not start it: {e}"),
        })?;
    Ok((request_tx, response_rx, handle))
}

fn zenoh_err(what: &'static str) -> impl FnOnce(zenoh::Error) -> BridgeError {
    move |e| BridgeError::Zenoh {
        what,
        reason: e.to_string(),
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
                assembler: Assembler::new(sensors),
                metrics: VehicleMetrics::new(config.metrics_window),
            };
            (id.clone(), Mutex::new(slot))
        })
        .collect();
    let shared = Arc::new(Shared {
        world: config.world.clone(),
        vehicles,
        logged_bad_sources: Mutex::new(HashSet::new()),
    });
    let notify = Arc::new(Notify::new());

    // Subscribers and publishers first, claims last: a simulator that sees
    // the claim token can rely on the routes to this agent being in place.
    let pattern = Pattern::world(&config.world);
    let mut subscribers = Vec::new();
    for expr in [pattern.cameras(), pattern.speed(), pattern.route()] {
        let (shared, notify) = (shared.clone(), notify.clone());
        let subscriber = session
            .declare_subscriber(expr)
            .callback(move |sample| on_sensor(&shared, &notify, &sample))
            .await
            .map_err(zenoh_err("subscribing to sensors"))?;
        subscribers.push(subscriber);
    }
    let mut publishers: BTreeMap<VehicleId, Publisher<'static>> = BTreeMap::new();
    for vehicle in &chosen {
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
    let mut tokens = Vec::new();
    for vehicle in &chosen {
        tokens.push(claim(session, &config.world, vehicle, &config.agent).await?);
    }
    tracing::info!(
        world = %config.world,
        agent = %config.agent,
        policy = %policy_name,
        vehicles = chosen.len(),
        "serving"
    );

    let presence = session
        .liveliness()
        .declare_subscriber(pattern.world_presence())
        .await
        .map_err(zenoh_err("following simulator presence"))?;
    let world_gone = async {
        loop {
            match presence.recv_async().await {
                Ok(sample) if sample.kind() == zenoh::sample::SampleKind::Delete => {
                    tracing::info!(world = %config.world, "the simulator left");
                    if config.exit_with_world {
                        return;
                    }
                }
                Ok(_) => tracing::info!(world = %config.world, "the simulator is back"),
                Err(_) => std::future::pending::<()>().await,
            }
        }
    };
    tokio::pin!(world_gone);

    let (request_tx, mut response_rx, policy_thread) = spawn_policy(policy)?;
    let mut run = Run {
        config: &config,
        policy_name,
        started,
        batches: 0,
        batch_sizes: BTreeMap::new(),
        policy_ms: LatencyWindow::new(config.metrics_window),
        policy_failures: 0,
    };
    let mut report_tick = config
        .report_interval
        .map(|every| tokio::time::interval_at(tokio::time::Instant::now() + every, every));
    tokio::pin!(shutdown);
    let outcome = loop {
        let tick = async {
            match report_tick.as_mut() {
                Some(t) => t.tick().await,
                None => std::future::pending().await,
            }
        };
        tokio::select! {
            biased;
            () = &mut shutdown => break Ok(()),
            () = &mut world_gone => break Ok(()),
            () = notify.notified() => {}
            _ = tick => {
                tracing::info!("{}", run.report(&shared).line());
                continue;
            }
        }
        let batch = gather(&shared, &notify, window).await;
        if batch.is_empty() {
            continue;
        }
        let timing: Vec<(Instant, Instant)> = batch
            .iter()
            .map(|r| (r.first_part_at, r.completed_at))
            .collect();
        let observations: Vec<Observation> = batch.into_iter().map(|r| r.observation).collect();
        if request_tx.send(observations).await.is_err() {
            break Err(BridgeError::PolicyThread {
                reason: "it exited".into(),
            });
        }
        let Some(output) = response_rx.recv().await else {
            break Err(BridgeError::PolicyThread {
                reason: "it exited without answering".into(),
            });
        };
        if let Err(e) = run.publish(&shared, &publishers, output, &timing).await {
            break Err(e);
        }
    };
    drop(tokens);
    drop(request_tx);
    if policy_thread.join().is_err() {
        tracing::error!("the policy thread panicked while stopping");
    }
    let report = run.report(&shared);
    tracing::info!("final: {}", report.line());
    outcome.map(|()| report)
}

/// Waits until every served vehicle has a ready observation or `window`
/// has passed since the first one, then takes them all.
async fn gather(shared: &Shared, notify: &Notify, window: Duration) -> Vec<Ready> {
    let deadline = tokio::time::Instant::now() + window;
    loop {
        let all_ready = shared
            .vehicles
            .values()
            .all(|slot| lock(slot).assembler.has_ready());
        if all_ready {
            break;
        }
        if tokio::time::timeout_at(deadline, notify.notified())
            .await
            .is_err()
        {
            break;
        }
    }
    shared
        .vehicles
        .values()
        .filter_map(|slot| lock(slot).assembler.take_ready())
        .collect()
}

/// The batching loop's own counters.
struct Run<'a> {
    config: &'a ServeConfig,
    policy_name: String,
    started: Instant,
    batches: u64,
    batch_sizes: BTreeMap<usize, u64>,
    policy_ms: LatencyWindow,
    policy_failures: u64,
}

impl Run<'_> {
    async fn publish(
        &mut self,
        shared: &Shared,
        publishers: &BTreeMap<VehicleId, Publisher<'static>>,
        output: PolicyOutput,
        timing: &[(Instant, Instant)],
    ) -> Result<(), BridgeError> {
        let PolicyOutput {
            batch,
            result,
            elapsed,
        } = output;
        self.batches += 1;
        *self.batch_sizes.entry(batch.len()).or_default() += 1;
        self.policy_ms.record(elapsed);
        let decisions = match result {
            Ok(d) if d.len() == batch.len() => Ok(d),
            Ok(d) => Err(format!(
                "returned {} decisions for a batch of {}",
                d.len(),
                batch.len()
            )),
            Err(e) => Err(e.0),
        };
        let decisions = decisions.unwrap_or_else(|reason| {
            self.policy_failures += 1;
            // Log the first failure and then every 1000th, not every step.
            if self.policy_failures == 1 || self.policy_failures.is_multiple_of(1000) {
                tracing::error!(
                    policy = %self.policy_name,
                    failures = self.policy_failures,
                    %reason,
                    "the policy failed; answering with full brake"
                );
            }
            let fallback: Vec<Decision> = batch.iter().map(|_| Controls::BRAKE.into()).collect();
            for obs in &batch {
                if let Some(mut slot) = shared.slot(&obs.header.vehicle) {
                    slot.metrics.policy_fallbacks += 1;
                }
            }
            fallback
        });
        for ((obs, decision), (first_part_at, completed_at)) in
            batch.iter().zip(decisions).zip(timing)
        {
            let action = Action {
                header: obs.header.clone(),
                agent: self.config.agent.clone(),
                controls: decision.controls,
                waypoints_in_ego_m: decision.waypoints_in_ego_m,
            };
            let Some(publisher) = publishers.get(&obs.header.vehicle) else {
                continue;
            };
            let bytes = match codec::encode(&action) {
                Ok(bytes) => bytes,
                Err(e) => {
                    // A policy produced an out-of-range action: send the fallback instead.
                    tracing::error!(vehicle = %obs.header.vehicle, error = %e, "invalid action; braking");
                    codec::encode(&Action {
                        controls: Controls::BRAKE,
                        waypoints_in_ego_m: Vec::new(),
                        ..action
                    })?
                }
            };
            publisher
                .put(bytes)
                .await
                .map_err(zenoh_err("publishing an action"))?;
            if let Some(mut slot) = shared.slot(&obs.header.vehicle) {
                slot.metrics.steps_served += 1;
                slot.metrics
                    .assembly_wait
                    .record(completed_at.duration_since(*first_part_at));
                slot.metrics.end_to_end.record(first_part_at.elapsed());
            }
        }
        Ok(())
    }

    fn report(&self, state: &Shared) -> Report {
        let vehicles: BTreeMap<String, VehicleReport> = state
            .vehicles
            .iter()
            .map(|(id, slot)| {
                let slot = lock(slot);
                let m = &slot.metrics;
                let report = VehicleReport {
                    steps_served: m.steps_served,
                    policy_fallbacks: m.policy_fallbacks,
                    decode_errors: m.decode_errors,
                    assembly: slot.assembler.counts(),
                    assembly_wait_ms: m.assembly_wait.summary(),
                    end_to_end_ms: m.end_to_end.summary(),
                };
                (id.to_string(), report)
            })
            .collect();
        Report {
            world: self.config.world.to_string(),
            agent: self.config.agent.to_string(),
            policy: self.policy_name.clone(),
            uptime_s: self.started.elapsed().as_secs_f64(),
            steps_served: vehicles.values().map(|v| v.steps_served).sum(),
            batches: self.batches,
            batch_sizes: self.batch_sizes.clone(),
            policy_ms: self.policy_ms.summary(),
            vehicles,
        }
    }
}
