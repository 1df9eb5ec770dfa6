//! A TLS link under load in both directions stays up and loses nothing.
//!
//! zenoh-link-tls 1.10.2 reads and writes one rustls stream from its RX and
//! TX tasks at once (eclipse-zenoh/zenoh#2557); the workspace patches it
//! (`bridge/vendor/README.md`). This drives the case the race needs: two
//! sessions over mutual TLS, each publishing large payloads to the other as
//! fast as the link takes them, so that every link reads while it writes.
//! With the race, a link closes itself ("TX task failed: handshake not
//! complete") and samples are lost, or the process aborts.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use anyhow::{Result, anyhow, ensure};
use detrive_tests::{completed, free_port};
use zenoh::Session;
use zenoh::qos::CongestionControl;

/// Payload size: several TLS records and Zenoh fragments per sample.
const PAYLOAD: usize = 256 * 1024;
/// How long both sides publish.
const LOAD: Duration = Duration::from_secs(8);

async fn open(config: &Path, mode: &str, endpoint: &str, listen: bool) -> Result<Session> {
    let mut config = zenoh::Config::from_file(config).map_err(|e| anyhow!("{e}"))?;
    let endpoints = if listen {
        "listen/endpoints"
    } else {
        "connect/endpoints"
    };
    config
        .insert_json5("mode", &format!("\"{mode}\""))
        .and_then(|()| config.insert_json5(endpoints, &format!("[\"{endpoint}\"]")))
        .and_then(|()| config.insert_json5("scouting/multicast/enabled", "false"))
        // Shared memory would carry the payloads past the TLS link.
        .and_then(|()| config.insert_json5("transport/shared_memory/enabled", "false"))
        .map_err(|e| anyhow!("{e}"))?;
    zenoh::open(config).await.map_err(|e| anyhow!("{e}"))
}

/// Counts the probes and the payloads on `key`, and the gaps in the
/// payloads' sequence numbers.
#[derive(Default)]
struct Received {
    probes: AtomicU64,
    samples: AtomicU64,
    gaps: AtomicU64,
    last: AtomicU64,
}

async fn receive(session: &Session, key: &str) -> Result<Arc<Received>> {
    let received = Arc::new(Received::default());
    let counts = received.clone();
    session
        .declare_subscriber(key.to_owned())
        .callback(move |sample| {
            let bytes = sample.payload().to_bytes();
            if bytes.len() != PAYLOAD {
                counts.probes.fetch_add(1, Ordering::Relaxed);
                return;
            }
            let seq = u64::from_le_bytes(bytes[..8].try_into().unwrap());
            let previous = counts.last.swap(seq, Ordering::Relaxed);
            if counts.samples.fetch_add(1, Ordering::Relaxed) > 0 && seq != previous + 1 {
                counts.gaps.fetch_add(1, Ordering::Relaxed);
            }
        })
        .background()
        .await
        .map_err(|e| anyhow!("{e}"))?;
    Ok(received)
}

/// Publishes numbered payloads on `key` until `until`; the count sent.
async fn flood(session: Session, key: &'static str, until: Instant) -> Result<u64> {
    let publisher = session
        .declare_publisher(key)
        .congestion_control(CongestionControl::Block)
        .await
        .map_err(|e| anyhow!("{e}"))?;
    let mut payload = vec![0x5a_u8; PAYLOAD];
    let mut seq = 0_u64;
    while Instant::now() < until {
        payload[..8].copy_from_slice(&seq.to_le_bytes());
        publisher
            .put(payload.clone())
            .await
            .map_err(|e| anyhow!("{e}"))?;
        seq += 1;
    }
    Ok(seq)
}

#[test]
fn a_tls_link_loaded_both_ways_stays_up_and_loses_nothing() -> Result<()> {
    let root = std::env::temp_dir().join(format!("detrive-tls-load-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let lab = root.join("lab");
    let mut cmd = detrive_tests::detrive(&["certs", "--names", "router,simulator", "--out"])
        .map_err(|e| anyhow!(e))?;
    completed(cmd.arg(&lab)).map_err(|e| anyhow!(e))?;
    let port = free_port()?;
    let rt = tokio::runtime::Runtime::new()?;
    rt.block_on(async {
        let a = open(
            &lab.join("router.json5"),
            "router",
            &format!("tls/127.0.0.1:{port}"),
            true,
        )
        .await?;
        let b = open(
            &lab.join("simulator.json5"),
            "client",
            &format!("tls/localhost:{port}"),
            false,
        )
        .await?;
        let at_a = receive(&a, "load/b-to-a").await?;
        let at_b = receive(&b, "load/a-to-b").await?;
        // Routes exist once a probe (an 8-byte payload, not counted) gets
        // through both ways.
        let probe_deadline = Instant::now() + Duration::from_secs(10);
        loop {
            a.put("load/a-to-b", vec![0_u8; 8])
                .await
                .map_err(|e| anyhow!("{e}"))?;
            b.put("load/b-to-a", vec![0_u8; 8])
                .await
                .map_err(|e| anyhow!("{e}"))?;
            tokio::time::sleep(Duration::from_millis(50)).await;
            if at_a.probes.load(Ordering::Relaxed) > 0 && at_b.probes.load(Ordering::Relaxed) > 0 {
                break;
            }
            ensure!(
                Instant::now() < probe_deadline,
                "no route over TLS within 10 s"
            );
        }
        let until = Instant::now() + LOAD;
        let (sent_a, sent_b) = tokio::try_join!(
            tokio::spawn(flood(a.clone(), "load/a-to-b", until)),
            tokio::spawn(flood(b.clone(), "load/b-to-a", until)),
        )?;
        let (sent_a, sent_b) = (sent_a?, sent_b?);
        // Let the last samples in flight arrive.
        let settle = Instant::now() + Duration::from_secs(10);
        while (at_b.samples.load(Ordering::Relaxed) < sent_a
            || at_a.samples.load(Ordering::Relaxed) < sent_b)
            && Instant::now() < settle
        {
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        let (got_b, got_a) = (
            at_b.samples.load(Ordering::Relaxed),
            at_a.samples.load(Ordering::Relaxed),
        );
        let gaps = at_a.gaps.load(Ordering::Relaxed) + at_b.gaps.load(Ordering::Relaxed);
        eprintln!(
            "{} MiB each way: a -> b sent {sent_a} received {got_b}; b -> a sent {sent_b} received {got_a}; {gaps} gaps",
            (sent_a.min(sent_b) as usize * PAYLOAD) >> 20
        );
        ensure!(
            sent_a > 100 && sent_b > 100,
            "too little load to mean anything"
        );
        ensure!(
            got_b == sent_a && got_a == sent_b && gaps == 0,
            "samples lost over TLS: the link closed under load"
        );
        for s in [a, b] {
            let _ = s.close().await;
        }
        let _ = std::fs::remove_dir_all(&root);
        Ok(())
    })
}
