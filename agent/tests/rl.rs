//! Determinism of the RL expert's random parts for a seed: sampling from the
//! Beta head and building the network. libtorch's generator is global to
//! the process, so these live in a test binary of their own and take turns.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::sync::Mutex;

use detrive_agent::rl::beta::Beta;
use detrive_agent::rl::net::{RoachConfig, RoachPolicy};
use tch::nn::VarStore;
use tch::{Device, Kind, Tensor};

static GENERATOR: Mutex<()> = Mutex::new(());

#[test]
fn samples_have_the_mean_and_follow_the_seed() {
    let _turn = GENERATOR
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let full = |v| Tensor::full([20_000], v, (Kind::Double, Device::Cpu));
    let d = Beta::new(full(2.0), full(6.0));
    tch::manual_seed(7);
    let a = d.sample();
    tch::manual_seed(7);
    let b = d.sample();
    assert!(a.equal(&b), "the same seed gave other samples");
    let mean = a.mean(Kind::Double).double_value(&[]);
    assert!(
        (mean - 0.25).abs() < 0.01,
        "mean {mean}, Beta(2, 6) has 0.25"
    );
    assert!(a.min().double_value(&[]) > 0.0 && a.max().double_value(&[]) < 1.0);
}

#[test]
fn the_same_seed_builds_the_same_network() {
    let _turn = GENERATOR
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let config = RoachConfig::cpu();
    let build = || {
        tch::manual_seed(42);
        let vs = VarStore::new(Device::Cpu);
        let net = RoachPolicy::new(&vs.root(), config);
        (vs, net)
    };
    let ((_a, net_a), (_b, net_b)) = (build(), build());
    let s = config.bev_size;
    let bev = Tensor::randint(
        256,
        [2, config.bev_channels, s, s],
        (Kind::Uint8, Device::Cpu),
    );
    let state = Tensor::randn([2, config.state_dim], (Kind::Float, Device::Cpu));
    let (x, y) = (net_a.forward(&bev, &state), net_b.forward(&bev, &state));
    assert!(x.value.equal(&y.value) && x.dist.alpha.equal(&y.dist.alpha));
}

mod learner {
    //! The shared learner fed synthetic observations (a straight route band
    //! in a 48 x 48 view, the ego driving along it).

    use std::path::PathBuf;
    use std::sync::{Arc, Mutex as StdMutex};
    use std::time::Duration;

    use detrive_agent::model::checkpoint;
    use detrive_agent::rl::learner::{Learner, LearnerOptions, UpdateLog, drives_with_mode};
    use detrive_agent::rl::observe::CHANNELS;
    use detrive_bridge::policy::GroundTruth;
    use detrive_bridge::{Decision, Observation};
    use detrive_protocol::{
        BirdsEyeView, CollisionTarget, Controls, EgoState, Event, EventKind, ExpertLabel, Header,
        NavCommand, Pixels, Pose3, Route, Speed, VehicleId, WorldId,
    };

    use super::GENERATOR;

    const SIDE: u32 = 48;

    fn options() -> LearnerOptions {
        LearnerOptions {
            seed: 3,
            steps_per_vehicle: 4,
            vehicles: 2,
            epochs: 2,
            minibatch: 4,
            bev_size: SIDE,
            wait_timeout: Duration::from_millis(200),
            ..LearnerOptions::default()
        }
    }

    fn observation(vehicle: &str, step: u64, events: Vec<EventKind>) -> Observation {
        observation_at(vehicle, 0, step, 0.5 * step as f32, events)
    }

