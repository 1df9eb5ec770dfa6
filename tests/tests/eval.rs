//! `detrive eval` end to end: the simulator and the agent as separate
//! processes, `results.json` in the leaderboard's layout.

use std::process::Command;

use anyhow::{Result, anyhow, ensure};
use detrive_tests::{binary, init_checkpoint};
use serde_json::Value;

fn eval(args: &[&str]) -> Result<(std::process::Output, std::path::PathBuf)> {
    let out = std::env::temp_dir().join(format!(
        "detrive-eval-{}-{}",
        std::process::id(),
        args.join("-").len()
    ));
    let _ = std::fs::remove_dir_all(&out);
    let output = Command::new(binary("detrive").map_err(|e| anyhow!(e))?)
        .arg("eval")
        .args(args)
        .arg("--out")
        .arg(&out)
        .output()?;
    Ok((output, out))
}

/// The results.json of a successful run (the stderr of a failed one as the error).
fn results(output: &std::process::Output, out: &std::path::Path) -> Result<Value> {
    ensure!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    Ok(serde_json::from_str(&std::fs::read_to_string(
        out.join("results.json"),
    )?)?)
}

#[test]
fn the_expert_scores_a_route_into_results_json() -> Result<()> {
    let (output, out) = eval(&["--policy", "expert", "--scenario", "val-straight-0"])?;
    let results = results(&output, &out)?;
    assert_eq!(results["global"]["driving_score"], 100.0, "{results:#}");
    assert_eq!(results["global"]["route_completion"], 100.0);
    // Figures compare only within a version of the suites (MuJoCo's: 2).
    assert_eq!(results["suites_version"], 2, "{results:#}");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("suites version 2 "), "{stderr}");
    let per_km = results["global"]["infractions_per_km"]
        .as_object()
        .cloned()
        .unwrap_or_default();
    for key in [
        "collisions_pedestrian",
        "collisions_vehicle",
        "collisions_layout",
        "red_light",
        "stop_sign",
        "outside_route_lanes",
        "route_deviation",
        "route_timeout",
        "agent_blocked",
    ] {
        assert!(per_km.contains_key(key), "{key} missing: {per_km:?}");
    }
    let routes = results["routes"].as_array().cloned().unwrap_or_default();
    assert_eq!(routes.len(), 1);
    assert_eq!(routes[0]["status"], "route_completed");
    assert!(String::from_utf8_lossy(&output.stderr).contains("driving score (mean)"));
    let plot = std::fs::read(out.join("plots/val-straight-0.png"))?;
    assert!(
        plot.starts_with(b"\x89PNG\r\n\x1a\n"),
        "the trajectory plot is a PNG"
    );
    let timeline = std::fs::read(out.join("plots/val-straight-0-timeline.png"))?;
    assert!(
        timeline.starts_with(b"\x89PNG\r\n\x1a\n"),
        "and its timeline"
    );
    // The step-by-step trace: a header and a row per simulated step.
    let csv = std::fs::read_to_string(out.join("plots/val-straight-0.csv"))?;
    assert!(csv.starts_with("time_s,x_m,y_m,speed_mps,steer,throttle,brake,"));
    assert_eq!(
        Some(csv.lines().count() as u64 - 1),
        results["steps"].as_u64()
    );
    assert!(
        !out.join("video").exists(),
        "the expert has no predictions to film"
    );
    Ok(())
}

#[test]
fn a_checkpoint_drives_over_the_bridge_with_every_step_answered() -> Result<()> {
    let checkpoint = init_checkpoint("compact").map_err(|e| anyhow!(e))?;
    let path = checkpoint.to_string_lossy().into_owned();
    let (output, out) = eval(&[
        "--policy",
        &path,
        "--scenario",
        "val-intersection-left-0",
        "--max-steps",
        "40",
    ])?;
    let results = results(&output, &out)?;
    assert_eq!(results["steps"], 40, "{results:#}");
    assert_eq!(results["fallbacks"], 0, "{results:#}");
    assert_eq!(results["routes"][0]["status"], "aborted");
    let agent: Value = serde_json::from_str(&std::fs::read_to_string(out.join("agent.json"))?)?;
    assert_eq!(agent["steps_served"], 40);
    // The front-camera video, named after its route, finished (GIF trailer).
    let gif = std::fs::read(out.join("video/val-intersection-left-0-ego0.gif"))?;
    assert!(
        gif.starts_with(b"GIF89a") && gif.ends_with(&[0x3b]),
        "{} bytes",
        gif.len()
    );
    assert!(out.join("plots/val-intersection-left-0.png").is_file());
    // The model drove: each row says what the rule-based expert would have done.
    let csv = std::fs::read_to_string(out.join("plots/val-intersection-left-0.csv"))?;
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|r| r.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 40);
    for row in &rows {
        let brake: f64 = row[11].parse()?;
        assert!((0.0..=1.0).contains(&brake), "{row:?}");
    }
    Ok(())
}

