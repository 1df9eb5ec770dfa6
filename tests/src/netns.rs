//! Three hosts on one machine: Linux network namespaces made by the test
//! itself (`ip netns`, veth pairs; needs root, which CI has).
//!
//! ```text
//!   sim (10.0.1.2) ──veth── (10.0.1.1) router (10.0.2.1) ──veth── (10.0.2.2) agent
//! ```
//!
//! The simulator and the agent reach each other only through the router's
//! namespace, which does not forward IP: Zenoh's router is the only path.
//! Faults are injected on the router's two links: [`Hosts::partition`]
//! takes a link down (everything in flight and queued on it is lost), and
//! [`Hosts::shape`] puts a token-bucket filter on it (a slow link, whose
//! queue delays what is sent). Each host's processes get a `/dev/shm` of
//! their own, so that Zenoh's shared memory cannot bypass the links.
//! Dropping [`Hosts`] deletes the namespaces and with them the links.

use std::process::Command;
use std::sync::atomic::{AtomicU32, Ordering};

/// Which of the three hosts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Host {
    /// The simulator's host.
    Sim,
    /// The router's host, between the other two.
    Router,
    /// The agent's host.
    Agent,
}

/// The router's address as the simulator's host reaches it.
pub const ROUTER_FROM_SIM: &str = "10.0.1.1";
/// The router's address as the agent's host reaches it.
pub const ROUTER_FROM_AGENT: &str = "10.0.2.1";

/// Three namespaces and their links; deleted on drop.
#[derive(Debug)]
pub struct Hosts {
    prefix: String,
}

fn ip(args: &[&str]) -> Result<(), String> {
    let out = Command::new("ip")
        .args(args)
        .output()
        .map_err(|e| format!("running ip {args:?}: {e} (is iproute2 installed?)"))?;
    if out.status.success() {
        Ok(())
    } else {
        Err(format!(
            "ip {}: {} (network namespaces need root)",
            args.join(" "),
            String::from_utf8_lossy(&out.stderr).trim()
        ))
    }
}

impl Hosts {
    /// Makes the namespaces `dt<pid>-<n>-{sim,router,agent}` and links them.
    pub fn new() -> Result<Self, String> {
        static NEXT: AtomicU32 = AtomicU32::new(0);
        let prefix = format!(
            "dt{}-{}",
            std::process::id(),
            NEXT.fetch_add(1, Ordering::Relaxed)
        );
        let hosts = Self { prefix };
        for host in [Host::Sim, Host::Router, Host::Agent] {
            ip(&["netns", "add", &hosts.ns(host)])?;
            ip(&["-n", &hosts.ns(host), "link", "set", "lo", "up"])?;
        }
        let router = hosts.ns(Host::Router);
        for (host, link, net) in [
            (Host::Sim, "r-sim", "10.0.1"),
            (Host::Agent, "r-agent", "10.0.2"),
        ] {
            let other = hosts.ns(host);
            ip(&[
                "link", "add", link, "netns", &router, "type", "veth", "peer", "name", "eth0",
                "netns", &other,
            ])?;
            ip(&[
                "-n",
                &router,
                "addr",
                "add",
                &format!("{net}.1/24"),
                "dev",
                link,
            ])?;
            ip(&["-n", &router, "link", "set", link, "up"])?;
            ip(&[
                "-n",
                &other,
                "addr",
                "add",
                &format!("{net}.2/24"),
                "dev",
                "eth0",
            ])?;
            ip(&["-n", &other, "link", "set", "eth0", "up"])?;
        }
        Ok(hosts)
    }

    /// The namespace of a host.
    pub fn ns(&self, host: Host) -> String {
        let name = match host {
            Host::Sim => "sim",
            Host::Router => "router",
            Host::Agent => "agent",
        };
        format!("{}-{name}", self.prefix)
    }

    /// `cmd` run inside `host`'s namespace (same program, arguments,
    /// working directory and environment), with a `/dev/shm` of its own:
    /// namespaces share the machine's shared memory, and Zenoh would carry
    /// large payloads through it, past the links, as it does between
    /// processes of one host. Hosts do not share memory.
    pub fn on(&self, host: Host, cmd: &Command) -> Command {
        let mut wrapped = Command::new("ip");
        // `ip netns exec` runs the command in a mount namespace of its own.
        wrapped
            .args(["netns", "exec", &self.ns(host), "sh", "-c"])
            .arg(r#"mount -t tmpfs tmpfs /dev/shm && exec "$0" "$@""#)
            .arg(cmd.get_program())
            .args(cmd.get_args());
        if let Some(dir) = cmd.get_current_dir() {
            wrapped.current_dir(dir);
        }
        for (key, value) in cmd.get_envs() {
            match value {
                Some(value) => wrapped.env(key, value),
                None => wrapped.env_remove(key),
            };
        }
        wrapped
    }

    /// Starts `cmd` inside `host`'s namespace.
    pub fn spawn(&self, host: Host, name: &str, cmd: &Command) -> Result<crate::Proc, String> {
        crate::Proc::spawn(name, &mut self.on(host, cmd))
    }

    /// The router's end of the link to `host` (Sim or Agent).
    fn link(host: Host) -> &'static str {
        match host {
            Host::Sim => "r-sim",
            _ => "r-agent",
        }
    }

    /// Takes the link between the router and `host` down (`cut`) or up again.
    pub fn partition(&self, host: Host, cut: bool) -> Result<(), String> {
        let state = if cut { "down" } else { "up" };
        ip(&[
            "-n",
            &self.ns(Host::Router),
            "link",
            "set",
            Self::link(host),
            state,
        ])
    }

    /// Limits what the router sends to `host` to `rate` (tc syntax, for
    /// example `4mbit`) through a token-bucket filter whose queue holds up
    /// to `latency` (for example `400ms`) of traffic; `None` removes it.
    pub fn shape(&self, host: Host, rate_latency: Option<(&str, &str)>) -> Result<(), String> {
        let ns = self.ns(Host::Router);
        let link = Self::link(host);
        let mut cmd = Command::new("ip");
        cmd.args(["netns", "exec", &ns, "tc", "qdisc"]);
        match rate_latency {
            Some((rate, latency)) => cmd.args([
                "replace", "dev", link, "root", "tbf", "rate", rate, "burst", "32kbit", "latency",
                latency,
            ]),
            None => cmd.args(["del", "dev", link, "root"]),
        };
        let out = cmd.output().map_err(|e| format!("running tc: {e}"))?;
        if out.status.success() {
            Ok(())
        } else {
            Err(format!(
                "tc on {link}: {}",
                String::from_utf8_lossy(&out.stderr).trim()
            ))
        }
    }
}

impl Drop for Hosts {
    fn drop(&mut self) {
        for host in [Host::Sim, Host::Router, Host::Agent] {
            let _ = ip(&["netns", "del", &self.ns(host)]);
        }
    }
}
