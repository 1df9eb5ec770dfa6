//! Recording a world's keys into MCAP, and replaying a recording on Zenoh.
//!
//! A recording holds one MCAP channel per key (the topic is the key
//! expression, for example `detrive/v1/town/ego0/camera/front`), and each
//! message is the protocol payload exactly as it travelled, with the
//! message encoding [`MESSAGE_ENCODING`] (the Zenoh encoding of the
//! protocol). Channel metadata names the key's family and message kind.
//! `log_time` is when the recorder received the sample, `publish_time` the
//! sender's `wall_time_ns` from the message header where there is one.
//!
//! Crash safety: the writer closes its chunk and flushes the file every
//! [`RecordConfig::flush_every`], so a recorder that is killed leaves a file
//! that [`read`] (and any streaming MCAP reader) reads up to the last
//! flushed chunk. Zenoh's callbacks never wait on the disk: samples go
//! through a bounded queue to a writer thread, and a full queue drops the
//! sample and counts it.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, SyncSender, TrySendError};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use detrive_protocol::keys::{Key, Pattern};
use detrive_protocol::{WorldId, codec};
use serde::Serialize;
use zenoh::Session;
use zenoh::qos::CongestionControl;

use crate::discovery::{Withdrawal, simulator_gone};
use crate::error::{BridgeError, zenoh_err};

/// The message encoding of every channel: the protocol payload, preamble included.
pub const MESSAGE_ENCODING: &str = crate::serve::ENCODING;
/// Samples waiting for the writer thread before new ones are dropped.
const QUEUE: usize = 4096;

/// Why a recording could not be written or read.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// The file could not be created, written or read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The reason.
        source: std::io::Error,
    },
    /// The MCAP layer refused.
    #[error("{path}: MCAP: {reason}")]
    Mcap {
        /// The file.
        path: PathBuf,
        /// The reason.
        reason: String,
    },
    /// Zenoh failed.
    #[error(transparent)]
    Bridge(#[from] BridgeError),
}

/// What to record.
#[derive(Debug, Clone)]
pub struct RecordConfig {
    /// The world to record (`None`: every world).
    pub world: Option<WorldId>,
    /// The MCAP file to write (replaced if it exists).
    pub path: PathBuf,
    /// How often the current chunk is closed and the file flushed.
    pub flush_every: Duration,
    /// Also stop when the world's simulator leaves (needs `world`).
    pub exit_with_world: bool,
    /// With `exit_with_world`: how long the simulator may be gone before
    /// the recorder stops (zero: at once).
    pub exit_grace: Duration,
    /// Once the simulator has left, go on recording until nothing has
    /// arrived for this long (at most [`DRAIN_LIMIT`] times it): the last
    /// step's messages can still be on their way, an agent's action on
    /// another link, a frame queued behind the token's removal.
    pub drain: Duration,
}

/// How many quiet periods ([`RecordConfig::drain`]) a drain lasts at most.
pub const DRAIN_LIMIT: u32 = 10;

/// What a recording holds, as the recorder or [`read`] counts it.
#[derive(Debug, Clone, Default, Serialize, PartialEq, Eq)]
pub struct RecordReport {
    /// The file.
    pub path: PathBuf,
    /// Messages written (or read).
    pub messages: u64,
    /// Payload bytes written (or read).
    pub bytes: u64,
    /// Samples dropped because the writer fell behind (recorder only).
    pub dropped: u64,
    /// Messages per key family (`camera`, `action`, `events`, ...).
    pub by_family: BTreeMap<String, u64>,
    /// Distinct keys (MCAP channels).
    pub channels: usize,
    /// Whether the file ended in the middle of a record (a killed recorder).
    pub truncated: bool,
}

struct Sample {
    key: String,
    payload: Vec<u8>,
    received_ns: u64,
}

fn now_ns() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as u64)
}

fn family(key: &str) -> &'static str {
    Key::parse(key).map_or("unknown", |k| k.family())
}