    /// An observation of episode `episode` at `speed` m/s.
    fn observation_at(
        vehicle: &str,
        episode: u64,
        step: u64,
        speed: f32,
        events: Vec<EventKind>,
    ) -> Observation {
        let header = Header {
            world: WorldId::new("w").unwrap(),
            vehicle: VehicleId::new(vehicle).unwrap(),
            episode,
            step,
            sim_time_s: step as f64 * 0.05,
            wall_time_ns: 0,
        };
        let ppm = 4.0;
        let ego_px = [24.0f32, 40.0];
        let mut data = Vec::new();
        for name in CHANNELS {
            for _ in 0..SIDE {
                for c in 0..SIDE {
                    let left = (ego_px[0] - c as f32 - 0.5) / ppm;
                    let on = name == "route" && left.abs() <= 1.2;
                    data.push(u8::from(on) * 255);
                }
            }
        }
        let bev = BirdsEyeView {
            header: header.clone(),
            width: SIDE,
            height: SIDE,
            pixels_per_m: ppm,
            ego_px,
            channels: CHANNELS.iter().map(|c| c.to_string()).collect(),
            data: Pixels::from(data),
        };
        let ego = EgoState {
            header: header.clone(),
            world_from_ego: Pose3::IDENTITY,
            velocity_in_ego_mps: [speed, 0.0, 0.0],
            acceleration_in_ego_mps2: [0.0; 3],
            yaw_rate_rps: 0.0,
            applied: Controls {
                steer: 0.0,
                throttle: 0.5,
                brake: 0.0,
            },
        };
        Observation {
            cameras: Vec::new(),
            speed: Speed {
                header: header.clone(),
                speed_mps: speed,
            },
            route: Route {
                header: header.clone(),
                command: NavCommand::FollowLane,
                target_in_ego_m: [10.0, 0.0],
                gnss: None,
            },
            ground_truth: GroundTruth {
                bev: Some(bev),
                ego: Some(ego),
                events: events
                    .into_iter()
                    .map(|kind| Event {
                        header: header.clone(),
                        kind,
                    })
                    .collect(),
                episodes: Vec::new(),
                expert: None,
            },
            header,
        }
    }

    /// Steps 0..n of vehicles a and b, one batch per step; a collision
    /// reported with b's step 3 observation.
    fn drive(learner: &Learner, steps: std::ops::Range<u64>) -> Vec<Vec<Decision>> {
        steps
            .map(|step| {
                let hit = if step == 3 {
                    vec![EventKind::Collision {
                        target: CollisionTarget::Static,
                        other_id: None,
                        impulse_ns: 50.0,
                    }]
                } else {
                    Vec::new()
                };
                let batch = [
                    observation("a", step, Vec::new()),
                    observation("b", step, hit),
                ];
                learner.act(&batch).unwrap()
            })
            .collect()
    }

    fn temp(name: &str) -> PathBuf {
        std::env::temp_dir().join(format!(
            "detrive-rl-{}-{name}.safetensors",
            std::process::id()
        ))
    }

    fn saving(learner: &Learner, path: PathBuf) {
        let path = Arc::new(StdMutex::new(path));
        learner.on_update(move |view| {
            view.save(&path.lock().unwrap()).unwrap();
        });
    }

    #[test]
    fn an_update_comes_when_every_share_is_full_and_counts_the_collision() {
        let _turn = GENERATOR
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let learner = Learner::new(options());
        // Step k's observation closes step k - 1: after step 4, each vehicle
        // has its 4 transitions.
        drive(&learner, 0..4);
        assert_eq!(learner.updates(), 0);
        let decisions = drive(&learner, 4..5);
        assert_eq!(learner.updates(), 1);
        assert_eq!(decisions[0].len(), 2);
        for d in decisions.iter().flatten() {
            let c = d.controls;
            assert!((-1.0..=1.0).contains(&c.steer) && c.throttle * c.brake == 0.0);
        }
        let log = learner.log();
        let line = &log[0];
        assert_eq!(line.samples, 8);
        assert_eq!(line.terminations, [1, 0, 0, 0, 0], "b's collision");
        assert_eq!(line.trajectory_returns.len(), 1);
        assert!(line.missing_vehicles.is_empty());
        assert!(line.policy_loss.is_finite() && line.value_loss.is_finite());
    }

