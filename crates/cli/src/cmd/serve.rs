//! `skillopt serve --protocol simspark|rcssservermj [--agent-port P] [--monitor-port Q] ...`:
//! skillopt's world behind a real server's protocol, for agents that train on SimSpark (the
//! Nao) or RCSSServerMJ (the Booster T1).

use skillopt_serve::Protocol;
use skillopt_serve::rcssservermj;
use skillopt_serve::simspark::{Options, Server};
use std::net::IpAddr;
use std::time::Duration;

#[derive(clap::Args)]
pub struct Args {
    /// simspark (rcssserver3d's agent and monitor ports, the Nao) or rcssservermj (rcsssmj's,
    /// the Booster T1).
    #[arg(long, default_value = "simspark")]
    pub protocol: Protocol,
    /// Agent port (default: the real server's, 3100 for simspark, 60000 for rcssservermj).
    #[arg(long)]
    pub agent_port: Option<u16>,
    /// Monitor/trainer port (default 3200 for simspark, 60001 for rcssservermj).
    #[arg(long)]
    pub monitor_port: Option<u16>,
    /// Robot type (0-4) of the world before the first agent asks for one (simspark only).
    #[arg(long, default_value_t = 0)]
    pub robot_type: u8,
    /// Robots in the world: how many agents (a team) this server takes.
    #[arg(long, default_value_t = 1)]
    pub robots: usize,
    /// Address to listen on (loopback unless told otherwise).
    #[arg(long, default_value = "127.0.0.1")]
    pub bind: IpAddr,
    /// Step every 20 ms of wall time instead of when every agent sent (syn) (simspark only).
    #[arg(long)]
    pub real_time: bool,
    /// Send `(See (mypos x y z) (myorien a))` every 3rd cycle (head pose; SimSpark's
    /// setSenseMyPos; simspark only).
    #[arg(long)]
    pub see_mypos: bool,
    /// Leave the objects out of `See` (goal posts, corner flags, ball, robots; sent every
    /// 3rd cycle as the real server does; simspark only).
    #[arg(long)]
    pub no_see_objects: bool,
    /// Vision noise as SimSpark's `addNoise true` (the installed server's default): a
    /// calibration error per robot and Gaussian noise per object; off by default
    /// (deterministic; simspark only).
    #[arg(long)]
    pub see_noise: bool,
    /// Seed of that noise.
    #[arg(long, default_value_t = 0)]
    pub see_noise_seed: u64,
    /// Drop an agent that has a robot and sends no (syn) for this long, s.
    #[arg(long, default_value_t = 10.0)]
    pub agent_timeout_s: f64,
    /// skillopt's physics for the Nao (simspark only): a physics variant text
    /// (docs/optimizers.md, "Physics-robust scoring"); the default is the SimSpark-like
    /// default physics (docs/fidelity.md), e.g. `rapier` for rapier's own settings.
    #[arg(long, value_name = "VARIANT")]
    pub physics: Option<String>,
}

pub fn run(a: Args) -> anyhow::Result<()> {
    if !(a.agent_timeout_s.is_finite() && a.agent_timeout_s > 0.0) {
        anyhow::bail!("--agent-timeout-s must be a positive number of seconds");
    }
    let (ap, mp) = a.protocol.default_ports();
    if a.protocol == Protocol::Rcssservermj {
        if a.physics.is_some() {
            anyhow::bail!("--physics: the Nao's physics (simspark only)");
        }
        return run_rcssservermj(&a, ap, mp);
    }
    let physics = super::physics_arg(a.physics.as_deref(), skillopt_trial::physics::parse_variant)?;
    let opts = Options {
        bind: a.bind,
        agent_port: a.agent_port.unwrap_or(ap),
        monitor_port: a.monitor_port.unwrap_or(mp),
        robot_type: a.robot_type,
        robots: a.robots,
        real_time: a.real_time,
        see_mypos: a.see_mypos,
        see_objects: !a.no_see_objects,
        see_noise: a.see_noise,
        see_noise_seed: a.see_noise_seed,
        agent_timeout: Duration::from_secs_f64(a.agent_timeout_s),
        physics,
        ..Options::default()
    };
    let mut server = Server::bind(opts)?;
    stop_on_signals();
    eprintln!(
        "skillopt serve: SimSpark protocol, agents on {}, monitor on {}, {} robot(s) of type {}, {}",
        server.agent_addr(),
        server.monitor_addr(),
        a.robots,
        a.robot_type,
        if a.real_time {
            "real-time (20 ms cycles)"
        } else {
            "sync mode (a step once every agent sent (syn))"
        }
    );
    let stats = server.run()?;
    eprintln!(
        "skillopt serve: stopped after {} cycles ({} connections, {} dropped)",
        stats.cycles, stats.accepted, stats.dropped
    );
    Ok(())
}

fn run_rcssservermj(a: &Args, ap: u16, mp: u16) -> anyhow::Result<()> {
    if a.real_time || a.see_mypos || a.no_see_objects || a.see_noise || a.robot_type != 0 {
        anyhow::bail!(
            "--real-time, --see-mypos, --no-see-objects, --see-noise and --robot-type are \
             SimSpark options; the rcssservermj \
             side serves the Booster T1 in sync mode only"
        );
    }
    let opts = rcssservermj::Options {
        bind: a.bind,
        agent_port: a.agent_port.unwrap_or(ap),
        monitor_port: a.monitor_port.unwrap_or(mp),
        robots: a.robots,
        agent_timeout: Duration::from_secs_f64(a.agent_timeout_s),
        ..rcssservermj::Options::default()
    };
    let mut server = rcssservermj::Server::bind(opts)?;
    stop_on_signals();
    eprintln!(
        "skillopt serve: RCSSServerMJ protocol, agents on {}, monitor on {}, {} Booster T1(s), \
         sync mode (a step once every agent replied)",
        server.agent_addr(),
        server.monitor_addr(),
        a.robots,
    );
    let stats = server.run()?;
    eprintln!(
        "skillopt serve: stopped after {} cycles ({} connections, {} dropped)",
        stats.cycles, stats.accepted, stats.dropped
    );
    Ok(())
}

/// SIGINT and SIGTERM end the server at once (it holds nothing to save). Installed
/// explicitly: a process started in the background of a non-interactive shell inherits
/// SIGINT ignored, and harnesses stop their server with SIGINT (then wait 5 s and kill).
fn stop_on_signals() {
    extern "C" fn on_signal(_: libc::c_int) {
        // SAFETY: _exit is async-signal-safe.
        unsafe { libc::_exit(0) }
    }
    let handler: extern "C" fn(libc::c_int) = on_signal;
    for sig in [libc::SIGINT, libc::SIGTERM] {
        // SAFETY: installs a handler that only calls an async-signal-safe function.
        unsafe {
            libc::signal(sig, handler as libc::sighandler_t);
        }
    }
}
