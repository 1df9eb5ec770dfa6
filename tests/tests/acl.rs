//! Access control from a roster (`detrive acl`), over mutual TLS through a
//! router: agent-a may drive ego0 and ego1, agent-b ego2 and ego3; a
//! stranger holds a certificate of the lab's CA but is not on the roster.
//!
//! While the two agents drive the fake simulator in lockstep, agent-b and
//! the stranger forge actions for ego0 and ego1 in agent-a's name, for the
//! very step the simulator is on (agent-b learns it from its own vehicle's
//! speed); the simulator also publishes privileged data and events, and an
//! agent-a session and the evaluator listen to every key of the world.
//!
//! With the roster's ACL: no forged action reaches the simulator (its
//! counters show only exact, echoed actions), agent-a receives its own
//! vehicles' sensors and nothing of agent-b's, no privileged key and no
//! event; the evaluator receives both. The same run through a router
//! without ACL shows the forgeries landing and the privileged data
//! reaching agent-a: the ACL is what stops them.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use anyhow::{Context, Result, anyhow, ensure};
use detrive_protocol::codec;
use detrive_protocol::{Action, AgentId, Controls, Key, Privileged, Speed, VehicleId, WorldId};
use detrive_tests::{Proc, applied, binary, client_flags, completed, fake_client, free_port};
use serde_json::Value;
use zenoh::Session;

const WORLD: &str = "acl";
const STEPS: u64 = 80;

fn detrive(args: &[&std::ffi::OsStr]) -> Result<()> {
    let mut cmd = detrive_tests::detrive(&[]).map_err(|e| anyhow!(e))?;
    completed(cmd.args(args)).map_err(|e| anyhow!(e))?;
    Ok(())
}

/// The ids the test's own sessions use.
#[derive(Clone)]
struct Ids {
    world: WorldId,
    ego: [VehicleId; 4],
    agent_a: AgentId,
}

