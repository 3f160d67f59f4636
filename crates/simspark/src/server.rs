//! Starting a local rcssserver3d (SimSpark 0.3.2 / rcssserver3d 0.7.3, as built by
//! ../shared/simspark/build.sh) with the measuring configuration of
//! ../shared/simspark/README.md, in a fresh run directory (its cwd and $HOME, so nothing is
//! read from or written to ~/.simspark):
//!
//! * a main script: agent sync mode, no real-time timer, no internal monitor, no log file,
//!   single-threaded (the multi-threaded server segfaults with Ruby 3.1 once a monitor
//!   connects), one monitor message per cycle;
//! * the installed `naosoccersim.rb` with beam noise 0 and the referee's fallen / not
//!   standing / half-time limits at 1e6 s (it never repositions a fallen robot), seed 1;
//! * `rsg/agent/nao/naoneckhead.rsg` with `setSenseMyPos` / `setSenseMyOrien` on;
//! * optionally `rsg/agent/nao/hingejoint.rsg` with another `$FMax` (motor torque, N m):
//!   the only way to make SimSpark's Nao (nearly) limp, since a speed of 0 holds a joint
//!   with the full 10 N m.
//!
//! The server reads `rsg/...` relative to its cwd before its install directory, which is
//! what makes the per-run copies take effect. It is stopped with SIGINT (it ignores the
//! first SIGTERM) when the handle drops, and gets SIGKILL if this process dies first:
//! a sync-mode server without agents spins at 100 % CPU.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicU32, Ordering};
use std::time::{Duration, Instant};

#[derive(Debug, Clone)]
pub struct ServerOptions {
    /// Max motor torque of every hinge, N m (`$FMax` in hingejoint.rsg; installed: 10).
    /// `Some(0.0)` is a limp robot, which ODE cannot simulate: the first joint to hit a stop
    /// (bounce 1) sends the robot flying within 0.4 s (measured). See the module doc.
    pub motor_max_torque_nm: Option<f64>,
    /// `FoulOnSelfCollisions` (SimSpark's default: on).
    pub self_collision_fouls: bool,
    /// Keep the run directory after a clean stop.
    pub keep_run_dir: bool,
    /// Tag in the run directory's name.
    pub tag: String,
    /// ODE's world ERP (`World::setERP` after the scene is built; ODE's default, which
    /// SimSpark keeps: 0.2). For measuring what SimSpark's results depend on.
    pub world_erp: Option<f64>,
    /// Changes to the Nao's scene files, applied in order (see [`RsgEdit`]).
    pub rsg_edits: Vec<RsgEdit>,
}

/// A change to one of the Nao's scene files (`rsg/agent/nao/FILE`), written to the run
/// directory (SimSpark reads the run directory's copy before the installed one): for
/// measuring what SimSpark's results depend on (docs/fidelity.md, "Perturbing the oracle").
#[derive(Debug, Clone, PartialEq)]
pub struct RsgEdit {
    /// The file read: the run directory's copy if an earlier edit (or the server's own
    /// configuration) wrote one, else the installed file.
    pub file: String,
    /// The name written (`None`: `file` itself), e.g. a variant of `hingejoint.rsg` that
    /// some joints then import instead.
    pub save_as: Option<String>,
    /// Replaced exactly once (an error names the file otherwise).
    pub from: String,
    pub to: String,
}

impl Default for ServerOptions {
    fn default() -> Self {
        ServerOptions {
            motor_max_torque_nm: None,
            self_collision_fouls: true,
            keep_run_dir: false,
            tag: "run".into(),
            world_erp: None,
            rsg_edits: Vec::new(),
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ServerError {
    #[error(
        "rcssserver3d is not on PATH (build it with ../shared/simspark/build.sh, then `. ../shared/simspark/env.sh`)"
    )]
    NotFound,
    #[error("SimSpark install {prefix}: {what}")]
    Install { prefix: String, what: String },
    #[error("{path}: {source}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error(transparent)]
    Spawn(#[from] SpawnError),
    #[error("rcssserver3d exited during startup ({status}); its log: {log}")]
    Exited { status: String, log: String },
    #[error(
        "rcssserver3d did not listen on ports {agent_port} and {monitor_port} within {after_s} s; its log: {log}"
    )]
    NotListening {
        after_s: f64,
        agent_port: u16,
        monitor_port: u16,
        log: String,
    },
}

