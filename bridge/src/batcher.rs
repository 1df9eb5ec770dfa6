//! The batching loop, on its own named thread (`detrive-policy`): wait for
//! ready observations, gather the batch, run the policy inline, publish the
//! actions. Keeping the loop and the policy on one plain thread means one
//! wake-up per step (the callback's) instead of a hop through the async
//! runtime and a second thread, and inference can never stall the runtime.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

use detrive_protocol::{Action, Controls, VehicleId, codec};
use zenoh::Wait;
use zenoh::pubsub::Publisher;

use crate::assembly::Ready;
use crate::error::BridgeError;
use crate::metrics::{LatencyWindow, Report, VehicleReport};
use crate::policy::{Decision, Observation, Policy, PolicyError};
use crate::serve::{ServeConfig, Shared, lock};

/// A wake-up signal with a stop flag: callbacks ring it, the loop waits on it.
///
/// Waking a parked thread costs tens of microseconds here (the notifier's
/// futex call and the sleeper's return from it: 12 and 22 us measured on a
/// 2-core VM), more than the rest of the agent's step. So the first part of
/// the one observation a batch still waits for gives the loop a
/// [`Wake::heads_up`]: the loop wakes while the other parts are still on
/// their way, and then spins (yielding the core to any thread that wants it)
/// for the ring, at most `spin_limit` per heads-up; a ring that finds it
/// spinning sets a flag and makes no call at all.
#[derive(Debug, Default)]
pub(crate) struct Wake {
    state: Mutex<WakeState>,
    ring: Condvar,
    /// Mirrors `state.pending`, for the spinning loop to poll without the lock.
    rung: AtomicBool,
    /// The longest spin after a heads-up; zero: no heads-ups, no spins.
    spin_limit: Duration,
}

#[derive(Debug, Default)]
struct WakeState {
    pending: bool,
    stop: bool,
    /// A heads-up not yet taken by the loop.
    early: bool,
    /// The loop is spinning: a ring needs no notification.
    spinning: bool,
}

/// Why [`Wake::wait_until`] returned.
#[derive(Debug, PartialEq, Eq)]
enum Woke {
    Rung,
    /// A heads-up: an observation is assembling, the ring is near.
    Early,
    TimedOut,
    Stopped,
}

impl Wake {
    /// A wake whose loop spins at most `spin_limit` after a heads-up.
    pub(crate) fn new(spin_limit: Duration) -> Self {
        Self {
            spin_limit,
            ..Self::default()
        }
    }

    /// Wakes the loop (a complete observation is ready).
    pub(crate) fn ring(&self) {
        let spinning = {
            let mut state = lock(&self.state);
            state.pending = true;
            self.rung.store(true, Ordering::Release);
            state.spinning
        };
        if !spinning {
            self.ring.notify_one();
        }
    }

    /// Tells the loop that an observation has started to arrive, so that it
    /// is awake for the ring. Does nothing if the loop already knows, is
    /// spinning, or has a ring pending, or when spinning is off.
    pub(crate) fn heads_up(&self) {
        if self.spin_limit.is_zero() {
            return;
        }
        let notify = {
            let mut state = lock(&self.state);
            let news = !(state.pending || state.early || state.spinning);
            state.early |= news;
            news
        };
        if notify {
            self.ring.notify_one();
        }
    }

    /// Asks the loop to finish.
    pub(crate) fn stop(&self) {
        lock(&self.state).stop = true;
        self.ring.notify_one();
    }

    fn wait_until(&self, deadline: Instant) -> Woke {
        let mut state = lock(&self.state);
        loop {
            if state.stop {
                return Woke::Stopped;
            }
            if state.pending {
                state.pending = false;
                state.early = false;
                self.rung.store(false, Ordering::Relaxed);
                return Woke::Rung;
            }
            if state.early {
                state.early = false;
                return Woke::Early;
            }
            let Some(left) = deadline.checked_duration_since(Instant::now()) else {
                return Woke::TimedOut;
            };
            state = self
                .ring
                .wait_timeout(state, left)
                .map(|(guard, _)| guard)
                .unwrap_or_else(|poisoned| poisoned.into_inner().0);
        }
    }

    /// Spins until a ring, the spin limit or `deadline`, whichever comes
    /// first; the next [`Wake::wait_until`] then takes the ring without
    /// parking.
    fn spin(&self, deadline: Instant) {
        if self.spin_limit.is_zero() {
            return;
        }
        lock(&self.state).spinning = true;
        let until = deadline.min(Instant::now() + self.spin_limit);
        while !self.rung.load(Ordering::Acquire) && Instant::now() < until {
            std::thread::yield_now();
        }
        lock(&self.state).spinning = false;
    }
}

/// The loop, its policy, its publishers and its own counters.
pub(crate) struct Batcher<P> {
    config: ServeConfig,
    shared: Arc<Shared>,
    wake: Arc<Wake>,
    publishers: BTreeMap<VehicleId, Publisher<'static>>,
    policy: P,
    window: Duration,
    started: Instant,
    batches: u64,
    batch_sizes: BTreeMap<usize, u64>,
    policy_ms: LatencyWindow,
    policy_failures: u64,
}

