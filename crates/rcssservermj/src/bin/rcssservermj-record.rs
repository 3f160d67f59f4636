//! `rcssservermj-record [--out-dir DIR] [--aport 60100 --mport 60101] [--only NAME]...
//! [--runs 2]`: records the T1 golden traces (`skillopt_rcssservermj::record::SCRIPTS`) on
//! a fresh local RCSSServerMJ each (`python3 -m rcsssmj ... --sync --no-render
//! --no-realtime`), writing `<name>.csv` to DIR (default `tests/golden/rcssservermj`).
//! `--runs 2` records each twice in fresh servers and fails unless the two are identical.

use clap::Parser;
use skillopt_rcssservermj::record::{SCRIPTS, Script, record_script, script};
use skillopt_rcssservermj::server::{self, LocalServer, ServerOptions};
use skillopt_rcssservermj::trace::Trace;
use skillopt_rcssservermj::{Session, SessionConfig};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(about = "Record the T1 golden traces on a local RCSSServerMJ")]
struct Args {
    /// Where the CSVs go.
    #[arg(long, default_value = "tests/golden/rcssservermj")]
    out_dir: PathBuf,
    #[arg(long, default_value_t = 60100)]
    aport: u16,
    #[arg(long, default_value_t = 60101)]
    mport: u16,
    /// Only these scripts (stand, squat, fall_back, fall_front); all by default.
    #[arg(long)]
    only: Vec<String>,
    /// Record each this many times (fresh servers) and require identical traces.
    #[arg(long, default_value_t = 1)]
    runs: u32,
}

fn record_once(a: &Args, s: &'static Script) -> Result<Trace, String> {
    let mut srv = LocalServer::start(&ServerOptions {
        tag: s.name.into(),
        ..ServerOptions::new(a.aport, a.mport)
    })
    .map_err(|e| e.to_string())?;
    let cfg = SessionConfig::new(&srv.agent_addr(), Some(&srv.monitor_addr()));
    let result = Session::connect(cfg).and_then(|mut session| {
        let meta = vec![
            ("trace".to_string(), s.name.to_string()),
            ("what".into(), s.what.into()),
            (
                "server".into(),
                server::rcsssmj_version().unwrap_or_else(|| "rcsssmj (version unknown)".into()),
            ),
            ("server_command".into(), srv.command_line.clone()),
            (
                "recorded_with".into(),
                format!(
                    "cargo run -p skillopt-rcssservermj --bin rcssservermj-record -- --only {}",
                    s.name
                ),
            ),
            (
                "agent".into(),
                "(init T1 skillopt 1); the first reply beams and commands all 23 joints".into(),
            ),
        ];
        record_script(&mut session, s, meta)
    });
    match result {
        Ok(t) => Ok(t),
        Err(e) => {
            srv.keep_run_dir();
            Err(format!(
                "{e} (server log in {})",
                srv.run_dir().join("server.log").display()
            ))
        }
    }
}

fn main() -> ExitCode {
    let a = Args::parse();
    let chosen: Vec<&'static Script> = if a.only.is_empty() {
        SCRIPTS.iter().collect()
    } else {
        let mut v = Vec::new();
        for n in &a.only {
            match script(n) {
                Some(s) => v.push(s),
                None => {
                    let names: Vec<&str> = SCRIPTS.iter().map(|s| s.name).collect();
                    eprintln!("rcssservermj-record: no script `{n}`; expected one of {names:?}");
                    return ExitCode::from(2);
                }
            }
        }
        v
    };
    if let Err(e) = std::fs::create_dir_all(&a.out_dir) {
        eprintln!("rcssservermj-record: {}: {e}", a.out_dir.display());
        return ExitCode::FAILURE;
    }
    for s in chosen {
        let mut first: Option<Trace> = None;
        for run in 0..a.runs.max(1) {
            let t = match record_once(&a, s) {
                Ok(t) => t,
                Err(e) => {
                    eprintln!("rcssservermj-record: {}: {e}", s.name);
                    return ExitCode::FAILURE;
                }
            };
            match &first {
                None => first = Some(t),
                Some(f) if f.to_csv() == t.to_csv() => {
                    eprintln!("{}: run {} identical to run 1", s.name, run + 1)
                }
                Some(_) => {
                    eprintln!(
                        "rcssservermj-record: {}: run {} differs from run 1 (not deterministic)",
                        s.name,
                        run + 1
                    );
                    return ExitCode::FAILURE;
                }
            }
        }
        let t = first.expect("one run");
        let path = a.out_dir.join(format!("{}.csv", s.name));
        let last = t.rows.last().expect("rows");
        eprintln!(
            "{}: {} rows, torso z end {:.3} m, up-z end {:.3} -> {}",
            s.name,
            t.rows.len(),
            last.torso_pos_m[2],
            last.torso_up_z(),
            path.display()
        );
        if let Err(e) = std::fs::write(&path, t.to_csv()) {
            eprintln!("rcssservermj-record: {}: {e}", path.display());
            return ExitCode::FAILURE;
        }
    }
    ExitCode::SUCCESS
}
