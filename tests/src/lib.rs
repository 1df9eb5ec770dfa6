//! Whole-system tests: they start the project's binaries and Python adapters
//! as processes, as a user would. This library holds what the tests share:
//! where the built binaries and the Python environment are.
//!
//! The binaries are the release build of the workspace (`make test` builds
//! it first); a test that cannot find one says how to build it.

use std::path::{Path, PathBuf};

pub mod netns;

/// The repository root.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default()
}

/// The path of a workspace binary built in the same profile as this test,
/// or an error saying how to build it.
pub fn binary(name: &str) -> Result<PathBuf, String> {
    // A test executable is target/<profile>/deps/<name>-<hash>, a binary of
    // this crate target/<profile>/<name>.
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let profile_dir = exe
        .parent()
        .and_then(|dir| {
            if dir.file_name().is_some_and(|n| n == "deps") {
                dir.parent()
            } else {
                Some(dir)
            }
        })
        .ok_or_else(|| format!("unexpected executable path {}", exe.display()))?;
    let path = profile_dir.join(name);
    if path.is_file() {
        Ok(path)
    } else {
        Err(format!(
            "{} is missing: build it with `cargo build --release --workspace` (make test does)",
            path.display()
        ))
    }
}

/// The Python interpreter of the project's environment (`.venv/`).
pub fn python() -> Result<PathBuf, String> {
    let path = repo_root().join(".venv/bin/python");
    if path.is_file() {
        Ok(path)
    } else {
        Err(format!("{} is missing: run `make setup`", path.display()))
    }
}

/// A TCP port on loopback that was free a moment ago, for one test's Zenoh endpoint.
pub fn free_port() -> std::io::Result<u16> {
    Ok(std::net::TcpListener::bind("127.0.0.1:0")?
        .local_addr()?
        .port())
}

/// A child process that is killed when dropped, so a failing test leaves nothing behind.
pub struct Proc {
    child: std::process::Child,
    name: String,
    /// Stderr, once a reader thread owns it (see [`Proc::wait_for_stderr`]).
    stderr_reader: Option<std::thread::JoinHandle<String>>,
    /// Stderr lines as the reader thread reads them.
    stderr_lines: Option<std::sync::mpsc::Receiver<String>>,
}

impl Proc {
    /// Starts `cmd` with piped stdout and stderr.
    pub fn spawn(name: &str, cmd: &mut std::process::Command) -> Result<Self, String> {
        let child = cmd
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .map_err(|e| format!("starting {name}: {e}"))?;
        Ok(Self {
            child,
            name: name.to_owned(),
            stderr_reader: None,
            stderr_lines: None,
        })
    }

    /// The process id.
    pub fn pid(&self) -> u32 {
        self.child.id()
    }

    /// Whether the process has not exited yet.
    pub fn is_running(&mut self) -> bool {
        matches!(self.child.try_wait(), Ok(None))
    }

    /// Sends SIGKILL (a crash, as far as the other processes can tell).
    pub fn kill(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }

    /// Waits up to `timeout` for the process to exit and returns its exit
    /// status, stdout and stderr; kills it and errs if it does not exit.
    pub fn finish(mut self, timeout: std::time::Duration) -> Result<Output, String> {
        let deadline = std::time::Instant::now() + timeout;
        loop {
            match self.child.try_wait() {
                Ok(Some(_)) => break,
                Ok(None) if std::time::Instant::now() < deadline => {
                    // Polling a child process: std has no wait with a timeout.
                    std::thread::sleep(std::time::Duration::from_millis(20));
                }
                Ok(None) => {
                    self.kill();
                    let out = self.collect();
                    return Err(format!(
                        "{} did not exit within {timeout:?}; stderr:\n{}",
                        self.name, out.stderr
                    ));
                }
                Err(e) => return Err(format!("waiting for {}: {e}", self.name)),
            }
        }
        Ok(self.collect())
    }

    fn collect(&mut self) -> Output {
        use std::io::Read;
        let mut stdout = String::new();
        let mut stderr = String::new();
        if let Some(mut s) = self.child.stdout.take() {
            let _ = s.read_to_string(&mut stdout);
        }
        if let Some(mut s) = self.child.stderr.take() {
            let _ = s.read_to_string(&mut stderr);
        } else if let Some(reader) = self.stderr_reader.take() {
            stderr = reader.join().unwrap_or_default();
        }
        let success = self.child.wait().map(|s| s.success()).unwrap_or(false);
        Output {
            success,
            stdout,
            stderr,
        }
    }