impl<P: Policy> Batcher<P> {
    pub(crate) fn new(
        config: ServeConfig,
        shared: Arc<Shared>,
        wake: Arc<Wake>,
        publishers: BTreeMap<VehicleId, Publisher<'static>>,
        policy: P,
        window: Duration,
        started: Instant,
    ) -> Self {
        let policy_ms = LatencyWindow::new(config.metrics_window);
        Self {
            config,
            shared,
            wake,
            publishers,
            policy,
            window,
            started,
            batches: 0,
            batch_sizes: BTreeMap::new(),
            policy_ms,
            policy_failures: 0,
        }
    }

    /// Serves until [`Wake::stop`]; returns the final report.
    pub(crate) fn run(mut self) -> Result<Report, BridgeError> {
        let far = Duration::from_secs(3600);
        let mut next_report = Instant::now() + self.config.report_interval.unwrap_or(far);
        loop {
            match self.wake.wait_until(next_report) {
                Woke::Stopped => break,
                Woke::TimedOut => {
                    tracing::info!("{}", self.report().line());
                    next_report = Instant::now() + self.config.report_interval.unwrap_or(far);
                    continue;
                }
                Woke::Early => {
                    self.wake.spin(next_report);
                    continue;
                }
                Woke::Rung => {}
            }
            let Some(batch) = self.gather() else { break };
            if !batch.is_empty() {
                self.serve_batch(batch)?;
            }
        }
        Ok(self.report())
    }

    /// Waits until every served vehicle has a ready observation or the
    /// window has passed since the first one, then takes them all.
    /// `None` when asked to stop.
    fn gather(&self) -> Option<Vec<Ready>> {
        let deadline = Instant::now() + self.window;
        loop {
            let all_ready = self
                .shared
                .vehicles
                .values()
                .all(|slot| lock(slot).assembler.has_ready());
            if all_ready {
                break;
            }
            match self.wake.wait_until(deadline) {
                Woke::Stopped => return None,
                Woke::TimedOut => break,
                Woke::Early => self.wake.spin(deadline),
                Woke::Rung => {}
            }
        }
        Some(self.shared.take_ready())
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
            batch_sizes: self.batch_sizes.clone(),
            policy_ms: self.policy_ms.summary(),
            vehicles,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ring_before_the_wait_is_not_lost() {
        let wake = Wake::default();
        wake.ring();
        assert_eq!(wake.wait_until(Instant::now()), Woke::Rung);
        assert_eq!(wake.wait_until(Instant::now()), Woke::TimedOut);
        wake.stop();
        assert_eq!(
            wake.wait_until(Instant::now() + Duration::from_secs(60)),
            Woke::Stopped
        );
    }

    #[test]
    fn a_heads_up_wakes_the_wait_early_and_a_ring_then_ends_the_spin() {
        let wake = std::sync::Arc::new(Wake::new(Duration::from_secs(30)));
        wake.heads_up();
        let far = Instant::now() + Duration::from_secs(60);
        assert_eq!(wake.wait_until(far), Woke::Early);
        // Taken: a second wait does not see it again.
        assert_eq!(wake.wait_until(Instant::now()), Woke::TimedOut);
        let ringer = {
            let wake = wake.clone();
            std::thread::spawn(move || {
                // Ring once the loop spins (a ring before the spin ends it at once).
                while !lock(&wake.state).spinning {
                    std::thread::yield_now();
                }
                wake.ring();
            })
        };
        let spun = Instant::now();
        wake.spin(far);
        assert!(
            spun.elapsed() < Duration::from_secs(30),
            "the ring ended the spin"
        );
        ringer.join().unwrap();
        assert_eq!(wake.wait_until(Instant::now()), Woke::Rung);
        assert!(!lock(&wake.state).spinning);
    }

    #[test]
    fn a_spin_ends_at_its_limit_or_the_deadline_without_a_ring() {
        let wake = Wake::new(Duration::from_millis(20));
        let spun = Instant::now();
        wake.spin(Instant::now() + Duration::from_secs(60));
        assert!(spun.elapsed() >= Duration::from_millis(20));
        let wake = Wake::new(Duration::from_secs(60));
        let spun = Instant::now();
        wake.spin(Instant::now() + Duration::from_millis(20));
        assert!(spun.elapsed() >= Duration::from_millis(20));
        assert!(spun.elapsed() < Duration::from_secs(60));
        assert_eq!(wake.wait_until(Instant::now()), Woke::TimedOut);
    }

    #[test]
    fn without_spinning_a_heads_up_is_not_given() {
        let wake = Wake::new(Duration::ZERO);
        wake.heads_up();
        assert_eq!(wake.wait_until(Instant::now()), Woke::TimedOut);
    }

    #[test]
    fn a_heads_up_is_not_given_over_a_pending_ring() {
        let wake = Wake::new(Duration::from_millis(1));
        wake.ring();
        wake.heads_up();
        assert_eq!(wake.wait_until(Instant::now()), Woke::Rung);
        assert_eq!(wake.wait_until(Instant::now()), Woke::TimedOut);
    }

    #[test]
    fn a_ring_from_another_thread_wakes_the_wait() {
        let wake = std::sync::Arc::new(Wake::default());
        let ringer = {
            let wake = wake.clone();
            std::thread::spawn(move || wake.ring())
        };
        assert_eq!(
            wake.wait_until(Instant::now() + Duration::from_secs(60)),
            Woke::Rung
        );
        ringer.join().unwrap();
    }
}
