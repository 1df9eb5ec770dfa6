//! Roach's reward (Zhang et al. 2021, section 3.2), from what a simulator
//! knows each step: the ego's speed, its lateral and heading error against
//! the route, the distance to the nearest hazard of each kind, the steering
//! it applied, and whether the episode ended and why.
//!
//! r = r_speed + r_position + r_action + r_terminal, where
//! * r_speed = 1 - |v - v_desired| / v_max: the desired speed is v_max
//!   with no hazard ahead and falls linearly to 0 as the nearest vehicle,
//!   pedestrian or red-light stop line comes from `slow_from_m` to
//!   `stop_at_m`; with `red_light_decel_mps2` above 0 it is also at most,
//!   before a red stop line, the speed from which braking at that
//!   deceleration stops at `stop_at_m` (this project's option: Roach's
//!   ramp is 5 m long at 6 m/s, and asks nothing of a car further out);
//! * r_position = -0.5 lateral error (m) - heading error (rad);
//! * r_action = -0.1 when the steering changed by more than 0.01;
//! * r_terminal = -1 at a termination, and minus the speed (m/s) too when
//!   it was a collision or a red light (faster is worse); 0 for reaching
//!   the end of the route.
//!
//! The hazard distances (`slow_from_m`, `stop_at_m`) are this project's
//! defaults, to be tuned with the expert's training; the terms' shapes and
//! weights are the paper's.

use serde::{Deserialize, Serialize};

/// Why an episode ended, as far as the reward cares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Termination {
    /// A collision with anything.
    Collision,
    /// Driving through a red light.
    RedLight,
    /// Standing still with nothing ahead for too long.
    Blocked,
    /// Leaving the route (further from it than the world allows).
    Deviation,
    /// Running out of time.
    Other,
    /// Reaching the end of the route: the episode ends without a penalty.
    Completed,
}

/// The reward's constants.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RewardConfig {
    /// Desired speed with nothing ahead, m/s (Roach: 6).
    pub v_max: f32,
    /// A hazard nearer than this starts to lower the desired speed, m.
    pub slow_from_m: f32,
    /// At this distance the desired speed is 0, m.
    pub stop_at_m: f32,
    /// Before a red stop line, the desired speed is also at most
    /// `sqrt(2 a (d - stop_at_m))`, the speed from which braking at `a`
    /// (this, m/s^2) stops at `stop_at_m`; 0: the linear ramp alone
    /// (Roach's shape).
    pub red_light_decel_mps2: f32,
}

impl Default for RewardConfig {
    fn default() -> Self {
        Self {
            v_max: 6.0,
            slow_from_m: 10.0,
            stop_at_m: 4.0,
            red_light_decel_mps2: 0.0,
        }
    }
}

/// One step's inputs.
#[derive(Debug, Clone, Copy, Default)]
pub struct StepState {
    /// Ego speed, m/s.
    pub speed_mps: f32,
    /// Distance to the nearest hazard ahead (vehicle, pedestrian or red
    /// stop line), m; `None` when there is none.
    pub hazard_m: Option<f32>,
    /// Distance to the nearest red stop line ahead, m (also counted in
    /// `hazard_m`); `None` when there is none.
    pub red_line_m: Option<f32>,
    /// Lateral distance from the route's centre line, m.
    pub lateral_m: f32,
    /// Angle between the ego's heading and the route's, rad.
    pub heading_rad: f32,
    /// The steering applied this step, [-1, 1].
    pub steer: f32,
    /// The steering of the step before.
    pub previous_steer: f32,
    /// Whether and why the episode ended at this step.
    pub terminated: Option<Termination>,
}

/// The reward and its terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reward {
    /// The speed term.
    pub speed: f32,
    /// The position term.
    pub position: f32,
    /// The steering-change term.
    pub action: f32,
    /// The terminal term.
    pub terminal: f32,
    /// Their sum.
    pub total: f32,
}

impl RewardConfig {
    /// The desired speed given the nearest hazard and the nearest red stop line.
    pub fn desired_speed(&self, hazard_m: Option<f32>, red_line_m: Option<f32>) -> f32 {
        let ramp = hazard_m.map_or(self.v_max, |d| {
            let span = (self.slow_from_m - self.stop_at_m).max(f32::EPSILON);
            self.v_max * ((d - self.stop_at_m) / span).clamp(0.0, 1.0)
        });
        match red_line_m {
            Some(d) if self.red_light_decel_mps2 > 0.0 => {
                let braking =
                    (2.0 * self.red_light_decel_mps2 * (d - self.stop_at_m).max(0.0)).sqrt();
                ramp.min(braking)
            }
            _ => ramp,
        }
    }

