//! Sample messages with distinct, non-round values (a swapped field shows as
//! a changed byte), shared by the golden-vector and bad-input tests.

#![allow(dead_code, clippy::unwrap_used)]

use detrive_protocol::codec::{self, CodecError};
use detrive_protocol::*;
use serde::Serialize;
use serde::de::DeserializeOwned;

pub fn header(step: u64) -> Header {
    Header {
        world: WorldId::new("town03-val").unwrap(),
        vehicle: VehicleId::new("ego_7").unwrap(),
        episode: 3,
        step,
        sim_time_s: 12.35 + step as f64 * 0.05,
        wall_time_ns: 1_765_612_800_123_456_789,
    }
}

pub fn agent() -> AgentId {
    AgentId::new("detrive-compact.2").unwrap()
}

pub fn camera_format() -> ImageFormat {
    // 3x2 RGB8 with 2 bytes of row padding: 11 bytes a row.
    ImageFormat {
        width: 3,
        height: 2,
        stride_bytes: 11,
        encoding: Encoding::Rgb8,
    }
}

pub fn camera_mount() -> Pose3 {
    Pose3 {
        translation_m: [1.3, 0.02, 1.55],
        rotation_xyzw: [-0.5, 0.5, -0.5, 0.5],
    }
}

pub fn intrinsics() -> Intrinsics {
    Intrinsics {
        fx: 221.7,
        fy: 219.3,
        cx: 1.52,
        cy: 0.97,
    }
}

pub fn camera_frame() -> CameraFrame<'static> {
    CameraFrame {
        header: header(247),
        sensor: SensorId::new("front").unwrap(),
        format: camera_format(),
        intrinsics: intrinsics(),
        ego_from_camera: camera_mount(),
        data: Pixels::from(
            (0..22u8)
                .map(|i| i.wrapping_mul(37).wrapping_add(11))
                .collect::<Vec<u8>>(),
        ),
    }
}

pub fn action() -> Action {
    Action {
        header: header(247),
        agent: agent(),
        controls: Controls {
            steer: -0.137,
            throttle: 0.612,
            brake: 0.0,
        },
        waypoints_in_ego_m: vec![[1.87, -0.04], [3.71, -0.13], [5.52, -0.29], [7.33, -0.51]],
    }
}

/// One golden sample: its file stem, its JSON value and its bytes, and a
/// decoder that turns bytes back into JSON through the typed message.
pub struct Sample {
    pub name: &'static str,
    pub json: serde_json::Value,
    pub bytes: Vec<u8>,
    pub decode: fn(&[u8]) -> Result<serde_json::Value, CodecError>,
}

/// The JSON value of `msg` as its text reads: floats printed at their own
/// precision (`0.97` for an f32, not its f64 widening), then parsed.
pub fn json<M: Serialize>(msg: &M) -> serde_json::Value {
    serde_json::from_str(&serde_json::to_string(msg).unwrap()).unwrap()
}

fn decode_json<M: Message + DeserializeOwned + Serialize>(
    bytes: &[u8],
) -> Result<serde_json::Value, CodecError> {
    Ok(json(&codec::decode::<M>(bytes)?))
}

