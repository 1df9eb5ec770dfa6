//! `detrive expert train` end to end with a real MuJoCo world over Zenoh
//! (and a SUMO world with two egos):
//! the same seed gives the same training, a resumed run continues from its
//! checkpoint, `detrive eval` drives the trained expert, `detrive expert
//! collect` records imitation data with it as the teacher and `detrive
//! dagger --teacher` labels a student's states with its rollouts.

use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::{Result, anyhow, ensure};
use detrive_tests::{completed, detrive};
use serde_json::Value;

/// A tiny run: one world, a curve, updates of 48 steps at 48 px.
const TRAIN: &[&str] = &["expert", "train", "--worlds", "1", "--scenario", "curve-0"];

/// Tiny updates: 48 steps a vehicle, 48 px, short episodes.
const TINY: &[&str] = &[
    "--max-episode-steps",
    "150",
    "--steps-per-vehicle",
    "48",
    "--minibatch",
    "16",
    "--epochs",
    "2",
    "--bev-size",
    "48",
];

fn out_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("detrive-expert-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn train(out: &Path, extra: &[&str]) -> Result<String> {
    train_episodes(out, "150", extra)
}

/// [`train`] with episodes of `steps` steps instead of [`TINY`]'s.
fn train_episodes(out: &Path, steps: &str, extra: &[&str]) -> Result<String> {
    let mut args = [TRAIN, TINY].concat();
    let at = args.iter().position(|a| *a == "--max-episode-steps");
    if let Some(value) = at.and_then(|i| args.get_mut(i + 1)) {
        *value = steps;
    }
    let out_s = out.to_str().ok_or_else(|| anyhow!("path"))?;
    args.extend(["--out", out_s]);
    args.extend(extra);
    let mut cmd = detrive(&args).map_err(|e| anyhow!(e))?;
    let output = cmd.output()?;
    ensure!(
        output.status.success(),
        "expert train failed:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    Ok(String::from_utf8_lossy(&output.stderr).into_owned())
}

fn log(out: &Path) -> Result<Vec<Value>> {
    let text = std::fs::read_to_string(out.join("expert_log.json"))?;
    Ok(serde_json::from_str(&text)?)
}

/// The tensor bytes of a safetensors file (after its JSON header, whose
/// metadata holds wall times).
fn tensor_bytes(path: &Path) -> Result<Vec<u8>> {
    let bytes = std::fs::read(path)?;
    ensure!(bytes.len() > 8, "{} is too short", path.display());
    let header = u64::from_le_bytes(bytes[..8].try_into()?) as usize;
    Ok(bytes[8 + header..].to_vec())
}

/// The JSON header of a safetensors file's bytes.
fn shard_header(bytes: &[u8]) -> Result<Value> {
    ensure!(bytes.len() > 8, "not a safetensors file");
    let len = u64::from_le_bytes(bytes[..8].try_into()?) as usize;
    Ok(serde_json::from_slice(&bytes[8..8 + len])?)
}

/// The scenario seeds of a world log's episodes ("episode 1 of 1:
/// curve-0 (curve, seed 123, noon)").
fn episode_seeds(world_log: &str) -> Vec<u64> {
    world_log
        .lines()
        .filter(|l| l.contains(" episode "))
        .filter_map(|l| l.split(", seed ").nth(1)?.split(',').next()?.parse().ok())
        .collect()
}

/// The fields of a log line that do not depend on wall time.
fn learnt(line: &Value) -> Value {
    let mut line = line.clone();
    if let Some(map) = line.as_object_mut() {
        map.remove("rollout_s");
        map.remove("update_s");
    }
    line
}

#[test]
fn training_is_deterministic_for_a_seed_and_a_resumed_run_continues() -> Result<()> {
    let (a, b) = (out_dir("a"), out_dir("b"));
    let progress = train(&a, &["--updates", "2", "--seed", "5"])?;
    ensure!(
        progress.contains("update 2/2") && a.join("rewards.png").is_file(),
        "no progress line or no curves:\n{progress}"
    );
    train(&b, &["--updates", "2", "--seed", "5"])?;
    let (log_a, log_b) = (log(&a)?, log(&b)?);
    assert_eq!(log_a.len(), 2);
    for (x, y) in log_a.iter().zip(&log_b) {
        assert_eq!(learnt(x), learnt(y), "the same seed trained otherwise");
    }
    assert_eq!(log_a[1]["total_steps"], 96);
    let (ta, tb) = (
        tensor_bytes(&a.join("last.safetensors"))?,
        tensor_bytes(&b.join("last.safetensors"))?,
    );
    ensure!(ta == tb, "the same seed gave other weights");

    // Another seed learns something else.
    let c = out_dir("c");
    train(&c, &["--updates", "1", "--seed", "6"])?;
    ensure!(
        learnt(&log(&c)?[0]) != learnt(&log_a[0]),
        "seed 6 trained like seed 5"
    );

    // Imitating the rule-based expert: the world labels every step with its
    // controls, and the update learns them too, the second also on 16 of
    // the first rollout's labelled states (the memory). The first rollout
    // is the same network's, so it drives the same; the weights come out
    // otherwise.
    let i = out_dir("imitate");
    let flags = ["--updates", "2", "--seed", "5", "--imitate", "1"];
    let progress = train(&i, &[&flags[..], &["--imitate-memory", "16"]].concat())?;
    ensure!(
        progress.contains("imitation L1") && progress.contains("past rollouts"),
        "no imitation or no memory in the progress line:\n{progress}"
    );
    let log_i = log(&i)?;
    assert_eq!(log_i[0]["memory_states"], 0);
    assert_eq!(log_i[1]["memory_states"], 16);
    ensure!(
        log_i[1]["memory_braking_share"]
            .as_f64()
            .is_some_and(|x| (0.0..=1.0).contains(&x)),
        "no braking share: {}",
        log_i[1]
    );
    ensure!(
        log_i[1]["memory_imitation_loss"]
            .as_f64()
            .is_some_and(|x| x.is_finite() && x > 0.0),
        "no term on the memory: {}",
        log_i[1]
    );
    for line in &log_i {
        assert_eq!(
            line["labelled"], line["samples"],
            "a step without its label"
        );
        ensure!(
            line["imitation_loss"]
                .as_f64()
                .is_some_and(|x| x.is_finite() && x != 0.0)
        );
    }
    for line in &log_a {
        assert_eq!(line["labelled"], 0, "labels without --imitate");
    }
    assert_eq!(log_i[0]["mean_reward"], log_a[0]["mean_reward"]);
    ensure!(
        tensor_bytes(&i.join("last.safetensors"))? != ta,
        "imitation changed nothing"
    );

    // Mode episodes: with 20-step episodes some of each update's are
    // driven with the policy's mode, learnt by the imitation term only.
    let m = out_dir("mode");
    let flags = ["--updates", "2", "--seed", "5", "--imitate", "1"];
    let progress = train_episodes(
        &m,
        "20",
        &[&flags[..], &["--mode-episodes", "0.5"]].concat(),
    )?;
    ensure!(
        progress.contains("mode episodes"),
        "no mode episodes in the progress line:\n{progress}"
    );
    let log_m = log(&m)?;
    let count = |key: &str| log_m.iter().filter_map(|l| l[key].as_u64()).sum::<u64>();
    ensure!(
        count("samples") > 0 && count("mode_steps") > 0,
        "sampled {} and mode {} steps",
        count("samples"),
        count("mode_steps")
    );
    for line in &log_m {
        // Every step is labelled; PPO's rows are the sampled ones.
        assert_eq!(line["labelled"], line["samples"]);
        if line["mode_steps"].as_u64() > Some(0) && line["samples"].as_u64() > Some(0) {
            ensure!(
                line["mode_imitation_loss"]
                    .as_f64()
                    .is_some_and(|x| x.is_finite() && x > 0.0),
                "no term on the mode episodes: {line}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&m);

    // Without --resume an existing run is refused; with it, it goes on.
    let refused = train(&a, &["--updates", "1", "--seed", "5"]);
    let message = format!("{:?}", refused.err());
    ensure!(message.contains("--resume"), "not refused: {message}");
    let world_log = a.join("world-0.log");
    let before = std::fs::read_to_string(&world_log)?;
    let resumed = train(&a, &["--updates", "1", "--resume", "--seed", "5"])?;
    ensure!(
        resumed.contains("resuming after update 2"),
        "no resume line:\n{resumed}"
    );
    let log_r = log(&a)?;
    assert_eq!(log_r.len(), 3);
    assert_eq!(learnt(&log_r[1]), learnt(&log_a[1]), "history kept");
    assert_eq!(log_r[2]["update"], 3);
    assert_eq!(log_r[2]["total_steps"], 144, "the step count continues");
    ensure!(
        tensor_bytes(&a.join("last.safetensors"))? != ta,
        "the resumed run did not change the weights"
    );
    // Its world goes on with new rounds: none of its scenarios' seeds is
    // one the first run drove (the world log is appended to).
    let after = std::fs::read_to_string(&world_log)?;
    let (old_seeds, new_seeds) = (
        episode_seeds(&before),
        episode_seeds(after.get(before.len()..).unwrap_or_default()),
    );
    ensure!(
        !old_seeds.is_empty() && !new_seeds.is_empty(),
        "no episodes logged:\n{after}"
    );
    ensure!(
        new_seeds.iter().all(|s| !old_seeds.contains(s)),
        "the resumed run drove seeds again: {old_seeds:?} then {new_seeds:?}"
    );

    // The trained expert drives a route of the validation split over the
    // bridge from the bird's-eye view.
    let eval_out = out_dir("eval");
    let checkpoint = a.join("last.safetensors");
    let mut eval = detrive(&[
        "eval",
        "--policy",
        checkpoint.to_str().unwrap_or_default(),
        "--scenario",
        "val-straight-0",
        "--max-steps",
        "60",
        "--out",
        eval_out.to_str().unwrap_or_default(),
    ])
    .map_err(|e| anyhow!(e))?;
    completed(&mut eval).map_err(|e| anyhow!(e))?;
    let results: Value =
        serde_json::from_str(&std::fs::read_to_string(eval_out.join("results.json"))?)?;
    assert_eq!(results["steps"], 60, "{results:#}");
    assert_eq!(results["fallbacks"], 0, "{results:#}");
    assert_eq!(results["routes"].as_array().map(Vec::len), Some(1));

    // As the collector's teacher: its controls and its logged future label
    // every other step that has 2 s of future (80 steps, poses 0 to 80:
    // steps 0, 2, ..., 40 have 40 steps after them).
    let data = out_dir("data");
    let mut collect = detrive(&[
        "expert",
        "collect",
        "--checkpoint",
        checkpoint.to_str().unwrap_or_default(),
        "--scenario",
        "curve-0",
        "--max-steps",
        "80",
        "--out",
        data.to_str().unwrap_or_default(),
    ])
    .map_err(|e| anyhow!(e))?;
    completed(&mut collect).map_err(|e| anyhow!(e))?;
    let shard = std::fs::read(data.join("curve-0.safetensors"))?;
    let header = shard_header(&shard)?;
    assert_eq!(header["waypoints"]["shape"], serde_json::json!([21, 4, 2]));
    assert_eq!(header["controls"]["shape"], serde_json::json!([21, 3]));
    let teacher = header["__metadata__"]["detrive.dataset"]
        .as_str()
        .unwrap_or_default();
    ensure!(teacher.contains("rl-expert"), "{teacher}");

    // Its exported network teaches the same, and two collectors at once
    // (every other scenario each) write the same shards as one.
    let export_dir = out_dir("exported");
    std::fs::create_dir_all(&export_dir)?;
    let exported = export_dir.join("expert.safetensors");
    let mut export = detrive(&[
        "expert",
        "export",
        "--checkpoint",
        checkpoint.to_str().unwrap_or_default(),
        "--out",
        exported.to_str().unwrap_or_default(),
    ])
    .map_err(|e| anyhow!(e))?;
    completed(&mut export).map_err(|e| anyhow!(e))?;
    // Fine-tuning from the exported network: its log carries on and the
    // update count continues (`--start turns`: the curve has no turn, so
    // the world starts anywhere on it).
    let tuned = out_dir("tuned");
    let exported_s = exported.to_str().unwrap_or_default();
    let progress = train(
        &tuned,
        &[
            "--init",
            exported_s,
            "--start",
            "turns",
            "--updates",
            "1",
            "--seed",
            "5",
        ],
    )?;
    ensure!(
        progress.contains("after update 3") && progress.contains("update 4/4"),
        "no start line or no progress:\n{progress}"
    );
    let log_t = log(&tuned)?;
    assert_eq!(log_t.len(), 4);
    for (x, y) in log_t.iter().zip(&log_r) {
        assert_eq!(learnt(x), learnt(y), "the parent's log changed");
    }
    assert_eq!(log_t[3]["total_steps"], 192);
    ensure!(
        tensor_bytes(&tuned.join("last.safetensors"))? != tensor_bytes(&checkpoint)?,
        "fine-tuning did not change the weights"
    );

    let parted = out_dir("data-parts");
    let mut collect = detrive(&[
        "expert",
        "collect",
        "--checkpoint",
        exported.to_str().unwrap_or_default(),
        "--parts",
        "2",
        "--scenario",
        "curve-0",
        "--scenario",
        "straight-lanes-0",
        "--max-steps",
        "80",
        "--out",
        parted.to_str().unwrap_or_default(),
    ])
    .map_err(|e| anyhow!(e))?;
    completed(&mut collect).map_err(|e| anyhow!(e))?;
    ensure!(
        std::fs::read(parted.join("curve-0.safetensors"))? == shard,
        "the exported expert in two parts collected another curve-0"
    );
    let outcomes: Value = serde_json::from_str(&std::fs::read_to_string(
        parted.join("student_outcomes.json"),
    )?)?;
    let driven: Vec<&str> = outcomes
        .as_array()
        .map(|rows| rows.iter().filter_map(|r| r["scenario"].as_str()).collect())
        .unwrap_or_default();
    assert_eq!(driven, ["curve-0", "straight-lanes-0"], "{outcomes:#}");

    // As DAgger's teacher: an (untrained) student drives a validation
    // route, and from each recorded state (every 4th of 40) the expert
    // drives the world itself for 2 s over a second world: every label is
    // its own, 40 of its steps each, and the student retrains on them and
    // on all the old data (`--mix all`: both shards of the two-part
    // collection, where half would take one).
    let dagger = out_dir("dagger");
    std::fs::create_dir_all(&dagger)?;
    let student = dagger.join("student.safetensors");
    let student_s = student.to_str().unwrap_or_default();
    let mut init = detrive(&["model", "init", "--config", "compact", "--out", student_s])
        .map_err(|e| anyhow!(e))?;
    completed(&mut init).map_err(|e| anyhow!(e))?;
    let out = dagger.join("run");
    #[rustfmt::skip]
    let mut run = detrive(&[
        "dagger", "--init", student_s,
        "--data", parted.to_str().unwrap_or_default(), "--mix", "all",
        "--teacher", checkpoint.to_str().unwrap_or_default(),
        "--out", out.to_str().unwrap_or_default(),
        "--iterations", "1", "--suite", "validation", "--scenario-stride", "15",
        "--every", "4", "--max-steps", "40", "--epochs", "1", "--batch", "4",
    ])
    .map_err(|e| anyhow!(e))?;
    completed(&mut run).map_err(|e| anyhow!(e))?;
    let iter = out.join("iter1");
    let header = shard_header(&std::fs::read(iter.join("new/val-straight-0.safetensors"))?)?;
    assert_eq!(header["waypoints"]["shape"], serde_json::json!([10, 4, 2]));
    let meta: Value = serde_json::from_str(
        header["__metadata__"]["detrive.dataset"]
            .as_str()
            .unwrap_or_default(),
    )?;
    assert_eq!(meta["teacher"], "rl-expert", "{meta:#}");
    assert_eq!(meta["student"], true, "{meta:#}");
    let outcomes: Value = serde_json::from_str(&std::fs::read_to_string(
        iter.join("new/student_outcomes_part0of15.json"),
    )?)?;
    assert_eq!(outcomes[0]["steps"], 40, "{outcomes:#}");
    assert_eq!(outcomes[0]["teacher_fell_back"], 0, "{outcomes:#}");
    let teacher: Value =
        serde_json::from_str(&std::fs::read_to_string(iter.join("teacher.json"))?)?;
    assert_eq!(teacher["policy"], "rl-expert");
    assert_eq!(teacher["steps_served"], 400, "{teacher:#}");
    ensure!(
        iter.join("model/best.safetensors").is_file(),
        "no retrained student"
    );
    let mixed: Vec<String> =
        serde_json::from_str(&std::fs::read_to_string(iter.join("mix.json"))?)?;
    assert_eq!(mixed.len(), 2, "{mixed:?}");

    for dir in [a, b, c, eval_out, data, parted, export_dir, dagger] {
        let _ = std::fs::remove_dir_all(dir);
    }
    Ok(())
}

/// SUMO, two egos in one world: the learner serves them one batch each
/// (the batcher does not wait for both). A vehicle whose share is full
/// must not wait for its world-mate, which shares its simulator: it did,
/// each update stalled for the 60 s timeout and went on without the other.
#[test]
fn sumo_trains_two_egos_of_one_world_deterministically_without_waiting_one_out() -> Result<()> {
    let run = |name: &str| -> Result<(Vec<Value>, Vec<u8>)> {
        let out = out_dir(name);
        let sumo = [
            "expert",
            "train",
            "--sim",
            "sumo",
            "--worlds",
            "1",
            "--vehicles",
            "2",
            "--scenario",
            "sumo-train-grid3-0",
        ];
        let budget = ["--updates", "2", "--seed", "5", "--out"];
        let mut cmd = detrive(&[&sumo[..], TINY, &budget].concat()).map_err(|e| anyhow!(e))?;
        completed(cmd.arg(&out)).map_err(|e| anyhow!(e))?;
        let run = (log(&out)?, tensor_bytes(&out.join("last.safetensors"))?);
        let _ = std::fs::remove_dir_all(&out);
        Ok(run)
    };
    let (log_a, weights_a) = run("sumo-a")?;
    assert_eq!(log_a.len(), 2);
    for line in &log_a {
        assert_eq!(line["missing_vehicles"], serde_json::json!([]), "{line}");
        assert_eq!(line["samples"], 96, "both egos' shares: {line}");
    }
    let (log_b, weights_b) = run("sumo-b")?;
    for (x, y) in log_a.iter().zip(&log_b) {
        assert_eq!(learnt(x), learnt(y), "the same seed trained otherwise");
    }
    ensure!(weights_a == weights_b, "the same seed gave other weights");
    Ok(())
}

#[test]
fn sigterm_stops_a_training_its_simulators_and_keeps_its_last_update() -> Result<()> {
    use std::os::unix::process::CommandExt;
    // A supervisor (a job scheduler, `timeout`, CI) signals the trainer
    // alone: it must stop its simulators too (a SIGTERM used to kill it
    // and leave them running). Ctrl-C (SIGINT, to the whole group) takes
    // the same path.
    let out = out_dir("sigterm");
    let out_s = out.to_str().ok_or_else(|| anyhow!("path"))?;
    let mut cmd = detrive(&[TRAIN, TINY, &["--out", out_s, "--updates", "1000"]].concat())
        .map_err(|e| anyhow!(e))?;
    cmd.process_group(0);
    let mut proc = detrive_tests::Proc::spawn("expert train", &mut cmd).map_err(|e| anyhow!(e))?;
    proc.wait_for_stderr("update 1/1000", Duration::from_secs(180))
        .map_err(|e| anyhow!(e))?;
    let sent = std::process::Command::new("kill")
        .args(["-TERM", &proc.pid().to_string()])
        .status()?;
    ensure!(sent.success(), "kill -TERM failed");
    let group = format!("-{}", proc.pid());
    let output = proc
        .finish(Duration::from_secs(60))
        .map_err(|e| anyhow!(e))?;
    ensure!(!output.success, "a stopped run reported success");
    ensure!(
        output.stderr.contains("stopped by a signal after update")
            && output.stderr.contains("--resume"),
        "{}",
        output.stderr
    );
    ensure!(!log(&out)?.is_empty() && out.join("last.safetensors").is_file());
    // Nothing of the run is left: its simulator is gone with it.
    let alive = std::process::Command::new("kill")
        .args(["-0", "--", &group])
        .stderr(std::process::Stdio::null())
        .status()?;
    ensure!(
        !alive.success(),
        "a simulator of the stopped run is still running"
    );
    let _ = std::fs::remove_dir_all(out);
    Ok(())
}

#[test]
fn bad_invocations_say_what_is_wrong() -> Result<()> {
    let out = out_dir("bad");
    let out_s = out.to_str().unwrap_or_default();
    let run = |args: &[&str]| -> Result<String> {
        let output = detrive(args).map_err(|e| anyhow!(e))?.output()?;
        ensure!(!output.status.success(), "{args:?} succeeded");
        Ok(String::from_utf8_lossy(&output.stderr).into_owned())
    };
    let no_budget = run(&["expert", "train", "--out", out_s])?;
    ensure!(no_budget.contains("--updates"), "{no_budget}");
    let one_update = ["expert", "train", "--out", out_s, "--updates", "1"];
    let nothing = run(&[&one_update[..], &["--resume"]].concat())?;
    ensure!(nothing.contains("last.safetensors"), "{nothing}");
    let negative = run(&[&one_update[..], &["--imitate=-1"]].concat())?;
    ensure!(negative.contains("weight of 0 or more"), "{negative}");
    let memory = run(&[&one_update[..], &["--imitate-memory", "64"]].concat())?;
    ensure!(memory.contains("give --imitate too"), "{memory}");
    let braking = run(&[
        &one_update[..],
        &["--imitate", "1", "--imitate-braking", "0.25"],
    ]
    .concat())?;
    ensure!(braking.contains("give --imitate-memory too"), "{braking}");
    let over = run(&[
        &one_update[..],
        &[
            "--imitate",
            "1",
            "--imitate-memory",
            "64",
            "--imitate-braking",
            "2",
        ],
    ]
    .concat())?;
    ensure!(over.contains("from 0 to 1"), "{over}");
    let mode = run(&[&one_update[..], &["--mode-episodes", "0.5"]].concat())?;
    ensure!(mode.contains("give --imitate too"), "{mode}");
    let all_mode = run(&[&one_update[..], &["--imitate", "1", "--mode-episodes", "1"]].concat())?;
    ensure!(all_mode.contains("under 1"), "{all_mode}");
    let kl = run(&[&one_update[..], &["--target-kl=-0.1"]].concat())?;
    ensure!(kl.contains("0 (off) or more"), "{kl}");
    let decel = run(&[&one_update[..], &["--red-light-decel=-1"]].concat())?;
    ensure!(decel.contains("0 m/s^2 or more"), "{decel}");
    let sumo_anywhere =
        run(&[&one_update[..], &["--sim", "sumo", "--start", "anywhere"]].concat())?;
    ensure!(sumo_anywhere.contains("MuJoCo only"), "{sumo_anywhere}");
    let sumo_turns = run(&[&one_update[..], &["--sim", "sumo", "--start", "turns"]].concat())?;
    ensure!(
        sumo_turns.contains("--start turns is MuJoCo only"),
        "{sumo_turns}"
    );
    let sumo_mixed = run(&[&one_update[..], &["--sim", "sumo", "--start", "mixed"]].concat())?;
    ensure!(
        sumo_mixed.contains("--start mixed is MuJoCo only"),
        "{sumo_mixed}"
    );
    let sumo_lights = run(&[
        &one_update[..],
        &["--sim", "sumo", "--start", "mixed-lights"],
    ]
    .concat())?;
    ensure!(
        sumo_lights.contains("--start mixed-lights is MuJoCo only"),
        "{sumo_lights}"
    );
    // The shipped expert's network is 96 px: a 48 px run cannot start from it.
    let shipped = detrive_tests::repo_root().join("models/expert-rl-mujoco.safetensors");
    let shipped_s = shipped.to_str().unwrap_or_default();
    let small = run(&[&one_update[..], &["--init", shipped_s, "--bev-size", "48"]].concat())?;
    ensure!(
        small.contains("--init") && small.contains("has shape"),
        "{small}"
    );
    let both = run(&[&one_update[..], &["--init", shipped_s, "--resume"]].concat())?;
    ensure!(both.contains("cannot be used with"), "{both}");
    // --expert-action is refused for the rule-based expert, before anything starts.
    let eval_out = out.join("eval");
    let eval_s = eval_out.to_str().unwrap_or_default();
    let rule_based = run(&[
        "eval",
        "--policy",
        "expert",
        "--expert-action",
        "mean",
        "--out",
        eval_s,
    ])?;
    ensure!(
        rule_based.contains("--expert-action is for an RL expert"),
        "{rule_based}"
    );
    let _ = std::fs::remove_dir_all(out);
    Ok(())
}
