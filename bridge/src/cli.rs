//! Command-line flags of an agent serving a world, shared by every agent binary.

use std::time::Duration;

use clap::Args;
use detrive_protocol::{AgentId, IdError, WorldId};

use crate::discovery::VehicleSelection;
use crate::serve::ServeConfig;

/// Which world and vehicles to serve, and how.
#[derive(Debug, Clone, Args)]
pub struct ServeArgs {
    /// The world to serve (the simulator's `--world`).
    #[arg(long, default_value = "default")]
    pub world: WorldId,

    /// Vehicles to claim: `all`, a comma-separated list (`ego0,ego1`) or a
    /// pattern with `*` (`ego*`). A vehicle another agent holds is refused.
    #[arg(long, default_value = "all")]
    pub vehicles: VehicleSelection,

    /// This agent's id, as its claims show it to simulators and other
    /// agents (default: `agent-<process id>`).
    #[arg(long)]
    pub agent_id: Option<AgentId>,

    /// How long the first ready observation waits for the other vehicles'
    /// before the batch goes to the policy (default: 5 ms in lockstep, 1 ms
    /// in real time).
    #[arg(long, value_name = "MS")]
    pub batch_window_ms: Option<u64>,

    /// When the one observation a batch still waits for starts to arrive,
    /// the policy thread spins this long for its last part instead of
    /// sleeping (yielding the core to any other thread that wants it). That
    /// takes the wake-up of a sleeping thread (about 35 us on a 2-core VM)
    /// off each step, for at most this much CPU per step: worth it where
    /// the agent has cores to spare (250 is a fit for 256x256 frames), not
    /// where it shares two with a rendering simulator. 0: sleep at once.
    /// An instant policy served on the callbacks (see --policy-thread)
    /// needs no spin.
    #[arg(long, value_name = "US", default_value_t = crate::serve::DEFAULT_SPIN.as_micros() as u64)]
    pub spin_us: u64,

    /// Run an instant policy (the scripted ones: constant, echo-step,
    /// failing) on the policy thread, where a network runs. By default the
    /// Zenoh callback that completes a batch serves it at once, which saves
    /// the policy thread's wake-up (tens of microseconds) on every step; a
    /// network always runs on the policy thread, so this flag shows the
    /// bridge as a network sees it.
    #[arg(long)]
    pub policy_thread: bool,

    /// How long to wait for the simulator to appear.
    #[arg(long, default_value_t = 30.0, value_name = "SECONDS")]
    pub wait_s: f64,

    /// Log a metrics line this often (0: only at the end).
    #[arg(long, default_value_t = 10.0, value_name = "SECONDS")]
    pub report_every_s: f64,

    /// Exit when the simulator leaves (default: keep the claims and wait for it).
    #[arg(long)]
    pub exit_with_world: bool,

    /// With --exit-with-world: how long the simulator may be gone before
    /// this agent exits. A link that drops for a moment (a router
    /// restarting, a network blip) takes the simulator's presence with it
    /// until it heals; a few seconds here ride that out. A simulator that
    /// exits withdraws its world, and this agent then exits at once. 0:
    /// exit as soon as the presence goes.
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "SECONDS",
        requires = "exit_with_world"
    )]
    pub exit_grace_s: f64,

    /// Write the final metrics as JSON to this file.
    #[arg(long, value_name = "FILE")]
    pub metrics_json: Option<std::path::PathBuf>,
}

impl ServeArgs {
    /// The serving configuration these flags describe.
    pub fn config(&self) -> Result<ServeConfig, IdError> {
        let agent = match &self.agent_id {
            Some(id) => id.clone(),
            None => AgentId::new(format!("agent-{}", std::process::id()))?,
        };
        let mut config = ServeConfig::new(agent, self.world.clone());
        config.vehicles = self.vehicles.clone();
        config.batch_window = self.batch_window_ms.map(Duration::from_millis);
        config.spin = Duration::from_micros(self.spin_us);
        config.inline_instant = !self.policy_thread;
        config.discovery_timeout = Duration::from_secs_f64(self.wait_s.max(0.0));
        config.exit_with_world = self.exit_with_world;
        config.exit_grace = Duration::from_secs_f64(self.exit_grace_s.max(0.0));
        config.report_interval =
            (self.report_every_s > 0.0).then(|| Duration::from_secs_f64(self.report_every_s));
        Ok(config)
    }
}