/// How long a started server may take to listen on both ports (a loaded 2-core machine
/// takes a few seconds).
pub const STARTUP_LISTEN_TIMEOUT: Duration = Duration::from_secs(30);

/// Whether a local TCP socket listens on `port` (127.0.0.1 or any address), from
/// /proc/net/tcp and tcp6; `None` when neither file can be read.
pub fn listening(port: u16) -> Option<bool> {
    let want = format!(":{port:04X}");
    let mut readable = false;
    for file in ["/proc/net/tcp", "/proc/net/tcp6"] {
        let Ok(text) = std::fs::read_to_string(file) else {
            continue;
        };
        readable = true;
        // Columns: sl local_address rem_address st ...; st 0A = LISTEN.
        let found = text.lines().skip(1).any(|line| {
            let mut cols = line.split_whitespace().skip(1);
            let local = cols.next().unwrap_or("");
            let state = cols.nth(1).unwrap_or("");
            local.ends_with(&want) && state == "0A"
        });
        if found {
            return Some(true);
        }
    }
    readable.then_some(false)
}

/// Stops a server process we started: SIGINT, up to `grace` to exit, then SIGKILL; reaped.
pub fn stop_child(mut c: Child, grace: Duration) {
    if let Ok(None) = c.try_wait() {
        // SAFETY: signals our own child by its pid, which it keeps until we wait.
        unsafe {
            libc::kill(c.id() as libc::pid_t, libc::SIGINT);
        }
        let t0 = Instant::now();
        while t0.elapsed() < grace {
            if let Ok(Some(_)) = c.try_wait() {
                break;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        if let Ok(None) = c.try_wait() {
            let _ = c.kill();
        }
    }
    let _ = c.wait();
}

/// A fresh run directory's path under `parent`: `<prefix>-<tag>-<pid>-<n>`, `n` counting the
/// servers this process started.
pub fn new_run_dir(parent: &Path, prefix: &str, tag: &str) -> PathBuf {
    static SEQ: AtomicU32 = AtomicU32::new(0);
    parent.join(format!(
        "{prefix}-{tag}-{}-{}",
        std::process::id(),
        SEQ.fetch_add(1, Ordering::Relaxed)
    ))
}

/// Starting a server process failed: what could not be created or run, and why.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {source}")]
pub struct SpawnError {
    pub path: String,
    pub source: std::io::Error,
}

/// A server process this process started in its own run directory, shared by the local
/// rcssserver3d ([`LocalServer`]) and rcssservermj (`skillopt_rcssservermj::LocalServer`):
/// its stdout and stderr go to `server.log` there, and it gets SIGKILL if this process dies
/// first (`PR_SET_PDEATHSIG`), so no server outlives its client. Dropped, it is resumed if
/// paused, stopped (SIGINT, up to 5 s, then SIGKILL) and its run directory removed unless
/// kept.
#[derive(Debug)]
pub struct ServerProcess {
    child: Option<Child>,
    run_dir: PathBuf,
    keep: bool,
}

impl ServerProcess {
    /// Runs `cmd` (program, arguments and environment set by the caller) in `run_dir`
    /// (created if missing); `keep`: keep the run directory after a clean stop too.
    pub fn spawn(
        mut cmd: Command,
        run_dir: PathBuf,
        keep: bool,
    ) -> Result<ServerProcess, SpawnError> {
        let at = |p: &Path| {
            let path = p.display().to_string();
            move |source| SpawnError { path, source }
        };
        std::fs::create_dir_all(&run_dir).map_err(at(&run_dir))?;
        let log_path = run_dir.join("server.log");
        let log = std::fs::File::create(&log_path).map_err(at(&log_path))?;
        let log2 = log.try_clone().map_err(at(&log_path))?;
        cmd.current_dir(&run_dir)
            .stdin(Stdio::null())
            .stdout(log)
            .stderr(log2);
        // SAFETY: prctl is async-signal-safe; it only sets this child's parent-death signal.
        unsafe {
            use std::os::unix::process::CommandExt;
            cmd.pre_exec(|| {
                libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL, 0, 0, 0);
                Ok(())
            });
        }
        let child = cmd.spawn().map_err(at(Path::new(cmd.get_program())))?;
        Ok(ServerProcess {
            child: Some(child),
            run_dir,
            keep,
        })
    }

    pub fn run_dir(&self) -> &Path {
        &self.run_dir
    }

    pub fn log_path(&self) -> PathBuf {
        self.run_dir.join("server.log")
    }

    pub fn pid(&self) -> Option<u32> {
        self.child.as_ref().map(Child::id)
    }

    /// `Some(exit status)` once the server has exited.
    pub fn try_status(&mut self) -> Option<String> {
        let c = self.child.as_mut()?;
        match c.try_wait() {
            Ok(Some(st)) => Some(st.to_string()),
            _ => None,
        }
    }

    /// The server's log (stdout and stderr).
    pub fn log_text(&self) -> String {
        std::fs::read_to_string(self.log_path()).unwrap_or_default()
    }

    /// The last `max_bytes` of the server's log.
    pub fn log_tail(&self, max_bytes: usize) -> String {
        let t = self.log_text();
        let mut k = t.len().saturating_sub(max_bytes);
        while !t.is_char_boundary(k) {
            k += 1;
        }
        t[k..].to_string()
    }

    /// Keeps the run directory (server.log) after stopping, e.g. after an error.
    pub fn keep_run_dir(&mut self) {
        self.keep = true;
    }

    /// SIGINT, up to 5 s to exit, then SIGKILL.
    pub fn stop(&mut self) {
        let Some(c) = self.child.take() else {
            return;
        };
        stop_child(c, Duration::from_secs(5));
        if !self.keep {
            let _ = std::fs::remove_dir_all(&self.run_dir);
        }
    }

    /// Kills the server abruptly (tests of a server dying mid-trial).
    pub fn kill(&mut self) {
        if let Some(c) = self.child.as_mut() {
            let _ = c.kill();
            let _ = c.wait();
        }
    }

    /// Stops (SIGSTOP) or resumes (SIGCONT) the server: tests of a server that stops
    /// answering.
    pub fn pause(&mut self, paused: bool) {
        if let Some(c) = self.child.as_ref() {
            let sig = if paused { libc::SIGSTOP } else { libc::SIGCONT };
            // SAFETY: signals our own child by its pid, which it keeps until we wait.
            unsafe {
                libc::kill(c.id() as libc::pid_t, sig);
            }
        }
    }
}

impl Drop for ServerProcess {
    fn drop(&mut self) {
        // A stopped process does not handle SIGINT: resume it first.
        self.pause(false);
        self.stop();
    }
}

/// Finds `rcssserver3d` on PATH; its install prefix is two levels up.
pub fn find_rcssserver3d() -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join("rcssserver3d"))
        .find(|p| p.is_file())
}