    #[test]
    fn the_same_seed_gives_the_same_actions_and_the_same_network() {
        let _turn = GENERATOR
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let run = |name| {
            let learner = Learner::new(options());
            let path = temp(name);
            saving(&learner, path.clone());
            let decisions = drive(&learner, 0..5);
            let (tensors, _) = checkpoint::read_tensors(&path).unwrap();
            let _ = std::fs::remove_file(&path);
            (decisions, tensors)
        };
        let (da, ta) = run("seed-a");
        let (db, tb) = run("seed-b");
        assert_eq!(da, db);
        assert_eq!(ta.len(), tb.len());
        for (name, t) in &ta {
            assert!(t.equal(&tb[name]), "{name} differs");
        }
        // Another seed samples other actions.
        let other = Learner::new(LearnerOptions {
            seed: 4,
            ..options()
        });
        assert_ne!(drive(&other, 0..1), da[..1].to_vec());
    }

    #[test]
    fn a_step_that_fell_back_is_not_learnt_from() {
        let _turn = GENERATOR
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let learner = Learner::new(LearnerOptions {
            vehicles: 1,
            ..options()
        });
        // Step 3's action never came (the simulator fell back): 2 -> 4 is
        // not a transition of the policy's, so the 4th one is 5 -> 6.
        for step in [0, 1, 2, 4, 5] {
            learner.act(&[observation("a", step, Vec::new())]).unwrap();
        }
        assert_eq!(learner.updates(), 0);
        learner.act(&[observation("a", 6, Vec::new())]).unwrap();
        assert_eq!(learner.updates(), 1);
        assert_eq!(learner.log()[0].samples, 4);
    }

    #[test]
    fn vehicles_of_one_world_fill_their_shares_at_different_steps_without_waiting() {
        let _turn = GENERATOR
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        // Two vehicles of one world (one simulator), b's step 2 fell
        // back: a's share is full two steps before b's. a must not wait for b
        // (its simulator is b's too): the batch goes on, and the update
        // comes with b's share, nobody missing. A zero wait would update
        // without b at once if a waited.
        let zero_wait = || {
            Learner::new(LearnerOptions {
                wait_timeout: Duration::ZERO,
                ..options()
            })
        };
        let learner = zero_wait();
        for step in 0..7 {
            let mut batch = vec![observation("a", step, Vec::new())];
            if step != 2 {
                batch.push(observation("b", step, Vec::new()));
            }
            learner.act(&batch).unwrap();
            assert_eq!(learner.updates(), u64::from(step == 6), "after step {step}");
        }
        // The same when the batcher serves them one at a time.
        let learner = zero_wait();
        for step in 0..7 {
            learner.act(&[observation("a", step, Vec::new())]).unwrap();
            if step != 2 {
                learner.act(&[observation("b", step, Vec::new())]).unwrap();
            }
            assert_eq!(
                learner.updates(),
                u64::from(step == 6),
                "one by one, step {step}"
            );
        }
        let line = &learner.log()[0];
        assert!(
            line.missing_vehicles.is_empty(),
            "{:?}",
            line.missing_vehicles
        );
        // a's 6 transitions (two past its share) and b's 4 (1 -> 3 is not one).
        assert_eq!(line.samples, 10);
    }

    #[test]
    fn a_termination_reported_with_the_next_episode_is_scored_with_the_last_step_of_its_own() {
        let _turn = GENERATOR
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        // The collision of step 2 arrives with episode 1's first
        // observation (the simulator restarted the route). Its reward, and
        // so the trajectory's return, must not depend on where or how fast
        // the new episode starts: at 0 m/s or at 9 m/s, the same return.
        let hit = || {
            vec![EventKind::Collision {
                target: CollisionTarget::Vehicle,
                other_id: None,
                impulse_ns: 50.0,
            }]
        };
        let returns = |restart_speed: f32| {
            let learner = Learner::new(LearnerOptions {
                vehicles: 1,
                ..options()
            });
            for step in 0..3 {
                learner
                    .act(&[observation_at("a", 0, step, 4.0, Vec::new())])
                    .unwrap();
            }
            learner
                .act(&[observation_at("a", 1, 0, restart_speed, hit())])
                .unwrap();
            for step in 1..3 {
                learner
                    .act(&[observation_at("a", 1, step, 4.0, Vec::new())])
                    .unwrap();
            }
            let log = learner.log();
            assert_eq!(log.len(), 1, "an update after 4 transitions");
            assert_eq!(log[0].terminations, [1, 0, 0, 0, 0], "the collision");
            log[0].trajectory_returns.clone()
        };
        let (standing, moving) = (returns(0.0), returns(9.0));
        assert_eq!(standing.len(), 1);
        assert!(
            (standing[0] - moving[0]).abs() < 1e-6,
            "{standing:?} vs {moving:?}"
        );
    }

