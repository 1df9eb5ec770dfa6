//! The baseline of the bridge benchmark: a bare Zenoh echo with the same
//! process layout as `detrive serve`, but no protocol. Every sample on the
//! request key is answered with a fixed small payload on the reply key;
//! whatever the bridge adds on top shows as the ratio between the two.
//!
//! The reply is put from the subscriber's callback, on the thread that
//! received the sample: the tightest loop bare Zenoh allows. (Receiving
//! through the subscriber's channel instead adds a wake-up of the task that
//! waits on it, 20-40 us on a small VM, which the bridge's own loop mostly
//! avoids; a baseline that paid it would flatter the bridge.)

use std::future::Future;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use zenoh::Session;
use zenoh::Wait;
use zenoh::qos::{CongestionControl, Priority};

use crate::error::{BridgeError, zenoh_err};

/// Echoes until `shutdown` resolves; returns how many samples it answered.
/// Readiness is announced by a liveliness token on `<reply_key>/ready`.
pub async fn run(
    session: &Session,
    request_key: &str,
    reply_key: &str,
    reply_bytes: usize,
    shutdown: impl Future<Output = ()>,
) -> Result<u64, BridgeError> {
    let publisher = session
        .declare_publisher(reply_key.to_owned())
        .congestion_control(CongestionControl::Block)
        .priority(Priority::RealTime)
        .express(true)
        .await
        .map_err(zenoh_err("declaring the reply publisher"))?;
    let reply = vec![0x5a_u8; reply_bytes];
    let answered = Arc::new(AtomicU64::new(0));
    let failed = Arc::new(AtomicU64::new(0));
    let subscriber = {
        let (answered, failed) = (answered.clone(), failed.clone());
        session
            .declare_subscriber(request_key.to_owned())
            .callback(move |sample| {
                // Look at the payload as the bridge does: one contiguous view.
                let _ = sample.payload().to_bytes();
                match publisher.put(reply.clone()).wait() {
                    Ok(()) => answered.fetch_add(1, Ordering::Relaxed),
                    Err(_) => failed.fetch_add(1, Ordering::Relaxed),
                };
            })
            .await
            .map_err(zenoh_err("declaring the request subscriber"))?
    };
    let _ready = session
        .liveliness()
        .declare_token(format!("{reply_key}/ready"))
        .await
        .map_err(zenoh_err("declaring the ready token"))?;
    shutdown.await;
    drop(subscriber);
    let failed = failed.load(Ordering::Relaxed);
    if failed > 0 {
        return Err(BridgeError::Zenoh {
            what: "publishing a reply",
            reason: format!("{failed} replies could not be put"),
        });
    }
    Ok(answered.load(Ordering::Relaxed))
}
