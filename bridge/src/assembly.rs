//! Per-vehicle assembly of one [`Observation`] per (episode, step) from the
//! separate sensor messages. Pure state, no Zenoh: the runtime feeds it.
//!
//! Bounded by construction: one partial observation and one ready
//! observation per vehicle. A part of a newer step evicts an incomplete
//! older observation (counted); a complete observation that was not served
//! before the next one completed is superseded (counted: latest wins).
//!
//! An agent that asked for ground truth also waits for the step's
//! bird's-eye view and ego state, and gets the events and episode messages
//! that arrived since its previous observation (at most
//! [`MAX_PENDING_EVENTS`] kept; more are counted and dropped).

use std::time::Instant;

use detrive_protocol::{
    BirdsEyeView, CameraFrame, EgoState, Episode, Event, ExpertLabel, Header, Privileged, Route,
    SensorId, SensorSpec, Speed,
};

use crate::policy::{GroundTruth, Observation};

/// At most this many events and episode messages wait for a vehicle's next
/// observation (a step has a handful; a vehicle whose observations stopped
/// must not grow without bound).
pub const MAX_PENDING_EVENTS: usize = 4096;

/// One sensor message, decoded.
#[derive(Debug, Clone)]
pub enum Part {
    /// A camera frame.
    Camera(CameraFrame<'static>),
    /// The speed.
    Speed(Speed),
    /// The route.
    Route(Route),
    /// The bird's-eye view (ground truth).
    Bev(BirdsEyeView<'static>),
    /// The true ego state (ground truth).
    Ego(EgoState),
    /// The expert's label (ground truth).
    Expert(ExpertLabel),
}

impl Part {
    /// The header of the sensor message.
    pub fn header(&self) -> &Header {
        match self {
            Self::Camera(m) => &m.header,
            Self::Speed(m) => &m.header,
            Self::Route(m) => &m.header,
            Self::Bev(m) => &m.header,
            Self::Ego(m) => &m.header,
            Self::Expert(m) => &m.header,
        }
    }
}

/// Counters of one vehicle's assembly.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct AssemblyCounts {
    /// Observations completed.
    pub completed: u64,
    /// Incomplete observations evicted by a part of a newer step.
    pub evicted_incomplete: u64,
    /// Complete observations replaced by a newer one before they were served.
    pub superseded: u64,
    /// Parts for a step older than the one being assembled or already done.
    pub stale_parts: u64,
    /// Parts from a camera the world did not declare.
    pub unknown_sensor: u64,
    /// Events or episode messages dropped because more than
    /// [`MAX_PENDING_EVENTS`] waited.
    pub dropped_events: u64,
}

/// A complete observation and when its first part arrived.
#[derive(Debug, Clone)]
pub struct Ready {
    /// The observation.
    pub observation: Observation,
    /// Arrival of its first part.
    pub first_part_at: Instant,
    /// Arrival of its last part.
    pub completed_at: Instant,
}

#[derive(Debug)]
struct Partial {
    episode: u64,
    step: u64,
    first_part_at: Instant,
    cameras: Vec<Option<CameraFrame<'static>>>,
    speed: Option<Speed>,
    route: Option<Route>,
    bev: Option<BirdsEyeView<'static>>,
    ego: Option<EgoState>,
    expert: Option<ExpertLabel>,
}

impl Partial {
    fn is_complete(&self, needs: Needs) -> bool {
        self.speed.is_some()
            && self.route.is_some()
            && self.cameras.iter().all(Option::is_some)
            && (!needs.bev || self.bev.is_some())
            && (!needs.ego || self.ego.is_some())
            && (!needs.expert || self.expert.is_some())
    }
}

/// Which ground truth completes an observation.
#[derive(Debug, Clone, Copy, Default)]
struct Needs {
    bev: bool,
    ego: bool,
    expert: bool,
}

/// Assembles the observations of one vehicle.
#[derive(Debug)]
pub struct Assembler {
    cameras: Vec<SensorId>,
    needs: Needs,
    partial: Option<Partial>,
    ready: Option<Ready>,
    /// Events and episode messages for the next observation.
    pending: GroundTruth,
    /// The newest (episode, step) completed, to refuse late parts of it.
    last_completed: Option<(u64, u64)>,
    counts: AssemblyCounts,
}

impl Assembler {
    /// An assembler for a vehicle with the declared `sensors`.
    pub fn new(sensors: &[SensorSpec]) -> Self {
        let cameras = sensors
            .iter()
            .filter_map(|s| match s {
                SensorSpec::Camera { sensor, .. } => Some(sensor.clone()),
                SensorSpec::Speed | SensorSpec::Route => None,
            })
            .collect();
        Self {
            cameras,
            needs: Needs::default(),
            partial: None,
            ready: None,
            pending: GroundTruth::default(),
            last_completed: None,
            counts: AssemblyCounts::default(),
        }
    }