/// The main script (replaces rcssserver3d.rb).
fn main_script() -> String {
    [
        "# written by skillopt-simspark (crates/simspark/src/server.rs)",
        "$recordLogfile = false",
        "$enableInternalMonitor = false",
        "$enableRealTimeMode = false",
        "$agentSyncMode = true",
        "$serverMultiThreadedMode = false",
        "$monitorStep = 0.02",
        "sparkSetupServer()",
        "run \"scripts/materials.rb\"",
        "sparkResetLogging()",
        "sparkLogErrorToCerr()",
        "run \"naosoccersim.rb\"",
        "",
    ]
    .join("\n")
}

/// Replaces the one line that starts with `prefix` (after indentation) by `line`.
fn replace_line(text: &str, prefix: &str, line: &str, file: &str) -> Result<String, String> {
    let mut n = 0;
    let out: Vec<String> = text
        .lines()
        .map(|l| {
            if l.trim_start().starts_with(prefix) {
                n += 1;
                line.to_string()
            } else {
                l.to_string()
            }
        })
        .collect();
    if n != 1 {
        return Err(format!(
            "{file}: expected exactly one line starting with `{prefix}`, found {n}"
        ));
    }
    Ok(out.join("\n") + "\n")
}

fn replace_once(text: &str, from: &str, to: &str, file: &str) -> Result<String, String> {
    match text.matches(from).count() {
        1 => Ok(text.replacen(from, to, 1)),
        n => Err(format!(
            "{file}: expected `{from}` once, found it {n} times"
        )),
    }
}

