//! What the agent sends (rcsssmj 0.2.1's `DefaultActionParser` / `SoccerActionParser`):
//!
//! * `(init T1 <team> <unum>)`: the first message, joins a team with the T1;
//! * `(beam x y theta_deg)`: only before kick-off; the left team's x is made -|x|; it zeroes
//!   every joint and puts the torso origin at 0.6735 m;
//! * per joint `(<effector> q dq kp kd tau)`: q in deg, dq in deg/s, kp in N m/rad, kd in
//!   N m s/rad, tau in N m; torque = kp (q - q_now) + kd (dq - dq_now) + tau, clamped to the
//!   joint's force range. Sticky: a joint keeps its last command;
//! * `(syn)`: in sync mode, "this cycle's actions are complete".
//!
//! Quirks guarded here by construction: an unknown effector name kills the server's
//! simulation thread (a `KeyError` in `ctrl_motor`), so joint commands are only written from
//! the T1 table by index, never from a caller's string; the server parses every number with
//! Python's `float`, so non-finite values are refused before anything is sent.
//!
//! Numbers go out with at most 4 decimals ([`wire_value`]); [`WireCommand`] holds exactly
//! the values the server parses back, which is what the golden traces record.

use crate::joints::{T1_EFFECTORS, T1_JOINTS};
use skillopt_sim::MotorCommand;
use std::fmt::Write;

/// Decimals of every number sent.
pub const WIRE_DECIMALS: usize = 4;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EffectorError {
    #[error("joint {effector}: {field} is {value}, expected a finite number")]
    NonFinite {
        effector: &'static str,
        field: &'static str,
        value: f64,
    },
    #[error("expected {expected} joint commands (the T1's), got {got}")]
    Count { expected: usize, got: usize },
    #[error("{what} `{name}`: expected 1-32 characters of A-Z a-z 0-9 _ -")]
    Name { what: &'static str, name: String },
    #[error("player number {0}: expected 1-99")]
    Unum(u32),
    #[error("{what} {value}: expected a finite number")]
    Value { what: &'static str, value: f64 },
}

/// Writes `v` with at most [`WIRE_DECIMALS`] decimals, trailing zeros dropped, `-0` as `0`.
pub fn write_wire_value(out: &mut String, v: f64) {
    let start = out.len();
    let _ = write!(out, "{v:.WIRE_DECIMALS$}");
    if out[start..].contains('.') {
        while out.ends_with('0') {
            out.pop();
        }
        if out.ends_with('.') {
            out.pop();
        }
    }
    if &out[start..] == "-0" {
        out.truncate(start);
        out.push('0');
    }
}

/// The number the server reads back from what [`write_wire_value`] sends.
pub fn wire_value(v: f64) -> f64 {
    let mut s = String::with_capacity(24);
    write_wire_value(&mut s, v);
    s.parse().unwrap_or(f64::NAN)
}

/// One joint's command in the wire's units, each field as the server parses it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WireCommand {
    pub q_deg: f64,
    pub dq_deg_s: f64,
    pub kp: f64,
    pub kd: f64,
    pub tau_nm: f64,
}

impl WireCommand {
    /// Converts (deg, deg/s) and quantizes like the wire; refuses non-finite fields.
    pub fn from_motor(j: usize, c: &MotorCommand) -> Result<WireCommand, EffectorError> {
        let effector = T1_EFFECTORS.get(j).copied().unwrap_or("?");
        let check = |field: &'static str, value: f64| {
            if value.is_finite() {
                Ok(wire_value(value))
            } else {
                Err(EffectorError::NonFinite {
                    effector,
                    field,
                    value,
                })
            }
        };
        Ok(WireCommand {
            q_deg: check("q", c.q_rad.to_degrees())?,
            dq_deg_s: check("dq", c.dq_rad_s.to_degrees())?,
            kp: check("kp", c.kp)?,
            kd: check("kd", c.kd)?,
            tau_nm: check("tau", c.tau_nm)?,
        })
    }

    /// The command the server applies (it converts q and dq with Python's `math.radians`).
    pub fn to_motor(&self) -> MotorCommand {
        MotorCommand {
            q_rad: self.q_deg.to_radians(),
            dq_rad_s: self.dq_deg_s.to_radians(),
            kp: self.kp,
            kd: self.kd,
            tau_nm: self.tau_nm,
        }
    }

    pub fn fields(&self) -> [f64; 5] {
        [self.q_deg, self.dq_deg_s, self.kp, self.kd, self.tau_nm]
    }
}

/// All 23 joints' commands for one cycle, in effector order.
pub fn wire_commands(cmds: &[MotorCommand]) -> Result<Vec<WireCommand>, EffectorError> {
    if cmds.len() != T1_JOINTS {
        return Err(EffectorError::Count {
            expected: T1_JOINTS,
            got: cmds.len(),
        });
    }
    cmds.iter()
        .enumerate()
        .map(|(j, c)| WireCommand::from_motor(j, c))
        .collect()
}

/// Appends `(he1 q dq kp kd tau)...(rle6 ...)` for every joint, effector order.
pub fn write_motors(out: &mut String, cmds: &[WireCommand]) {
    for (name, c) in T1_EFFECTORS.iter().zip(cmds) {
        out.push('(');
        out.push_str(name);
        for v in c.fields() {
            out.push(' ');
            write_wire_value(out, v);
        }
        out.push(')');
    }
}

