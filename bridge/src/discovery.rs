//! Finding a world and claiming its vehicles, through liveliness tokens.

use std::time::Duration;

use detrive_protocol::keys::{Key, Pattern};
use detrive_protocol::{AgentId, VehicleId, WorldId, WorldInfo, codec};
use tokio::sync::watch;
use zenoh::Session;
use zenoh::handlers::FifoChannelHandler;
use zenoh::liveliness::LivelinessToken;
use zenoh::sample::{Sample, SampleKind};

use crate::error::{BridgeError, zenoh_err};

/// A liveliness subscriber, as [`simulator_gone`] follows one.
pub type PresenceSubscriber = zenoh::pubsub::Subscriber<FifoChannelHandler<Sample>>;

/// Whether a world's simulator has withdrawn it. A simulator that exits
/// cleanly deletes its world info before its tokens go (PROTOCOL.md,
/// section 3); a link that drops takes the tokens without that delete, so
/// the two can be told apart.
pub struct Withdrawal {
    withdrawn: watch::Receiver<bool>,
    _subscriber: zenoh::pubsub::Subscriber<()>,
}

impl Withdrawal {
    /// Subscribes to the world's info: a delete withdraws the world, a put
    /// (the same world started again) announces it anew.
    pub async fn follow(session: &Session, world: &WorldId) -> Result<Self, BridgeError> {
        let (tx, withdrawn) = watch::channel(false);
        let key = Key::WorldInfo {
            world: world.clone(),
        }
        .expr();
        let subscriber = session
            .declare_subscriber(key)
            .callback(move |sample| {
                tx.send_replace(sample.kind() == SampleKind::Delete);
            })
            .await
            .map_err(zenoh_err("following the world's info"))?;
        Ok(Self {
            withdrawn,
            _subscriber: subscriber,
        })
    }

    fn is_withdrawn(&self) -> bool {
        *self.withdrawn.borrow()
    }

    /// Returns once the world is withdrawn.
    async fn wait(&mut self) {
        if self.withdrawn.wait_for(|w| *w).await.is_err() {
            std::future::pending::<()>().await;
        }
    }
}

/// Follows a world's simulator through `presence` (a liveliness subscriber
/// on the world's presence key) and logs it leaving and coming back.
///
/// With `exit` (a grace and the world's [`Withdrawal`]) it returns once the
/// simulator has been gone for the grace without coming back, or at once
/// when it withdrew the world (it exited); a zero grace returns as soon as
/// its token goes. A link that drops for a moment (a router restarting, a
/// network blip) takes the token with it and brings it back when it heals,
/// which a grace rides out. Without `exit`, or when the subscriber closes,
/// it never returns.
pub async fn simulator_gone(
    presence: &PresenceSubscriber,
    world: &WorldId,
    mut exit: Option<(Duration, Withdrawal)>,
) {
    // Whether the token came back (false: the subscriber closed).
    async fn returned(presence: &PresenceSubscriber) -> bool {
        while let Ok(sample) = presence.recv_async().await {
            if sample.kind() == SampleKind::Put {
                return true;
            }
        }
        false
    }
    loop {
        let Ok(sample) = presence.recv_async().await else {
            break;
        };
        if sample.kind() == SampleKind::Put {
            tracing::info!(%world, "the simulator is back");
            continue;
        }
        tracing::info!(%world, "the simulator left");
        let Some((grace, withdrawal)) = exit.as_mut() else {
            continue;
        };
        let grace = *grace;
        if grace.is_zero() {
            return;
        }
        if withdrawal.is_withdrawn() {
            tracing::info!(%world, "the simulator withdrew the world");
            return;
        }
        tokio::select! {
            back = tokio::time::timeout(grace, returned(presence)) => match back {
                Ok(true) => tracing::info!(%world, "the simulator is back"),
                Ok(false) => break,
                Err(_) => {
                    tracing::info!(
                        %world,
                        grace_s = grace.as_secs_f64(),
                        "the simulator did not come back in time"
                    );
                    return;
                }
            },
            () = withdrawal.wait() => {
                tracing::info!(%world, "the simulator withdrew the world");
                return;
            }
        }
    }
    std::future::pending::<()>().await;
}

/// Which vehicles of a world an agent serves.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum VehicleSelection {
    /// Every vehicle the world announces.
    All,
    /// These vehicles (each must exist).
    List(Vec<VehicleId>),
    /// Vehicles whose id matches a pattern where `*` matches any run of characters.
    Glob(String),
}

