//! Claims arbitrated by the simulator (PROTOCOL.md section 3): agents that
//! claim the same vehicle at the same instant, from sessions of their own
//! against a real `detrive_sim` simulator process, never both win.

use std::time::Duration;

use anyhow::{Result, anyhow, ensure};
use detrive_bridge::discovery::{claim, find_world};
use detrive_bridge::{BridgeError, ZenohArgs};
use detrive_protocol::{AgentId, VehicleId, WorldId};
use detrive_tests::{fake_simulator, free_port};

const VEHICLES: usize = 6;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn simultaneous_claims_have_exactly_one_winner_per_vehicle() -> Result<()> {
    let port = free_port()?;
    let n = VEHICLES.to_string();
    // A long run: it only has to outlive the claims.
    let mut sim = fake_simulator(
        port,
        &[
            "--world",
            "arbitrate",
            "--vehicles",
            &n,
            "--steps",
            "100000",
            "--pace",
        ],
    )
    .map_err(|e| anyhow!(e))?;
    let world = WorldId::new("arbitrate")?;
    let zenoh = ZenohArgs {
        connect: vec![format!("tcp/127.0.0.1:{port}")],
        ..ZenohArgs::default()
    };
    let (a, b) = (zenoh.open().await?, zenoh.open().await?);
    let timeout = Duration::from_secs(60);
    let (info_a, info_b) = tokio::join!(
        find_world(&a, &world, timeout),
        find_world(&b, &world, timeout)
    );
    ensure!(info_a?.vehicles.len() == VEHICLES && info_b?.vehicles.len() == VEHICLES);
    let ids = (AgentId::new("a")?, AgentId::new("b")?);

    let mut tokens = Vec::new();
    let mut wins = (0, 0);
    for i in 0..VEHICLES {
        let vehicle = VehicleId::new(format!("ego{i}"))?;
        // Both claims in flight at once, as two agents started together.
        let (got_a, got_b) = tokio::join!(
            claim(&a, &world, &vehicle, &ids.0),
            claim(&b, &world, &vehicle, &ids.1)
        );
        match (got_a, got_b) {
            (Ok(token), Err(BridgeError::AlreadyClaimed { holder, .. })) => {
                ensure!(holder == ids.0, "{vehicle}: b refused naming {holder}");
                wins.0 += 1;
                tokens.push(token);
            }
            (Err(BridgeError::AlreadyClaimed { holder, .. }), Ok(token)) => {
                ensure!(holder == ids.1, "{vehicle}: a refused naming {holder}");
                wins.1 += 1;
                tokens.push(token);
            }
            (got_a, got_b) => {
                return Err(anyhow!(
                    "{vehicle}: want one winner and one refusal, got a: {:?}, b: {:?}",
                    got_a.map(|_| "claimed"),
                    got_b.map(|_| "claimed")
                ));
            }
        }
    }
    ensure!(wins.0 + wins.1 == VEHICLES, "{wins:?}");

    drop(tokens);
    sim.kill();
    a.close().await.map_err(|e| anyhow!("{e}"))?;
    b.close().await.map_err(|e| anyhow!("{e}"))?;
    Ok(())
}
