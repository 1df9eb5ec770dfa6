//! The batching loop, on its own named thread (`detrive-policy`): wait for
//! ready observations, gather the batch, run the policy inline, publish the
//! actions. Keeping the loop and the policy on one plain thread means one
//! wake-up per step (the callback's) instead of a hop through the async
//! runtime and a second thread, and inference can never stall the runtime.
//!
//! An instant policy ([`Policy::instant`]: scripted, no inference) needs no
//! thread of its own: the callback whose sample completes the batch serves
//! it, and the step's path has no wake-up at all.

use std::collections::BTreeMap;
use std::sync::atomic::Ordering;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use detrive_protocol::{Action, Controls, VehicleId, codec};
use zenoh::Wait;
use zenoh::pubsub::Publisher;

use crate::assembly::Ready;
use crate::error::BridgeError;
use crate::metrics::{LatencyWindow, Report, VehicleReport};
use crate::policy::{Decision, Observation, Policy, PolicyError};
use crate::serve::{ServeConfig, Shared, lock};
use crate::wake::{Wake, Woke};

/// What serves a batch: the policy, its publishers and its counters. The
/// loop and, for an instant policy ([`Policy::instant`]), the callbacks
/// share it behind one lock; whoever holds the lock takes the ready
/// observations and serves them, so a batch is served once and at most one
/// is in flight.
pub(crate) struct Server<P> {
    config: ServeConfig,
    shared: Arc<Shared>,
    publishers: BTreeMap<VehicleId, Publisher<'static>>,
    policy: P,
    started: Instant,
    batches: u64,
    batches_on_callbacks: u64,
    batch_sizes: BTreeMap<usize, u64>,
    policy_ms: LatencyWindow,
    policy_failures: u64,
    /// An error met while a callback served (publishing failed): the loop
    /// returns it and serving ends.
    failure: Option<BridgeError>,
}

impl<P: Policy> Server<P> {
    pub(crate) fn new(
        config: ServeConfig,
        shared: Arc<Shared>,
        publishers: BTreeMap<VehicleId, Publisher<'static>>,
        policy: P,
        started: Instant,
    ) -> Self {
        let policy_ms = LatencyWindow::new(config.metrics_window);
        Self {
            config,
            shared,
            publishers,
            policy,
            started,
            batches: 0,
            batches_on_callbacks: 0,
            batch_sizes: BTreeMap::new(),
            policy_ms,
            policy_failures: 0,
            failure: None,
        }
    }

    /// Takes every ready observation and serves them as one batch (none
    /// ready: nothing to do); `on_callback` counts where.
    fn serve_ready(&mut self, on_callback: bool) -> Result<(), BridgeError> {
        let batch = self.shared.take_ready();
        if batch.is_empty() {
            return Ok(());
        }
        self.batches_on_callbacks += u64::from(on_callback);
        let served = self.serve_batch(batch);
        self.shared.batches_served.fetch_add(1, Ordering::Release);
        served
    }