    /// Also waits for these kinds of ground truth in every observation
    /// (`Bev`, `Ego` and `Expert` are assembled; ground-truth objects are
    /// not part of an observation and are ignored).
    pub fn requiring(mut self, ground_truth: &[Privileged]) -> Self {
        self.needs = Needs {
            bev: ground_truth.contains(&Privileged::Bev),
            ego: ground_truth.contains(&Privileged::Ego),
            expert: ground_truth.contains(&Privileged::Expert),
        };
        self
    }

    /// Keeps an event for the vehicle's next observation.
    pub fn push_event(&mut self, event: Event) {
        if self.pending_len() >= MAX_PENDING_EVENTS {
            self.counts.dropped_events += 1;
        } else {
            self.pending.events.push(event);
        }
    }

    /// Keeps an episode start or end for the vehicle's next observation.
    pub fn push_episode(&mut self, episode: Episode) {
        if self.pending_len() >= MAX_PENDING_EVENTS {
            self.counts.dropped_events += 1;
        } else {
            self.pending.episodes.push(episode);
        }
    }

    fn pending_len(&self) -> usize {
        self.pending.events.len() + self.pending.episodes.len()
    }

    /// Adds one part that arrived at `now`. Returns true when it completed
    /// an observation (which is then available from [`Assembler::take_ready`]).
    pub fn push(&mut self, part: Part, now: Instant) -> bool {
        let (episode, step) = (part.header().episode, part.header().step);
        if self
            .last_completed
            .is_some_and(|done| (episode, step) <= done)
        {
            self.counts.stale_parts += 1;
            return false;
        }
        let camera_index = match &part {
            Part::Camera(frame) => match self.cameras.iter().position(|c| *c == frame.sensor) {
                Some(i) => Some(i),
                None => {
                    self.counts.unknown_sensor += 1;
                    return false;
                }
            },
            Part::Speed(_) | Part::Route(_) | Part::Bev(_) | Part::Ego(_) | Part::Expert(_) => None,
        };
        let partial = match &mut self.partial {
            Some(p) if (p.episode, p.step) == (episode, step) => p,
            Some(p) if (p.episode, p.step) > (episode, step) => {
                self.counts.stale_parts += 1;
                return false;
            }
            slot => {
                if slot.is_some() {
                    self.counts.evicted_incomplete += 1;
                }
                slot.insert(Partial {
                    episode,
                    step,
                    first_part_at: now,
                    cameras: vec![None; self.cameras.len()],
                    speed: None,
                    route: None,
                    bev: None,
                    ego: None,
                    expert: None,
                })
            }
        };
        match part {
            Part::Camera(frame) => {
                if let Some(i) = camera_index {
                    partial.cameras[i] = Some(frame);
                }
            }
            Part::Speed(speed) => partial.speed = Some(speed),
            Part::Route(route) => partial.route = Some(route),
            Part::Bev(bev) => partial.bev = Some(bev),
            Part::Ego(ego) => partial.ego = Some(ego),
            Part::Expert(label) => partial.expert = Some(label),
        }
        if !partial.is_complete(self.needs) {
            return false;
        }
        let Some(Partial {
            first_part_at,
            cameras,
            speed: Some(speed),
            route: Some(route),
            bev,
            ego,
            expert,
            ..
        }) = self.partial.take()
        else {
            return false;
        };
        let mut ground_truth = std::mem::take(&mut self.pending);
        ground_truth.bev = bev;
        ground_truth.ego = ego;
        ground_truth.expert = expert;
        if let Some(old) = self.ready.take() {
            self.counts.superseded += 1;
            // Its events are not lost with it: they come first.
            let mut old = old.observation.ground_truth;
            old.events.append(&mut ground_truth.events);
            old.episodes.append(&mut ground_truth.episodes);
            ground_truth.events = old.events;
            ground_truth.episodes = old.episodes;
        }
        let observation = Observation {
            header: speed.header.clone(),
            cameras: cameras.into_iter().flatten().collect(),
            speed,
            route,
            ground_truth,
        };
        self.ready = Some(Ready {
            observation,
            first_part_at,
            completed_at: now,
        });
        self.last_completed = Some((episode, step));
        self.counts.completed += 1;
        true
    }