/// Records until `shutdown` resolves, then finishes the file (its summary
/// section) and returns what was written.
pub async fn record(
    session: &Session,
    config: RecordConfig,
    shutdown: impl Future<Output = ()>,
) -> Result<RecordReport, RecordError> {
    let path = config.path.clone();
    let file = File::create(&path).map_err(|source| RecordError::Io {
        path: path.clone(),
        source,
    })?;
    let (tx, rx) = std::sync::mpsc::sync_channel::<Sample>(QUEUE);
    let dropped = Arc::new(AtomicU64::new(0));
    // When the last sample arrived, ns after `epoch`: what a drain waits on.
    let epoch = Instant::now();
    let last_arrival = Arc::new(AtomicU64::new(0));
    let writer = {
        let path = path.clone();
        let flush_every = config.flush_every;
        std::thread::Builder::new()
            .name("detrive-record".into())
            .spawn(move || write_loop(BufWriter::new(file), &path, &rx, flush_every))
            .map_err(|source| RecordError::Io {
                path: config.path.clone(),
                source,
            })?
    };
    let pattern = match &config.world {
        Some(world) => Pattern::world(world),
        None => Pattern::any_world(),
    }
    .all_vehicle_keys();
    let subscriber = {
        let (tx, dropped): (SyncSender<Sample>, _) = (tx.clone(), dropped.clone());
        let last_arrival = last_arrival.clone();
        session
            .declare_subscriber(pattern)
            .callback(move |sample| {
                // A delete carries no message: the simulator withdrawing
                // its world's info as it exits (PROTOCOL.md, section 3).
                if sample.kind() != zenoh::sample::SampleKind::Put {
                    return;
                }
                last_arrival.store(elapsed_ns(epoch), Ordering::Relaxed);
                let item = Sample {
                    key: sample.key_expr().as_str().to_owned(),
                    payload: sample.payload().to_bytes().into_owned(),
                    received_ns: now_ns(),
                };
                if let Err(TrySendError::Full(_)) = tx.try_send(item) {
                    dropped.fetch_add(1, Ordering::Relaxed);
                }
            })
            .await
            .map_err(zenoh_err("subscribing to the world's keys"))?
    };
    let presence = match (&config.world, config.exit_with_world) {
        (Some(world), true) => Some((
            session
                .liveliness()
                .declare_subscriber(Pattern::world(world).world_presence())
                .history(true)
                .await
                .map_err(zenoh_err("following simulator presence"))?,
            Withdrawal::follow(session, world).await?,
        )),
        _ => None,
    };
    let world_left = async {
        match (presence, &config.world) {
            (Some((presence, withdrawal)), Some(world)) => {
                simulator_gone(&presence, world, Some((config.exit_grace, withdrawal))).await;
            }
            _ => std::future::pending::<()>().await,
        }
    };
    tracing::info!(path = %path.display(), "recording");
    let mut shutdown = std::pin::pin!(shutdown);
    tokio::select! {
        () = &mut shutdown => {}
        // A shutdown (Ctrl-C) ends a drain at once.
        () = world_left => tokio::select! {
            () = drain(epoch, &last_arrival, config.drain) => {}
            () = &mut shutdown => {}
        },
    }
    subscriber
        .undeclare()
        .await
        .map_err(zenoh_err("undeclaring the recorder's subscriber"))?;
    drop(tx);
    let mut report = writer.join().map_err(|_| RecordError::Mcap {
        path: path.clone(),
        reason: "the writer thread panicked".into(),
    })??;
    report.dropped = dropped.load(Ordering::Relaxed);
    Ok(report)
}

fn elapsed_ns(epoch: Instant) -> u64 {
    u64::try_from(epoch.elapsed().as_nanos()).unwrap_or(u64::MAX)
}

/// Waits until no sample has arrived for `quiet`, or [`DRAIN_LIMIT`]
/// times `quiet` in all.
async fn drain(epoch: Instant, last_arrival: &AtomicU64, quiet: Duration) {
    let deadline = Instant::now() + quiet * DRAIN_LIMIT;
    let quiet_ns = u64::try_from(quiet.as_nanos()).unwrap_or(u64::MAX);
    loop {
        let since = elapsed_ns(epoch).saturating_sub(last_arrival.load(Ordering::Relaxed));
        let now = Instant::now();
        if since >= quiet_ns || now >= deadline {
            return;
        }
        let wait = Duration::from_nanos(quiet_ns - since).min(deadline - now);
        tokio::time::sleep(wait).await;
    }
}