fn decode_camera(bytes: &[u8]) -> Result<serde_json::Value, CodecError> {
    Ok(json(&codec::decode::<CameraFrame<'_>>(bytes)?))
}

fn decode_bev(bytes: &[u8]) -> Result<serde_json::Value, CodecError> {
    Ok(json(&codec::decode::<BirdsEyeView<'_>>(bytes)?))
}

fn sample<M: Message + Serialize>(
    name: &'static str,
    msg: &M,
    decode: fn(&[u8]) -> Result<serde_json::Value, CodecError>,
) -> Sample {
    Sample {
        name,
        json: json(msg),
        bytes: codec::encode(msg).unwrap(),
        decode,
    }
}

fn event(name: &'static str, step: u64, kind: EventKind) -> Sample {
    sample(
        name,
        &Event {
            header: header(step),
            kind,
        },
        decode_json::<Event>,
    )
}

pub fn all() -> Vec<Sample> {
    let world_info = WorldInfo {
        world: WorldId::new("town03-val").unwrap(),
        wall_time_ns: 1_765_612_799_987_654_321,
        simulator: "mujoco 4.0.1".into(),
        control_rate_hz: 20.0,
        mode: StepMode::Lockstep {
            deadline_ms: 173,
            fallback: Fallback::Brake,
        },
        vehicles: vec![VehicleSpec {
            vehicle: VehicleId::new("ego_7").unwrap(),
            sensors: vec![
                SensorSpec::Camera {
                    sensor: SensorId::new("front").unwrap(),
                    format: camera_format(),
                    intrinsics: intrinsics(),
                    ego_from_camera: camera_mount(),
                },
                SensorSpec::Speed,
                SensorSpec::Route,
            ],
        }],
    };
    let world_info_realtime = WorldInfo {
        mode: StepMode::RealTime,
        simulator: "sumo 1.28.0".into(),
        control_rate_hz: 10.5,
        vehicles: vec![],
        ..world_info.clone()
    };
    let episode_start = Episode {
        header: header(0),
        phase: EpisodePhase::Start {
            scenario: "town/val/3".into(),
            route_length_m: 412.75,
            seed: 90_210,
        },
    };
    let episode_end = Episode {
        header: header(1893),
        phase: EpisodePhase::End {
            reason: EndReason::RouteTimeout,
            route_completion: 0.8125,
        },
    };
    let speed = Speed {
        header: header(247),
        speed_mps: 6.83,
    };
    let route = Route {
        header: header(247),
        command: NavCommand::TurnLeft,
        target_in_ego_m: [23.4, 8.9],
        gnss: Some(Gnss {
            latitude_deg: 48.137_154,
            longitude_deg: 11.576_124,
            altitude_m: 519.3,
        }),
    };
    let route_no_gnss = Route {
        command: NavCommand::ChangeLaneRight,
        gnss: None,
        ..route.clone()
    };
    let ego = EgoState {
        header: header(247),
        world_from_ego: Pose3 {
            translation_m: [104.25, -37.5, 0.31],
            rotation_xyzw: [0.0, 0.0, 0.382_683_432_365_089_8, 0.923_879_532_511_286_7],
        },
        velocity_in_ego_mps: [6.83, -0.07, 0.01],
        acceleration_in_ego_mps2: [0.42, 0.19, -0.02],
        yaw_rate_rps: 0.035,
        applied: Controls {
            steer: 0.021,
            throttle: 0.43,
            brake: 0.0,
        },
    };
    let objects = GroundTruthObjects {
        header: header(247),
        camera: SensorId::new("front").unwrap(),
        objects: vec![
            GroundTruthObject {
                id: 5_011,
                class: ObjectClass::Pedestrian,
                box_in_ego: Box3 {
                    center_m: [14.2, 2.6, 0.9],
                    size_m: [0.5, 0.6, 1.8],
                    yaw_rad: -1.57,
                },
                velocity_in_ego_mps: [-0.3, -1.2],
                box_in_image: Some(Box2 {
                    min_px: [161.5, 102.25],
                    max_px: [173.75, 141.0],
                }),
                light_state: None,
            },
            GroundTruthObject {
                id: 77,
                class: ObjectClass::TrafficLight,
                box_in_ego: Box3 {
                    center_m: [31.0, -6.5, 4.1],
                    size_m: [0.3, 0.4, 1.1],
                    yaw_rad: 3.1,
                },
                velocity_in_ego_mps: [0.0, 0.0],
                box_in_image: None,
                light_state: Some(TrafficLightState::Red),
            },
        ],
    };
    let bev = BirdsEyeView {
        header: header(247),
        width: 4,
        height: 3,
        pixels_per_m: 5.0,
        ego_px: [2.0, 2.5],
        channels: vec!["road".into(), "vehicles".into()],
        data: Pixels::from(
            (0..24u8)
                .map(|i| i.wrapping_mul(91).wrapping_add(3))
                .collect::<Vec<u8>>(),
        ),
    };
    let expert = ExpertLabel {
        header: header(247),
        expert: "autopilot".into(),
        controls: Controls {
            steer: 0.093,
            throttle: 0.0,
            brake: 0.74,
        },
        waypoints_in_ego_m: vec![[1.63, 0.05], [3.08, 0.17], [4.36, 0.38], [5.49, 0.66]],
        waypoint_spacing_s: 0.5,
        target_speed_mps: 4.25,
    };

    vec![
        sample("world_info", &world_info, decode_json::<WorldInfo>),
        sample(
            "world_info_realtime",
            &world_info_realtime,
            decode_json::<WorldInfo>,
        ),
        sample("episode_start", &episode_start, decode_json::<Episode>),
        sample("episode_end", &episode_end, decode_json::<Episode>),
        sample("camera_frame", &camera_frame(), decode_camera),
        sample("speed", &speed, decode_json::<Speed>),
        sample("route", &route, decode_json::<Route>),
        sample("route_no_gnss", &route_no_gnss, decode_json::<Route>),
        sample("action", &action(), decode_json::<Action>),
        sample("ego_state", &ego, decode_json::<EgoState>),
        sample(
            "ground_truth_objects",
            &objects,
            decode_json::<GroundTruthObjects>,
        ),
        sample("birds_eye_view", &bev, decode_bev),
        sample("expert_label", &expert, decode_json::<ExpertLabel>),
        event(
            "event_collision",
            251,
            EventKind::Collision {
                target: CollisionTarget::Pedestrian,
                other_id: Some(5_011),
                impulse_ns: 812.5,
            },
        ),
        event("event_red_light", 252, EventKind::RedLight { light_id: 77 }),
        event("event_stop_sign", 253, EventKind::StopSign { sign_id: 12 }),
        event(
            "event_outside_lanes",
            254,
            EventKind::OutsideRouteLanes { distance_m: 0.34 },
        ),
        event(
            "event_route_deviation",
            255,
            EventKind::RouteDeviation { distance_m: 31.2 },
        ),
        event(
            "event_blocked",
            256,
            EventKind::AgentBlocked { still_s: 180.05 },
        ),
        event(
            "event_timeout",
            257,
            EventKind::RouteTimeout {
                elapsed_s: 335.2,
                allowed_s: 335.2,
            },
        ),
        event(
            "event_progress",
            258,
            EventKind::RouteProgress {
                completed_m: 96.4,
                total_m: 412.75,
            },
        ),
        event(
            "event_missed_deadline",
            259,
            EventKind::MissedDeadline {
                deadline_ms: 173,
                fallback: Fallback::Hold,
            },
        ),
        event(
            "event_rejected_stale",
            260,
            EventKind::ActionRejected {
                agent: agent(),
                reason: RejectReason::StaleStep { answered_step: 258 },
            },
        ),
        event(
            "event_rejected_episode",
            261,
            EventKind::ActionRejected {
                agent: agent(),
                reason: RejectReason::WrongEpisode {
                    answered_episode: 2,
                },
            },
        ),
        event(
            "event_rejected_unclaimed",
            262,
            EventKind::ActionRejected {
                agent: agent(),
                reason: RejectReason::NotClaimed,
            },
        ),
        event(
            "event_latency",
            263,
            EventKind::ActionLatency { latency_ms: 17.25 },
        ),
    ]
}
