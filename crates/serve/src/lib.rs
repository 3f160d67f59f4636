//! skillopt-serve: skillopt's simulator behind a real server's protocol, so that existing
//! agents (any language, unchanged) train on it: `skillopt serve --protocol simspark`.
//!
//! * [`conn`]: framed non-blocking connections with bounded buffers and the `poll(2)` wait,
//!   shared by every protocol (SimSpark and RCSSServerMJ both frame messages with a u32
//!   big-endian length);
//! * [`simspark`]: rcssserver3d 0.7.3's agent and monitor ports on `skillopt_sim::World`;
//! * [`rcssservermj`]: RCSSServerMJ (rcsssmj 0.2.1)'s agent and monitor ports on
//!   `skillopt_sim::T1World` (the Booster T1);
//! * [`gfmt`]: numbers printed as C++ streams print them.
//!
//! Each protocol has its own `Options`/`Server`, selected by [`Protocol`].

pub mod conn;
pub mod gfmt;
pub mod rcssservermj;
pub mod simspark;

use std::fmt;
use std::str::FromStr;

/// The wire protocols `skillopt serve` can speak.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Protocol {
    /// SimSpark / rcssserver3d (the Nao): agent port 3100, monitor port 3200.
    Simspark,
    /// RCSSServerMJ (the Booster T1): agent port 60000, monitor port 60001.
    Rcssservermj,
}

impl Protocol {
    pub const ALL: [Protocol; 2] = [Protocol::Simspark, Protocol::Rcssservermj];

    /// The real server's default (agent, monitor) ports.
    pub fn default_ports(self) -> (u16, u16) {
        match self {
            Protocol::Simspark => (3100, 3200),
            Protocol::Rcssservermj => (60000, 60001),
        }
    }
}

impl fmt::Display for Protocol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Protocol::Simspark => "simspark",
            Protocol::Rcssservermj => "rcssservermj",
        })
    }
}

impl FromStr for Protocol {
    type Err = String;
    fn from_str(s: &str) -> Result<Protocol, String> {
        Protocol::ALL
            .into_iter()
            .find(|p| p.to_string() == s)
            .ok_or_else(|| format!("unknown protocol `{s}` (expected simspark or rcssservermj)"))
    }
}