    #[test]
    fn a_vehicles_sample_does_not_depend_on_its_batch() {
        let _turn = GENERATOR
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let together = Learner::new(options())
            .act(&[
                observation("a", 0, Vec::new()),
                observation("b", 0, Vec::new()),
            ])
            .unwrap();
        let apart = Learner::new(options());
        let b = apart.act(&[observation("b", 0, Vec::new())]).unwrap();
        let a = apart.act(&[observation("a", 0, Vec::new())]).unwrap();
        for (x, y) in [(&together[0], &a[0]), (&together[1], &b[0])] {
            let (x, y) = (x.controls, y.controls);
            assert!((x.steer - y.steer).abs() < 1e-4, "{x:?} vs {y:?}");
            assert!((x.throttle - y.throttle).abs() < 1e-4 && (x.brake - y.brake).abs() < 1e-4);
        }
        assert_ne!(together[0].controls, together[1].controls);
    }

    /// Labels an observation with the expert controls of these tests:
    /// brake 0.5, steer -0.6 (the action (0.25, 0.2)).
    fn label(obs: &mut Observation) {
        obs.ground_truth.expert = Some(ExpertLabel {
            header: obs.header.clone(),
            expert: "autopilot".to_owned(),
            controls: Controls {
                steer: -0.6,
                throttle: 0.0,
                brake: 0.5,
            },
            waypoints_in_ego_m: Vec::new(),
            waypoint_spacing_s: 0.5,
            target_speed_mps: 0.0,
        });
    }

    /// Steps 0..n of vehicles a and b, each labelled ([`label`]).
    fn drive_labelled(learner: &Learner, steps: std::ops::Range<u64>) {
        for step in steps {
            let batch = ["a", "b"].map(|v| {
                let mut obs = observation(v, step, Vec::new());
                label(&mut obs);
                obs
            });
            learner.act(&batch).unwrap();
        }
    }

    #[test]
    fn imitation_pulls_the_policy_towards_the_experts_labels() {
        let _turn = GENERATOR
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        // The imitating run never stops its epochs early (target KL 0).
        let run = |weight, target_kl| {
            let learner = Learner::new(LearnerOptions {
                imitation_weight: weight,
                learning_rate: 1e-3,
                target_kl,
                ..options()
            });
            // 12 updates of 8 transitions each.
            drive_labelled(&learner, 0..49);
            learner.log()
        };
        let plain = run(0.0, LearnerOptions::default().target_kl);
        let imitating = run(5.0, 0.0);
        assert_eq!(imitating.len(), 12);
        assert!(imitating.iter().all(|l| l.epochs == 2), "an early stop");
        for (p, i) in plain.iter().zip(&imitating) {
            assert_eq!(
                (p.labelled, i.labelled),
                (8, 8),
                "every transition labelled"
            );
            assert_eq!(p.imitation_loss, 0.0, "weight 0 adds no term");
        }
        // The first update's rollout is the same network's in both runs; the
        // labels themselves change nothing of it.
        assert_eq!(plain[0].mean_reward, imitating[0].mean_reward);
        let l1: Vec<f64> = imitating.iter().map(|l| l.imitation_loss).collect();
        eprintln!("imitation L1 by update: {l1:?}");
        assert!(l1.iter().all(|x| x.is_finite()), "{l1:?}");
        assert!(
            l1[11] < l1[0] / 3.0,
            "the mode did not come nearer the expert's action: {l1:?}"
        );
    }

