//! What a dataset's labels hold (`detrive dataset --describe`): per
//! scenario family and in all, how fast the expert drove, how often it
//! stood, planned to stop or to slow down, braked, and had a pedestrian in
//! the camera's view. A student learns to stop only from labels that stop;
//! this is where to see whether a teacher's data has them.
//!
//! A family is a shard's name without its trailing `-<number>` (the
//! collectors write one shard per scenario, `town-loop-3.safetensors`).

use std::collections::BTreeMap;
use std::path::PathBuf;

use serde::Serialize;

use super::dataset::{DatasetError, SHARD_WAYPOINTS as NUM_WAYPOINTS, read_shard};

/// A speed below this is standing still, m/s.
pub const STILL_BELOW_MPS: f32 = 0.5;
/// A plan whose last waypoint is nearer than this plans to stop, m.
pub const STOP_WITHIN_M: f32 = 2.0;
/// A plan slows when its last step is shorter than this share of its first.
pub const SLOW_STEP_RATIO: f32 = 0.75;
/// Only a vehicle at least this fast can plan to slow, m/s.
pub const SLOW_FROM_MPS: f32 = 1.0;
/// The detection class of pedestrians (the protocol's `ObjectClass`).
const PEDESTRIAN_CLASS: i64 = 1;

/// The labels of one sample that the description reads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// The ego's speed, m/s.
    pub speed_mps: f32,
    /// The expert's waypoints in the ego frame, m.
    pub waypoints: [[f32; 2]; NUM_WAYPOINTS],
    /// The expert's brake, [0, 1].
    pub brake: f32,
    /// The navigation command's index.
    pub command: i64,
    /// Whether a pedestrian's box is in the image (`None`: no boxes recorded).
    pub pedestrian_in_view: Option<bool>,
}

impl Sample {
    /// Whether the ego stands still.
    pub fn still(&self) -> bool {
        self.speed_mps < STILL_BELOW_MPS
    }

    /// Whether the plan ends within [`STOP_WITHIN_M`] of the ego.
    pub fn plans_to_stop(&self) -> bool {
        let [x, y] = self.waypoints[NUM_WAYPOINTS - 1];
        x.hypot(y) < STOP_WITHIN_M
    }

    /// Whether a moving ego's plan slows: its last step between waypoints
    /// is shorter than [`SLOW_STEP_RATIO`] of its first (from the ego).
    pub fn plans_to_slow(&self) -> bool {
        let step = |a: [f32; 2], b: [f32; 2]| (b[0] - a[0]).hypot(b[1] - a[1]);
        let first = step([0.0, 0.0], self.waypoints[0]);
        let last = step(
            self.waypoints[NUM_WAYPOINTS - 2],
            self.waypoints[NUM_WAYPOINTS - 1],
        );
        self.speed_mps >= SLOW_FROM_MPS && last < SLOW_STEP_RATIO * first
    }

    /// Whether the expert brakes.
    pub fn brakes(&self) -> bool {
        self.brake > 0.0
    }
}

/// The summary of a set of samples.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Shards the samples came from.
    pub shards: usize,
    /// Samples.
    pub samples: usize,
    /// Speed percentiles 5, 25, 50, 75, 95 (nearest rank), m/s.
    pub speed_percentiles_mps: [f32; 5],
    /// Share standing still (below [`STILL_BELOW_MPS`]).
    pub still: f64,
    /// Share whose plan stops ([`Sample::plans_to_stop`]).
    pub plans_to_stop: f64,
    /// Share whose plan slows ([`Sample::plans_to_slow`]).
    pub plans_to_slow: f64,
    /// Share in which the expert brakes.
    pub brakes: f64,
    /// Share with a pedestrian in view (`None` when a shard has no boxes).
    pub pedestrian_in_view: Option<f64>,
    /// Samples per navigation command index.
    pub commands: BTreeMap<i64, usize>,
}