impl std::str::FromStr for VehicleSelection {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        if s == "all" {
            Ok(Self::All)
        } else if s.contains('*') {
            Ok(Self::Glob(s.to_owned()))
        } else {
            s.split(',')
                .map(|id| VehicleId::new(id.trim()).map_err(|e| e.to_string()))
                .collect::<Result<Vec<_>, _>>()
                .map(Self::List)
        }
    }
}

impl std::fmt::Display for VehicleSelection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::All => f.write_str("all"),
            Self::List(ids) => {
                let ids: Vec<&str> = ids.iter().map(VehicleId::as_str).collect();
                f.write_str(&ids.join(","))
            }
            Self::Glob(glob) => f.write_str(glob),
        }
    }
}

/// Whether `text` matches `glob`, where `*` matches any run of characters.
pub fn glob_match(glob: &str, text: &str) -> bool {
    let mut parts = glob.split('*');
    let first = parts.next().unwrap_or_default();
    let Some(mut rest) = text.strip_prefix(first) else {
        return false;
    };
    let parts: Vec<&str> = parts.collect();
    let Some((last, middle)) = parts.split_last() else {
        return rest.is_empty();
    };
    for part in middle {
        match rest.find(part) {
            Some(at) => rest = &rest[at + part.len()..],
            None => return false,
        }
    }
    rest.len() >= last.len() && rest.ends_with(last)
}

impl VehicleSelection {
    /// The vehicles of `info` this selection picks, in the world's order.
    pub fn select(&self, info: &WorldInfo) -> Result<Vec<VehicleId>, BridgeError> {
        let available = || {
            let ids: Vec<&str> = info.vehicles.iter().map(|v| v.vehicle.as_str()).collect();
            if ids.is_empty() {
                "no vehicles".to_owned()
            } else {
                ids.join(", ")
            }
        };
        let picked: Vec<VehicleId> = match self {
            Self::All => info.vehicles.iter().map(|v| v.vehicle.clone()).collect(),
            Self::Glob(glob) => info
                .vehicles
                .iter()
                .filter(|v| glob_match(glob, v.vehicle.as_str()))
                .map(|v| v.vehicle.clone())
                .collect(),
            Self::List(ids) => {
                if let Some(missing) = ids
                    .iter()
                    .find(|id| !info.vehicles.iter().any(|v| v.vehicle == **id))
                {
                    return Err(BridgeError::NoVehicles {
                        world: info.world.clone(),
                        selection: missing.to_string(),
                        available: available(),
                    });
                }
                ids.clone()
            }
        };
        if picked.is_empty() {
            return Err(BridgeError::NoVehicles {
                world: info.world.clone(),
                selection: self.to_string(),
                available: available(),
            });
        }
        Ok(picked)
    }
}

/// Waits for the simulator of `world` (its liveliness token), then fetches
/// its [`WorldInfo`].
pub async fn find_world(
    session: &Session,
    world: &WorldId,
    timeout: Duration,
) -> Result<WorldInfo, BridgeError> {
    let not_found = || BridgeError::WorldNotFound {
        world: world.clone(),
        waited_ms: timeout.as_millis() as u64,
    };
    let presence = session
        .liveliness()
        .declare_subscriber(Pattern::world(world).world_presence())
        .history(true)
        .await
        .map_err(zenoh_err("subscribing to simulator presence"))?;
    let deadline = tokio::time::Instant::now() + timeout;
    tokio::time::timeout_at(deadline, presence.recv_async())
        .await
        .map_err(|_| not_found())?
        .map_err(|e| BridgeError::Zenoh {
            what: "waiting for simulator presence",
            reason: e.to_string(),
        })?;
    let key = Key::WorldInfo {
        world: world.clone(),
    }
    .expr();
    // The simulator is up; its world-info queryable may still be propagating.
    while tokio::time::Instant::now() < deadline {
        let replies = session
            .get(&key)
            .timeout(Duration::from_millis(500))
            .await
            .map_err(zenoh_err("querying world info"))?;
        while let Ok(reply) = replies.recv_async().await {
            let Ok(sample) = reply.result() else { continue };
            let bytes = sample.payload().to_bytes();
            match codec::decode::<WorldInfo>(&bytes) {
                Ok(info) => return Ok(info),
                Err(e) => tracing::error!(%key, error = %e, "world info does not decode"),
            }
        }
        // No answer yet: wait for the next change of presence or a short while.
        let retry = tokio::time::Instant::now() + Duration::from_millis(100);
        let _ = tokio::time::timeout_at(retry.min(deadline), presence.recv_async()).await;
    }
    Err(not_found())
}