    /// The complete observation waiting to be served, if any.
    pub fn take_ready(&mut self) -> Option<Ready> {
        self.ready.take()
    }

    /// Whether a complete observation is waiting.
    pub fn has_ready(&self) -> bool {
        self.ready.is_some()
    }

    /// Whether an observation has some of its parts and waits for the rest.
    pub fn is_assembling(&self) -> bool {
        self.partial.is_some()
    }

    /// The counters so far.
    pub fn counts(&self) -> AssemblyCounts {
        self.counts
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use detrive_protocol::{
        Encoding, ImageFormat, Intrinsics, NavCommand, Pixels, Pose3, VehicleId, WorldId,
    };

    use super::*;

    fn header(episode: u64, step: u64) -> Header {
        Header {
            world: WorldId::new("w").unwrap(),
            vehicle: VehicleId::new("v").unwrap(),
            episode,
            step,
            sim_time_s: step as f64 * 0.05,
            wall_time_ns: 0,
        }
    }

    pub(crate) fn sensors() -> Vec<SensorSpec> {
        vec![
            SensorSpec::Camera {
                sensor: SensorId::new("front").unwrap(),
                format: ImageFormat::packed(2, 1, Encoding::Mono8),
                intrinsics: Intrinsics::from_hfov(2, 1, 1.0),
                ego_from_camera: Pose3::IDENTITY,
            },
            SensorSpec::Speed,
            SensorSpec::Route,
        ]
    }

    pub(crate) fn camera(episode: u64, step: u64, name: &str) -> Part {
        Part::Camera(CameraFrame {
            header: header(episode, step),
            sensor: SensorId::new(name).unwrap(),
            format: ImageFormat::packed(2, 1, Encoding::Mono8),
            intrinsics: Intrinsics::from_hfov(2, 1, 1.0),
            ego_from_camera: Pose3::IDENTITY,
            data: Pixels::from(vec![step as u8, 0]),
        })
    }

    pub(crate) fn speed(episode: u64, step: u64) -> Part {
        Part::Speed(Speed {
            header: header(episode, step),
            speed_mps: step as f32,
        })
    }

    pub(crate) fn route(episode: u64, step: u64) -> Part {
        Part::Route(Route {
            header: header(episode, step),
            command: NavCommand::FollowLane,
            target_in_ego_m: [10.0, 0.0],
            gnss: None,
        })
    }

    #[test]
    fn completes_in_any_order() {
        let mut a = Assembler::new(&sensors());
        let now = Instant::now();
        assert!(!a.push(route(0, 5), now));
        assert!(!a.push(camera(0, 5, "front"), now));
        assert!(a.push(speed(0, 5), now));
        let ready = a.take_ready().unwrap();
        assert_eq!(ready.observation.header.step, 5);
        assert_eq!(ready.observation.cameras[0].data[..], [5, 0]);
        assert_eq!(a.counts().completed, 1);
    }

    #[test]
    fn a_newer_step_evicts_an_incomplete_one() {
        let mut a = Assembler::new(&sensors());
        let now = Instant::now();
        a.push(camera(0, 5, "front"), now);
        a.push(speed(0, 6), now);
        assert_eq!(a.counts().evicted_incomplete, 1);
        // The late route of step 5 is stale now.
        assert!(!a.push(route(0, 5), now));
        assert_eq!(a.counts().stale_parts, 1);
        a.push(camera(0, 6, "front"), now);
        assert!(a.push(route(0, 6), now));
        assert_eq!(a.take_ready().unwrap().observation.header.step, 6);
    }

    #[test]
    fn latest_wins_when_not_served() {
        let mut a = Assembler::new(&sensors());
        let now = Instant::now();
        for step in [1, 2] {
            a.push(camera(0, step, "front"), now);
            a.push(speed(0, step), now);
            a.push(route(0, step), now);
        }
        assert_eq!(a.counts().superseded, 1);
        assert_eq!(a.take_ready().unwrap().observation.header.step, 2);
        assert!(a.take_ready().is_none());
        // A repeat of a completed step is stale.
        assert!(!a.push(speed(0, 2), now));
        assert_eq!(a.counts().stale_parts, 1);
    }

    #[test]
    fn a_new_episode_restarts_the_steps() {
        let mut a = Assembler::new(&sensors());
        let now = Instant::now();
        for part in [camera(0, 900, "front"), speed(0, 900), route(0, 900)] {
            a.push(part, now);
        }
        a.take_ready();
        for part in [camera(1, 0, "front"), speed(1, 0), route(1, 0)] {
            a.push(part, now);
        }
        assert_eq!(a.take_ready().unwrap().observation.header.episode, 1);
    }

    fn ego(episode: u64, step: u64) -> Part {
        Part::Ego(EgoState {
            header: header(episode, step),
            world_from_ego: Pose3::IDENTITY,
            velocity_in_ego_mps: [step as f32, 0.0, 0.0],
            acceleration_in_ego_mps2: [0.0; 3],
            yaw_rate_rps: 0.0,
            applied: detrive_protocol::Controls {
                steer: 0.0,
                throttle: 0.0,
                brake: 0.0,
            },
        })
    }

    fn event(episode: u64, step: u64, completed_m: f32) -> Event {
        Event {
            header: header(episode, step),
            kind: detrive_protocol::EventKind::RouteProgress {
                completed_m,
                total_m: 100.0,
            },
        }
    }

    #[test]
    fn ground_truth_completes_the_observation_and_events_come_with_the_next() {
        let mut a = Assembler::new(&sensors()).requiring(&[Privileged::Ego]);
        let now = Instant::now();
        for part in [camera(0, 1, "front"), speed(0, 1), route(0, 1)] {
            assert!(!a.push(part, now), "complete without its ego state");
        }
        assert!(a.push(ego(0, 1), now));
        let first = a.take_ready().unwrap().observation;
        assert_eq!(first.ground_truth.ego.unwrap().velocity_in_ego_mps[0], 1.0);
        assert!(first.ground_truth.events.is_empty());
        // What happened during step 1 arrives before the parts of step 2.
        a.push_event(event(0, 1, 3.0));
        for part in [camera(0, 2, "front"), speed(0, 2), route(0, 2), ego(0, 2)] {
            a.push(part, now);
        }
        let second = a.take_ready().unwrap().observation;
        assert_eq!(second.ground_truth.events, vec![event(0, 1, 3.0)]);
    }

    fn expert(episode: u64, step: u64, steer: f32) -> Part {
        Part::Expert(ExpertLabel {
            header: header(episode, step),
            expert: "autopilot".to_owned(),
            controls: detrive_protocol::Controls {
                steer,
                throttle: 0.5,
                brake: 0.0,
            },
            waypoints_in_ego_m: Vec::new(),
            waypoint_spacing_s: 0.5,
            target_speed_mps: 6.0,
        })
    }

    #[test]
    fn an_expert_label_completes_the_observation_that_asks_for_it() {
        let mut a = Assembler::new(&sensors()).requiring(&[Privileged::Ego, Privileged::Expert]);
        let now = Instant::now();
        for part in [camera(0, 1, "front"), speed(0, 1), route(0, 1), ego(0, 1)] {
            assert!(!a.push(part, now), "complete without its expert label");
        }
        // A label of another step is not this step's.
        assert!(!a.push(expert(0, 0, 0.9), now));
        assert!(a.push(expert(0, 1, -0.25), now));
        let got = a.take_ready().unwrap().observation.ground_truth;
        assert_eq!(got.expert.unwrap().controls.steer, -0.25);
        assert_eq!(a.counts().stale_parts, 1);
    }

    #[test]
    fn a_superseded_observation_hands_its_events_on() {
        let mut a = Assembler::new(&sensors());
        let now = Instant::now();
        for step in [1, 2] {
            a.push_event(event(0, step, step as f32));
            for part in [camera(0, step, "front"), speed(0, step), route(0, step)] {
                a.push(part, now);
            }
        }
        let ready = a.take_ready().unwrap().observation;
        assert_eq!(
            ready.ground_truth.events,
            vec![event(0, 1, 1.0), event(0, 2, 2.0)]
        );
    }

    #[test]
    fn pending_events_are_bounded() {
        let mut a = Assembler::new(&sensors());
        for i in 0..MAX_PENDING_EVENTS + 3 {
            a.push_event(event(0, i as u64, 0.0));
        }
        assert_eq!(a.counts().dropped_events, 3);
    }

    #[test]
    fn undeclared_cameras_are_counted_not_used() {
        let mut a = Assembler::new(&sensors());
        assert!(!a.push(camera(0, 1, "rear"), Instant::now()));
        assert_eq!(a.counts().unknown_sensor, 1);
    }
}