    /// Steps of vehicles a and b with no label.
    fn drive_unlabelled(learner: &Learner, steps: std::ops::Range<u64>) {
        for step in steps {
            let batch = ["a", "b"].map(|v| observation(v, step, Vec::new()));
            learner.act(&batch).unwrap();
        }
    }

    /// Six updates with labels, six without: a memory of 16 states keeps
    /// the first six updates' labels learnt (DAgger's aggregated dataset),
    /// without one the term stops with the labels.
    #[test]
    fn the_memory_keeps_learning_the_labels_of_past_rollouts() {
        let _turn = GENERATOR
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let run = |memory| {
            let learner = Learner::new(LearnerOptions {
                imitation_weight: 5.0,
                imitation_memory: memory,
                learning_rate: 1e-3,
                target_kl: 0.0,
                ..options()
            });
            drive_labelled(&learner, 0..24);
            drive_unlabelled(&learner, 24..49);
            learner.log()
        };
        let with = run(16);
        let without = run(0);
        assert_eq!((with.len(), without.len()), (12, 12));
        let held: Vec<usize> = with.iter().map(|l| l.memory_states).collect();
        assert_eq!(held, [0, 8, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16]);
        let labelled: Vec<usize> = with.iter().map(|l| l.labelled).collect();
        assert_eq!(labelled, [8, 8, 8, 8, 8, 8, 0, 0, 0, 0, 0, 0]);
        // The first update has no past: both runs are the same there.
        assert_eq!(with[0].memory_imitation_loss, 0.0);
        assert_eq!(with[0].imitation_loss, without[0].imitation_loss);
        assert!(
            without
                .iter()
                .all(|l| l.memory_states == 0 && l.memory_imitation_loss == 0.0)
        );
        assert!(without[6..].iter().all(|l| l.imitation_loss == 0.0));
        let past: Vec<f64> = with.iter().map(|l| l.memory_imitation_loss).collect();
        eprintln!("L1 on the memory's states by update: {past:?}");
        assert!(
            past[1..].iter().all(|x| x.is_finite() && *x > 0.0),
            "{past:?}"
        );
        assert!(
            past[11] < 0.8 * past[6],
            "the labels of past rollouts were not learnt on: {past:?}"
        );
        // A seed gives the same draws and the same run.
        let again = run(16);
        let loss = |log: &[UpdateLog]| {
            log.iter()
                .map(|l| (l.policy_loss, l.memory_imitation_loss))
                .collect::<Vec<_>>()
        };
        assert_eq!(loss(&with), loss(&again));
    }

    /// Episodes of four steps for vehicles a and b, identical but for the
    /// vehicle's id; a step is labelled ([`label`]) only when
    /// `labelled(vehicle, episode)`. Returns each step's decisions.
    fn drive_episodes(
        learner: &Learner,
        episodes: std::ops::Range<u64>,
        labelled: impl Fn(&str, u64) -> bool,
    ) -> Vec<(u64, Vec<Decision>)> {
        let mut out = Vec::new();
        for episode in episodes {
            for step in 0..4 {
                let batch = ["a", "b"].map(|v| {
                    let mut obs = observation_at(v, episode, step, 0.5 * step as f32, Vec::new());
                    if labelled(v, episode) {
                        label(&mut obs);
                    }
                    obs
                });
                out.push((episode, learner.act(&batch).unwrap()));
            }
        }
        out
    }