fn check_name(what: &'static str, name: &str) -> Result<(), EffectorError> {
    let ok = !name.is_empty()
        && name.len() <= 32
        && name
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-');
    if ok {
        Ok(())
    } else {
        Err(EffectorError::Name {
            what,
            name: name.to_string(),
        })
    }
}

/// `(init T1 <team> <unum>)`.
pub fn init(team: &str, unum: u32) -> Result<String, EffectorError> {
    check_name("team name", team)?;
    if !(1..=99).contains(&unum) {
        return Err(EffectorError::Unum(unum));
    }
    Ok(format!("(init T1 {team} {unum})"))
}

fn finite(what: &'static str, value: f64) -> Result<(), EffectorError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(EffectorError::Value { what, value })
    }
}

/// `(beam x y theta_deg)`.
pub fn beam(x_m: f64, y_m: f64, yaw_deg: f64) -> Result<String, EffectorError> {
    finite("beam x", x_m)?;
    finite("beam y", y_m)?;
    finite("beam yaw", yaw_deg)?;
    let mut s = String::from("(beam ");
    write_wire_value(&mut s, x_m);
    s.push(' ');
    write_wire_value(&mut s, y_m);
    s.push(' ');
    write_wire_value(&mut s, yaw_deg);
    s.push(')');
    Ok(s)
}

/// The sync effector.
pub const SYN: &str = "(syn)";

/// Monitor (trainer) commands, sent on the monitor port (rcsssmj's `SoccerCommandParser`).
/// They act after the physics of the cycle in which the server's monitor thread has
/// received them, so the session waits to see their effect (`Session::place`).
pub mod monitor {
    use super::*;

    /// `(agent (unum N) (team T) (move3d x y z qw qx qy qz))`: puts the torso at a pose and
    /// resets every joint to 0 (`player.place_at` + `init_joints`), velocities zero. `team`
    /// is the team's name or `Left` / `Right`.
    pub fn place_agent(
        unum: u32,
        team: &str,
        pos_m: [f64; 3],
        quat_wxyz: [f64; 4],
    ) -> Result<String, EffectorError> {
        check_name("team name", team)?;
        if !(1..=99).contains(&unum) {
            return Err(EffectorError::Unum(unum));
        }
        let mut s = format!("(agent (unum {unum}) (team {team}) (move3d");
        for v in pos_m.iter().chain(&quat_wxyz) {
            finite("placement", *v)?;
            s.push(' ');
            write_wire_value(&mut s, *v);
        }
        s.push_str("))");
        Ok(s)
    }

    /// `(ball (pos x y z))`.
    pub fn place_ball(pos_m: [f64; 3]) -> Result<String, EffectorError> {
        let mut s = String::from("(ball (pos");
        for v in pos_m {
            finite("ball position", v)?;
            s.push(' ');
            write_wire_value(&mut s, v);
        }
        s.push_str("))");
        Ok(s)
    }

    /// `(kickOff Left)`: the game starts (beams are refused from then on).
    pub const KICK_OFF_LEFT: &str = "(kickOff Left)";
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn motor_message_matches_the_captured_first_reply() {
        // shared/rcssservermj/wire-capture.txt's first reply was written by agent.py from
        // the prepare stand; ours differs only in dropping trailing zeros.
        let cmds: Vec<MotorCommand> = skillopt_sim::t1::prepare_stand_commands();
        let w = wire_commands(&cmds).unwrap();
        let mut s = String::new();
        write_motors(&mut s, &w);
        assert!(
            s.starts_with("(he1 0 0 5 0.1 0)(he2 0 0 5 0.1 0)(lae1 14.3239 0 40 0.5 0)"),
            "{s}"
        );
        assert!(
            s.ends_with("(rle5 -5.7296 0 450 0.5 0)(rle6 0 0 450 0.5 0)"),
            "{s}"
        );
        assert_eq!(s.matches('(').count(), 23);
        // What the server reads back is what the record says.
        assert_eq!(w[2].q_deg, 14.3239);
        assert!((w[2].to_motor().q_rad - 0.25).abs() < 1e-6);
    }

    #[test]
    fn non_finite_and_wrong_counts_are_refused_naming_the_joint() {
        let mut cmds = skillopt_sim::t1::prepare_stand_commands();
        cmds[14].kd = f64::NAN;
        let e = wire_commands(&cmds).unwrap_err();
        assert_eq!(
            e.to_string(),
            "joint lle4: kd is NaN, expected a finite number"
        );
        let e = wire_commands(&cmds[..3]).unwrap_err();
        assert!(e.to_string().contains("expected 23"), "{e}");
    }

    #[test]
    fn init_beam_and_monitor_commands() {
        assert_eq!(init("skillopt", 1).unwrap(), "(init T1 skillopt 1)");
        assert!(init("a b", 1).is_err());
        assert!(init("x)(bogus", 1).is_err());
        assert!(init("skillopt", 0).is_err());
        assert_eq!(beam(-5.0, 0.0, 0.0).unwrap(), "(beam -5 0 0)");
        assert!(beam(f64::INFINITY, 0.0, 0.0).is_err());
        assert_eq!(
            monitor::place_agent(1, "skillopt", [-2.0, 1.0, 0.7], [1.0, 0.0, 0.0, 0.0]).unwrap(),
            "(agent (unum 1) (team skillopt) (move3d -2 1 0.7 1 0 0 0))"
        );
        assert_eq!(
            monitor::place_ball([1.0, 0.0, 0.1]).unwrap(),
            "(ball (pos 1 0 0.1))"
        );
        assert_eq!(wire_value(-0.00001), 0.0);
        assert_eq!(wire_value(1.23456), 1.2346);
    }
}