/// How long an agent waits for the simulator to answer a claim.
pub const CLAIM_TIMEOUT: Duration = Duration::from_secs(10);

/// Claims `vehicle` for `agent`; the claim lasts as long as the returned
/// token.
///
/// The simulator arbitrates (PROTOCOL.md section 3): it follows the first
/// claim token it sees for a vehicle and names that agent with a holder
/// token. This declares the claim token, then waits for the holder token:
/// naming this agent, the vehicle is ours; naming another, the claim is
/// withdrawn and refused. Asking the other agents for their tokens instead
/// would race with the routing of those tokens, which reach this session
/// through the simulator only once the peers have found each other.
pub async fn claim(
    session: &Session,
    world: &WorldId,
    vehicle: &VehicleId,
    agent: &AgentId,
) -> Result<LivelinessToken, BridgeError> {
    let holders = session
        .liveliness()
        .declare_subscriber(Pattern::world(world).vehicle(vehicle).holders())
        .history(true)
        .await
        .map_err(zenoh_err("subscribing to the vehicle's holder"))?;
    let key = Key::Claim {
        world: world.clone(),
        vehicle: vehicle.clone(),
        agent: agent.clone(),
    };
    let token = session
        .liveliness()
        .declare_token(key.expr())
        .await
        .map_err(zenoh_err("declaring the claim token"))?;
    let deadline = tokio::time::Instant::now() + CLAIM_TIMEOUT;
    loop {
        let sample = tokio::time::timeout_at(deadline, holders.recv_async())
            .await
            .map_err(|_| BridgeError::ClaimUnanswered {
                world: world.clone(),
                vehicle: vehicle.clone(),
                waited_ms: CLAIM_TIMEOUT.as_millis() as u64,
            })?
            .map_err(|e| BridgeError::Zenoh {
                what: "waiting for the vehicle's holder",
                reason: e.to_string(),
            })?;
        if sample.kind() != SampleKind::Put {
            continue;
        }
        let Ok(Key::Holder { agent: holder, .. }) = Key::parse(sample.key_expr().as_str()) else {
            continue;
        };
        if holder == *agent {
            return Ok(token);
        }
        token
            .undeclare()
            .await
            .map_err(zenoh_err("withdrawing a refused claim"))?;
        return Err(BridgeError::AlreadyClaimed {
            world: world.clone(),
            vehicle: vehicle.clone(),
            holder,
        });
    }
}

#[cfg(test)]
mod tests {
    use detrive_protocol::{StepMode, VehicleSpec};

    use super::*;

    #[test]
    fn globs() {
        assert!(glob_match("ego*", "ego_12"));
        assert!(glob_match("*", "anything"));
        assert!(glob_match("a*b*c", "a-x-b-y-c"));
        assert!(!glob_match("a*b*c", "a-x-c"));
        assert!(glob_match("exact", "exact"));
        assert!(!glob_match("exact", "exactly"));
        assert!(!glob_match("*ab", "b"));
    }

    fn info() -> WorldInfo {
        WorldInfo {
            world: WorldId::new("w").unwrap(),
            wall_time_ns: 0,
            simulator: "test".into(),
            control_rate_hz: 20.0,
            mode: StepMode::RealTime,
            vehicles: ["ego0", "ego1", "npc0"]
                .map(|v| VehicleSpec {
                    vehicle: VehicleId::new(v).unwrap(),
                    sensors: vec![],
                })
                .into(),
        }
    }

    #[test]
    fn selections() {
        let pick = |s: &str| s.parse::<VehicleSelection>().unwrap().select(&info());
        assert_eq!(pick("all").unwrap().len(), 3);
        assert_eq!(pick("ego*").unwrap().len(), 2);
        assert_eq!(pick("npc0").unwrap()[0].as_str(), "npc0");
        let err = pick("ego0,ghost").unwrap_err().to_string();
        assert!(
            err.contains("\"ghost\"") && err.contains("ego0, ego1, npc0"),
            "{err}"
        );
        assert!(pick("bus*").is_err());
    }
}
