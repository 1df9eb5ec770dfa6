//! What the RL expert reads from one observation's ground truth: the
//! network's inputs (the bird's-eye view at the network's size, the ego
//! state vector) and the reward's inputs (lateral and heading error against
//! the route, the nearest hazard on it, whether and why the episode ended).
//!
//! Everything comes from the bird's-eye view, the ego state and the events
//! the simulator publishes, so that any adapter that renders Roach's
//! channels can train the expert. The route's geometry is read from the
//! view's `route` plane (the route ahead drawn as a band 2.4 m wide, centred
//! on the lane, starting at the ego's projection): its centre line near the
//! ego gives the lateral error, and 0 and 4 m ahead the heading error. A
//! hazard is a vehicle, a pedestrian or a red stop line on that band ahead.

use detrive_protocol::{
    BirdsEyeView, EgoState, EndReason, Episode, EpisodePhase, Event, EventKind,
};

use detrive_bridge::Observation;
use tch::Tensor;

use super::reward::{StepState, Termination};

/// The channel names the expert reads, in the order the network sees them
/// (the adapters' `detrive_sim.bev.BEV_CHANNELS`).
pub const CHANNELS: [&str; 12] = [
    "road",
    "route",
    "lane_markings",
    "vehicles_t0",
    "vehicles_t1",
    "vehicles_t2",
    "vehicles_t3",
    "pedestrians_t0",
    "pedestrians_t1",
    "pedestrians_t2",
    "pedestrians_t3",
    "traffic_lights",
];

// Indices into CHANNELS of the planes the reward reads.
const ROUTE: usize = 1;
const VEHICLES_NOW: usize = 3;
const PEDESTRIANS_NOW: usize = 7;
const LIGHTS: usize = 11;

/// Half the width of the adapters' route band, m.
pub const ROUTE_HALF_WIDTH_M: f32 = 1.2;
/// A stop line at or above this intensity is red (red 255, yellow 170, green 80).
const RED: u8 = 250;
/// Hazards nearer than this along the ego's axis are beside or behind its
/// centre, not ahead (half a car's length).
const AHEAD_FROM_M: f32 = 1.0;

/// Why a bird's-eye view cannot be read.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ObserveError {
    /// A channel the expert needs is not in the view.
    #[error("the bird's-eye view has no {0:?} channel (it has {1:?})")]
    MissingChannel(&'static str, Vec<String>),
    /// The view's size is not a whole multiple of the network's.
    #[error("a {got} x {got} bird's-eye view cannot be pooled to the network's {want} x {want}")]
    Size {
        /// The view's side.
        got: u32,
        /// The network's side.
        want: u32,
    },
    /// The view is not square, or its bytes do not match its shape.
    #[error("bird's-eye view of {width} x {height} x {planes} with {bytes} bytes")]
    Shape {
        /// Width.
        width: u32,
        /// Height.
        height: u32,
        /// Planes.
        planes: usize,
        /// Bytes.
        bytes: usize,
    },
}

/// A bird's-eye view with its planes found by name.
#[derive(Debug)]
pub struct Bev<'a> {
    view: &'a BirdsEyeView<'a>,
    planes: [usize; 12],
    side: usize,
}

impl<'a> Bev<'a> {
    /// Checks the view's shape and finds the expert's channels in it.
    pub fn new(view: &'a BirdsEyeView<'a>) -> Result<Self, ObserveError> {
        let (w, h) = (view.width as usize, view.height as usize);
        if w != h || view.data.len() != w * h * view.channels.len() {
            return Err(ObserveError::Shape {
                width: view.width,
                height: view.height,
                planes: view.channels.len(),
                bytes: view.data.len(),
            });
        }
        let mut planes = [0; 12];
        for (slot, name) in planes.iter_mut().zip(CHANNELS) {
            *slot = view
                .channels
                .iter()
                .position(|c| c == name)
                .ok_or_else(|| ObserveError::MissingChannel(name, view.channels.clone()))?;
        }
        Ok(Self {
            view,
            planes,
            side: w,
        })
    }

    fn plane(&self, index: usize) -> &[u8] {
        let n = self.side * self.side;
        &self.view.data[index * n..(index + 1) * n]
    }

    /// The plane of `CHANNELS[channel]`.
    fn channel(&self, channel: usize) -> &[u8] {
        self.plane(self.planes[channel])
    }

