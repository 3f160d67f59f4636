//! What the live tests share: a fresh real SimSpark and a recorder on it.

use skillopt_simspark::record::Recorder;
use skillopt_simspark::server::find_rcssserver3d;
use skillopt_simspark::{LocalServer, ServerOptions, Session, SessionConfig};

/// A server in the measuring configuration and a recorder of a robot of `robot_type` on it;
/// None, with a message, when rcssserver3d is not on PATH.
pub fn recorder(robot_type: u8) -> Option<(LocalServer, Recorder)> {
    if find_rcssserver3d().is_none() {
        eprintln!(
            "SKIPPED: rcssserver3d is not on PATH (build ../shared/simspark, then `. ../shared/simspark/env.sh`)"
        );
        return None;
    }
    let srv = LocalServer::start(&ServerOptions::default()).expect("server starts");
    let s = Session::connect(SessionConfig::new(
        &srv.agent_addr(),
        Some(&srv.monitor_addr()),
        robot_type,
    ))
    .expect("session");
    Some((srv, Recorder::new(s).unwrap()))
}
