//! Starting a local RCSSServerMJ: `python3 -m rcsssmj --host 127.0.0.1 --aport A --mport M
//! --sync --no-render --no-realtime [--sequential]` in a fresh run directory (its cwd: the
//! server writes its log there), the measuring set-up of `shared/rcssservermj/README.md`:
//! sync mode (the server waits for every agent's reply), as fast as possible, headless
//! (without `--no-render` it aborts on a machine without a display), loopback only.
//!
//! The Python interpreter is `$RCSSSMJ_PYTHON` or `python3`. The handle stops the server with
//! SIGINT (its own handler shuts it down cleanly), SIGKILL after 5 s, when dropped; the child
//! also gets SIGKILL if this process dies first (`PR_SET_PDEATHSIG`), so no server outlives
//! its client.

use skillopt_simspark::server::{ServerProcess, SpawnError, new_run_dir};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[derive(Debug, Clone)]
pub struct ServerOptions {
    /// Agent port (the server's default 60000).
    pub agent_port: u16,
    /// Monitor port (the server's default 60001).
    pub monitor_port: u16,
    /// `--sequential`: a command acts in the next step instead of one cycle later.
    pub sequential: bool,
    /// Keep the run directory (the server's log) after a clean stop.
    pub keep_run_dir: bool,
    /// Tag in the run directory's name.
    pub tag: String,
}

impl ServerOptions {
    pub fn new(agent_port: u16, monitor_port: u16) -> ServerOptions {
        ServerOptions {
            agent_port,
            monitor_port,
            sequential: false,
            keep_run_dir: false,
            tag: "run".into(),
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ServerError {
    #[error(
        "rcsssmj is not installed for {python} (`{python} -m pip install rcsssmj==0.2.1`, or set RCSSSMJ_PYTHON to an interpreter that has it)"
    )]
    NotInstalled { python: String },
    #[error(transparent)]
    Spawn(#[from] SpawnError),
    #[error("rcssservermj exited during startup ({status}); its log {log_path}: {log}")]
    Exited {
        status: String,
        log_path: String,
        log: String,
    },
    #[error("port {port} on 127.0.0.1 is already in use (another server?); choose other ports")]
    PortInUse { port: u16 },
}

/// The interpreter that runs the server.
pub fn python() -> String {
    std::env::var("RCSSSMJ_PYTHON").unwrap_or_else(|_| "python3".into())
}

/// Whether `python()` can import rcsssmj (looks the module up without importing MuJoCo:
/// fast). Tests that need the server skip with a message when this is false.
pub fn rcsssmj_available() -> bool {
    Command::new(python())
        .args([
            "-c",
            "import importlib.util, sys; sys.exit(importlib.util.find_spec('rcsssmj') is None)",
        ])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// rcsssmj's installed version (`importlib.metadata`), for trace headers.
pub fn rcsssmj_version() -> Option<String> {
    let out = Command::new(python())
        .args([
            "-c",
            "import importlib.metadata as m; print(m.version('rcsssmj'), m.version('mujoco'))",
        ])
        .stdin(Stdio::null())
        .stderr(Stdio::null())
        .output()
        .ok()?;
    let s = String::from_utf8_lossy(&out.stdout).trim().to_string();
    let (a, b) = s.split_once(' ')?;
    Some(format!("rcsssmj {a}, mujoco {b}"))
}

fn port_free(port: u16) -> bool {
    std::net::TcpListener::bind(("127.0.0.1", port)).is_ok()
}

/// A running rcssservermj; stopped on drop. The process handle's methods (`stop`, `kill`,
/// `pause`, `pid`, `run_dir`, `log_tail`, ...) are SimSpark's [`ServerProcess`]'s, through
/// `Deref`.
pub struct LocalServer {
    process: ServerProcess,
    pub agent_port: u16,
    pub monitor_port: u16,
    /// The command line it was started with (for trace headers).
    pub command_line: String,
}

impl std::ops::Deref for LocalServer {
    type Target = ServerProcess;
    fn deref(&self) -> &ServerProcess {
        &self.process
    }
}

impl std::ops::DerefMut for LocalServer {
    fn deref_mut(&mut self) -> &mut ServerProcess {
        &mut self.process
    }
}

impl LocalServer {
    pub fn start(opts: &ServerOptions) -> Result<LocalServer, ServerError> {
        let py = python();
        if !rcsssmj_available() {
            return Err(ServerError::NotInstalled { python: py });
        }
        for port in [opts.agent_port, opts.monitor_port] {
            if !port_free(port) {
                return Err(ServerError::PortInUse { port });
            }
        }
        let run_dir = new_run_dir(&std::env::temp_dir(), "skillopt-rcsssmj", &opts.tag);
        let mut args: Vec<String> = [
            "-m",
            "rcsssmj",
            "--host",
            "127.0.0.1",
            "--aport",
            &opts.agent_port.to_string(),
            "--mport",
            &opts.monitor_port.to_string(),
            "--sync",
            "--no-render",
            "--no-realtime",
        ]
        .map(String::from)
        .to_vec();
        if opts.sequential {
            args.push("--sequential".into());
        }
        let command_line = format!("{py} {}", args.join(" "));
        let mut cmd = Command::new(&py);
        cmd.args(&args);
        let process = ServerProcess::spawn(cmd, run_dir, opts.keep_run_dir)?;
        let mut s = LocalServer {
            process,
            agent_port: opts.agent_port,
            monitor_port: opts.monitor_port,
            command_line,
        };
        // An early death (bad install, a port taken meanwhile) is reported here; otherwise
        // the session's connect retries until the ports open (MuJoCo's compile takes ~1 s).
        let t0 = Instant::now();
        while t0.elapsed() < Duration::from_millis(300) {
            if let Some(e) = s.exited_error() {
                return Err(e);
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        Ok(s)
    }

    /// `Some(error with the log)` once the server has exited.
    pub fn exited_error(&mut self) -> Option<ServerError> {
        let st = self.try_status()?;
        self.keep_run_dir();
        Some(ServerError::Exited {
            status: st,
            log_path: self.log_path().display().to_string(),
            log: self.log_tail(2000),
        })
    }

    pub fn agent_addr(&self) -> String {
        format!("127.0.0.1:{}", self.agent_port)
    }

    pub fn monitor_addr(&self) -> String {
        format!("127.0.0.1:{}", self.monitor_port)
    }
}