    fn serve_batch(&mut self, batch: Vec<Ready>) -> Result<(), BridgeError> {
        let timing: Vec<(Instant, Instant)> = batch
            .iter()
            .map(|r| (r.first_part_at, r.completed_at))
            .collect();
        let observations: Vec<Observation> = batch.into_iter().map(|r| r.observation).collect();
        let start = Instant::now();
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            self.policy.act(&observations)
        }))
        .unwrap_or_else(|_| Err(PolicyError("the policy panicked".into())));
        self.batches += 1;
        *self.batch_sizes.entry(observations.len()).or_default() += 1;
        self.policy_ms.record(start.elapsed());
        let decisions = self.checked(result, &observations);
        for ((obs, decision), (first_part_at, completed_at)) in
            observations.iter().zip(decisions).zip(timing)
        {
            self.publish(obs, decision)?;
            if let Some(mut slot) = self.shared.slot(&obs.header.vehicle) {
                slot.metrics.steps_served += 1;
                slot.metrics
                    .assembly_wait
                    .record(completed_at.duration_since(first_part_at));
                slot.metrics.end_to_end.record(first_part_at.elapsed());
            }
        }
        Ok(())
    }

    /// The decisions, or full brake for the whole batch when the policy
    /// failed or answered with the wrong number of decisions.
    fn checked(
        &mut self,
        result: Result<Vec<Decision>, PolicyError>,
        batch: &[Observation],
    ) -> Vec<Decision> {
        let reason = match result {
            Ok(d) if d.len() == batch.len() => return d,
            Ok(d) => format!(
                "returned {} decisions for a batch of {}",
                d.len(),
                batch.len()
            ),
            Err(e) => e.0,
        };
        self.policy_failures += 1;
        // Log the first failure and then every 1000th, not every step.
        if self.policy_failures == 1 || self.policy_failures.is_multiple_of(1000) {
            tracing::error!(
                policy = %self.policy.name(),
                failures = self.policy_failures,
                %reason,
                "the policy failed; answering with full brake"
            );
        }
        for obs in batch {
            if let Some(mut slot) = self.shared.slot(&obs.header.vehicle) {
                slot.metrics.policy_fallbacks += 1;
            }
        }
        batch.iter().map(|_| Controls::BRAKE.into()).collect()
    }

    fn publish(&self, obs: &Observation, decision: Decision) -> Result<(), BridgeError> {
        let Some(publisher) = self.publishers.get(&obs.header.vehicle) else {
            return Ok(());
        };
        let action = Action {
            header: obs.header.clone(),
            agent: self.config.agent.clone(),
            controls: decision.controls,
            waypoints_in_ego_m: decision.waypoints_in_ego_m,
        };
        let bytes = match codec::encode(&action) {
            Ok(bytes) => bytes,
            Err(e) => {
                // An out-of-range action from the policy: send the fallback instead.
                tracing::error!(vehicle = %obs.header.vehicle, error = %e, "invalid action; braking");
                codec::encode(&Action {
                    controls: Controls::BRAKE,
                    waypoints_in_ego_m: Vec::new(),
                    ..action
                })?
            }
        };
        publisher.put(bytes).wait().map_err(|e| BridgeError::Zenoh {
            what: "publishing an action",
            reason: e.to_string(),
        })
    }

    fn report(&self) -> Report {
        let vehicles: BTreeMap<String, VehicleReport> = self
            .shared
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
            policy: self.policy.name().to_owned(),
            uptime_s: self.started.elapsed().as_secs_f64(),
            steps_served: vehicles.values().map(|v| v.steps_served).sum(),
            batches: self.batches,
            batches_on_callbacks: self.batches_on_callbacks,
            batch_sizes: self.batch_sizes.clone(),
            policy_ms: self.policy_ms.summary(),
            vehicles,
        }
    }
}

/// A server a callback may serve on, whatever its policy's type.
pub(crate) trait ServeNow: Send + Sync {
    /// Serves the ready observations on the calling thread, unless the loop
    /// or another callback is serving: `false` then, and the caller rings
    /// the loop instead; `false` too when an observation is ready after the
    /// batch was served. A failure is kept for the loop, which is stopped.
    fn serve_now(&self, wake: &Wake) -> bool;
}

impl<P: Policy> ServeNow for Mutex<Server<P>> {
    fn serve_now(&self, wake: &Wake) -> bool {
        let mut server = match self.try_lock() {
            Ok(server) => server,
            Err(std::sync::TryLockError::Poisoned(poisoned)) => poisoned.into_inner(),
            Err(std::sync::TryLockError::WouldBlock) => return false,
        };
        // Checked under the server's lock: once the loop has stopped and
        // taken its final report, nothing more is served.
        if server.failure.is_some() || wake.is_stopped() {
            return true;
        }
        if let Err(e) = server.serve_ready(true) {
            server.failure = Some(e);
            wake.stop();
            return true;
        }
        // An observation that completed while the batch was taken, behind
        // the take, with others still ready, did not ring (it was not its
        // batch's first): the loop must see it.
        server.shared.ready.load(Ordering::Relaxed) == 0
    }
}