    /// Appends the network's input, the 12 planes in [`CHANNELS`] order at
    /// `size` x `size`: each output pixel is the maximum of its block, so a
    /// thin line or a pedestrian never vanishes.
    pub fn append_input(&self, size: u32, out: &mut Vec<u8>) -> Result<(), ObserveError> {
        let side = self.side as u32;
        if size == 0 || !side.is_multiple_of(size) {
            return Err(ObserveError::Size {
                got: side,
                want: size,
            });
        }
        let f = (side / size) as usize;
        let size = size as usize;
        for &p in &self.planes {
            let plane = self.plane(p);
            for r in 0..size {
                for c in 0..size {
                    let mut m = 0u8;
                    for dr in 0..f {
                        let row = &plane[(r * f + dr) * self.side + c * f..][..f];
                        m = m.max(row.iter().copied().max().unwrap_or(0));
                    }
                    out.push(m);
                }
            }
        }
        Ok(())
    }

    /// Ego-frame (forward, left) of a pixel's centre, m.
    fn ego_frame(&self, row: usize, col: usize) -> (f32, f32) {
        let [ego_col, ego_row] = self.view.ego_px;
        let ppm = self.view.pixels_per_m;
        (
            (ego_row - row as f32 - 0.5) / ppm,
            (ego_col - col as f32 - 0.5) / ppm,
        )
    }

    /// The ego's lateral error (m, left positive) and heading error (rad)
    /// against the route band; `None` when no route is in view.
    pub fn route_errors(&self) -> Option<(f32, f32)> {
        let route = self.channel(ROUTE);
        // Centre of the band in two strips across the ego's axis.
        let (mut near, mut far) = ((0.0f32, 0u32), (0.0f32, 0u32));
        let mut nearest = f32::INFINITY;
        for (i, &v) in route.iter().enumerate() {
            if v == 0 {
                continue;
            }
            let (fwd, left) = self.ego_frame(i / self.side, i % self.side);
            if fwd.abs() <= 0.5 {
                near.0 += left;
                near.1 += 1;
            } else if (fwd - 4.0).abs() <= 0.5 {
                far.0 += left;
                far.1 += 1;
            }
            nearest = nearest.min(fwd.hypot(left));
        }
        if !nearest.is_finite() {
            return None;
        }
        if near.1 == 0 {
            // The band is not beside the ego: it is at least this far off.
            return Some((nearest + ROUTE_HALF_WIDTH_M, 0.0));
        }
        let lateral = near.0 / near.1 as f32;
        let heading = if far.1 == 0 {
            0.0
        } else {
            (far.0 / far.1 as f32 - lateral).atan2(4.0)
        };
        Some((lateral, heading))
    }

    /// Distance (m) to the nearest vehicle, pedestrian or red stop line on
    /// the route band ahead of the ego; `None` when there is none.
    pub fn hazard_m(&self) -> Option<f32> {
        self.hazards().0
    }

    /// [`Self::hazard_m`] and the distance (m) to the nearest red stop line
    /// alone, from one pass over the view.
    pub fn hazards(&self) -> (Option<f32>, Option<f32>) {
        let route = self.channel(ROUTE);
        let vehicles = self.channel(VEHICLES_NOW);
        let people = self.channel(PEDESTRIANS_NOW);
        let lights = self.channel(LIGHTS);
        let nearer = |n: Option<f32>, d: f32| Some(n.map_or(d, |n: f32| n.min(d)));
        let (mut nearest, mut red_line) = (None, None);
        for i in 0..route.len() {
            let red = lights[i] >= RED;
            if route[i] == 0 || (vehicles[i] == 0 && people[i] == 0 && !red) {
                continue;
            }
            let (fwd, left) = self.ego_frame(i / self.side, i % self.side);
            if fwd < AHEAD_FROM_M {
                continue;
            }
            let d = fwd.hypot(left);
            nearest = nearer(nearest, d);
            if red {
                red_line = nearer(red_line, d);
            }
        }
        (nearest, red_line)
    }
}

/// Length of the ego state vector.
pub const STATE_DIM: usize = 6;

/// The network's ego state: velocity forward and left over `v_max`, the
/// controls applied in the previous step (steer, throttle, brake), and the
/// yaw rate (rad/s).
pub fn state_vector(ego: &EgoState, v_max: f32) -> [f32; STATE_DIM] {
    let [vx, vy, _] = ego.velocity_in_ego_mps;
    let a = &ego.applied;
    [
        vx / v_max,
        vy / v_max,
        a.steer,
        a.throttle,
        a.brake,
        ego.yaw_rate_rps,
    ]
}

