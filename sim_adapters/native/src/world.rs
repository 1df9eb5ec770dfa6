//! The step protocol's bookkeeping on the simulator's side, with no Zenoh in
//! it: who holds each vehicle, which step it is on, which action answers
//! it, and what is applied when none does. The rules are
//! `detrive_sim.runtime.Simulator`'s, one for one (the module's tests and
//! `sim_adapters/tests/test_runtime.py`, run on both runtimes, hold them to it).

use std::collections::VecDeque;
use std::time::Instant;

use detrive_protocol::{
    Action, AgentId, Controls, EventKind, Fallback, Header, RejectReason, StepMode, VehicleId,
};

/// How many of the latest steps' timings a vehicle keeps.
pub const KEPT_TIMINGS: usize = 8192;

/// What happened to one vehicle's actions (`VehicleCounters` in Python).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Counters {
    /// Actions applied.
    pub applied: u64,
    /// Steps that applied the fallback.
    pub fallbacks: u64,
    /// Lockstep steps whose claimed vehicle got no action by the deadline.
    pub missed_deadlines: u64,
    /// Actions for a step other than the current one.
    pub stale: u64,
    /// Actions for another episode.
    pub wrong_episode: u64,
    /// Actions from an agent that does not hold the vehicle.
    pub not_claimed: u64,
    /// Payloads on the vehicle's action key that did not decode.
    pub decode_errors: u64,
    /// Per answered step: from the start of its publication to its
    /// action's arrival (the callback), milliseconds.
    pub round_trip_ms: VecDeque<f64>,
    /// Per published step: the time its messages took to be encoded, milliseconds.
    pub encode_ms: VecDeque<f64>,
    /// Per published step: the time its messages took to be put, milliseconds.
    pub put_ms: VecDeque<f64>,
}

/// Appends `value`, dropping the oldest beyond [`KEPT_TIMINGS`].
pub fn keep(window: &mut VecDeque<f64>, value: f64) {
    if window.len() == KEPT_TIMINGS {
        window.pop_front();
    }
    window.push_back(value);
}

/// One vehicle's state.
#[derive(Debug)]
pub struct Vehicle {
    /// Its id.
    pub id: VehicleId,
    /// The header of the step last published (None before the first).
    pub header: Option<Header>,
    /// When that step's publication started.
    pub sent_at: Option<Instant>,
    /// The agent whose claim the simulator follows.
    pub holder: Option<AgentId>,
    /// Agents with a claim token, in the order they were seen; the first holds.
    pub claimants: Vec<AgentId>,
    /// The action waiting to be applied.
    pub pending: Option<Action>,
    /// What the last step applied.
    pub last_applied: Controls,
    /// Its counters.
    pub counters: Counters,
}

impl Vehicle {
    fn new(id: VehicleId) -> Self {
        Self {
            id,
            header: None,
            sent_at: None,
            holder: None,
            claimants: Vec::new(),
            pending: None,
            last_applied: Controls::BRAKE,
            counters: Counters::default(),
        }
    }
}

/// The controls applied to one vehicle for one step.
#[derive(Debug, Clone)]
pub struct Applied {
    /// What was applied.
    pub controls: Controls,
    /// The agent's action, or None when the fallback was applied.
    pub action: Option<Action>,
    /// Lockstep: the vehicle's holder sent nothing in time.
    pub missed_deadline: bool,
}

/// How a claim changed a vehicle's holder.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum HolderChange {
    /// It did not.
    Same,
    /// From `before` to `after` (either may be None).
    Changed {
        /// The holder before.
        before: Option<AgentId>,
        /// The holder now.
        after: Option<AgentId>,
    },
}

/// What became of an action that arrived.
#[derive(Debug, Clone, PartialEq)]
pub enum Arrival {
    /// No step was published yet: nothing to answer.
    Early,
    /// Refused, and recorded as an event of the current step.
    Rejected(RejectReason),
    /// Kept to be applied (or, in real time, kept unless a newer one is held).
    Kept,
}

/// Every vehicle of one world.
#[derive(Debug)]
pub struct World {
    /// How the world steps.
    pub mode: StepMode,
    /// The vehicles, in their `WorldInfo` order.
    pub vehicles: Vec<Vehicle>,
    /// Rejections since the last collect: published as events by the next.
    pub rejections: Vec<(Header, EventKind)>,
}

