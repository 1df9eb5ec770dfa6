//! Zenoh session set-up shared by every binary: the same flags everywhere
//! (`--mode`, `--connect`, `--listen`, `--zenoh-config`, `--scouting`).

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use zenoh::{Config, Session};

use crate::error::BridgeError;

/// Zenoh's role for this process.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Mode {
    /// Talk to other peers directly (the default: no router to start).
    Peer,
    /// Connect to a router and go through it.
    Client,
    /// Route for others (what `detrive router` runs).
    Router,
}

impl Mode {
    fn as_str(self) -> &'static str {
        match self {
            Self::Peer => "peer",
            Self::Client => "client",
            Self::Router => "router",
        }
    }
}

/// How to reach the other processes. Every Detrive command takes these flags.
#[derive(Debug, Clone, Args, Default)]
pub struct ZenohArgs {
    /// Zenoh mode: `peer` (default; no router needed), `client` (through a
    /// router given with --connect) or `router`.
    #[arg(long, value_enum)]
    pub mode: Option<Mode>,

    /// Endpoint to connect to, for example `tcp/127.0.0.1:7447` or
    /// `tls/lab-router:7447`; repeat for several. Links: `tcp`, `tls`,
    /// `unixsock-stream` (`quic`, `udp` and `ws` in a build with the
    /// `detrive-bridge/all-transports` feature).
    #[arg(long = "connect", value_name = "ENDPOINT")]
    pub connect: Vec<String>,

    /// Endpoint to listen on, for example `tcp/0.0.0.0:7447`; repeat for several.
    #[arg(long = "listen", value_name = "ENDPOINT")]
    pub listen: Vec<String>,

    /// A Zenoh JSON5 configuration file, passed to Zenoh unchanged (TLS,
    /// authentication, access control). The flags above override its
    /// mode and endpoints when given.
    #[arg(long = "zenoh-config", value_name = "FILE")]
    pub zenoh_config: Option<PathBuf>,

    /// Turn multicast scouting on (off by default: give endpoints instead,
    /// which is faster to start and does not leak onto the lab network).
    #[arg(long)]
    pub scouting: bool,

    /// Listen nowhere: a process that only connects (the server of a child
    /// process's world, over the child's private socket). Without a
    /// `--listen`, Zenoh's peer also listens on a TCP port of the kernel's
    /// choosing, which such a link does not need; when the child's endpoint
    /// was a loopback port picked free, the kernel once gave that very port
    /// to the server, and the child could not listen.
    #[arg(skip)]
    pub connect_only: bool,
}

impl ZenohArgs {
    /// The Zenoh configuration these flags describe.
    pub fn config(&self) -> Result<Config, BridgeError> {
        let mut config = match &self.zenoh_config {
            Some(path) => Config::from_file(path).map_err(|e| BridgeError::ZenohConfig {
                what: format!("reading {}", path.display()),
                reason: e.to_string(),
            })?,
            None => Config::default(),
        };
        let mut set = |key: &str, value: String| {
            config
                .insert_json5(key, &value)
                .map_err(|e| BridgeError::ZenohConfig {
                    what: format!("setting {key} = {value}"),
                    reason: e.to_string(),
                })
        };
        if let Some(mode) = self.mode {
            set("mode", format!("{:?}", mode.as_str()))?;
        } else if self.zenoh_config.is_none() {
            set("mode", "\"peer\"".into())?;
        }
        for (flag, endpoint) in self
            .connect
            .iter()
            .map(|e| ("--connect", e))
            .chain(self.listen.iter().map(|e| ("--listen", e)))
        {
            check_link(flag, endpoint)?;
        }
        if !self.connect.is_empty() {
            set("connect/endpoints", json_list(&self.connect))?;
        }
        if !self.listen.is_empty() {
            set("listen/endpoints", json_list(&self.listen))?;
        } else if self.connect_only {
            set("listen/endpoints", "[]".into())?;
        }
        if self.zenoh_config.is_none() || self.scouting {
            set("scouting/multicast/enabled", self.scouting.to_string())?;
        }
        Ok(config)
    }

    /// Opens a session with these flags.
    pub async fn open(&self) -> Result<Session, BridgeError> {
        let config = self.config()?;
        zenoh::open(config).await.map_err(|e| BridgeError::Zenoh {
            what: "opening the session",
            reason: e.to_string(),
        })
    }

    /// Opens a session, runs `job` on it, then closes the session (closing
    /// explicitly flushes what is still queued; a failure to close is logged).
    pub async fn with_session<T>(
        &self,
        job: impl AsyncFnOnce(&Session) -> Result<T, BridgeError>,
    ) -> Result<T, BridgeError> {
        let session = self.open().await?;
        let result = job(&session).await;
        if let Err(e) = session.close().await {
            tracing::warn!(error = %e, "closing the zenoh session");
        }
        result
    }
}

