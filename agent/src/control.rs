//! Waypoints to vehicle controls: the lateral and longitudinal PID
//! controllers of the reference implementation (TransFuser's AIM, which
//! Detrive reuses), as pure structs with no tch and no Zenoh.
//!
//! Frames: the controllers work in the reference's waypoint frame, x to the
//! right and y *backwards* (forward is negative y), as the model predicts
//! them. [`reference_from_ego`] converts from the protocol's ego frame
//! (x forward, y left).

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

/// Gains and window length of one PID controller.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PidConfig {
    /// Proportional gain.
    pub kp: f64,
    /// Integral gain (on the mean of the window).
    pub ki: f64,
    /// Derivative gain (on the last difference).
    pub kd: f64,
    /// Length of the error window.
    pub n: usize,
}

/// The waypoint-to-control mapping.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlConfig {
    /// Lateral controller (steer from the aim angle).
    pub turn: PidConfig,
    /// Longitudinal controller (throttle from the speed error).
    pub speed: PidConfig,
    /// Throttle is clipped to [0, max_throttle].
    pub max_throttle: f64,
    /// Brake when the desired speed is below this, m/s.
    pub brake_speed: f64,
    /// Brake when speed / desired speed is above this.
    pub brake_ratio: f64,
    /// The speed error fed to the longitudinal controller is clipped to [0, clip_delta], m/s.
    pub clip_delta: f64,
}

impl ControlConfig {
    /// The paper's values: lateral Kp 1.25 Ki 0.75 Kd 0.3 n 30, longitudinal
    /// Kp 5.0 Ki 0.5 Kd 1.0 n 40, max throttle 0.75.
    pub const PAPER: Self = Self {
        turn: PidConfig {
            kp: 1.25,
            ki: 0.75,
            kd: 0.3,
            n: 30,
        },
        speed: PidConfig {
            kp: 5.0,
            ki: 0.5,
            kd: 1.0,
            n: 40,
        },
        max_throttle: 0.75,
        brake_speed: 0.4,
        brake_ratio: 1.1,
        clip_delta: 0.25,
    };

    /// The released code's values: as the paper, but a lateral window of 40.
    pub const RELEASED: Self = Self {
        turn: PidConfig {
            n: 40,
            ..Self::PAPER.turn
        },
        ..Self::PAPER
    };
}

/// One PID controller over a window of the last `n` errors, pre-filled with zeros.
#[derive(Debug, Clone)]
pub struct Pid {
    config: PidConfig,
    window: VecDeque<f64>,
}

impl Pid {
    /// A controller with an all-zero window.
    pub fn new(config: PidConfig) -> Self {
        Self {
            config,
            window: std::iter::repeat_n(0.0, config.n).collect(),
        }
    }

    /// Feeds one error and returns the control value.
    pub fn step(&mut self, error: f64) -> f64 {
        if self.config.n > 0 && self.window.len() == self.config.n {
            self.window.pop_front();
        }
        self.window.push_back(error);
        let (integral, derivative) = match self.window.len() {
            0 | 1 => (0.0, 0.0),
            len => (
                self.window.iter().sum::<f64>() / len as f64,
                self.window[len - 1] - self.window[len - 2],
            ),
        };
        self.config.kp * error + self.config.ki * integral + self.config.kd * derivative
    }

    /// Empties the window (back to zeros), for a new episode.
    pub fn reset(&mut self) {
        *self = Self::new(self.config);
    }
}

/// What the controller computed for one step, with its intermediates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlOutput {
    /// Steer in [-1, 1], positive to the right.
    pub steer: f64,
    /// Throttle in [0, max_throttle].
    pub throttle: f64,
    /// Whether the brake rule fired.
    pub brake: bool,
    /// The aim point (x right, y forward), metres: the middle of the first two waypoints.
    pub aim: [f64; 2],
    /// The aim angle from straight ahead, in units of 90 degrees (positive right).
    pub angle: f64,
    /// Desired speed: twice the distance between the first two waypoints, m/s.
    pub desired_speed: f64,
    /// The clipped speed error fed to the longitudinal controller, m/s.
    pub delta: f64,
}

/// Why waypoints cannot be turned into controls.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ControlError {
    /// Fewer than two waypoints.
    #[error("need at least 2 waypoints, got {0}")]
    TooFewWaypoints(usize),
    /// A waypoint or the speed is NaN or infinite.
    #[error("{0} is not finite")]
    NotFinite(&'static str),
}