    /// A mode episode drives with the policy's mode (two vehicles that see
    /// the same thing act alike, where samples differ), and its labelled
    /// states teach the imitation term, never PPO: with labels in the mode
    /// episodes only, PPO's rows carry none and the mode's L1 still falls.
    #[test]
    fn mode_episodes_drive_with_the_mode_and_teach_the_imitation_term_only() {
        let _turn = GENERATOR
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let o = LearnerOptions {
            imitation_weight: 5.0,
            mode_episodes: 0.5,
            learning_rate: 1e-3,
            target_kl: 0.0,
            ..options()
        };
        let by_mode = |v: &str, e: u64| drives_with_mode(&o, "w", v, e);
        // About the share asked for, drawn per vehicle and episode.
        let drawn = (0..400).filter(|&e| by_mode("a", e)).count();
        assert!((150..250).contains(&drawn), "{drawn} of 400 episodes");
        let learner = Learner::new(o.clone());
        let steps = drive_episodes(&learner, 0..40, by_mode);
        let (mut alike, mut apart) = (0, 0);
        for (episode, d) in &steps {
            match (by_mode("a", *episode), by_mode("b", *episode)) {
                (true, true) => {
                    assert_eq!(d[0].controls, d[1].controls, "episode {episode}");
                    alike += 1;
                }
                (false, false) => {
                    assert_ne!(d[0].controls, d[1].controls, "episode {episode}");
                    apart += 1;
                }
                _ => {}
            }
        }
        assert!(alike > 0 && apart > 0, "{alike} alike, {apart} apart");
        let log = learner.log();
        assert!(log.len() >= 10, "{} updates", log.len());
        assert!(log.iter().all(|l| l.labelled == 0), "a label in PPO's rows");
        // An update whose rollout is all mode episodes learns them too.
        assert!(
            log.iter().any(|l| l.samples == 0 && l.mode_steps > 0),
            "no rollout of mode episodes only: the case is not covered"
        );
        let mode: Vec<f64> = log
            .iter()
            .filter(|l| l.mode_steps > 0)
            .map(|l| l.mode_imitation_loss)
            .collect();
        eprintln!("L1 on the mode episodes' states by update: {mode:?}");
        assert!(mode.len() >= 5 && mode.iter().all(|x| x.is_finite() && *x > 0.0));
        assert!(
            mode[mode.len() - 1] < mode[0] / 3.0,
            "the mode episodes' labels were not learnt: {mode:?}"
        );
        // Each vehicle-episode gives 3 transitions (its last step is cut by
        // the next episode); each update takes them into PPO's rows or the
        // mode episodes', the last few wait for an update that never came.
        let sampled: usize = log.iter().map(|l| l.samples).sum();
        let moded: usize = log.iter().map(|l| l.mode_steps).sum();
        let mode_episodes = (0..40)
            .map(|e| usize::from(by_mode("a", e)) + usize::from(by_mode("b", e)))
            .sum::<usize>();
        assert!(
            sampled + moded <= 240 && sampled + moded + 16 > 240,
            "{sampled} + {moded}"
        );
        assert!(
            moded <= 3 * mode_episodes && moded + 8 >= 3 * mode_episodes,
            "{moded} mode steps of {mode_episodes} mode episodes"
        );
        // Without the share nothing is driven by the mode.
        let plain = Learner::new(options());
        drive_episodes(&plain, 0..8, |_, _| false);
        assert!(plain.log().iter().all(|l| l.mode_steps == 0));
    }

    #[test]
    fn a_resumed_learner_continues_from_its_checkpoint() {
        let _turn = GENERATOR
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let path = temp("resume");
        let first = Learner::new(options());
        saving(&first, path.clone());
        drive(&first, 0..5);
        let resumed = Learner::resume(options(), &path).unwrap();
        let _ = std::fs::remove_file(&path);
        assert_eq!(resumed.updates(), 1);
        assert_eq!(resumed.log().len(), 1);
        // The same network and the same keyed samples: the same next actions.
        let next = drive(&first, 5..6);
        assert_eq!(drive(&resumed, 5..6), next);
        // A fresh learner of the same seed, which has not learnt, acts otherwise.
        assert_ne!(drive(&Learner::new(options()), 5..6), next);
    }
}
