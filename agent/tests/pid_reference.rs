//! The control mapping against the reference implementation: 60 sequential
//! calls of `control_pid` on one controller pair, every output and
//! intermediate within 1e-5 (tests/vectors/pid_control_reference.json,
//! copied from the reference data of the project).

#![allow(clippy::unwrap_used, clippy::expect_used)]

use detrive_agent::control::{ControlConfig, Controller, PidConfig};
use serde_json::Value;

#[test]
fn reproduces_all_60_reference_steps() {
    let text = include_str!("vectors/pid_control_reference.json");
    let reference: Value = serde_json::from_str(text).unwrap();
    let c = &reference["config"];
    let f = |k: &str| c[k].as_f64().unwrap();
    let config = ControlConfig {
        turn: PidConfig {
            kp: f("turn_KP"),
            ki: f("turn_KI"),
            kd: f("turn_KD"),
            n: c["turn_n"].as_u64().unwrap() as usize,
        },
        speed: PidConfig {
            kp: f("speed_KP"),
            ki: f("speed_KI"),
            kd: f("speed_KD"),
            n: c["speed_n"].as_u64().unwrap() as usize,
        },
        max_throttle: f("max_throttle"),
        brake_speed: f("brake_speed"),
        brake_ratio: f("brake_ratio"),
        clip_delta: f("clip_delta"),
    };
    assert_eq!(
        config,
        ControlConfig::RELEASED,
        "the reference runs the released preset"
    );
    let mut controller = Controller::new(config);
    let cases = reference["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 60);
    let close = |name: &str, t: u64, got: f64, want: f64| {
        assert!(
            (got - want).abs() <= 1e-5,
            "step {t}: {name} = {got}, reference {want}"
        );
    };
    for case in cases {
        let t = case["t"].as_u64().unwrap();
        let waypoints: Vec<[f32; 2]> = serde_json::from_value(case["waypoints"].clone()).unwrap();
        let out = controller
            .step(&waypoints, case["speed"].as_f64().unwrap())
            .unwrap();
        close("steer", t, out.steer, case["steer"].as_f64().unwrap());
        close(
            "throttle",
            t,
            out.throttle,
            case["throttle"].as_f64().unwrap(),
        );
        close("angle", t, out.angle, case["angle"].as_f64().unwrap());
        close(
            "desired_speed",
            t,
            out.desired_speed,
            case["desired_speed"].as_f64().unwrap(),
        );
        close("delta", t, out.delta, case["delta"].as_f64().unwrap());
        let aim: [f64; 2] = serde_json::from_value(case["aim"].clone()).unwrap();
        close("aim.x", t, out.aim[0], aim[0]);
        close("aim.y", t, out.aim[1], aim[1]);
        assert_eq!(
            out.brake,
            case["brake_flag"].as_bool().unwrap(),
            "step {t}: brake"
        );
        let brake = if out.brake { 1.0 } else { 0.0 };
        close("brake", t, brake, case["control_brake"].as_f64().unwrap());
    }
}
