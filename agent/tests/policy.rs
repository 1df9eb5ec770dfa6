//! The model as a bridge policy, on observations built in the test: input
//! conversion, per-vehicle fallbacks, batching that does not change a
//! vehicle's answer, controller state per vehicle and episode.

#![allow(clippy::unwrap_used, clippy::expect_used)]

use detrive_agent::model::{Model, ModelConfig};
use detrive_agent::policy::{ModelPolicy, PolicyCounts};
use detrive_bridge::policy::{Decision, Observation, Policy};
use detrive_protocol::{
    CameraFrame, Controls, Encoding, Header, ImageFormat, Intrinsics, NavCommand, Pixels, Pose3,
    Route, SensorId, Speed, VehicleId, WorldId,
};
use tch::Device;

/// The same weights every time. libtorch's generator is global to the
/// process, so every initialisation in this binary takes its turn here: a
/// model built in a parallel test would otherwise draw numbers in between.
fn seeded_model(config: ModelConfig) -> Model {
    static SEEDED: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _turn = SEEDED
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    tch::manual_seed(9);
    Model::new(config, Device::Cpu).unwrap()
}

fn policy(config: ModelConfig) -> ModelPolicy {
    ModelPolicy::new(seeded_model(config))
}

fn header(vehicle: &str, episode: u64, step: u64) -> Header {
    Header {
        world: WorldId::new("w").unwrap(),
        vehicle: VehicleId::new(vehicle).unwrap(),
        episode,
        step,
        sim_time_s: step as f64 * 0.05,
        wall_time_ns: 0,
    }
}

/// A deterministic test pattern, `channels` bytes per pixel.
fn pixels(width: u32, height: u32, encoding: Encoding, seed: u8) -> Vec<u8> {
    let channels = match encoding {
        Encoding::Mono8 => 1,
        Encoding::Rgba8 => 4,
        _ => 3,
    };
    (0..width * height * channels)
        .map(|i| (i.wrapping_mul(31) as u8).wrapping_add(seed.wrapping_mul(17)))
        .collect()
}

fn observation(
    vehicle: &str,
    episode: u64,
    step: u64,
    frame: (u32, u32, Encoding, Vec<u8>),
) -> Observation {
    let (width, height, encoding, data) = frame;
    let header = header(vehicle, episode, step);
    let channels = data.len() as u32 / (width * height);
    Observation {
        cameras: vec![CameraFrame {
            header: header.clone(),
            sensor: SensorId::new("front").unwrap(),
            format: ImageFormat {
                width,
                height,
                stride_bytes: width * channels,
                encoding,
            },
            intrinsics: Intrinsics::from_hfov(width, height, 1.57),
            ego_from_camera: Pose3::IDENTITY,
            data: Pixels::from(data),
        }],
        speed: Speed {
            header: header.clone(),
            speed_mps: 3.0,
        },
        route: Route {
            header: header.clone(),
            command: NavCommand::FollowLane,
            target_in_ego_m: [20.0, 1.5],
            gnss: None,
        },
        header,
        ground_truth: Default::default(),
    }
}

fn rgb(vehicle: &str, step: u64, size: u32, seed: u8) -> Observation {
    observation(
        vehicle,
        0,
        step,
        (
            size,
            size,
            Encoding::Rgb8,
            pixels(size, size, Encoding::Rgb8, seed),
        ),
    )
}

fn close(a: &Decision, b: &Decision) -> bool {
    let c = |x: f32, y: f32| (x - y).abs() <= 1e-4;
    c(a.controls.steer, b.controls.steer)
        && c(a.controls.throttle, b.controls.throttle)
        && c(a.controls.brake, b.controls.brake)
        && a.waypoints_in_ego_m.len() == b.waypoints_in_ego_m.len()
        && a.waypoints_in_ego_m
            .iter()
            .zip(&b.waypoints_in_ego_m)
            .all(|(p, q)| c(p[0], q[0]) && c(p[1], q[1]))
}

#[test]
fn bad_frames_brake_alone_and_the_rest_of_the_batch_drives() {
    let mut p = policy(ModelConfig::compact());
    let mono = observation(
        "c",
        0,
        0,
        (64, 64, Encoding::Mono8, pixels(64, 64, Encoding::Mono8, 1)),
    );
    let mut nan_speed = rgb("d", 0, 128, 2);
    nan_speed.speed.speed_mps = f32::NAN;
    let mut no_camera = rgb("e", 0, 128, 3);
    no_camera.cameras.clear();
    let batch = [
        rgb("a", 0, 256, 4),
        rgb("b", 0, 128, 5),
        mono,
        nan_speed,
        no_camera,
    ];
    let decisions = p.act(&batch).unwrap();
    assert_eq!(decisions.len(), 5);
    for d in &decisions[..2] {
        assert_eq!(d.waypoints_in_ego_m.len(), 4);
        assert!(d.waypoints_in_ego_m.iter().flatten().all(|v| v.is_finite()));
        assert!((-1.0..=1.0).contains(&d.controls.steer));
    }
    for d in &decisions[2..] {
        assert_eq!(d.controls, Controls::BRAKE);
        assert!(d.waypoints_in_ego_m.is_empty());
    }
    assert_eq!(
        p.counts(),
        PolicyCounts {
            driven: 2,
            rejected: 3,
            resized: 1
        }
    );
}

