//! Mutual TLS through a router, with the lab certificates of `detrive
//! certs`: the fake simulator and `detrive serve` connect as clients over
//! `tls/`, lockstep is exact; a party whose certificate another CA signed
//! is refused (and one that trusts another CA refuses the router), and so
//! is one that speaks plain TCP to the TLS port.

use std::path::Path;
use std::process::Command;
use std::time::Duration;

use anyhow::{Result, anyhow, ensure};
use detrive_tests::{
    Proc, applied, binary, client_flags, completed, exact_lockstep, fake_client, free_port,
};
use serde_json::Value;

fn certs(dir: &Path, names: &str) -> Result<()> {
    let mut cmd =
        detrive_tests::detrive(&["certs", "--names", names, "--out"]).map_err(|e| anyhow!(e))?;
    completed(cmd.arg(dir)).map_err(|e| anyhow!(e))?;
    Ok(())
}

/// `detrive serve --policy echo-step` as a client of `endpoint` with a Zenoh config.
fn agent(config: &Path, endpoint: &str, extra: &[&str]) -> Result<Proc> {
    let mut cmd = Command::new(binary("detrive").map_err(|e| anyhow!(e))?);
    cmd.arg("serve")
        .arg("--zenoh-config")
        .arg(config)
        .args(["--mode", "client", "--connect", endpoint])
        .args(["--policy", "echo-step"])
        .args(extra);
    Proc::spawn("agent", &mut cmd).map_err(|e| anyhow!(e))
}

#[test]
fn lockstep_is_exact_over_mutual_tls_and_strangers_are_refused() -> Result<()> {
    let root = std::env::temp_dir().join(format!("detrive-tls-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let (lab, other) = (root.join("lab"), root.join("other"));
    certs(&lab, "router,simulator,agent")?;
    certs(&other, "agent")?; // the same name, signed by another CA
    let port = free_port()?;
    let listen = format!("tls/127.0.0.1:{port}");
    let endpoint = format!("tls/localhost:{port}"); // the name the certificates carry
    let mut cmd = Command::new(binary("detrive").map_err(|e| anyhow!(e))?);
    cmd.arg("router")
        .arg("--zenoh-config")
        .arg(lab.join("router.json5"))
        .args(["--listen", &listen]);
    let mut router = Proc::spawn("router", &mut cmd).map_err(|e| anyhow!(e))?;
    router
        .wait_for_stderr("router up", Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;

    // Strangers fail to open a session: one that trusts another CA (it
    // refuses the router), one that trusts the lab CA but shows a certificate
    // of another CA (the router refuses it: mutual TLS), one on plain TCP.
    let foreign_client = root.join("foreign-client.json5");
    std::fs::write(
        &foreign_client,
        detrive_bridge::certs::tls_config(
            &lab.join("ca.pem"),
            &other.join("agent.pem"),
            &other.join("agent.key"),
        ),
    )?;
    for (name, config, to) in [
        (
            "trusts another CA",
            other.join("agent.json5"),
            endpoint.clone(),
        ),
        (
            "client certificate of another CA",
            foreign_client,
            endpoint.clone(),
        ),
        (
            "plain TCP",
            lab.join("agent.json5"),
            format!("tcp/127.0.0.1:{port}"),
        ),
    ] {
        let stranger = agent(&config, &to, &["--world", "tls", "--wait-s", "5"])?;
        let out = stranger
            .finish(Duration::from_secs(60))
            .map_err(|e| anyhow!(e))?;
        // Refused at the session, not later for want of a simulator (none runs yet).
        ensure!(
            !out.success && out.stderr.contains("opening the session"),
            "{name}: the session opened:\n{}",
            out.stderr
        );
    }

    let sim_config = lab.join("simulator.json5");
    let sim = fake_client(
        &client_flags(&sim_config, &endpoint),
        &[
            "--world",
            "tls",
            "--vehicles",
            "4",
            "--steps",
            "50",
            "--expect",
            "echo-step",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let served = agent(
        &lab.join("agent.json5"),
        &endpoint,
        &["--world", "tls", "--exit-with-world"],
    )?;
    let summary = exact_lockstep(sim, served).map_err(|e| anyhow!(e));
    router.kill();
    assert_eq!(applied(&summary?), 200);
    Ok(())
}

/// A JSON Zenoh config (JSON is JSON5) with user/password authentication.
fn usrpwd_config(path: &Path, usrpwd: Value) -> Result<()> {
    let config = serde_json::json!({
        "scouting": { "multicast": { "enabled": false } },
        "transport": { "auth": { "usrpwd": usrpwd } },
    });
    std::fs::write(path, serde_json::to_string_pretty(&config)?)?;
    Ok(())
}

#[test]
fn a_router_with_passwords_refuses_a_wrong_one_and_serves_the_right_one() -> Result<()> {
    let dir = std::env::temp_dir().join(format!("detrive-usrpwd-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir)?;
    let dictionary = dir.join("users.txt");
    std::fs::write(&dictionary, "simulator:sim-secret\nagent:agent-secret\n")?;
    usrpwd_config(
        &dir.join("router.json5"),
        serde_json::json!({ "dictionary_file": dictionary }),
    )?;
    for (name, user, password) in [
        ("simulator", "simulator", "sim-secret"),
        ("agent", "agent", "agent-secret"),
        ("wrong", "agent", "guessed"),
    ] {
        usrpwd_config(
            &dir.join(format!("{name}.json5")),
            serde_json::json!({ "user": user, "password": password }),
        )?;
    }
    let port = free_port()?;
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let mut cmd = Command::new(binary("detrive").map_err(|e| anyhow!(e))?);
    cmd.arg("router")
        .arg("--zenoh-config")
        .arg(dir.join("router.json5"))
        .args(["--listen", &endpoint]);
    let mut router = Proc::spawn("router", &mut cmd).map_err(|e| anyhow!(e))?;
    router
        .wait_for_stderr("router up", Duration::from_secs(30))
        .map_err(|e| anyhow!(e))?;
    let wrong = agent(
        &dir.join("wrong.json5"),
        &endpoint,
        &["--world", "pw", "--wait-s", "5"],
    )?
    .finish(Duration::from_secs(60))
    .map_err(|e| anyhow!(e))?;
    ensure!(
        !wrong.success && wrong.stderr.contains("opening the session"),
        "a wrong password opened a session:\n{}",
        wrong.stderr
    );

    let sim_config = dir.join("simulator.json5");
    let sim = fake_client(
        &client_flags(&sim_config, &endpoint),
        &[
            "--world",
            "pw",
            "--vehicles",
            "2",
            "--steps",
            "30",
            "--expect",
            "echo-step",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let served = agent(
        &dir.join("agent.json5"),
        &endpoint,
        &["--world", "pw", "--exit-with-world"],
    )?;
    let summary = exact_lockstep(sim, served).map_err(|e| anyhow!(e));
    router.kill();
    assert_eq!(applied(&summary?), 60);
    Ok(())
}