fn write_loop(
    out: BufWriter<File>,
    path: &Path,
    rx: &Receiver<Sample>,
    flush_every: Duration,
) -> Result<RecordReport, RecordError> {
    let mcap_err = |e: mcap::McapError| RecordError::Mcap {
        path: path.to_owned(),
        reason: e.to_string(),
    };
    let options = mcap::WriteOptions::new()
        .compression(None)
        .profile("detrive")
        .library(concat!("detrive-bridge ", env!("CARGO_PKG_VERSION")));
    let mut writer = mcap::Writer::with_options(out, options).map_err(mcap_err)?;
    let mut channels: BTreeMap<String, (u16, u32)> = BTreeMap::new();
    let mut report = RecordReport {
        path: path.to_owned(),
        ..RecordReport::default()
    };
    let mut last_flush = Instant::now();
    loop {
        let wait = flush_every.saturating_sub(last_flush.elapsed());
        match rx.recv_timeout(wait) {
            Ok(sample) => {
                let entry = match channels.get_mut(&sample.key) {
                    Some(entry) => entry,
                    None => {
                        let kind = codec::peek_kind(&sample.payload)
                            .map_or_else(|_| "unknown".to_owned(), |k| k.name().to_owned());
                        let metadata = BTreeMap::from([
                            ("family".to_owned(), family(&sample.key).to_owned()),
                            ("message".to_owned(), kind),
                        ]);
                        let id = writer
                            .add_channel(0, &sample.key, MESSAGE_ENCODING, &metadata)
                            .map_err(mcap_err)?;
                        channels.entry(sample.key.clone()).or_insert((id, 0))
                    }
                };
                let publish_time = codec::decode_any(&sample.payload)
                    .ok()
                    .and_then(|m| m.header().map(|h| h.wall_time_ns))
                    .filter(|&t| t > 0)
                    .unwrap_or(sample.received_ns);
                writer
                    .write_to_known_channel(
                        &mcap::records::MessageHeader {
                            channel_id: entry.0,
                            sequence: entry.1,
                            log_time: sample.received_ns,
                            publish_time,
                        },
                        &sample.payload,
                    )
                    .map_err(mcap_err)?;
                entry.1 = entry.1.wrapping_add(1);
                report.messages += 1;
                report.bytes += sample.payload.len() as u64;
                *report
                    .by_family
                    .entry(family(&sample.key).to_owned())
                    .or_default() += 1;
            }
            Err(RecvTimeoutError::Timeout) => {}
            Err(RecvTimeoutError::Disconnected) => break,
        }
        if last_flush.elapsed() >= flush_every {
            writer.flush().map_err(mcap_err)?;
            last_flush = Instant::now();
        }
    }
    writer.finish().map_err(mcap_err)?;
    report.channels = channels.len();
    Ok(report)
}

/// One recorded message.
#[derive(Debug, Clone)]
pub struct Recorded {
    /// Its key.
    pub key: String,
    /// When the recorder received it, ns since the Unix epoch.
    pub log_time_ns: u64,
    /// The protocol payload.
    pub payload: Vec<u8>,
}

/// Reads a recording, in file order, up to its end or to the point where a
/// killed recorder stopped writing (then `truncated` is set).
pub fn read(path: &Path) -> Result<(Vec<Recorded>, RecordReport), RecordError> {
    let data = std::fs::read(path).map_err(|source| RecordError::Io {
        path: path.to_owned(),
        source,
    })?;
    let mut report = RecordReport {
        path: path.to_owned(),
        ..RecordReport::default()
    };
    let stream = mcap::MessageStream::new(&data).map_err(|e| RecordError::Mcap {
        path: path.to_owned(),
        reason: e.to_string(),
    })?;
    let mut out = Vec::new();
    let mut keys = std::collections::BTreeSet::new();
    for message in stream {
        match message {
            Ok(m) => {
                keys.insert(m.channel.topic.clone());
                report.messages += 1;
                report.bytes += m.data.len() as u64;
                *report
                    .by_family
                    .entry(family(&m.channel.topic).to_owned())
                    .or_default() += 1;
                out.push(Recorded {
                    key: m.channel.topic.clone(),
                    log_time_ns: m.log_time,
                    payload: m.data.into_owned(),
                });
            }
            Err(mcap::McapError::UnexpectedEof | mcap::McapError::UnexpectedEoc) => {
                report.truncated = true;
                break;
            }
            Err(e) => {
                return Err(RecordError::Mcap {
                    path: path.to_owned(),
                    reason: format!("after {} messages: {e}", report.messages),
                });
            }
        }
    }
    report.channels = keys.len();
    Ok((out, report))
}

