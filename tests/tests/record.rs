//! Recording and replay: `detrive record` writes a world's keys into MCAP
//! while the fake simulator and `detrive serve` run; the file decodes
//! message by message, a killed recorder leaves a readable file, and
//! `detrive replay` republishes exactly what was recorded.

use std::collections::BTreeMap;
use std::process::Command;
use std::time::Duration;

use anyhow::{Result, anyhow, ensure};
use detrive_bridge::ZenohArgs;
use detrive_bridge::record::read;
use detrive_protocol::codec;
use detrive_tests::{Proc, agent, binary, fake_simulator, free_port};

fn scratch(name: &str) -> Result<std::path::PathBuf> {
    let dir = std::env::temp_dir().join(format!("detrive-record-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir)?;
    Ok(dir)
}

/// A recorder listening on its own port (started first, so it misses nothing).
fn recorder(port: u16, world: &str, out: &std::path::Path, extra: &[&str]) -> Result<Proc> {
    let mut cmd = Command::new(binary("detrive").map_err(|e| anyhow!(e))?);
    cmd.args(["record", "--listen"])
        .arg(format!("tcp/127.0.0.1:{port}"))
        .args(["--world", world, "--out"])
        .arg(out)
        .args(extra);
    let mut proc = Proc::spawn("recorder", &mut cmd).map_err(|e| anyhow!(e))?;
    proc.wait_for_stderr("recording", Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    Ok(proc)
}

/// Simulator listening on `sim`, connected to the recorder on `rec`; the
/// agent connects to both.
fn drive(world: &str, sim: u16, rec: u16, steps: &str, pace: bool) -> Result<(Proc, Proc)> {
    let rec_endpoint = format!("tcp/127.0.0.1:{rec}");
    let mut args = vec![
        "--world",
        world,
        "--vehicles",
        "2",
        "--steps",
        steps,
        "--connect",
        &rec_endpoint,
    ];
    if pace {
        args.extend(["--pace", "--rate-hz", "20"]);
    }
    let simulator = fake_simulator(sim, &args).map_err(|e| anyhow!(e))?;
    let served = agent(
        sim,
        &[
            "--world",
            world,
            "--exit-with-world",
            "--connect",
            &rec_endpoint,
        ],
    )
    .map_err(|e| anyhow!(e))?;
    Ok((simulator, served))
}

#[test]
fn a_recording_holds_every_step_and_replays_exactly() -> Result<()> {
    let dir = scratch("full")?;
    let file = dir.join("rec.mcap");
    let (sim_port, rec_port) = (free_port()?, free_port()?);
    let rec = recorder(rec_port, "rec", &file, &["--exit-with-world"])?;
    let (sim, served) = drive("rec", sim_port, rec_port, "60", false)?;
    let sim_out = sim
        .finish(Duration::from_secs(120))
        .map_err(|e| anyhow!(e))?;
    ensure!(sim_out.success, "simulator failed:\n{}", sim_out.stderr);
    served
        .finish(Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    let rec_out = rec
        .finish(Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    ensure!(rec_out.success, "recorder failed:\n{}", rec_out.stderr);
    let report: serde_json::Value = serde_json::from_str(&rec_out.stdout)?;
    for family in ["camera", "speed", "route", "action"] {
        assert_eq!(report["by_family"][family], 120, "{report:#}");
    }
    assert_eq!(report["dropped"], 0, "{report:#}");

    // Every message decodes, and each vehicle's frames are steps 0..60 in order.
    let (messages, summary) = read(&file)?;
    assert!(!summary.truncated);
    assert_eq!(summary.messages, report["messages"].as_u64().unwrap_or(0));
    let mut steps: BTreeMap<String, Vec<u64>> = BTreeMap::new();
    for m in &messages {
        let decoded = codec::decode_any(&m.payload).map_err(|e| anyhow!("{}: {e}", m.key))?;
        if m.key.contains("/camera/") {
            let header = decoded.header().ok_or_else(|| anyhow!("no header"))?;
            steps.entry(m.key.clone()).or_default().push(header.step);
        }
    }
    assert_eq!(steps.len(), 2);
    for seen in steps.values() {
        assert_eq!(*seen, (0..60).collect::<Vec<u64>>());
    }

    // Replay as fast as possible into a subscriber: the same payloads, key by key.
    let port = free_port()?;
    let runtime = tokio::runtime::Runtime::new()?;
    let (received, replay_log) = runtime.block_on(async {
        let session = ZenohArgs {
            listen: vec![format!("tcp/127.0.0.1:{port}")],
            ..ZenohArgs::default()
        }
        .open()
        .await?;
        // A callback that only appends: the test never holds Zenoh's threads back.
        let got = std::sync::Arc::new(std::sync::Mutex::new(Vec::<(String, Vec<u8>)>::new()));
        let sink = got.clone();
        let sub = session
            .declare_subscriber("detrive/v1/rec/**")
            .callback(move |sample| {
                let item = (
                    sample.key_expr().as_str().to_owned(),
                    sample.payload().to_bytes().into_owned(),
                );
                sink.lock()
                    .unwrap_or_else(std::sync::PoisonError::into_inner)
                    .push(item);
            })
            .await
            .map_err(|e| anyhow!("{e}"))?;
        let replay = Command::new(binary("detrive").map_err(|e| anyhow!(e))?)
            .args(["replay", "--speed", "0", "--connect"])
            .arg(format!("tcp/127.0.0.1:{port}"))
            .arg(&file)
            .output()?;
        ensure!(
            replay.status.success(),
            "{}",
            String::from_utf8_lossy(&replay.stderr)
        );
        let deadline = std::time::Instant::now() + Duration::from_secs(10);
        let count = || got.lock().map_or(0, |g| g.len());
        while count() < messages.len() && std::time::Instant::now() < deadline {
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        sub.undeclare().await.map_err(|e| anyhow!("{e}"))?;
        let got = std::mem::take(
            &mut *got
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner),
        );
        session.close().await.map_err(|e| anyhow!("{e}"))?;
        Ok::<_, anyhow::Error>((got, String::from_utf8_lossy(&replay.stderr).into_owned()))
    })?;
    let by_key = |items: Vec<(String, Vec<u8>)>| {
        let mut map: BTreeMap<String, Vec<Vec<u8>>> = BTreeMap::new();
        for (k, v) in items {
            map.entry(k).or_default().push(v);
        }
        map
    };
    let recorded = by_key(messages.into_iter().map(|m| (m.key, m.payload)).collect());
    let replayed = by_key(received);
    let differing: Vec<String> = recorded
        .keys()
        .chain(replayed.keys())
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .filter(|k| recorded.get(*k) != replayed.get(*k))
        .map(|k| {
            let count = |m: &BTreeMap<String, Vec<Vec<u8>>>| m.get(k).map_or(0, Vec::len);
            format!(
                "{k}: {} recorded, {} replayed",
                count(&recorded),
                count(&replayed)
            )
        })
        .collect();
    assert!(
        differing.is_empty(),
        "replayed samples differ from the recording:\n{}\nthe replay's log:\n{replay_log}",
        differing.join("\n")
    );
    Ok(())
}

#[test]
fn a_killed_recorder_leaves_a_file_readable_to_its_last_flush() -> Result<()> {
    let dir = scratch("killed")?;
    let file = dir.join("rec.mcap");
    let (sim_port, rec_port) = (free_port()?, free_port()?);
    let mut rec = recorder(rec_port, "killed", &file, &["--flush-every-s", "0.2"])?;
    let (mut sim, served) = drive("killed", sim_port, rec_port, "400", true)?;
    sim.wait_for_stderr("step 80 of 400", Duration::from_secs(120))
        .map_err(|e| anyhow!(e))?;
    rec.kill(); // SIGKILL: no chance to finish the file
    let (messages, summary) = read(&file)?;
    assert!(summary.truncated, "{summary:?}");
    // At 20 Hz, 80 steps are 4 s: all but the last 0.2 s are in flushed chunks.
    let frames = summary.by_family.get("camera").copied().unwrap_or(0);
    assert!(frames >= 100, "{summary:?}");
    for m in &messages {
        codec::decode_any(&m.payload).map_err(|e| anyhow!("{}: {e}", m.key))?;
    }
    sim.kill();
    drop(served);
    Ok(())
}