/// How the step that led to an observation ended its trajectory, as far as
/// learning cares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// It goes on.
    Continues,
    /// The trajectory ends here (the value after it is 0).
    Terminated(Termination),
    /// Cut short by something outside the task (a stopped simulator, a step
    /// limit): the value after it is not 0, and the step is not learnt from.
    Truncated,
}

/// The outcome of a step from the events and episode messages that came
/// with the next observation. A collision or a red light ends the
/// trajectory as in Roach, although the leaderboard episode drives on (the
/// learner starts a new trajectory from the next step).
pub fn outcome(events: &[Event], episodes: &[Episode]) -> Outcome {
    let mut out = Outcome::Continues;
    for e in episodes {
        if let EpisodePhase::End { reason, .. } = &e.phase {
            out = match reason {
                EndReason::RouteCompleted => Outcome::Terminated(Termination::Completed),
                EndReason::AgentBlocked => Outcome::Terminated(Termination::Blocked),
                EndReason::RouteDeviation => Outcome::Terminated(Termination::Deviation),
                EndReason::RouteTimeout => Outcome::Terminated(Termination::Other),
                EndReason::Aborted | EndReason::SimulatorShutdown => Outcome::Truncated,
            };
        }
    }
    if events
        .iter()
        .any(|e| matches!(e.kind, EventKind::RedLight { .. }))
    {
        out = Outcome::Terminated(Termination::RedLight);
    }
    if events
        .iter()
        .any(|e| matches!(e.kind, EventKind::Collision { .. }))
    {
        out = Outcome::Terminated(Termination::Collision);
    }
    out
}

/// One observation turned into the network's inputs and the reward's.
pub struct Prepared {
    /// The view at the network's size, [`CHANNELS`] order.
    pub bev: Vec<u8>,
    /// The ego state vector.
    pub state: [f32; STATE_DIM],
    /// The reward's inputs of this state (steering and termination unset).
    pub step: StepState,
    /// How the step that led here ended.
    pub outcome: Outcome,
}

/// Reads one observation; the error names what is missing.
pub fn prepare(obs: &Observation, bev_size: u32, v_max: f32) -> Result<Prepared, String> {
    let gt = &obs.ground_truth;
    let view = gt
        .bev
        .as_ref()
        .ok_or("no bird's-eye view (serve with ground truth bev)")?;
    let ego = gt
        .ego
        .as_ref()
        .ok_or("no ego state (serve with ground truth ego)")?;
    let bev = Bev::new(view).map_err(|e| e.to_string())?;
    let mut pixels = Vec::with_capacity(12 * (bev_size as usize).pow(2));
    bev.append_input(bev_size, &mut pixels)
        .map_err(|e| e.to_string())?;
    let (lateral_m, heading_rad) = bev.route_errors().unwrap_or((5.0, 0.0));
    let (hazard_m, red_line_m) = bev.hazards();
    Ok(Prepared {
        bev: pixels,
        state: state_vector(ego, v_max),
        step: StepState {
            speed_mps: ego.velocity_in_ego_mps[0],
            hazard_m,
            red_line_m,
            lateral_m,
            heading_rad,
            ..StepState::default()
        },
        outcome: outcome(&gt.events, &gt.episodes),
    })
}

/// Stacks prepared observations into the network's inputs.
pub fn inputs(prepared: &[Prepared], bev_size: u32) -> (Tensor, Tensor) {
    let s = i64::from(bev_size);
    let n = prepared.len() as i64;
    let pixels: Vec<u8> = prepared
        .iter()
        .flat_map(|p| p.bev.iter().copied())
        .collect();
    let state: Vec<f32> = prepared.iter().flat_map(|p| p.state).collect();
    (
        Tensor::from_slice(&pixels).view([n, 12, s, s]),
        Tensor::from_slice(&state).view([n, STATE_DIM as i64]),
    )
}

#[cfg(test)]
mod tests {
    use detrive_protocol::{CollisionTarget, Header, Pixels, VehicleId, WorldId};

    use super::*;

    const SIDE: usize = 40;
    const PPM: f32 = 5.0;

    fn header() -> Header {
        Header {
            world: WorldId::new("w").unwrap(),
            vehicle: VehicleId::new("v").unwrap(),
            episode: 0,
            step: 3,
            sim_time_s: 0.15,
            wall_time_ns: 0,
        }
    }