/// How to replay.
#[derive(Debug, Clone)]
pub struct ReplayConfig {
    /// The recording.
    pub path: PathBuf,
    /// Playback speed: 1.0 is real time, 2.0 twice as fast, 0 as fast as possible.
    pub speed: f64,
    /// Wait up to this long for a subscriber to any recorded key before starting.
    pub wait_subscribers: Duration,
}

/// Republishes a recording on Zenoh with its original timing scaled by
/// `speed`; returns what was published.
pub async fn replay(session: &Session, config: ReplayConfig) -> Result<RecordReport, RecordError> {
    let (messages, mut report) = read(&config.path)?;
    if report.truncated {
        tracing::warn!(
            path = %config.path.display(),
            messages = report.messages,
            "the recording ends mid-record (its recorder was killed); replaying what it holds"
        );
    }
    let mut publishers = BTreeMap::new();
    for m in &messages {
        if !publishers.contains_key(&m.key) {
            let publisher = session
                .declare_publisher(m.key.clone())
                .encoding(zenoh::bytes::Encoding::from(MESSAGE_ENCODING))
                .congestion_control(CongestionControl::Block)
                .await
                .map_err(zenoh_err("declaring a replay publisher"))?;
            publishers.insert(m.key.clone(), publisher);
        }
    }
    // Samples put before a route exists are lost: wait for a subscriber.
    let deadline = Instant::now() + config.wait_subscribers;
    loop {
        let mut matched = false;
        for p in publishers.values() {
            let status = p
                .matching_status()
                .await
                .map_err(zenoh_err("reading a publisher's matching status"))?;
            matched |= status.matching();
        }
        if matched || Instant::now() >= deadline {
            if !matched {
                tracing::warn!("no subscriber to the recorded keys; replaying anyway");
            }
            break;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    let start = Instant::now();
    let first = messages.first().map_or(0, |m| m.log_time_ns);
    for m in &messages {
        if config.speed > 0.0 {
            let due =
                Duration::from_nanos(m.log_time_ns.saturating_sub(first)).div_f64(config.speed);
            if let Some(wait) = due.checked_sub(start.elapsed()) {
                tokio::time::sleep(wait).await;
            }
        }
        publishers[&m.key]
            .put(m.payload.clone())
            .await
            .map_err(zenoh_err("republishing a recorded sample"))?;
    }
    for (_, p) in publishers {
        p.undeclare()
            .await
            .map_err(zenoh_err("undeclaring a replay publisher"))?;
    }
    report.dropped = 0;
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn a_drain_ends_after_a_quiet_period_or_at_its_limit() {
        let quiet = Duration::from_millis(100);
        let epoch = Instant::now();
        let last = AtomicU64::new(elapsed_ns(epoch));
        // Nothing more arrives: one quiet period.
        let start = Instant::now();
        drain(epoch, &last, quiet).await;
        let took = start.elapsed();
        assert!(
            took >= quiet.mul_f64(0.9) && took < quiet * (DRAIN_LIMIT - 1),
            "{took:?}"
        );

        // Samples keep arriving (a last arrival that is never a quiet
        // period old): the limit ends it.
        let last = AtomicU64::new(elapsed_ns(epoch) + 3_600_000_000_000);
        let start = Instant::now();
        drain(epoch, &last, quiet).await;
        assert!(
            start.elapsed() >= quiet * DRAIN_LIMIT,
            "{:?}",
            start.elapsed()
        );
    }
}