/// Serializes [`LocalServer::start`]'s port choice and wait within a process.
static START_LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn free_port() -> Result<u16, ServerError> {
    let l = std::net::TcpListener::bind("127.0.0.1:0").map_err(|source| ServerError::Io {
        path: "127.0.0.1:0".into(),
        source,
    })?;
    Ok(l.local_addr().expect("bound").port())
}

/// A running rcssserver3d; stopped on drop. The process handle's methods (`stop`, `kill`,
/// `pid`, `run_dir`, `log_text`, ...) are [`ServerProcess`]'s, through `Deref`.
pub struct LocalServer {
    process: ServerProcess,
    pub agent_port: u16,
    pub monitor_port: u16,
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
        let exe = find_rcssserver3d().ok_or(ServerError::NotFound)?;
        let prefix = exe
            .parent()
            .and_then(Path::parent)
            .ok_or(ServerError::NotFound)?
            .to_path_buf();
        let share = prefix.join("share").join("rcssserver3d");
        let install = |what: String| ServerError::Install {
            prefix: prefix.display().to_string(),
            what,
        };
        let read = |p: PathBuf| {
            std::fs::read_to_string(&p).map_err(|source| ServerError::Io {
                path: p.display().to_string(),
                source,
            })
        };
        let runs = std::env::var_os("SIMSPARK_BUILD")
            .map(PathBuf::from)
            .or_else(|| {
                std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache/simspark-build"))
            })
            .unwrap_or_else(std::env::temp_dir)
            .join("runs");
        let run_dir = new_run_dir(&runs, "skillopt", &opts.tag);
        let write = |rel: &str, text: &str| {
            let p = run_dir.join(rel);
            std::fs::create_dir_all(p.parent().expect("has a parent"))
                .and_then(|_| std::fs::write(&p, text))
                .map_err(|source| ServerError::Io {
                    path: p.display().to_string(),
                    source,
                })
        };
        write("home/.keep", "")?;
        let mut anchor = main_script();
        if let Some(erp) = opts.world_erp {
            anchor.push_str(&format!(
                "get($scenePath+'world').setERP({erp})  # skillopt: world ERP\n"
            ));
        }
        write("anchor.rb", &anchor)?;

        let mut sim = read(share.join("naosoccersim.rb"))?;
        let mut vars: Vec<(&str, &str)> = vec![
            ("BeamNoiseXY", "0.0"),
            ("BeamNoiseAngle", "0.0"),
            ("NotStandingMaxTime", "1e6"),
            ("GoalieNotStandingMaxTime", "1e6"),
            ("GroundMaxTime", "1e6"),
            ("GoalieGroundMaxTime", "1e6"),
            ("RuleHalfTime", "1e6"),
        ];
        if !opts.self_collision_fouls {
            vars.push(("FoulOnSelfCollisions", "false"));
        }
        for (k, v) in vars {
            sim = replace_line(
                &sim,
                &format!("addSoccerVar('{k}',"),
                &format!("addSoccerVar('{k}', {v})  # skillopt"),
                "naosoccersim.rb",
            )
            .map_err(install)?;
        }
        sim = replace_once(
            &sim,
            "randomServer.seed(0)",
            "randomServer.seed(1)",
            "naosoccersim.rb",
        )
        .map_err(install)?;
        write("naosoccersim.rb", &sim)?;

        let nao = share.join("rsg").join("agent").join("nao");
        let mut head = read(nao.join("naoneckhead.rsg"))?;
        for f in ["setSenseMyPos", "setSenseMyOrien"] {
            head = replace_once(
                &head,
                &format!("({f} false)"),
                &format!("({f} true)"),
                "naoneckhead.rsg",
            )
            .map_err(install)?;
        }
        write("rsg/agent/nao/naoneckhead.rsg", &head)?;
        if let Some(fmax) = opts.motor_max_torque_nm {
            let hinge = read(nao.join("hingejoint.rsg"))?;
            let hinge = replace_line(
                &hinge,
                "(def $FMax",
                &format!("    (def $FMax {fmax})  ; skillopt: motor torque"),
                "hingejoint.rsg",
            )
            .map_err(install)?;
            write("rsg/agent/nao/hingejoint.rsg", &hinge)?;
        }
        for e in &opts.rsg_edits {
            let own = run_dir.join("rsg/agent/nao").join(&e.file);
            let text = if own.is_file() {
                read(own)?
            } else {
                read(nao.join(&e.file))?
            };
            let text = replace_once(&text, &e.from, &e.to, &e.file).map_err(install)?;
            let name = e.save_as.as_deref().unwrap_or(&e.file);
            write(&format!("rsg/agent/nao/{name}"), &text)?;
        }