    /// A view 8 m wide, ego at column 20, row 30 (2 m from the bottom).
    fn view(draw: impl Fn(&str, f32, f32) -> u8) -> BirdsEyeView<'static> {
        let mut data = Vec::new();
        let ego_px = [20.0, 30.0];
        for name in CHANNELS {
            for r in 0..SIDE {
                for c in 0..SIDE {
                    let fwd = (ego_px[1] - r as f32 - 0.5) / PPM;
                    let left = (ego_px[0] - c as f32 - 0.5) / PPM;
                    data.push(draw(name, fwd, left));
                }
            }
        }
        BirdsEyeView {
            header: header(),
            width: SIDE as u32,
            height: SIDE as u32,
            pixels_per_m: PPM,
            ego_px,
            channels: CHANNELS.iter().map(|c| c.to_string()).collect(),
            data: Pixels::from(data),
        }
    }

    /// A straight route band with its centre `offset` m to the left.
    fn band(name: &str, left: f32, offset: f32) -> bool {
        name == "route" && (left - offset).abs() <= ROUTE_HALF_WIDTH_M
    }

    #[test]
    fn route_errors_of_a_straight_and_a_slanted_band() {
        let v = view(|n, fwd, left| u8::from(band(n, left, 0.6) && fwd > -2.0) * 255);
        let (lateral, heading) = Bev::new(&v).unwrap().route_errors().unwrap();
        assert!((lateral - 0.6).abs() < 0.11, "{lateral}");
        assert!(heading.abs() < 1e-3, "{heading}");
        // A band whose centre drifts left 1 m per 4 m: heading atan(1/4).
        let v = view(|n, fwd, left| u8::from(band(n, left, fwd / 4.0)) * 255);
        let (lateral, heading) = Bev::new(&v).unwrap().route_errors().unwrap();
        assert!(lateral.abs() < 0.11, "{lateral}");
        assert!((heading - 0.25f32.atan()).abs() < 0.03, "{heading}");
        // A band 2.5 m to the right (the ego left its lane to the left).
        let v = view(|n, _, left| u8::from(band(n, left, -2.5)) * 255);
        let (lateral, _) = Bev::new(&v).unwrap().route_errors().unwrap();
        assert!((lateral + 2.5).abs() < 0.11, "{lateral}");
        // A band that starts 3 m ahead, nothing beside the ego: at least
        // that far plus the band's half width off.
        let v = view(|n, fwd, left| u8::from(band(n, left, 0.0) && fwd > 3.0) * 255);
        let (lateral, _) = Bev::new(&v).unwrap().route_errors().unwrap();
        assert!(
            (lateral - (3.0 + ROUTE_HALF_WIDTH_M)).abs() < 0.2,
            "{lateral}"
        );
        assert!(
            Bev::new(&view(|_, _, _| 0))
                .unwrap()
                .route_errors()
                .is_none()
        );
    }

    #[test]
    fn hazards_count_only_on_the_route_ahead() {
        let car_at = |ahead: f32, left: f32| {
            move |n: &str, fwd: f32, l: f32| {
                let on = match n {
                    "vehicles_t0" => (fwd - ahead).abs() < 1.0 && (l - left).abs() < 0.9,
                    _ => band(n, l, 0.0),
                };
                u8::from(on) * 255
            }
        };
        let d = Bev::new(&view(car_at(5.0, 0.0)))
            .unwrap()
            .hazard_m()
            .unwrap();
        assert!((d - 4.1).abs() < 0.15, "{d}");
        // Beside the route (another lane) or behind: no hazard.
        assert!(
            Bev::new(&view(car_at(5.0, 3.5)))
                .unwrap()
                .hazard_m()
                .is_none()
        );
        assert!(
            Bev::new(&view(car_at(-3.0, 0.0)))
                .unwrap()
                .hazard_m()
                .is_none()
        );
        // A red stop line is a hazard, a green one is not.
        let line = |value: u8| {
            move |n: &str, fwd: f32, l: f32| match n {
                "traffic_lights" => u8::from((fwd - 3.0).abs() < 0.3) * value,
                _ => u8::from(band(n, l, 0.0)) * 255,
            }
        };
        assert!(Bev::new(&view(line(255))).unwrap().hazard_m().is_some());
        assert!(Bev::new(&view(line(80))).unwrap().hazard_m().is_none());
        // The red line is told apart from a car; the nearer of both is the hazard.
        let (any, red) = Bev::new(&view(line(255))).unwrap().hazards();
        assert!(any.is_some() && any == red, "{any:?} {red:?}");
        let (any, red) = Bev::new(&view(car_at(5.0, 0.0))).unwrap().hazards();
        assert!(any.is_some() && red.is_none(), "{any:?} {red:?}");
        let both = |n: &str, fwd: f32, l: f32| match n {
            "traffic_lights" => u8::from((fwd - 5.0).abs() < 0.3) * 255,
            "vehicles_t0" => u8::from((fwd - 2.5).abs() < 0.5 && l.abs() < 0.9) * 255,
            _ => u8::from(band(n, l, 0.0)) * 255,
        };
        let (any, red) = Bev::new(&view(both)).unwrap().hazards();
        let (any, red) = (any.unwrap(), red.unwrap());
        assert!(
            (any - 2.1).abs() < 0.15 && (red - 4.8).abs() < 0.15,
            "{any} {red}"
        );
    }

    #[test]
    fn the_input_is_max_pooled_in_channel_order() {
        // One lit pixel in the pedestrians plane survives a 4x pooling.
        let v = view(|n, fwd, left| {
            u8::from(n == "pedestrians_t0" && (fwd - 1.3).abs() < 0.1 && (left - 0.1).abs() < 0.1)
                * 200
        });
        let mut out = Vec::new();
        Bev::new(&v).unwrap().append_input(10, &mut out).unwrap();
        assert_eq!(out.len(), 12 * 10 * 10);
        let plane = |i: usize| &out[i * 100..(i + 1) * 100];
        assert_eq!(plane(7).iter().filter(|&&x| x == 200).count(), 1);
        assert!(
            (0..12)
                .filter(|&i| i != 7)
                .all(|i| plane(i).iter().all(|&x| x == 0))
        );
        assert_eq!(
            Bev::new(&v).unwrap().append_input(16, &mut out),
            Err(ObserveError::Size { got: 40, want: 16 })
        );
    }

    #[test]
    fn the_reward_planes_are_the_named_channels() {
        assert_eq!(CHANNELS[ROUTE], "route");
        assert_eq!(CHANNELS[VEHICLES_NOW], "vehicles_t0");
        assert_eq!(CHANNELS[PEDESTRIANS_NOW], "pedestrians_t0");
        assert_eq!(CHANNELS[LIGHTS], "traffic_lights");
    }

    #[test]
    fn views_without_the_channels_or_with_bad_sizes_are_refused() {
        let mut v = view(|_, _, _| 0);
        v.channels[1] = "path".into();
        assert!(matches!(
            Bev::new(&v),
            Err(ObserveError::MissingChannel("route", _))
        ));
        let mut v = view(|_, _, _| 0);
        let mut planes = v.data.into_vec();
        planes.pop();
        v.data = planes.into();
        assert!(matches!(Bev::new(&v), Err(ObserveError::Shape { .. })));
    }

    #[test]
    fn outcomes_from_events_and_episode_ends() {
        let event = |kind| Event {
            header: header(),
            kind,
        };
        let end = |reason| Episode {
            header: header(),
            phase: EpisodePhase::End {
                reason,
                route_completion: 0.5,
            },
        };
        let progress = event(EventKind::RouteProgress {
            completed_m: 1.0,
            total_m: 2.0,
        });
        assert_eq!(
            outcome(std::slice::from_ref(&progress), &[]),
            Outcome::Continues
        );
        let hit = event(EventKind::Collision {
            target: CollisionTarget::Vehicle,
            other_id: Some(3),
            impulse_ns: 10.0,
        });
        assert_eq!(
            outcome(&[progress, hit.clone()], &[]),
            Outcome::Terminated(Termination::Collision)
        );
        let red = event(EventKind::RedLight { light_id: 1 });
        assert_eq!(
            outcome(&[red], &[end(EndReason::RouteCompleted)]),
            Outcome::Terminated(Termination::RedLight)
        );
        assert_eq!(
            outcome(&[], &[end(EndReason::RouteCompleted)]),
            Outcome::Terminated(Termination::Completed)
        );
        assert_eq!(
            outcome(&[], &[end(EndReason::AgentBlocked)]),
            Outcome::Terminated(Termination::Blocked)
        );
        assert_eq!(
            outcome(&[], &[end(EndReason::RouteDeviation)]),
            Outcome::Terminated(Termination::Deviation)
        );
        assert_eq!(
            outcome(&[], &[end(EndReason::RouteTimeout)]),
            Outcome::Terminated(Termination::Other)
        );
        assert_eq!(
            outcome(&[], &[end(EndReason::SimulatorShutdown)]),
            Outcome::Truncated
        );
    }
}