impl Summary {
    /// Summarises `samples` that came from `shards` shards.
    pub fn of(samples: &[Sample], shards: usize) -> Self {
        let n = samples.len();
        let share = |f: &dyn Fn(&Sample) -> bool| {
            if n == 0 {
                0.0
            } else {
                samples.iter().filter(|s| f(s)).count() as f64 / n as f64
            }
        };
        let mut speeds: Vec<f32> = samples.iter().map(|s| s.speed_mps).collect();
        speeds.sort_by(f32::total_cmp);
        let percentile = |p: f64| -> f32 {
            if speeds.is_empty() {
                return 0.0;
            }
            let rank = (p / 100.0 * n as f64).ceil() as usize;
            speeds[rank.clamp(1, n) - 1]
        };
        let mut commands = BTreeMap::new();
        for s in samples {
            *commands.entry(s.command).or_insert(0) += 1;
        }
        let pedestrian_in_view = samples
            .iter()
            .all(|s| s.pedestrian_in_view.is_some())
            .then(|| share(&|s| s.pedestrian_in_view == Some(true)));
        Self {
            shards,
            samples: n,
            speed_percentiles_mps: [5.0, 25.0, 50.0, 75.0, 95.0].map(percentile),
            still: share(&Sample::still),
            plans_to_stop: share(&Sample::plans_to_stop),
            plans_to_slow: share(&Sample::plans_to_slow),
            brakes: share(&Sample::brakes),
            pedestrian_in_view,
            commands,
        }
    }
}

/// A dataset described: every family, and all of it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Description {
    /// Image height and width of the first shard.
    pub image_hw: (i64, i64),
    /// Per family, sorted by name.
    pub families: BTreeMap<String, Summary>,
    /// Every sample.
    pub all: Summary,
}

/// A shard's family: its file name without the extension and a trailing
/// `-<number>`.
pub fn family(path: &std::path::Path) -> String {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    match stem.rsplit_once('-') {
        Some((head, tail))
            if !head.is_empty() && !tail.is_empty() && tail.bytes().all(|b| b.is_ascii_digit()) =>
        {
            head.to_owned()
        }
        _ => stem,
    }
}

/// Reads the labels of every shard in `paths` (images of any size, one
/// shard in memory at a time) and describes them.
pub fn describe(paths: &[PathBuf]) -> Result<Description, DatasetError> {
    let mut by_family: BTreeMap<String, (Vec<Sample>, usize)> = BTreeMap::new();
    let mut image_hw = None;
    for path in paths {
        let ([images, speed, command, _target, waypoints, controls], detection) =
            read_shard(path, image_hw)?;
        let size = images.size();
        image_hw.get_or_insert((size[2], size[3]));
        let corrupt = |e: tch::TchError| DatasetError::Corrupt {
            path: path.clone(),
            reason: e.to_string(),
        };
        let speed = Vec::<f32>::try_from(&speed).map_err(corrupt)?;
        let command = Vec::<i64>::try_from(&command).map_err(corrupt)?;
        let waypoints = Vec::<f32>::try_from(&waypoints.flatten(0, -1)).map_err(corrupt)?;
        let controls = Vec::<f32>::try_from(&controls.flatten(0, -1)).map_err(corrupt)?;
        let pedestrians = match detection {
            Some((_, classes)) => Some(
                Vec::<bool>::try_from(&classes.eq(PEDESTRIAN_CLASS).any_dim(1, false))
                    .map_err(corrupt)?,
            ),
            None => None,
        };
        let entry = by_family.entry(family(path)).or_default();
        entry.1 += 1;
        for (i, (&speed_mps, &command)) in speed.iter().zip(&command).enumerate() {
            let w = &waypoints[i * 2 * NUM_WAYPOINTS..(i + 1) * 2 * NUM_WAYPOINTS];
            entry.0.push(Sample {
                speed_mps,
                waypoints: std::array::from_fn(|k| [w[2 * k], w[2 * k + 1]]),
                brake: controls[i * 3 + 2],
                command,
                pedestrian_in_view: pedestrians.as_ref().map(|p| p[i]),
            });
        }
    }
    let all: Vec<Sample> = by_family
        .values()
        .flat_map(|(s, _)| s.iter().copied())
        .collect();
    if all.is_empty() {
        let shown: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
        return Err(DatasetError::Empty(if shown.is_empty() {
            "the given paths (no .safetensors shards there)".into()
        } else {
            shown.join(", ")
        }));
    }
    Ok(Description {
        image_hw: image_hw.unwrap_or_default(),
        all: Summary::of(&all, paths.len()),
        families: by_family
            .into_iter()
            .map(|(name, (samples, shards))| (name, Summary::of(&samples, shards)))
            .collect(),
    })
}