    /// Waits until a line of stderr contains `needle`, for at most `timeout`
    /// (lines read by an earlier wait do not count again). Stderr stays
    /// complete in the [`Output`] of [`Proc::finish`].
    pub fn wait_for_stderr(
        &mut self,
        needle: &str,
        timeout: std::time::Duration,
    ) -> Result<(), String> {
        use std::io::BufRead;
        if self.stderr_lines.is_none() {
            let stderr = self
                .child
                .stderr
                .take()
                .ok_or_else(|| format!("{}: stderr is not piped", self.name))?;
            let (tx, rx) = std::sync::mpsc::channel();
            self.stderr_lines = Some(rx);
            self.stderr_reader = Some(std::thread::spawn(move || {
                let mut all = String::new();
                let mut reader = std::io::BufReader::new(stderr);
                let mut line = String::new();
                while reader.read_line(&mut line).map(|n| n > 0).unwrap_or(false) {
                    let _ = tx.send(line.clone());
                    all.push_str(&line);
                    line.clear();
                }
                all
            }));
        }
        let lines = self
            .stderr_lines
            .as_ref()
            .ok_or_else(|| format!("{}: no stderr reader", self.name))?;
        let deadline = std::time::Instant::now() + timeout;
        loop {
            let left = deadline.saturating_duration_since(std::time::Instant::now());
            match lines.recv_timeout(left) {
                Ok(line) if line.contains(needle) => return Ok(()),
                Ok(_) => {}
                Err(_) => {
                    return Err(format!(
                        "{} never printed {needle:?} within {timeout:?}",
                        self.name
                    ));
                }
            }
        }
    }
}

impl Drop for Proc {
    fn drop(&mut self) {
        if matches!(self.child.try_wait(), Ok(None)) {
            self.kill();
        }
    }
}