/// The loop: it waits for rings, gathers a batch (the batch window) and
/// serves it, and logs the metrics now and then.
pub(crate) struct Batcher<P> {
    config: ServeConfig,
    shared: Arc<Shared>,
    wake: Arc<Wake>,
    server: Arc<Mutex<Server<P>>>,
    window: Duration,
}

impl<P: Policy> Batcher<P> {
    pub(crate) fn new(
        config: ServeConfig,
        shared: Arc<Shared>,
        wake: Arc<Wake>,
        server: Arc<Mutex<Server<P>>>,
        window: Duration,
    ) -> Self {
        Self {
            config,
            shared,
            wake,
            server,
            window,
        }
    }

    /// Serves until [`Wake::stop`]; returns the final report, or the error
    /// that ended serving (a callback's or its own).
    pub(crate) fn run(self) -> Result<Report, BridgeError> {
        let far = Duration::from_secs(3600);
        let mut next_report = Instant::now() + self.config.report_interval.unwrap_or(far);
        'serving: loop {
            match self.wake.wait_until(next_report) {
                Woke::Stopped => break,
                Woke::TimedOut => {
                    tracing::info!("{}", lock(&self.server).report().line());
                    next_report = Instant::now() + self.config.report_interval.unwrap_or(far);
                    continue;
                }
                Woke::Early => {
                    self.wake.spin(next_report);
                    continue;
                }
                Woke::Rung => {}
            }
            loop {
                let generation = match self.gather() {
                    Gathered::Stopped => break 'serving,
                    Gathered::Nothing => break,
                    Gathered::Batch { generation } => generation,
                };
                let mut server = lock(&self.server);
                if server.failure.is_some() {
                    break 'serving;
                }
                if self.shared.batches_served.load(Ordering::Acquire) != generation {
                    // A callback served between the decision and the lock:
                    // what is ready now belongs to the next batch, which
                    // gets a window of its own.
                    continue;
                }
                if let Err(e) = server.serve_ready(false) {
                    server.failure.get_or_insert(e);
                    self.wake.stop();
                    break 'serving;
                }
                // One that completed behind the take, while others were
                // still ready, did not ring (with inline serving only the
                // completion that finds the count at zero does): gather
                // again for it. This load is made under the server's lock,
                // so no other take comes between it and this take's
                // decrements: if it reads zero, the next change of the
                // count is an increment from zero, which rings (or serves,
                // and a serving callback rings for what it leaves).
                if self.shared.ready.load(Ordering::Relaxed) == 0 {
                    break;
                }
            }
        }
        let mut server = lock(&self.server);
        match server.failure.take() {
            Some(e) => Err(e),
            None => Ok(server.report()),
        }
    }

    /// Waits until every served vehicle has a ready observation or the
    /// window has passed since the first one.
    ///
    /// A callback may serve the batch meanwhile (an instant policy): the
    /// wait then ends, or starts over for the next batch's first observation
    /// with a window of its own, so that a stale deadline never cuts the
    /// next batch short.
    fn gather(&self) -> Gathered {
        let served = || self.shared.batches_served.load(Ordering::Acquire);
        let mut generation = served();
        let mut deadline = Instant::now() + self.window;
        loop {
            let now_served = served();
            if now_served != generation {
                generation = now_served;
                deadline = Instant::now() + self.window;
            }
            let vehicles = &self.shared.vehicles;
            let ready = vehicles
                .values()
                .filter(|slot| lock(slot).assembler.has_ready())
                .count();
            if ready == 0 {
                return Gathered::Nothing;
            }
            if ready == vehicles.len() {
                return Gathered::Batch { generation };
            }
            match self.wake.wait_until(deadline) {
                Woke::Stopped => return Gathered::Stopped,
                Woke::TimedOut if served() == generation => return Gathered::Batch { generation },
                Woke::TimedOut | Woke::Rung => {}
                Woke::Early => self.wake.spin(deadline),
            }
        }
    }
}