impl World {
    /// A world of `vehicles`, none claimed.
    pub fn new(mode: StepMode, vehicles: impl IntoIterator<Item = VehicleId>) -> Self {
        Self {
            mode,
            vehicles: vehicles.into_iter().map(Vehicle::new).collect(),
            rejections: Vec::new(),
        }
    }

    fn lockstep(&self) -> bool {
        matches!(self.mode, StepMode::Lockstep { .. })
    }

    /// A claim token of `agent` on vehicle `v` appeared (`put`) or went.
    pub fn claim(&mut self, v: usize, agent: AgentId, put: bool) -> HolderChange {
        let vehicle = &mut self.vehicles[v];
        let before = vehicle.holder.clone();
        if put {
            if !vehicle.claimants.contains(&agent) {
                vehicle.claimants.push(agent);
            }
        } else {
            vehicle.claimants.retain(|a| *a != agent);
        }
        vehicle.holder = vehicle.claimants.first().cloned();
        if vehicle.holder == before {
            return HolderChange::Same;
        }
        vehicle.pending = None;
        HolderChange::Changed {
            before,
            after: vehicle.holder.clone(),
        }
    }

    /// Vehicle `v` publishes step `header`, starting at `now`.
    pub fn begin_step(&mut self, v: usize, header: Header, now: Instant) {
        let vehicle = &mut self.vehicles[v];
        if vehicle
            .pending
            .as_ref()
            .is_some_and(|p| p.header.episode != header.episode)
        {
            vehicle.pending = None;
        }
        vehicle.header = Some(header);
        vehicle.sent_at = Some(now);
    }

    /// An action for vehicle `v` arrived at `now`.
    pub fn arrive(&mut self, v: usize, action: Action, now: Instant) -> Arrival {
        let lockstep = self.lockstep();
        let vehicle = &mut self.vehicles[v];
        let Some(header) = vehicle.header.clone() else {
            return Arrival::Early;
        };
        if let Some(reason) = reject_reason(vehicle, &header, &action, lockstep) {
            self.rejections.push((
                header,
                EventKind::ActionRejected {
                    agent: action.agent.clone(),
                    reason: reason.clone(),
                },
            ));
            return Arrival::Rejected(reason);
        }
        let step = action.header.step;
        if step == header.step
            && let Some(sent_at) = vehicle.sent_at
        {
            let ms = now.saturating_duration_since(sent_at).as_secs_f64() * 1e3;
            keep(&mut vehicle.counters.round_trip_ms, ms);
        }
        if vehicle
            .pending
            .as_ref()
            .is_none_or(|p| step >= p.header.step)
        {
            vehicle.pending = Some(action);
        }
        Arrival::Kept
    }

    /// Lockstep: whether every claimed vehicle's current step has its action.
    pub fn all_answered(&self) -> bool {
        self.vehicles.iter().all(|v| {
            v.holder.is_none()
                || matches!(
                    (&v.pending, &v.header),
                    (Some(p), Some(h)) if p.header.step == h.step
                )
        })
    }

    /// The controls of vehicle `v` for its current step.
    pub fn apply(&mut self, v: usize) -> Applied {
        let lockstep = self.lockstep();
        let fallback = match self.mode {
            StepMode::Lockstep { fallback, .. } => fallback,
            StepMode::RealTime => Fallback::Hold,
        };
        let vehicle = &mut self.vehicles[v];
        let current = match (&vehicle.pending, &vehicle.header) {
            (Some(p), Some(h)) => p.header.step == h.step || !lockstep,
            _ => false,
        };
        // Lockstep applies an action once; real time keeps it for the steps after.
        let taken = if !current {
            None
        } else if lockstep {
            vehicle.pending.take()
        } else {
            vehicle.pending.clone()
        };
        if let Some(action) = taken {
            vehicle.counters.applied += 1;
            vehicle.last_applied = action.controls;
            return Applied {
                controls: action.controls,
                action: Some(action),
                missed_deadline: false,
            };
        }
        vehicle.counters.fallbacks += 1;
        let missed = lockstep && vehicle.holder.is_some();
        if missed {
            vehicle.counters.missed_deadlines += 1;
        }
        let controls = match fallback {
            Fallback::Hold => vehicle.last_applied,
            Fallback::Zero => Controls::ZERO,
            Fallback::Brake => Controls::BRAKE,
        };
        vehicle.last_applied = controls;
        Applied {
            controls,
            action: None,
            missed_deadline: missed,
        }
    }
}