/// Anonymous resident memory of process `pid` in KiB (Linux `/proc`:
/// heap and stacks, what a leak grows; shared-library pages that are
/// faulted in as code first runs are left out); `None` once it is gone.
pub fn rss_kib(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    status
        .lines()
        .find_map(|l| l.strip_prefix("RssAnon:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
}

/// What a finished process printed.
#[derive(Debug)]
pub struct Output {
    /// Whether it exited with status 0.
    pub success: bool,
    /// Its standard output.
    pub stdout: String,
    /// Its standard error.
    pub stderr: String,
}

/// `python -m detrive_sim.fake` listening on `port`, with extra arguments.
pub fn fake_simulator(port: u16, args: &[&str]) -> Result<Proc, String> {
    let mut cmd = std::process::Command::new(python()?);
    cmd.current_dir(repo_root().join("sim_adapters"))
        .args(["-m", "detrive_sim.fake", "--listen"])
        .arg(format!("tcp/127.0.0.1:{port}"))
        .args(args);
    Proc::spawn("fake simulator", &mut cmd)
}

/// `python -m detrive_sim.fake` with Zenoh flags of its own (a client of a
/// router, a config file) and the fake's flags.
pub fn fake_client(zenoh: &[&std::ffi::OsStr], args: &[&str]) -> Result<Proc, String> {
    Proc::spawn("fake simulator", &mut fake_command(zenoh, args)?)
}

/// The Zenoh flags of a client of `endpoint` (a router), for
/// [`fake_client`] or `detrive serve`.
pub fn client_of(endpoint: &str) -> [&std::ffi::OsStr; 4] {
    [
        "--mode".as_ref(),
        "client".as_ref(),
        "--connect".as_ref(),
        endpoint.as_ref(),
    ]
}

/// The Zenoh flags of a client of `endpoint` with a config file (TLS
/// certificates, passwords), for [`fake_client`] or `detrive serve`.
pub fn client_flags<'a>(config: &'a Path, endpoint: &'a str) -> [&'a std::ffi::OsStr; 6] {
    [
        "--zenoh-config".as_ref(),
        config.as_os_str(),
        "--mode".as_ref(),
        "client".as_ref(),
        "--connect".as_ref(),
        endpoint.as_ref(),
    ]
}

/// The command line of [`fake_client`], to start elsewhere (another namespace).
pub fn fake_command(
    zenoh: &[&std::ffi::OsStr],
    args: &[&str],
) -> Result<std::process::Command, String> {
    let mut cmd = std::process::Command::new(python()?);
    cmd.current_dir(repo_root().join("sim_adapters"))
        .args(["-m", "detrive_sim.fake"])
        .args(zenoh)
        .args(args);
    Ok(cmd)
}

/// Runs `cmd` to completion: its stdout, or an error with its stderr.
pub fn completed(cmd: &mut std::process::Command) -> Result<String, String> {
    let out = cmd
        .output()
        .map_err(|e| format!("running {:?}: {e}", cmd.get_program()))?;
    if out.status.success() {
        Ok(String::from_utf8_lossy(&out.stdout).into_owned())
    } else {
        Err(format!(
            "{:?} {:?} failed:\n{}",
            cmd.get_program(),
            cmd.get_args().collect::<Vec<_>>(),
            String::from_utf8_lossy(&out.stderr)
        ))
    }
}

/// `detrive` with arguments, to start as a process.
pub fn detrive(args: &[&str]) -> Result<std::process::Command, String> {
    let mut cmd = std::process::Command::new(binary("detrive")?);
    cmd.args(args);
    Ok(cmd)
}

/// Waits for a lockstep run of the fake simulator and its agent to end and
/// checks that both succeeded and that every action was applied at its own
/// step with no fallback. Returns the simulator's summary.
pub fn exact_lockstep(sim: Proc, agent: Proc) -> Result<serde_json::Value, String> {
    let sim_out = sim.finish(std::time::Duration::from_secs(180))?;
    let agent_out = agent.finish(std::time::Duration::from_secs(30))?;
    if !sim_out.success {
        return Err(format!("simulator failed:\n{}", sim_out.stderr));
    }
    if !agent_out.success {
        return Err(format!("agent failed:\n{}", agent_out.stderr));
    }
    let summary: serde_json::Value =
        serde_json::from_str(&sim_out.stdout).map_err(|e| format!("simulator summary: {e}"))?;
    if summary["mismatches"] != 0 || summary["fallbacks"] != 0 {
        return Err(format!("not exact: {summary:#}"));
    }
    Ok(summary)
}

/// Actions the simulator applied, over every agent that sent them.
pub fn applied(summary: &serde_json::Value) -> u64 {
    summary["applied_by_agent"]
        .as_object()
        .map(|m| m.values().filter_map(serde_json::Value::as_u64).sum())
        .unwrap_or(0)
}

/// A freshly initialised checkpoint of a model preset, written by `detrive model init`
/// into a scratch directory of this process.
pub fn init_checkpoint(config: &str) -> Result<PathBuf, String> {
    let dir = std::env::temp_dir().join(format!("detrive-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let path = dir.join(format!("{config}.safetensors"));
    if !path.is_file() {
        let status = std::process::Command::new(binary("detrive")?)
            .args(["model", "init", "--config", config, "--out"])
            .arg(&path)
            .status()
            .map_err(|e| e.to_string())?;
        if !status.success() {
            return Err(format!("detrive model init --config {config} failed"));
        }
    }
    Ok(path)
}

/// `python -m detrive_sim.mujoco run` listening on `port`, with extra arguments.
pub fn mujoco_simulator(port: u16, args: &[&str]) -> Result<Proc, String> {
    let mut cmd = std::process::Command::new(python()?);
    cmd.current_dir(repo_root().join("sim_adapters"))
        .args(["-m", "detrive_sim.mujoco", "run", "--listen"])
        .arg(format!("tcp/127.0.0.1:{port}"))
        .args(args);
    Proc::spawn("mujoco simulator", &mut cmd)
}

/// `python -m detrive_sim.sumo run` listening on `port`, with extra arguments.
pub fn sumo_simulator(port: u16, args: &[&str]) -> Result<Proc, String> {
    let mut cmd = std::process::Command::new(python()?);
    cmd.current_dir(repo_root().join("sim_adapters"))
        .args(["-m", "detrive_sim.sumo", "run", "--listen"])
        .arg(format!("tcp/127.0.0.1:{port}"))
        .args(args);
    Proc::spawn("sumo simulator", &mut cmd)
}

/// `detrive serve` connecting to `port`, with extra arguments.
pub fn agent(port: u16, args: &[&str]) -> Result<Proc, String> {
    let mut cmd = std::process::Command::new(binary("detrive")?);
    cmd.args(["serve", "--connect"])
        .arg(format!("tcp/127.0.0.1:{port}"))
        .args(["--report-every-s", "0", "--wait-s", "60"])
        .args(args);
    Proc::spawn("agent", &mut cmd)
}