/// What [`Batcher::gather`] found.
enum Gathered {
    /// A batch to serve, decided while `Shared::batches_served` read
    /// `generation`: a callback that served since took it.
    Batch { generation: u64 },
    /// Nothing ready: a callback served what rang.
    Nothing,
    /// Asked to stop.
    Stopped,
}

#[cfg(test)]
mod tests {
    use std::thread::ThreadId;

    use detrive_protocol::{AgentId, WorldId};

    use super::*;
    use crate::assembly::Part;
    use crate::assembly::tests::{camera, route, speed};
    use crate::serve::{dispatch, tests::shared};

    /// Where each batch was served and how big it was.
    type Calls = Arc<Mutex<Vec<(ThreadId, usize)>>>;

    /// Something a policy does inside its first call.
    type Hook = Box<dyn FnOnce() + Send>;

    /// An instant policy that records its calls.
    struct Recording(Calls, Option<Hook>);

    impl Policy for Recording {
        fn name(&self) -> &str {
            "recording"
        }

        fn instant(&self) -> bool {
            true
        }

        fn act(&mut self, batch: &[Observation]) -> Result<Vec<Decision>, PolicyError> {
            lock(&self.0).push((std::thread::current().id(), batch.len()));
            if let Some(hook) = self.1.take() {
                hook();
            }
            Ok(batch.iter().map(|_| Controls::BRAKE.into()).collect())
        }
    }

    /// A server of `vehicles` (no publishers: its actions go nowhere) and
    /// the record of its policy's calls.
    fn server(vehicles: &[&str]) -> (Arc<Shared>, Arc<Mutex<Server<Recording>>>, Calls) {
        server_with(Arc::new(shared(vehicles)), None)
    }

    /// The same for `shared`, its policy running `hook` in its first call.
    fn server_with(
        shared: Arc<Shared>,
        hook: Option<Hook>,
    ) -> (Arc<Shared>, Arc<Mutex<Server<Recording>>>, Calls) {
        let calls = Calls::default();
        let config = ServeConfig::new(AgentId::new("a").unwrap(), WorldId::new("w").unwrap());
        let server = Server::new(
            config,
            shared.clone(),
            BTreeMap::new(),
            Recording(calls.clone(), hook),
            Instant::now(),
        );
        (shared, Arc::new(Mutex::new(server)), calls)
    }

    /// Every part of `vehicle`'s observation of `step` arrives, and nothing
    /// rings: as for one that completes behind a take, with another vehicle
    /// still counted ready (not the one that finds the count at zero, and
    /// not the batch's last). The tests below call it from inside a batch,
    /// where the real race has it land mid-take: they pin the mechanism
    /// that recovers it, not the interleaving.
    fn arrive_silently(shared: &Shared, vehicle: &str, step: u64) {
        /// Serves nothing and asks for no ring.
        struct Deaf;
        impl ServeNow for Deaf {
            fn serve_now(&self, _: &Wake) -> bool {
                true
            }
        }
        // Its rings go to a wake nobody waits on.
        arrive(shared, &Wake::default(), Some(&Deaf), vehicle, step);
    }

    #[test]
    fn one_that_completes_unrung_while_a_callback_serves_is_left_to_the_loop() {
        let shared = Arc::new(shared(&["a", "b"]));
        let hook: Hook = {
            let shared = shared.clone();
            Box::new(move || arrive_silently(&shared, "a", 2))
        };
        let (shared, server, calls) = server_with(shared, Some(hook));
        let wake = Wake::default();
        arrive(&shared, &wake, Some(server.as_ref()), "a", 1);
        assert_eq!(wake.wait_until(Instant::now()), Woke::Rung);
        arrive(&shared, &wake, Some(server.as_ref()), "b", 1);
        assert_eq!(lock(&calls).len(), 1, "b completed the batch and served it");
        // a's next observation came in while the batch was served and rang
        // nobody: the serving callback rings for it.
        assert_eq!(shared.ready.load(Ordering::Relaxed), 1);
        assert_eq!(wake.wait_until(Instant::now()), Woke::Rung);
    }