#[test]
fn a_vehicle_gets_the_same_answer_alone_or_in_a_batch() {
    let observations: Vec<_> = (0..4)
        .map(|i| rgb(&format!("v{i}"), 0, 128, i as u8))
        .collect();
    let batched = policy(ModelConfig::compact()).act(&observations).unwrap();
    for (i, obs) in observations.iter().enumerate() {
        let alone = policy(ModelConfig::compact())
            .act(std::slice::from_ref(obs))
            .unwrap();
        assert!(
            close(&alone[0], &batched[i]),
            "vehicle {i}: {:?} vs {:?}",
            alone[0],
            batched[i]
        );
    }
    // Different images give different waypoints: the answer depends on the input.
    assert_ne!(batched[0].waypoints_in_ego_m, batched[1].waypoints_in_ego_m);
}

#[test]
fn bgr_and_rgba_frames_are_read_as_the_same_colours() {
    let rgb_obs = rgb("a", 0, 128, 7);
    let data = rgb_obs.cameras[0].data.to_vec();
    let bgr: Vec<u8> = data
        .chunks_exact(3)
        .flat_map(|p| [p[2], p[1], p[0]])
        .collect();
    let rgba: Vec<u8> = data
        .chunks_exact(3)
        .flat_map(|p| [p[0], p[1], p[2], 255])
        .collect();
    let want = policy(ModelConfig::compact()).act(&[rgb_obs]).unwrap();
    for (encoding, bytes) in [(Encoding::Bgr8, bgr), (Encoding::Rgba8, rgba)] {
        let obs = observation("a", 0, 0, (128, 128, encoding, bytes));
        let got = policy(ModelConfig::compact()).act(&[obs]).unwrap();
        assert!(close(&want[0], &got[0]), "{encoding:?}");
    }
}

/// A compact model whose waypoints are 1 m apart, slightly to the right,
/// whatever it sees: the PID controllers are then neither saturated nor idle.
fn steady_policy() -> ModelPolicy {
    let model = seeded_model(ModelConfig::compact());
    let vars = model.var_store().variables();
    tch::no_grad(|| {
        let _ = vars["output.weight"].shallow_clone().zero_();
        let step = tch::Tensor::from_slice(&[0.1f32, -1.0]); // reference frame: right, backwards
        vars["output.bias"].shallow_clone().copy_(&step);
    });
    ModelPolicy::new(model)
}

#[test]
fn controller_state_is_per_vehicle_and_resets_with_the_episode() {
    let mut p = steady_policy();
    let first = p.act(&[rgb("a", 0, 128, 1)]).unwrap();
    // The PID windows fill: the same input later in the episode answers differently.
    let mut later = first.clone();
    for step in 1..10 {
        later = p.act(&[rgb("a", step, 128, 1)]).unwrap();
    }
    assert!(!close(&first[0], &later[0]), "{first:?} {later:?}");
    // Another vehicle starts from empty windows.
    let other = p
        .act(&[observation(
            "b",
            0,
            0,
            (
                128,
                128,
                Encoding::Rgb8,
                rgb("b", 0, 128, 1).cameras[0].data.to_vec(),
            ),
        )])
        .unwrap();
    assert!(close(&first[0], &other[0]));
    // A new episode of vehicle a starts from empty windows too.
    let mut fresh = rgb("a", 0, 128, 1);
    fresh.header.episode = 1;
    let reset = p.act(&[fresh]).unwrap();
    assert!(close(&first[0], &reset[0]));
}

#[test]
fn cilrs_answers_with_its_controls() {
    let mut p = policy(ModelConfig::cilrs());
    let decisions = p.act(&[rgb("a", 0, 128, 1), rgb("b", 0, 128, 2)]).unwrap();
    for d in &decisions {
        assert!(d.waypoints_in_ego_m.is_empty());
        assert!((-1.0..=1.0).contains(&d.controls.steer));
        assert!(
            (0.0..=1.0).contains(&d.controls.throttle) && (0.0..=1.0).contains(&d.controls.brake)
        );
    }
    assert_eq!(p.name(), "model:cilrs");
}