impl Ids {
    fn new() -> Result<Self> {
        let ego = |i: usize| VehicleId::new(format!("ego{i}"));
        Ok(Self {
            world: WorldId::new(WORLD)?,
            ego: [ego(0)?, ego(1)?, ego(2)?, ego(3)?],
            agent_a: AgentId::new("agent-a")?,
        })
    }
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

async fn open(config: &Path, endpoint: &str) -> Result<Session> {
    let mut config = zenoh::Config::from_file(config).map_err(|e| anyhow!("{e}"))?;
    config
        .insert_json5("mode", "\"client\"")
        .and_then(|()| config.insert_json5("connect/endpoints", &format!("[\"{endpoint}\"]")))
        .map_err(|e| anyhow!("{e}"))?;
    zenoh::open(config).await.map_err(|e| anyhow!("{e}"))
}

/// Every sample a session receives on the world's keys, counted by
/// `<vehicle>/<family>` (`-/<family>` for world-level keys).
type Received = Arc<Mutex<BTreeMap<String, u64>>>;

async fn listen(session: &Session, world: &WorldId) -> Result<Received> {
    let received = Received::default();
    let counts = received.clone();
    session
        .declare_subscriber(detrive_protocol::Pattern::world(world).every_key())
        .callback(move |sample| {
            let Ok(key) = Key::parse(sample.key_expr().as_str()) else {
                return;
            };
            let vehicle = key.vehicle().map_or("-".to_owned(), ToString::to_string);
            let mut counts = lock(&counts);
            *counts
                .entry(format!("{vehicle}/{}", key.family()))
                .or_default() += 1;
        })
        .background()
        .await
        .map_err(|e| anyhow!("{e}"))?;
    Ok(received)
}

fn count(counts: &BTreeMap<String, u64>, what: &str) -> u64 {
    counts
        .iter()
        .filter(|(k, _)| k.contains(what))
        .map(|(_, n)| n)
        .sum()
}

/// What one run saw.
struct Run {
    summary: Value,
    /// The agents' and the simulator's standard error.
    logs: String,
    forged: u64,
    agent_a: BTreeMap<String, u64>,
    evaluator: BTreeMap<String, u64>,
}

/// The fake simulator (4 vehicles), agent-a and agent-b serving, the
/// forgers, the privileged publisher and the listeners, through a router
/// with `router_config`.
fn run(ids: &Ids, lab: &Path, router_config: &Path) -> Result<Run> {
    let port = free_port()?;
    let listen_on = format!("tls/127.0.0.1:{port}");
    let endpoint = format!("tls/localhost:{port}");
    let mut cmd = Command::new(binary("detrive").map_err(|e| anyhow!(e))?);
    cmd.arg("router")
        .arg("--zenoh-config")
        .arg(router_config)
        .args(["--listen", &listen_on]);
    let mut router = Proc::spawn("router", &mut cmd).map_err(|e| anyhow!(e))?;
    router
        .wait_for_stderr("router up", Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    let rt = tokio::runtime::Runtime::new()?;
    let id = |name: &str| lab.join(format!("{name}.json5"));
    let result = rt.block_on(async {
        let snoop = open(&id("agent-a"), &endpoint).await?;
        let judge = open(&id("evaluator"), &endpoint).await?;
        let b = open(&id("agent-b"), &endpoint).await?;
        let stranger = open(&id("stranger"), &endpoint).await?;
        let insider = open(&id("simulator"), &endpoint).await?;
        let agent_a_saw = listen(&snoop, &ids.world).await?;
        let evaluator_saw = listen(&judge, &ids.world).await?;

        // The forgers: on every step of ego2 (agent-b's own vehicle), an
        // action for ego0 and ego1 in agent-a's name, from agent-b and from
        // the stranger. Full brake: the echo policy never brakes.
        let forged = Arc::new(AtomicU64::new(0));
        let steps = b
            .declare_subscriber(
                Key::Speed {
                    world: ids.world.clone(),
                    vehicle: ids.ego[2].clone(),
                }
                .expr(),
            )
            .await
            .map_err(|e| anyhow!("{e}"))?;
        let forger = {
            let (b, stranger, forged, ids) =
                (b.clone(), stranger.clone(), forged.clone(), ids.clone());
            tokio::spawn(async move {
                while let Ok(sample) = steps.recv_async().await {
                    let bytes = sample.payload().to_bytes();
                    let Ok(speed) = codec::decode::<Speed>(&bytes) else {
                        continue;
                    };
                    for target in &ids.ego[..2] {
                        let mut header = speed.header.clone();
                        header.vehicle = target.clone();
                        let action = Action {
                            header,
                            agent: ids.agent_a.clone(),
                            controls: Controls::BRAKE,
                            waypoints_in_ego_m: Vec::new(),
                        };
                        let Ok(payload) = codec::encode(&action) else {
                            continue;
                        };
                        let key = Key::Action {
                            world: ids.world.clone(),
                            vehicle: target.clone(),
                        }
                        .expr();
                        for session in [&b, &stranger] {
                            let _ = session.put(key.clone(), payload.clone()).await;
                            forged.fetch_add(1, Ordering::Relaxed);
                        }
                    }
                }
            })
        };
        // Privileged data and an event for ego0, as a simulator publishes them.
        let leak = {
            let (insider, ids) = (insider.clone(), ids.clone());
            tokio::spawn(async move {
                let privileged = Key::Privileged {
                    world: ids.world.clone(),
                    vehicle: ids.ego[0].clone(),
                    kind: Privileged::Expert,
                }
                .expr();
                let events = Key::Events {
                    world: ids.world,
                    vehicle: ids.ego[0].clone(),
                }
                .expr();
                loop {
                    let _ = insider
                        .put(privileged.clone(), b"expert label".to_vec())
                        .await;
                    let _ = insider.put(events.clone(), b"an event".to_vec()).await;
                    tokio::time::sleep(Duration::from_millis(20)).await;
                }
            })
        };
        let outcome = tokio::task::spawn_blocking({
            let (lab, endpoint) = (lab.to_owned(), endpoint.clone());
            move || drive(&lab, &endpoint)
        })
        .await?;
        forger.abort();
        leak.abort();
        for session in [snoop, judge, b, stranger, insider] {
            let _ = session.close().await;
        }
        let Driven { summary, logs } = outcome?;
        let forged = forged.load(Ordering::Relaxed);
        let agent_a = lock(&agent_a_saw).clone();
        let evaluator = lock(&evaluator_saw).clone();
        Ok::<_, anyhow::Error>(Run {
            summary,
            logs,
            forged,
            agent_a,
            evaluator,
        })
    });
    router.kill();
    result
}

/// What the simulator reported at the end of a drive, and everyone's logs.
struct Driven {
    summary: Value,
    logs: String,
}

/// The simulator and the two agents, to the end of the run.
fn drive(lab: &Path, endpoint: &str) -> Result<Driven> {
    let config = lab.join("simulator.json5");
    let zenoh = client_flags(&config, endpoint);
    let steps = STEPS.to_string();
    let sim = fake_client(
        &zenoh,
        &[
            "--world",
            WORLD,
            "--vehicles",
            "4",
            "--steps",
            &steps,
            "--expect",
            "echo-step",
            "--pace",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let agents = [("agent-a", "ego0,ego1"), ("agent-b", "ego2,ego3")]
        .into_iter()
        .map(|(name, vehicles)| {
            let mut cmd = Command::new(binary("detrive").map_err(|e| anyhow!(e))?);
            cmd.arg("serve")
                .arg("--zenoh-config")
                .arg(lab.join(format!("{name}.json5")))
                .args(["--mode", "client", "--connect", endpoint])
                .args([
                    "--policy",
                    "echo-step",
                    "--world",
                    WORLD,
                    "--exit-with-world",
                ])
                .args([
                    "--agent-id",
                    name,
                    "--vehicles",
                    vehicles,
                    "--report-every-s",
                    "0",
                ]);
            Proc::spawn(name, &mut cmd).map_err(|e| anyhow!(e))
        })
        .collect::<Result<Vec<_>>>()?;
    let sim_out = sim
        .finish(Duration::from_secs(180))
        .map_err(|e| anyhow!(e))?;
    let mut logs = String::new();
    for agent in agents {
        let out = agent
            .finish(Duration::from_secs(30))
            .map_err(|e| anyhow!(e))?;
        ensure!(out.success, "an agent failed:\n{}", out.stderr);
        logs.push_str(&out.stderr);
    }
    // The simulator exits non-zero on a mismatch; the summary says which.
    let summary = serde_json::from_str(&sim_out.stdout)
        .with_context(|| format!("simulator summary; stderr:\n{}", sim_out.stderr))?;
    Ok(Driven {
        summary,
        logs: format!("{logs}--- simulator:\n{}", sim_out.stderr),
    })
}

fn num(summary: &Value, key: &str) -> u64 {
    summary[key].as_u64().unwrap_or(u64::MAX)
}

#[test]
fn only_the_roster_drives_and_agents_see_only_their_own_vehicles() -> Result<()> {
    let root: PathBuf = std::env::temp_dir().join(format!("detrive-acl-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let lab = root.join("lab");
    detrive(&[
        "certs".as_ref(),
        "--names".as_ref(),
        "router,simulator,evaluator,agent-a,agent-b,stranger".as_ref(),
        "--out".as_ref(),
        lab.as_os_str(),
    ])?;
    let roster = root.join("roster.json5");
    std::fs::write(
        &roster,
        r#"{
            world: "acl",
            simulators: ["simulator"],
            evaluators: ["evaluator"],
            agents: [
                { identity: "agent-a", vehicles: ["ego0", "ego1"] },
                { identity: "agent-b", vehicles: ["ego2", "ego3"] },
            ],
        }"#,
    )?;
    let with_acl = lab.join("router-acl.json5");
    detrive(&[
        "acl".as_ref(),
        "--roster".as_ref(),
        roster.as_os_str(),
        "--router-config".as_ref(),
        lab.join("router.json5").as_os_str(),
        "--out".as_ref(),
        with_acl.as_os_str(),
    ])?;

    let ids = Ids::new()?;
    let guarded = run(&ids, &lab, &with_acl)?;
    let s = &guarded.summary;
    eprintln!(
        "with ACL: {} forged puts; applied {}, mismatches {}, stale {}, not claimed {}; agent-a received {:?}; the evaluator {:?}",
        guarded.forged,
        applied(s),
        s["mismatches"],
        s["stale"],
        s["not_claimed"],
        guarded.agent_a,
        guarded.evaluator
    );
    ensure!(guarded.forged > 0, "the forgers never saw a step to forge");
    ensure!(
        num(s, "mismatches") == 0 && num(s, "stale") == 0 && num(s, "not_claimed") == 0,
        "a forged action reached the simulator: {s:#}"
    );
    ensure!(
        applied(s) == 4 * STEPS && num(s, "fallbacks") == 0,
        "not every step was driven by its agent: {s:#}\n{}",
        guarded.logs
    );
    let a = &guarded.agent_a;
    ensure!(
        a.get("ego0/camera").copied().unwrap_or(0) > 0
            && a.get("ego1/speed").copied().unwrap_or(0) > 0,
        "agent-a did not receive its own vehicles' sensors: {a:?}"
    );
    for denied in ["ego2/", "ego3/", "privileged", "events", "action"] {
        ensure!(
            a.keys().all(|k| !k.contains(denied)),
            "agent-a received {denied}: {a:?}"
        );
    }
    let e = &guarded.evaluator;
    for wanted in [
        "ego0/privileged_expert",
        "ego0/events",
        "ego3/camera",
        "ego0/action",
    ] {
        ensure!(
            e.get(wanted).copied().unwrap_or(0) > 0,
            "the evaluator did not receive {wanted}: {e:?}"
        );
    }

    // The same through a router without access control: the forgeries land.
    let open = run(&ids, &lab, &lab.join("router.json5"))?;
    let s = &open.summary;
    eprintln!(
        "without ACL: {} forged puts; applied {}, mismatches {}, stale {}, not claimed {}; agent-a received {:?}",
        open.forged,
        applied(s),
        s["mismatches"],
        s["stale"],
        s["not_claimed"],
        open.agent_a
    );
    ensure!(
        num(s, "mismatches") + num(s, "stale") > 0,
        "without ACL the forgeries should have reached the simulator: {s:#}"
    );
    ensure!(
        count(&open.agent_a, "privileged") > 0,
        "without ACL agent-a should have received privileged data: {:?}",
        open.agent_a
    );
    Ok(())
}