/// Why `action` is not applied to `vehicle` at step `header`, if it is not;
/// counts the refusal.
fn reject_reason(
    vehicle: &mut Vehicle,
    header: &Header,
    action: &Action,
    lockstep: bool,
) -> Option<RejectReason> {
    if vehicle.holder.as_ref() != Some(&action.agent) {
        vehicle.counters.not_claimed += 1;
        return Some(RejectReason::NotClaimed);
    }
    if action.header.episode != header.episode {
        vehicle.counters.wrong_episode += 1;
        return Some(RejectReason::WrongEpisode {
            answered_episode: action.header.episode,
        });
    }
    let step = action.header.step;
    let stale = if lockstep {
        // Only the current step is applied; an older one is stale, and a
        // newer one answers an observation that was never sent.
        step != header.step
    } else {
        // The newest action wins; one older than what is already held is stale.
        step > header.step
            || vehicle
                .pending
                .as_ref()
                .is_some_and(|p| step < p.header.step)
    };
    if stale {
        vehicle.counters.stale += 1;
        return Some(RejectReason::StaleStep {
            answered_step: step,
        });
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use detrive_protocol::WorldId;

    fn id(s: &str) -> AgentId {
        AgentId::new(s).unwrap()
    }

    fn header(step: u64, episode: u64) -> Header {
        Header {
            world: WorldId::new("w").unwrap(),
            vehicle: VehicleId::new("ego0").unwrap(),
            episode,
            step,
            sim_time_s: step as f64 * 0.05,
            wall_time_ns: 0,
        }
    }

    fn action(agent: &str, step: u64, episode: u64, steer: f32) -> Action {
        Action {
            header: header(step, episode),
            agent: id(agent),
            controls: Controls {
                steer,
                throttle: 0.5,
                brake: 0.0,
            },
            waypoints_in_ego_m: vec![[step as f32, 0.0]],
        }
    }

    fn lockstep(fallback: Fallback) -> World {
        let mode = StepMode::Lockstep {
            deadline_ms: 100,
            fallback,
        };
        World::new(mode, [VehicleId::new("ego0").unwrap()])
    }

    #[test]
    fn the_first_claim_holds_until_it_goes() {
        let mut w = lockstep(Fallback::Brake);
        let changed = |before: Option<&str>, after: Option<&str>| HolderChange::Changed {
            before: before.map(id),
            after: after.map(id),
        };
        assert_eq!(w.claim(0, id("a"), true), changed(None, Some("a")));
        assert_eq!(w.claim(0, id("b"), true), HolderChange::Same);
        assert_eq!(w.claim(0, id("a"), true), HolderChange::Same);
        assert_eq!(w.claim(0, id("a"), false), changed(Some("a"), Some("b")));
        assert_eq!(w.claim(0, id("b"), false), changed(Some("b"), None));
        assert_eq!(w.claim(0, id("b"), false), HolderChange::Same);
    }

    #[test]
    fn lockstep_applies_only_the_current_step_of_the_holder() {
        let mut w = lockstep(Fallback::Brake);
        w.claim(0, id("good"), true);
        let now = Instant::now();
        assert_eq!(w.arrive(0, action("good", 5, 0, 0.1), now), Arrival::Early);
        w.begin_step(0, header(5, 0), now);
        assert!(!w.all_answered());
        let stale = RejectReason::StaleStep { answered_step: 4 };
        assert_eq!(
            w.arrive(0, action("good", 4, 0, 0.1), now),
            Arrival::Rejected(stale)
        );
        // A newer step answers an observation that was never sent.
        assert!(matches!(
            w.arrive(0, action("good", 6, 0, 0.1), now),
            Arrival::Rejected(RejectReason::StaleStep { answered_step: 6 })
        ));
        assert!(matches!(
            w.arrive(0, action("good", 5, 9, 0.1), now),
            Arrival::Rejected(RejectReason::WrongEpisode {
                answered_episode: 9
            })
        ));
        assert_eq!(
            w.arrive(0, action("intruder", 5, 0, 0.1), now),
            Arrival::Rejected(RejectReason::NotClaimed)
        );
        assert_eq!(w.arrive(0, action("good", 5, 0, 0.25), now), Arrival::Kept);
        assert!(w.all_answered());
        let applied = w.apply(0);
        assert_eq!(applied.controls.steer, 0.25);
        assert_eq!(
            applied.action.map(|a| a.waypoints_in_ego_m),
            Some(vec![[5.0, 0.0]])
        );
        let c = &w.vehicles[0].counters;
        let counts = (c.stale, c.wrong_episode, c.not_claimed, c.applied);
        assert_eq!(counts, (2, 1, 1, 1));
        assert_eq!(c.round_trip_ms.len(), 1);
        assert_eq!(w.rejections.len(), 4);
        assert!(w.rejections.iter().all(|(h, _)| h.step == 5));

        // Applied once: the next step waits again, and misses its deadline.
        w.begin_step(0, header(6, 0), now);
        assert!(!w.all_answered());
        let missed = w.apply(0);
        assert!(missed.missed_deadline && missed.action.is_none());
        assert_eq!(missed.controls, Controls::BRAKE);
        assert_eq!(w.vehicles[0].counters.missed_deadlines, 1);
    }

    #[test]
    fn an_unclaimed_vehicle_is_not_waited_for_and_misses_nothing() {
        let mut w = lockstep(Fallback::Zero);
        w.begin_step(0, header(0, 0), Instant::now());
        assert!(w.all_answered());
        let applied = w.apply(0);
        assert!(!applied.missed_deadline);
        assert_eq!(applied.controls, Controls::ZERO);
        assert_eq!(w.vehicles[0].counters.fallbacks, 1);
    }

    #[test]
    fn hold_repeats_the_last_applied_controls() {
        let mut w = lockstep(Fallback::Hold);
        w.claim(0, id("a"), true);
        let now = Instant::now();
        w.begin_step(0, header(0, 0), now);
        w.arrive(0, action("a", 0, 0, 0.5), now);
        assert_eq!(w.apply(0).controls.steer, 0.5);
        w.begin_step(0, header(1, 0), now);
        let held = w.apply(0);
        assert!(held.missed_deadline);
        assert_eq!(held.controls.steer, 0.5);
    }

    #[test]
    fn a_new_episode_or_holder_drops_the_pending_action() {
        let mode = StepMode::RealTime;
        let mut w = World::new(mode, [VehicleId::new("ego0").unwrap()]);
        w.claim(0, id("a"), true);
        let now = Instant::now();
        w.begin_step(0, header(3, 0), now);
        w.arrive(0, action("a", 3, 0, 0.5), now);
        w.begin_step(0, header(0, 1), now);
        assert!(w.vehicles[0].pending.is_none());
        w.arrive(0, action("a", 0, 1, 0.5), now);
        w.claim(0, id("b"), true);
        w.claim(0, id("a"), false);
        assert!(w.vehicles[0].pending.is_none());
    }

    #[test]
    fn real_time_applies_the_newest_action_and_keeps_it() {
        let mut w = World::new(StepMode::RealTime, [VehicleId::new("ego0").unwrap()]);
        w.claim(0, id("a"), true);
        let now = Instant::now();
        w.begin_step(0, header(10, 0), now);
        assert_eq!(w.arrive(0, action("a", 8, 0, 0.1), now), Arrival::Kept);
        assert_eq!(w.arrive(0, action("a", 9, 0, 0.2), now), Arrival::Kept);
        // Older than the one held, or newer than the step: stale.
        assert!(matches!(
            w.arrive(0, action("a", 7, 0, 0.3), now),
            Arrival::Rejected(RejectReason::StaleStep { answered_step: 7 })
        ));
        assert!(matches!(
            w.arrive(0, action("a", 11, 0, 0.3), now),
            Arrival::Rejected(RejectReason::StaleStep { .. })
        ));
        assert_eq!(w.apply(0).controls.steer, 0.2);
        // Kept: the next step applies it again until a newer one comes.
        w.begin_step(0, header(11, 0), now);
        let again = w.apply(0);
        assert_eq!(again.controls.steer, 0.2);
        assert!(!again.missed_deadline);
        assert_eq!(w.vehicles[0].counters.applied, 2);
    }

    #[test]
    fn timings_keep_the_latest_window() {
        let mut window = VecDeque::new();
        for i in 0..KEPT_TIMINGS + 3 {
            keep(&mut window, i as f64);
        }
        assert_eq!(window.len(), KEPT_TIMINGS);
        assert_eq!(window.front(), Some(&3.0));
    }
}
