//! Per-vehicle assembly of one [`Observation`] per (episode, step) from the
//! separate sensor messages. Pure state, no Zenoh: the runtime feeds it.
//!
//! Bounded by construction: one partial observation and one ready
//! observation per vehicle. A part of a newer step evicts an incomplete
//! older observation (counted); a complete observation that was not served
//! before the next one completed is superseded (counted: latest wins).

use std::time::Instant;

use detrive_protocol::{CameraFrame, Header, Route, SensorId, SensorSpec, Speed};

use crate::policy::Observation;

/// One sensor message, decoded.
#[derive(Debug, Clone)]
pub enum Part {
    /// A camera frame.
    Camera(CameraFrame<'static>),
    /// The speed.
    Speed(Speed),
    /// The route.
    Route(Route),
}

impl Part {
    /// The header of the sensor message.
    pub fn header(&self) -> &Header {
        match self {
            Self::Camera(m) => &m.header,
            Self::Speed(m) => &m.header,
            Self::Route(m) => &m.header,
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
}

impl Partial {
    fn is_complete(&self) -> bool {
        self.speed.is_some() && self.route.is_some() && self.cameras.iter().all(Option::is_some)
    }
}

/// Assembles the observations of one vehicle.
#[derive(Debug)]
pub struct Assembler {
    cameras: Vec<SensorId>,
    partial: Option<Partial>,
    ready: Option<Ready>,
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
            partial: None,
            ready: None,
            last_completed: None,
            counts: AssemblyCounts::default(),
        }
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
            Part::Speed(_) | Part::Route(_) => None,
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
        }
        if !partial.is_complete() {
            return false;
        }
        let Some(Partial {
            first_part_at,
            cameras,
            speed: Some(speed),
            route: Some(route),
            ..
        }) = self.partial.take()
        else {
            return false;
        };
        let observation = Observation {
            header: speed.header.clone(),
            cameras: cameras.into_iter().flatten().collect(),
            speed,
            route,
        };
        if self.ready.is_some() {
            self.counts.superseded += 1;
        }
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

    /// The counters so far.
    pub fn counts(&self) -> AssemblyCounts {
        self.counts
    }
}

#[cfg(test)]
mod tests {
    use std::borrow::Cow;

    use detrive_protocol::{
        Encoding, ImageFormat, Intrinsics, NavCommand, Pose3, VehicleId, WorldId,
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

    fn sensors() -> Vec<SensorSpec> {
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

    fn camera(episode: u64, step: u64, name: &str) -> Part {
        Part::Camera(CameraFrame {
            header: header(episode, step),
            sensor: SensorId::new(name).unwrap(),
            format: ImageFormat::packed(2, 1, Encoding::Mono8),
            intrinsics: Intrinsics::from_hfov(2, 1, 1.0),
            ego_from_camera: Pose3::IDENTITY,
            data: Cow::Owned(vec![step as u8, 0]),
        })
    }

    fn speed(episode: u64, step: u64) -> Part {
        Part::Speed(Speed {
            header: header(episode, step),
            speed_mps: step as f32,
        })
    }

    fn route(episode: u64, step: u64) -> Part {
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

    #[test]
    fn undeclared_cameras_are_counted_not_used() {
        let mut a = Assembler::new(&sensors());
        assert!(!a.push(camera(0, 1, "rear"), Instant::now()));
        assert_eq!(a.counts().unknown_sensor, 1);
    }
}