/// The lateral and longitudinal controllers of one vehicle.
#[derive(Debug, Clone)]
pub struct Controller {
    config: ControlConfig,
    turn: Pid,
    speed: Pid,
}

impl Controller {
    /// A controller with empty windows.
    pub fn new(config: ControlConfig) -> Self {
        Self {
            config,
            turn: Pid::new(config.turn),
            speed: Pid::new(config.speed),
        }
    }

    /// Clears both windows, for a new episode.
    pub fn reset(&mut self) {
        self.turn.reset();
        self.speed.reset();
    }

    /// Controls for waypoints in the reference frame (x right, y backwards)
    /// at `speed_mps`, exactly as the reference `control_pid`.
    pub fn step(
        &mut self,
        waypoints: &[[f32; 2]],
        speed_mps: f64,
    ) -> Result<ControlOutput, ControlError> {
        let [w0, w1] = match waypoints {
            [w0, w1, ..] => [*w0, *w1].map(|[x, y]| [f64::from(x), -f64::from(y)]),
            _ => return Err(ControlError::TooFewWaypoints(waypoints.len())),
        };
        if !w0.iter().chain(&w1).all(|v| v.is_finite()) {
            return Err(ControlError::NotFinite("a waypoint"));
        }
        if !speed_mps.is_finite() {
            return Err(ControlError::NotFinite("the speed"));
        }
        let aim = [(w0[0] + w1[0]) / 2.0, (w0[1] + w1[1]) / 2.0];
        let angle = (std::f64::consts::FRAC_PI_2 - aim[1].atan2(aim[0])).to_degrees() / 90.0;
        let steer = self.turn.step(angle).clamp(-1.0, 1.0);

        let desired_speed = (w0[0] - w1[0]).hypot(w0[1] - w1[1]) * 2.0;
        let brake = desired_speed < self.config.brake_speed
            || speed_mps / desired_speed > self.config.brake_ratio;
        let delta = (desired_speed - speed_mps).clamp(0.0, self.config.clip_delta);
        let throttle = self.speed.step(delta).clamp(0.0, self.config.max_throttle);
        Ok(ControlOutput {
            steer,
            throttle: if brake { 0.0 } else { throttle },
            brake,
            aim,
            angle,
            desired_speed,
            delta,
        })
    }
}

/// A waypoint of the protocol's ego frame (x forward, y left) in the
/// reference frame (x right, y backwards).
pub fn reference_from_ego([forward, left]: [f32; 2]) -> [f32; 2] {
    [-left, -forward]
}

/// A waypoint of the reference frame (x right, y backwards) in the
/// protocol's ego frame (x forward, y left).
pub fn ego_from_reference([right, back]: [f32; 2]) -> [f32; 2] {
    [-back, -right]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_round_trip() {
        let ego = [7.5, -1.25];
        assert_eq!(ego_from_reference(reference_from_ego(ego)), ego);
        // Straight ahead in the ego frame is negative y in the reference frame.
        assert_eq!(reference_from_ego([4.0, 0.0]), [-0.0, -4.0]);
    }

    #[test]
    fn a_target_to_the_right_steers_right() {
        let mut c = Controller::new(ControlConfig::PAPER);
        let right = [
            reference_from_ego([2.0, -1.0]),
            reference_from_ego([4.0, -2.0]),
        ];
        assert!(c.step(&right, 2.0).unwrap().steer > 0.0);
    }

    #[test]
    fn bad_input_is_an_error() {
        let mut c = Controller::new(ControlConfig::PAPER);
        assert_eq!(
            c.step(&[[0.0, -1.0]], 1.0),
            Err(ControlError::TooFewWaypoints(1))
        );
        assert!(c.step(&[[f32::NAN, -1.0], [0.0, -2.0]], 1.0).is_err());
        assert!(c.step(&[[0.0, -1.0], [0.0, -2.0]], f64::NAN).is_err());
    }

    #[test]
    fn the_released_preset_differs_only_in_the_lateral_window() {
        assert_eq!(ControlConfig::RELEASED.turn.n, 40);
        assert_eq!(ControlConfig::PAPER.turn.n, 30);
        assert_eq!(ControlConfig::RELEASED.speed, ControlConfig::PAPER.speed);
    }
}