/// The links of the default build (zenoh's features, the workspace's
/// Cargo.toml); `all-transports` adds zenoh's others.
const LINKS: &[&str] = &["tcp", "tls", "unixsock-stream"];

/// Refuses an endpoint that is not LINK/ADDRESS, or (in the default build)
/// whose link this build lacks, naming the fix: zenoh itself says
/// "Unicast not supported for quic protocol".
fn check_link(flag: &str, endpoint: &str) -> Result<(), BridgeError> {
    let refuse = |reason: String| BridgeError::ZenohConfig {
        what: format!("{flag} {endpoint}"),
        reason,
    };
    let Some((link, _)) = endpoint.split_once('/') else {
        return Err(refuse(
            "an endpoint is LINK/ADDRESS, for example tcp/127.0.0.1:7447".into(),
        ));
    };
    if cfg!(feature = "all-transports") || LINKS.contains(&link) {
        return Ok(());
    }
    Err(refuse(format!(
        "this build has no {link:?} link (it has {}); QUIC, UDP and WebSocket come with `cargo build --release --features detrive-bridge/all-transports`",
        LINKS.join(", ")
    )))
}

fn json_list(items: &[String]) -> String {
    let quoted: Vec<String> = items.iter().map(|s| format!("{s:?}")).collect();
    format!("[{}]", quoted.join(","))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_endpoint_of_a_missing_link_is_refused_by_name() {
        let args = |e: &str| ZenohArgs {
            connect: vec![e.to_owned()],
            ..ZenohArgs::default()
        };
        assert!(args("tcp/127.0.0.1:7447").config().is_ok());
        assert!(args("tls/lab-router:7447").config().is_ok());
        let bad = |e: &str| args(e).config().map(|_| ()).unwrap_err().to_string();
        if cfg!(not(feature = "all-transports")) {
            for e in ["quic/127.0.0.1:7447", "bogus/127.0.0.1:7447"] {
                let message = bad(e);
                assert!(
                    message.contains(e) && message.contains("all-transports"),
                    "{message}"
                );
            }
        }
    }

    #[test]
    fn default_is_peer_without_multicast() {
        let config = ZenohArgs::default().config().unwrap();
        assert_eq!(config.get_json("mode").unwrap(), r#""peer""#);
        assert_eq!(
            config.get_json("scouting/multicast/enabled").unwrap(),
            "false"
        );
    }

    #[test]
    fn endpoints_and_mode_are_set() {
        let args = ZenohArgs {
            mode: Some(Mode::Client),
            connect: vec!["tcp/127.0.0.1:7447".into()],
            listen: vec!["tcp/127.0.0.1:0".into()],
            ..ZenohArgs::default()
        };
        let config = args.config().unwrap();
        assert_eq!(config.get_json("mode").unwrap(), r#""client""#);
        assert_eq!(
            config.get_json("connect/endpoints").unwrap(),
            r#"["tcp/127.0.0.1:7447"]"#
        );
    }

    #[test]
    fn a_connect_only_session_listens_nowhere() {
        let connect = vec!["tcp/127.0.0.1:7447".to_owned()];
        let only = ZenohArgs {
            connect: connect.clone(),
            connect_only: true,
            ..ZenohArgs::default()
        };
        let config = only.config().unwrap();
        assert_eq!(config.get_json("listen/endpoints").unwrap(), "[]");
        // Zenoh's own default for a peer listens on a port of its choosing.
        let peer = ZenohArgs {
            connect,
            ..ZenohArgs::default()
        };
        let default = peer.config().unwrap().get_json("listen/endpoints").unwrap();
        assert!(default.contains("tcp/[::]:0"), "{default}");
    }

    #[test]
    fn a_bad_endpoint_is_a_clear_error() {
        let args = ZenohArgs {
            connect: vec!["not an endpoint".into()],
            ..ZenohArgs::default()
        };
        let err = args.config().unwrap_err().to_string();
        assert!(
            err.contains("--connect not an endpoint") && err.contains("LINK/ADDRESS"),
            "{err}"
        );
    }

    #[test]
    fn a_missing_config_file_names_the_file() {
        let args = ZenohArgs {
            zenoh_config: Some("/nonexistent/zenoh.json5".into()),
            ..ZenohArgs::default()
        };
        let err = args.config().unwrap_err().to_string();
        assert!(err.contains("/nonexistent/zenoh.json5"), "{err}");
    }
}