#[test]
fn repetitions_drive_the_suite_again_and_score_each_repetition() -> Result<()> {
    let (output, out) = eval(&[
        "--policy",
        "expert",
        "--scenario",
        "val-town-0",
        "--max-steps",
        "30",
        "--repetitions",
        "2",
    ])?;
    let results = results(&output, &out)?;
    let routes: Vec<&str> = results["routes"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|r| r["route"].as_str())
        .collect();
    assert_eq!(routes, ["val-town-0", "val-town-0-rep2"], "{results:#}");
    assert_eq!(results["steps"], 60);
    let repetitions: Vec<u64> = results["repetitions"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|r| r["repetition"].as_u64())
        .collect();
    assert_eq!(repetitions, [1, 2], "{results:#}");
    // Each repetition's figures are its own route's, here one route each.
    for (k, route) in results["routes"]
        .as_array()
        .into_iter()
        .flatten()
        .enumerate()
    {
        assert_eq!(
            results["repetitions"][k]["driving_score"], route["driving_score"],
            "{results:#}"
        );
    }
    assert!(out.join("plots/val-town-0-rep2.csv").is_file());
    assert!(String::from_utf8_lossy(&output.stderr).contains("repetition 2"));
    // Zero repetitions is refused before anything starts.
    let (output, _) = eval(&["--policy", "expert", "--repetitions", "0"])?;
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("--repetitions"));
    Ok(())
}

#[test]
fn a_missing_checkpoint_is_a_clear_error() -> Result<()> {
    let (output, _) = eval(&[
        "--policy",
        "/nonexistent/model.safetensors",
        "--scenario",
        "val-straight-0",
    ])?;
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("/nonexistent/model.safetensors"),
        "{stderr}"
    );
    Ok(())
}

#[test]
fn the_sumo_expert_scores_a_test_route_into_results_json() -> Result<()> {
    let (output, out) = eval(&[
        "--sim",
        "sumo",
        "--policy",
        "expert",
        "--scenario",
        "sumo-test-grid4-0",
    ])?;
    let results = results(&output, &out)?;
    assert_eq!(results["sim"], "sumo", "{results:#}");
    assert_eq!(results["suites_version"], 1, "{results:#}");
    assert_eq!(results["global"]["driving_score"], 100.0, "{results:#}");
    assert_eq!(results["routes"][0]["route"], "sumo-test-grid4-0");
    // SUMO's signals reach the trace: a stop line ahead and its light's state.
    let csv = std::fs::read_to_string(out.join("plots/sumo-test-grid4-0.csv"))?;
    let lights: std::collections::BTreeSet<&str> = csv
        .lines()
        .skip(1)
        .filter_map(|row| row.split(',').nth(8))
        .filter(|light| !light.is_empty())
        .collect();
    assert!(!lights.is_empty(), "no stop line ahead on the whole route");
    assert!(
        lights
            .iter()
            .all(|l| ["red", "yellow", "green"].contains(l)),
        "{lights:?}"
    );
    assert!(out.join("plots/sumo-test-grid4-0-timeline.png").is_file());
    Ok(())
}

#[test]
fn sigterm_stops_an_evaluation_and_its_simulator_and_scores_nothing() -> Result<()> {
    use std::os::unix::process::CommandExt;
    // A supervisor signals `detrive eval` alone. The agent stopped, the
    // simulator drove the route on without it, and the evaluation wrote
    // that drive's score as its result: it must stop the simulator and say
    // so. Ctrl-C (SIGINT, to the whole group) takes the same path.
    let out = std::env::temp_dir().join(format!("detrive-eval-{}-sigterm", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let expert = detrive_tests::repo_root().join("models/expert-rl-mujoco.safetensors");
    let mut cmd = Command::new(binary("detrive").map_err(|e| anyhow!(e))?);
    cmd.arg("eval")
        .arg("--policy")
        .arg(&expert)
        .args(["--scenario", "val-straight-0", "--out"])
        .arg(&out)
        .process_group(0);
    let mut proc = detrive_tests::Proc::spawn("eval", &mut cmd).map_err(|e| anyhow!(e))?;
    proc.wait_for_stderr("serving world=eval", std::time::Duration::from_secs(120))
        .map_err(|e| anyhow!(e))?;
    std::thread::sleep(std::time::Duration::from_secs(1));
    let sent = Command::new("kill")
        .args(["-TERM", &proc.pid().to_string()])
        .status()?;
    ensure!(sent.success(), "kill -TERM failed");
    let group = format!("-{}", proc.pid());
    let output = proc
        .finish(std::time::Duration::from_secs(60))
        .map_err(|e| anyhow!(e))?;
    ensure!(
        !output.success,
        "an interrupted evaluation reported success"
    );
    ensure!(output.stderr.contains("interrupted"), "{}", output.stderr);
    ensure!(
        !out.join("results.json").exists(),
        "an interrupted evaluation wrote results"
    );
    let alive = Command::new("kill")
        .args(["-0", "--", &group])
        .stderr(std::process::Stdio::null())
        .status()?;
    ensure!(!alive.success(), "the simulator outlived the evaluation");
    let _ = std::fs::remove_dir_all(out);
    Ok(())
}