    /// The reward of one step.
    pub fn reward(&self, s: &StepState) -> Reward {
        let desired = self.desired_speed(s.hazard_m, s.red_line_m);
        let speed = 1.0 - (s.speed_mps - desired).abs() / self.v_max;
        let position = -0.5 * s.lateral_m.abs() - s.heading_rad.abs();
        let action = if (s.steer - s.previous_steer).abs() > 0.01 {
            -0.1
        } else {
            0.0
        };
        let terminal = match s.terminated {
            None | Some(Termination::Completed) => 0.0,
            Some(Termination::Deviation | Termination::Other | Termination::Blocked) => -1.0,
            Some(Termination::Collision | Termination::RedLight) => -1.0 - s.speed_mps.abs(),
        };
        Reward {
            speed,
            position,
            action,
            terminal,
            total: speed + position + action + terminal,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f32, b: f32) -> bool {
        (a - b).abs() < 1e-6
    }

    #[test]
    fn the_desired_speed_falls_linearly_towards_a_hazard() {
        let c = RewardConfig::default();
        assert!(close(c.desired_speed(None, None), 6.0));
        assert!(close(c.desired_speed(Some(30.0), None), 6.0));
        assert!(close(c.desired_speed(Some(7.0), None), 3.0)); // halfway from 10 m to 4 m
        assert!(close(c.desired_speed(Some(4.0), None), 0.0));
        assert!(close(c.desired_speed(Some(1.0), None), 0.0));
        // Without a braking deceleration, a red line is one more hazard.
        assert!(close(c.desired_speed(Some(30.0), Some(30.0)), 6.0));
    }

    #[test]
    fn a_braking_deceleration_slows_for_a_red_line_from_further_out() {
        let c = RewardConfig {
            red_light_decel_mps2: 1.0,
            ..RewardConfig::default()
        };
        // sqrt(2 * 1 * (d - 4)): 6 m/s (v_max) from 22 m, 4 m/s at 12 m, 2 at 6 m.
        assert!(close(c.desired_speed(Some(30.0), Some(30.0)), 6.0));
        assert!(close(c.desired_speed(Some(22.0), Some(22.0)), 6.0));
        assert!(close(c.desired_speed(Some(12.0), Some(12.0)), 4.0));
        assert!(close(c.desired_speed(Some(6.0), Some(6.0)), 2.0));
        // Nearer than 6 m the linear ramp is the lower: 5 m, 1 m/s.
        assert!(close(c.desired_speed(Some(5.0), Some(5.0)), 1.0));
        assert!(close(c.desired_speed(Some(3.0), Some(3.0)), 0.0));
        // A car 12 m ahead is no red line: the ramp alone.
        assert!(close(c.desired_speed(Some(12.0), None), 6.0));
        // A car nearer than the red line still counts.
        assert!(close(c.desired_speed(Some(7.0), Some(12.0)), 3.0));
        // Driving 6 m/s 12 m before the red line: 1 - 2/6.
        let r = c.reward(&StepState {
            speed_mps: 6.0,
            hazard_m: Some(12.0),
            red_line_m: Some(12.0),
            ..StepState::default()
        });
        assert!(close(r.speed, 1.0 - 2.0 / 6.0), "{r:?}");
    }

    #[test]
    fn the_constants_travel_in_the_checkpoint_and_default_when_absent() {
        let c = RewardConfig {
            red_light_decel_mps2: 1.5,
            ..RewardConfig::default()
        };
        let json = serde_json::to_string(&c).unwrap();
        assert_eq!(serde_json::from_str::<RewardConfig>(&json).unwrap(), c);
        assert_eq!(
            serde_json::from_str::<RewardConfig>("{}").unwrap(),
            RewardConfig::default()
        );
    }

    #[test]
    fn every_term_by_hand() {
        let c = RewardConfig::default();
        // Driving 6 m/s on the centre line, straight, nothing ahead: 1.
        let cruise = StepState {
            speed_mps: 6.0,
            ..StepState::default()
        };
        let r = c.reward(&cruise);
        assert!(close(r.total, 1.0) && close(r.speed, 1.0), "{r:?}");
        // 4 m/s with a car 7 m ahead (desired 3): 1 - 1/6; 0.4 m off the
        // centre, 0.1 rad off the heading: -0.2 - 0.1; steer 0.2 after 0.0: -0.1.
        let r = c.reward(&StepState {
            speed_mps: 4.0,
            hazard_m: Some(7.0),
            red_line_m: None,
            lateral_m: -0.4,
            heading_rad: 0.1,
            steer: 0.2,
            previous_steer: 0.0,
            terminated: None,
        });
        assert!(close(r.speed, 1.0 - 1.0 / 6.0), "{r:?}");
        assert!(close(r.position, -0.3), "{r:?}");
        assert!(close(r.action, -0.1), "{r:?}");
        assert!(close(r.total, 1.0 - 1.0 / 6.0 - 0.3 - 0.1), "{r:?}");
        // A steering change of 0.01 or less costs nothing.
        let steady = StepState {
            steer: 0.305,
            previous_steer: 0.3,
            ..cruise
        };
        assert!(close(c.reward(&steady).action, 0.0));
    }

    #[test]
    fn collisions_and_red_lights_cost_more_at_speed() {
        let c = RewardConfig::default();
        let at = |speed_mps, why| {
            c.reward(&StepState {
                speed_mps,
                terminated: Some(why),
                ..StepState::default()
            })
            .terminal
        };
        assert!(close(at(5.0, Termination::Collision), -6.0));
        assert!(close(at(2.0, Termination::RedLight), -3.0));
        assert!(close(at(5.0, Termination::Other), -1.0));
        assert!(close(at(5.0, Termination::Deviation), -1.0));
        assert!(close(at(0.0, Termination::Collision), -1.0));
    }
}