    #[test]
    fn one_that_completes_unrung_while_the_loop_serves_is_served_next() {
        let shared = Arc::new(shared(&["a", "b", "c"]));
        let hook: Hook = {
            let shared = shared.clone();
            Box::new(move || arrive_silently(&shared, "b", 1))
        };
        let (shared, server, calls) = server_with(shared, Some(hook));
        let wake = Arc::new(Wake::default());
        let running = run_loop(&shared, &wake, &server, Duration::from_millis(20));
        // a alone: its window ends and the loop serves it, during which b
        // completes without a ring.
        arrive(&shared, &wake, Some(server.as_ref()), "a", 1);
        let waited = Instant::now();
        while lock(&calls).len() < 2 && waited.elapsed() < Duration::from_secs(30) {
            std::thread::sleep(Duration::from_millis(5));
        }
        wake.stop();
        running.join().unwrap().unwrap();
        let sizes: Vec<usize> = lock(&calls).iter().map(|(_, n)| *n).collect();
        assert_eq!(sizes, [1, 1], "b was served after a");
    }

    /// Names `vehicle` in the header of `part` (a speed, route or camera).
    fn set_vehicle(part: &mut Part, vehicle: &VehicleId) {
        match part {
            Part::Speed(m) => m.header.vehicle = vehicle.clone(),
            Part::Route(m) => m.header.vehicle = vehicle.clone(),
            Part::Camera(m) => m.header.vehicle = vehicle.clone(),
            _ => unreachable!("the tests send speeds, routes and camera frames"),
        }
    }

    /// Every part of `vehicle`'s observation of `step` arrives, as the
    /// callbacks take them.
    fn arrive(
        shared: &Shared,
        wake: &Wake,
        inline: Option<&dyn ServeNow>,
        vehicle: &str,
        step: u64,
    ) {
        let id = VehicleId::new(vehicle).unwrap();
        for mut part in [speed(0, step), route(0, step), camera(0, step, "front")] {
            set_vehicle(&mut part, &id);
            let signal = shared.push(&mut shared.slot(&id).unwrap(), part, Instant::now());
            dispatch(shared, wake, inline, signal);
        }
    }

    #[test]
    fn an_instant_policy_is_served_by_the_callback_that_completes_the_batch() {
        let (shared, server, calls) = server(&["a", "b", "c"]);
        let wake = Wake::new(Duration::from_millis(1));
        let inline: &dyn ServeNow = server.as_ref();
        // The batch's first observation rings the loop (it starts the batch
        // window); no heads-up is given.
        arrive(&shared, &wake, Some(inline), "a", 1);
        assert_eq!(wake.wait_until(Instant::now()), Woke::Rung);
        // The next one neither rings nor serves.
        arrive(&shared, &wake, Some(inline), "b", 1);
        assert_eq!(wake.wait_until(Instant::now()), Woke::TimedOut);
        assert!(lock(&calls).is_empty(), "c is not ready yet");
        // The last one serves the batch here, and rings nothing.
        arrive(&shared, &wake, Some(inline), "c", 1);
        let here = std::thread::current().id();
        assert_eq!(*lock(&calls), [(here, 3)]);
        assert_eq!(wake.wait_until(Instant::now()), Woke::TimedOut);
        let report = lock(&server).report();
        assert_eq!((report.batches, report.batches_on_callbacks), (1, 1));
        assert_eq!(report.steps_served, 3);
        assert_eq!(shared.ready.load(Ordering::Relaxed), 0);
    }