impl Description {
    /// The description as a table, one row per family and one for all.
    pub fn table(&self) -> String {
        let pct = |x: f64| format!("{:.1}", 100.0 * x);
        let mut out = format!(
            "{:<24} {:>6} {:>8} {:>16} {:>7} {:>7} {:>7} {:>7} {:>11}\n",
            "family",
            "shards",
            "samples",
            "speed p5/50/95",
            "still%",
            "stops%",
            "slows%",
            "brakes%",
            "pedestrian%"
        );
        let rows = self
            .families
            .iter()
            .map(|(name, s)| (name.as_str(), s))
            .chain(std::iter::once(("all", &self.all)));
        for (name, s) in rows {
            let [p5, _, p50, _, p95] = s.speed_percentiles_mps;
            out += &format!(
                "{:<24} {:>6} {:>8} {:>16} {:>7} {:>7} {:>7} {:>7} {:>11}\n",
                name,
                s.shards,
                s.samples,
                format!("{p5:.1}/{p50:.1}/{p95:.1}"),
                pct(s.still),
                pct(s.plans_to_stop),
                pct(s.plans_to_slow),
                pct(s.brakes),
                s.pedestrian_in_view.map_or("-".into(), pct),
            );
        }
        out
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn sample(speed_mps: f32, steps_m: [f32; 4], brake: f32) -> Sample {
        let mut x = 0.0;
        let waypoints = steps_m.map(|d| {
            x += d;
            [x, 0.0]
        });
        Sample {
            speed_mps,
            waypoints,
            brake,
            command: 0,
            pedestrian_in_view: None,
        }
    }

    #[test]
    fn a_plan_stops_slows_or_keeps_its_speed_by_its_steps() {
        // 8 m/s, 4 m per half second: cruising.
        let cruise = sample(8.0, [4.0, 4.0, 4.0, 4.0], 0.0);
        assert!(!cruise.plans_to_stop() && !cruise.plans_to_slow() && !cruise.still());
        // Braking to a stop within the horizon: 3 + 1.5 + 0.5 + 0 m.
        let braking = sample(6.0, [3.0, 1.5, 0.5, 0.0], 0.6);
        assert!(!braking.plans_to_stop() && braking.plans_to_slow() && braking.brakes());
        // Standing and planning to stay: both still and a stop plan; a
        // plan cannot slow from standing.
        let standing = sample(0.1, [0.2, 0.1, 0.05, 0.0], 1.0);
        assert!(standing.still() && standing.plans_to_stop() && !standing.plans_to_slow());
        // The last step just at three quarters of the first is not slowing.
        assert!(!sample(4.0, [2.0, 2.0, 1.8, 1.5], 0.0).plans_to_slow());
        assert!(sample(4.0, [2.0, 2.0, 1.8, 1.49], 0.0).plans_to_slow());
    }

    #[test]
    fn a_summary_counts_shares_and_nearest_rank_percentiles() {
        let mut samples: Vec<Sample> = (1..=20)
            .map(|k| sample(k as f32, [4.0, 4.0, 4.0, 4.0], 0.0))
            .collect();
        samples[0] = sample(0.0, [0.0; 4], 1.0);
        samples[1].command = 3;
        let s = Summary::of(&samples, 2);
        assert_eq!(s.samples, 20);
        assert_eq!(s.shards, 2);
        // Nearest rank of 20 sorted speeds (0, 2, 3, ..., 20): the 1st,
        // 5th, 10th, 15th and 19th.
        assert_eq!(s.speed_percentiles_mps, [0.0, 5.0, 10.0, 15.0, 19.0]);
        assert_eq!(s.still, 0.05);
        assert_eq!(s.plans_to_stop, 0.05);
        assert_eq!(s.brakes, 0.05);
        assert_eq!(s.plans_to_slow, 0.0);
        assert_eq!(s.pedestrian_in_view, None);
        assert_eq!(s.commands, BTreeMap::from([(0, 19), (3, 1)]));
        // With boxes in every sample the pedestrian share is counted.
        for (k, s) in samples.iter_mut().enumerate() {
            s.pedestrian_in_view = Some(k < 5);
        }
        assert_eq!(Summary::of(&samples, 2).pedestrian_in_view, Some(0.25));
    }

    #[test]
    fn a_family_is_the_shard_name_without_its_number() {
        let f = |s: &str| family(std::path::Path::new(s));
        assert_eq!(f("data/town-loop-3.safetensors"), "town-loop");
        assert_eq!(
            f("data/intersection-left-12.safetensors"),
            "intersection-left"
        );
        assert_eq!(f("data/recorded.safetensors"), "recorded");
        assert_eq!(f("data/run-a.safetensors"), "run-a");
        assert_eq!(f("data/-3.safetensors"), "-3");
    }
}