        // One start at a time in this process, from picking the ports until both listen:
        // two servers started side by side (the live tests) could otherwise pick the same
        // free port, the second one fail to bind it, and its wait see the first one's
        // listener and send its agents to the wrong server (seen as connections the server
        // closed mid-trial).
        let _one_at_a_time = START_LOCK.lock().unwrap_or_else(|p| p.into_inner());
        let agent_port = free_port()?;
        let mut monitor_port = free_port()?;
        while monitor_port == agent_port {
            monitor_port = free_port()?;
        }
        let lib = format!(
            "{}:{}",
            prefix.join("lib/simspark").display(),
            prefix.join("lib/rcssserver3d").display()
        );
        let ld = match std::env::var("LD_LIBRARY_PATH") {
            Ok(old) if !old.is_empty() => format!("{lib}:{old}"),
            _ => lib,
        };
        let mut cmd = Command::new(&exe);
        cmd.arg("--script-path")
            .arg(run_dir.join("anchor.rb"))
            .arg("--agent-port")
            .arg(agent_port.to_string())
            .arg("--server-port")
            .arg(monitor_port.to_string())
            .env("HOME", run_dir.join("home"))
            .env("LD_LIBRARY_PATH", ld);
        let process = ServerProcess::spawn(cmd, run_dir, opts.keep_run_dir)?;
        let mut s = LocalServer {
            process,
            agent_port,
            monitor_port,
        };
        // Until both ports listen, read from /proc/net/tcp, not by connecting: rcssserver3d
        // 0.7.3 mishandles a client that connects and leaves at once (its monitor closed the
        // next real client in about 1 run of 3 under load; ../shared/simspark's harness
        // waits the same way). Early death (bad install, port taken) is reported here.
        let deadline = Instant::now() + STARTUP_LISTEN_TIMEOUT;
        loop {
            if let Some(st) = s.try_status() {
                s.keep_run_dir();
                return Err(ServerError::Exited {
                    status: st,
                    log: s.log_text(),
                });
            }
            match (listening(agent_port), listening(monitor_port)) {
                (Some(true), Some(true)) => break,
                // No /proc (not Linux): the client's connect retries until the ports open.
                (None, _) | (_, None) => {
                    std::thread::sleep(Duration::from_millis(200));
                    break;
                }
                _ if Instant::now() >= deadline => {
                    s.keep_run_dir();
                    return Err(ServerError::NotListening {
                        after_s: STARTUP_LISTEN_TIMEOUT.as_secs_f64(),
                        agent_port,
                        monitor_port,
                        log: s.log_text(),
                    });
                }
                _ => std::thread::sleep(Duration::from_millis(20)),
            }
        }
        Ok(s)
    }

    pub fn agent_addr(&self) -> String {
        format!("127.0.0.1:{}", self.agent_port)
    }

    pub fn monitor_addr(&self) -> String {
        format!("127.0.0.1:{}", self.monitor_port)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_text_replacements_insist_on_exactly_one_match() {
        let t = "a\n  addSoccerVar('X', 3)\naddSoccerVar('Y', 1)\n";
        let r = replace_line(t, "addSoccerVar('X',", "addSoccerVar('X', 9)", "f").unwrap();
        assert_eq!(r, "a\naddSoccerVar('X', 9)\naddSoccerVar('Y', 1)\n");
        let e = replace_line(t, "addSoccerVar('Z',", "", "f.rb").unwrap_err();
        assert!(e.contains("f.rb") && e.contains("found 0"), "{e}");
        assert!(replace_once("(a false)(a false)", "(a false)", "", "g").is_err());
        assert!(main_script().contains("$agentSyncMode = true"));
    }

    #[test]
    fn a_listening_socket_is_seen_in_proc_and_a_closed_one_is_not() {
        if std::fs::metadata("/proc/net/tcp").is_err() {
            eprintln!("SKIPPED: no /proc/net/tcp");
            return;
        }
        let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
        let port = l.local_addr().unwrap().port();
        assert_eq!(listening(port), Some(true));
        drop(l);
        assert_eq!(listening(port), Some(false));
    }
}