    #[test]
    fn a_callback_that_finds_the_server_busy_rings_the_loop_instead() {
        let (shared, server, calls) = server(&["a"]);
        let wake = Wake::default();
        // Another thread holds the server, as the loop does while it serves.
        let (held_tx, held_rx) = std::sync::mpsc::channel();
        let (release_tx, release_rx) = std::sync::mpsc::channel::<()>();
        let holder = {
            let server = server.clone();
            std::thread::spawn(move || {
                let _serving = lock(&server);
                held_tx.send(()).unwrap();
                release_rx.recv().unwrap();
            })
        };
        held_rx.recv().unwrap();
        arrive(&shared, &wake, Some(server.as_ref()), "a", 1);
        assert_eq!(wake.wait_until(Instant::now()), Woke::Rung);
        assert!(lock(&calls).is_empty());
        assert_eq!(shared.ready.load(Ordering::Relaxed), 1, "left for the loop");
        release_tx.send(()).unwrap();
        holder.join().unwrap();
    }

    #[test]
    fn once_the_loop_is_stopped_a_callback_serves_nothing() {
        let (shared, server, calls) = server(&["a"]);
        let wake = Wake::default();
        wake.stop();
        arrive(&shared, &wake, Some(server.as_ref()), "a", 1);
        assert!(lock(&calls).is_empty());
        assert_eq!(lock(&server).report().steps_served, 0);
    }

    /// Runs the loop of `server` on a thread of its own.
    fn run_loop(
        shared: &Arc<Shared>,
        wake: &Arc<Wake>,
        server: &Arc<Mutex<Server<Recording>>>,
        window: Duration,
    ) -> std::thread::JoinHandle<Result<Report, BridgeError>> {
        let mut config = ServeConfig::new(AgentId::new("a").unwrap(), WorldId::new("w").unwrap());
        config.report_interval = None;
        let batcher = Batcher::new(config, shared.clone(), wake.clone(), server.clone(), window);
        std::thread::spawn(move || batcher.run())
    }

    #[test]
    fn without_inline_serving_the_loop_serves_on_its_own_thread() {
        let (shared, server, calls) = server(&["a"]);
        let wake = Arc::new(Wake::default());
        let running = run_loop(&shared, &wake, &server, Duration::from_secs(1));
        arrive(&shared, &wake, None, "a", 1);
        let waited = Instant::now();
        while lock(&calls).is_empty() && waited.elapsed() < Duration::from_secs(60) {
            std::thread::sleep(Duration::from_millis(1));
        }
        wake.stop();
        let report = running.join().unwrap().unwrap();
        let calls = lock(&calls);
        assert_eq!(calls.len(), 1);
        assert_ne!(calls[0].0, std::thread::current().id());
        assert_eq!((report.batches, report.batches_on_callbacks), (1, 0));
    }

    /// A callback serves the batch while the loop waits out its window for
    /// it; the loop's window must not run on into the next step and cut
    /// that batch short when it ends.
    #[test]
    fn the_loop_gives_the_next_step_a_window_of_its_own_after_a_callback_served() {
        let (shared, server, calls) = server(&["a", "b"]);
        let wake = Arc::new(Wake::default());
        let window = Duration::from_millis(1000);
        let running = run_loop(&shared, &wake, &server, window);
        let inline: &dyn ServeNow = server.as_ref();
        // Step 1 starts the loop's window (given the time to wake and
        // start it); b completes the batch on the callback.
        arrive(&shared, &wake, Some(inline), "a", 1);
        std::thread::sleep(window / 10);
        arrive(&shared, &wake, Some(inline), "b", 1);
        // Step 2's first vehicle comes within that window, its second
        // after the window would have ended.
        std::thread::sleep(window * 6 / 10);
        arrive(&shared, &wake, Some(inline), "a", 2);
        std::thread::sleep(window * 6 / 10);
        arrive(&shared, &wake, Some(inline), "b", 2);
        wake.stop();
        let report = running.join().unwrap().unwrap();
        let sizes: Vec<usize> = lock(&calls).iter().map(|(_, n)| *n).collect();
        assert_eq!(sizes, [2, 2], "{report:?}");
        assert_eq!(report.batches_on_callbacks, 2);
    }
}
