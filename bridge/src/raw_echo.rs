//! The baseline of the bridge benchmark: a bare Zenoh echo with the same
//! process layout as `detrive serve`, but no protocol. Every sample on the
//! request key is answered with a fixed small payload on the reply key;
//! whatever the bridge adds on top shows as the ratio between the two.

use std::future::Future;

use zenoh::Session;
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
    let subscriber = session
        .declare_subscriber(request_key.to_owned())
        .await
        .map_err(zenoh_err("declaring the request subscriber"))?;
    let _ready = session
        .liveliness()
        .declare_token(format!("{reply_key}/ready"))
        .await
        .map_err(zenoh_err("declaring the ready token"))?;
    let reply = vec![0x5a_u8; reply_bytes];
    let mut answered = 0;
    tokio::pin!(shutdown);
    loop {
        tokio::select! {
            () = &mut shutdown => break,
            sample = subscriber.recv_async() => {
                let Ok(sample) = sample else { break };
                // Look at the payload as the bridge does: one contiguous view.
                let _ = sample.payload().to_bytes();
                publisher
                    .put(reply.clone())
                    .await
                    .map_err(zenoh_err("publishing a reply"))?;
                answered += 1;
            }
        }
    }
    Ok(answered)
}
