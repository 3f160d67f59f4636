//! RCSSServerMJ's messages (rcsssmj 0.2.1), as its code writes and reads them:
//!
//! * perceptions: `(time (now t))(GS (t ..)(pm ..)(tl ..)[(tr ..)](sl 0)(sr 0))(quat (n
//!   torso_quat) (q w x y z))(pos (n torso_pos) (p x y z))(GYR (n torso_gyro) (rt ..))(ACC (n
//!   torso_acc) (a ..))` then one `(HJ (n q_<joint>)(ax deg)(vx deg/s))` per joint in the
//!   robot's sensor order (= effector order). The server *truncates* (`np.trunc(v * 100) / 100`):
//!   time, joint angles and velocities (deg), gyro (deg/s) and accelerometer to 2 decimals, torso
//!   position and quaternion to 3; and prints each number with Python's `str(float)` (`21.0`,
//!   `-0.0`, `0.707`), which [`push_py_float`] reproduces;
//! * agent messages (`DefaultActionParser` / `SoccerActionParser`): `(init <model> <team>
//!   <unum>)` first, then `(beam x y theta_deg)`, `(<effector> q_deg dq_deg_s kp kd tau)`,
//!   `(syn)`, `(SPK ..)`;
//! * monitor commands (`SoccerCommandParser`): `(agent (unum N)(team T)(pos x y z) | (move x y
//!   z theta_deg) | (move3d x y z qw qx qy qz))`, `(ball (pos ..)[(vel ..)])`, `(kickOff
//!   [Left|Right])`, `(playMode M)`, `(dropBall)`, `(killsim)`;
//! * the monitor stream: `((RSMP 1 0)((gt 1 0)<sim time %.2f>)((sg 1 0)full|diff ..)((gs 1 0)..))`.

use skillopt_sim::T1Perception;
use skillopt_simspark::sexp::{self, Limits, Sexp};
use std::fmt::Write;

/// Appends `v` as Python's `str(float)` prints it: the shortest text that reads back as the
/// same double, always with a `.` or an exponent (`21.0`, `-0.0`, `1e-05`, `1e+16`, `nan`).
pub fn push_py_float(out: &mut String, v: f64) {
    if v.is_nan() {
        out.push_str("nan");
        return;
    }
    if v.is_infinite() {
        out.push_str(if v > 0.0 { "inf" } else { "-inf" });
        return;
    }
    let a = v.abs();
    if a != 0.0 && !(1e-4..1e16).contains(&a) {
        // Rust: `1e-5`, `1.5e16`; Python: `1e-05`, `1.5e+16`.
        let s = format!("{v:e}");
        let (mant, exp) = s.split_once('e').expect("{:e} has an exponent");
        let exp: i32 = exp.parse().expect("an integer exponent");
        let _ = write!(
            out,
            "{mant}e{}{:02}",
            if exp < 0 { '-' } else { '+' },
            exp.abs()
        );
    } else {
        // `{:?}` is the shortest round-trip text with a `.0` on integers, as Python's repr.
        let _ = write!(out, "{v:?}");
    }
}

/// The server's `np.trunc(v * 10^d) / 10^d`.
pub fn trunc(v: f64, decimals: u32) -> f64 {
    let s = 10f64.powi(decimals as i32);
    (v * s).trunc() / s
}

/// What a perception says beyond the robot's own sensors.
pub struct PerceptContext<'a> {
    /// Simulation time, s (the server's `mj_data.time`).
    pub time_s: f64,
    /// The game's play time, s (integer milliseconds / 1000, as the server keeps it).
    pub play_time_s: f64,
    pub play_mode: &'a str,
    pub team_left: Option<&'a str>,
    pub team_right: Option<&'a str>,
}

/// Writes one agent's perception into `out` (cleared first). `perceptors`: the `HJ` names
/// without their `q_` prefix, effector order.
pub fn write_perception(
    out: &mut String,
    p: &T1Perception,
    perceptors: &[String],
    ctx: &PerceptContext,
) {
    out.clear();
    out.push_str("(time (now ");
    push_py_float(out, trunc(ctx.time_s, 2));
    out.push_str("))(GS (t ");
    push_py_float(out, ctx.play_time_s);
    out.push_str(")(pm ");
    out.push_str(ctx.play_mode);
    out.push(')');
    if let Some(t) = ctx.team_left {
        let _ = write!(out, "(tl {t})");
    }
    if let Some(t) = ctx.team_right {
        let _ = write!(out, "(tr {t})");
    }
    out.push_str("(sl 0)(sr 0))(quat (n torso_quat) (q");
    for v in p.torso_quat_wxyz {
        out.push(' ');
        push_py_float(out, trunc(v, 3));
    }
    out.push_str("))(pos (n torso_pos) (p");
    for v in p.torso_pos_m {
        out.push(' ');
        push_py_float(out, trunc(v, 3));
    }
    out.push_str("))(GYR (n torso_gyro) (rt");
    for v in p.gyro_rad_s {
        out.push(' ');
        push_py_float(out, trunc(v.to_degrees(), 2));
    }
    out.push_str("))(ACC (n torso_acc) (a");
    for v in p.accel_m_s2 {
        out.push(' ');
        push_py_float(out, trunc(v, 2));
    }
    out.push_str("))");
    for (j, name) in perceptors.iter().enumerate() {
        let _ = write!(out, "(HJ (n q_{name})(ax ");
        push_py_float(out, trunc(p.joint_rad[j].to_degrees(), 2));
        out.push_str(")(vx ");
        push_py_float(out, trunc(p.joint_vel_rad_s[j].to_degrees(), 2));
        out.push_str("))");
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum AgentCommand {
    /// `(init model team unum)`.
    Init {
        model: String,
        team: String,
        unum: u32,
    },
    /// `(beam x y theta_deg)`.
    Beam {
        x_m: f64,
        y_m: f64,
        yaw_deg: f64,
    },
    /// `(<effector> q dq kp kd tau)`, in the wire's units (deg, deg/s).
    Motor {
        joint: usize,
        fields: [f64; 5],
    },
    Syn,
    /// `(SPK ..)`: the speaker (no hearing here).
    Say,
}

/// Parses one agent message. `effectors`: the robot's effector names (index = joint).
/// Anything the real server would ignore silently or die on (an unknown effector name kills
/// its simulation thread) is an error naming it.
pub fn parse_agent(text: &str, effectors: &[String]) -> Result<Vec<AgentCommand>, String> {
    let items = sexp::parse(text, Limits::AGENT).map_err(|e| e.to_string())?;
    let mut out = Vec::with_capacity(items.len());
    for it in &items {
        let Some(l) = it.list() else {
            return Err(format!("`{}` outside parentheses", it.atom().unwrap_or("")));
        };
        let Some(head) = it.head() else {
            return Err("an expression without a name".into());
        };
        let num = |k: usize, what: &str| -> Result<f64, String> {
            let a = l.get(k).and_then(Sexp::atom).unwrap_or("");
            match sexp::parse_f64(a) {
                Some(v) if v.is_finite() => Ok(v),
                _ => Err(format!("({head} ..): {what} `{a}` is not a finite number")),
            }
        };
        match head {
            "syn" => out.push(AgentCommand::Syn),
            "SPK" => out.push(AgentCommand::Say),
            "init" => {
                if l.len() != 4 {
                    return Err("expected (init <model> <team> <unum>)".into());
                }
                let atom = |k: usize| l[k].atom().unwrap_or("").to_string();
                let unum = atom(3).parse::<i64>().map_err(|_| {
                    format!("(init ..): player number `{}` is not an integer", atom(3))
                })?;
                out.push(AgentCommand::Init {
                    model: atom(1),
                    team: atom(2),
                    // The server's `abs(int) % 100`.
                    unum: (unum.unsigned_abs() % 100) as u32,
                });
            }
            "beam" => {
                if l.len() != 4 {
                    return Err("expected (beam x y theta_deg)".into());
                }
                out.push(AgentCommand::Beam {
                    x_m: num(1, "x")?,
                    y_m: num(2, "y")?,
                    yaw_deg: num(3, "theta")?,
                });
            }
            name => {
                let Some(joint) = effectors.iter().position(|e| e == name) else {
                    return Err(format!(
                        "unknown effector `{name}` (the T1's are {})",
                        effectors.join(" ")
                    ));
                };
                if l.len() != 6 {
                    return Err(format!(
                        "expected ({name} q dq kp kd tau), got {} values",
                        l.len() - 1
                    ));
                }
                let mut fields = [0.0; 5];
                for (k, (f, what)) in fields
                    .iter_mut()
                    .zip(["q", "dq", "kp", "kd", "tau"])
                    .enumerate()
                {
                    *f = num(k + 1, what)?;
                }
                out.push(AgentCommand::Motor { joint, fields });
            }
        }
    }
    Ok(out)
}

#[derive(Debug, Clone, PartialEq)]
pub enum MonitorCommand {
    /// `(agent ..)`: place a player's torso at `pos_m` with orientation `quat_wxyz` (torso ->
    /// world): `pos` gives the identity (facing +x, as rcsssmj's `place_at` with no
    /// quaternion), `move` a yaw, `move3d` any orientation.
    PlaceAgent {
        unum: u32,
        team: String,
        pos_m: [f64; 3],
        quat_wxyz: [f64; 4],
    },
    /// `(ball (pos x y z) [(vel vx vy vz)])`; without `pos` rcsssmj ignores it (`None`).
    Ball {
        pos_m: Option<[f64; 3]>,
        vel_m_s: Option<[f64; 3]>,
    },
    KickOff {
        left: Option<bool>,
    },
    PlayMode(String),
    DropBall,
    KillSim,
}

/// Parses one monitor message.
pub fn parse_monitor(text: &str) -> Result<Vec<MonitorCommand>, String> {
    let items = sexp::parse(text, Limits::AGENT).map_err(|e| e.to_string())?;
    let mut out = Vec::new();
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    for it in &items {
        let head = it.head().ok_or("an expression without a name")?;
        let l = it.list().expect("has a head");
        match head {
            "killsim" => out.push(MonitorCommand::KillSim),
            "dropBall" => out.push(MonitorCommand::DropBall),
            "ball" => {
                let pos_m = it.find("pos").and_then(|p| p.numbers::<3>());
                let vel_m_s = it.find("vel").and_then(|p| p.numbers::<3>());
                if !pos_m.is_none_or(|p| finite(&p)) || !vel_m_s.is_none_or(|v| finite(&v)) {
                    return Err("(ball ..): a non-finite number".into());
                }
                out.push(MonitorCommand::Ball { pos_m, vel_m_s });
            }
            "kickOff" => {
                let left = match l.get(1).and_then(Sexp::atom) {
                    Some("Left" | "left" | "L" | "l") => Some(true),
                    Some("Right" | "right" | "R" | "r") => Some(false),
                    _ => None,
                };
                out.push(MonitorCommand::KickOff { left });
            }
            "playMode" => {
                let m = l
                    .get(1)
                    .and_then(Sexp::atom)
                    .ok_or("expected (playMode <mode>)")?;
                out.push(MonitorCommand::PlayMode(m.to_string()));
            }
            "agent" => {
                let unum = it
                    .find("unum")
                    .and_then(|u| u.numbers::<1>())
                    .filter(|u| u[0] >= 0.0 && u[0].fract() == 0.0)
                    .ok_or("(agent ..) without (unum N)")?[0] as u32;
                let team = it
                    .find("team")
                    .and_then(|t| t.list()?.get(1)?.atom())
                    .ok_or("(agent ..) without (team T)")?
                    .to_string();
                let (pos_m, quat_wxyz) = if let Some(p) =
                    it.find("pos").and_then(|p| p.numbers::<3>())
                {
                    (p, [1.0, 0.0, 0.0, 0.0])
                } else if let Some(m) = it.find("move").and_then(|p| p.numbers::<4>()) {
                    // quat_from_axis_angle((0, 0, 1), radians(theta)).
                    let (s, c) = (m[3].to_radians() / 2.0).sin_cos();
                    ([m[0], m[1], m[2]], [c, 0.0, 0.0, s])
                } else if let Some(m) = it.find("move3d").and_then(|p| p.numbers::<7>()) {
                    ([m[0], m[1], m[2]], [m[3], m[4], m[5], m[6]])
                } else {
                    return Err("(agent ..) without (pos x y z), (move x y z theta) or (move3d x y z qw qx qy qz)".into());
                };
                if !finite(&pos_m) || !finite(&quat_wxyz) {
                    return Err("(agent ..): a non-finite number".into());
                }
                out.push(MonitorCommand::PlaceAgent {
                    unum,
                    team,
                    pos_m,
                    quat_wxyz,
                });
            }
            other => return Err(format!("unknown monitor command `{other}`")),
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn py(v: f64) -> String {
        let mut s = String::new();
        push_py_float(&mut s, v);
        s
    }

    #[test]
    fn numbers_print_as_pythons_str_of_the_truncated_value() {
        // Values as they appear in shared/rcssservermj/wire-capture.txt.
        assert_eq!(py(trunc(218.5700001, 2)), "218.57");
        assert_eq!(py(trunc(21.0, 3)), "21.0");
        assert_eq!(py(trunc(std::f64::consts::FRAC_1_SQRT_2, 3)), "0.707");
        assert_eq!(py(trunc(-std::f64::consts::FRAC_1_SQRT_2, 3)), "-0.707");
        assert_eq!(py(trunc(-0.0001, 2)), "-0.0");
        assert_eq!(py(trunc(0.6735, 3)), "0.673");
        assert_eq!(py(trunc(518.9234, 2)), "518.92");
        assert_eq!(py(trunc(-396.6789, 2)), "-396.67");
        // Truncation, not rounding; and the float behind 0.07 * 100 is 7.000000000000001.
        assert_eq!(py(trunc(0.069999999, 2)), "0.06");
        assert_eq!(py(trunc(0.07, 2)), "0.07");
        assert_eq!(py(0.001), "0.001");
        assert_eq!(py(1e-5), "1e-05");
        assert_eq!(py(1.5e16), "1.5e+16");
        assert_eq!(py(123456789.0), "123456789.0");
        assert_eq!(py(f64::NAN), "nan");
    }

    fn effs() -> Vec<String> {
        ["he1", "lle4"].iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn agent_messages_parse_and_bad_ones_name_the_problem() {
        let c = parse_agent("(init T1 skillopt 101)", &effs()).unwrap();
        assert_eq!(
            c,
            vec![AgentCommand::Init {
                model: "T1".into(),
                team: "skillopt".into(),
                unum: 1
            }]
        );
        let c = parse_agent("(beam -5 0 90)(lle4 11.4592 0 350 5.5 0)(syn)", &effs()).unwrap();
        assert_eq!(c.len(), 3);
        assert_eq!(
            c[1],
            AgentCommand::Motor {
                joint: 1,
                fields: [11.4592, 0.0, 350.0, 5.5, 0.0]
            }
        );
        let e = parse_agent("(bogus 1 0 50 1 0)", &effs()).unwrap_err();
        assert!(e.starts_with("unknown effector `bogus`"), "{e}");
        let e = parse_agent("(lle4 1 0 50 nan 0)", &effs()).unwrap_err();
        assert_eq!(e, "(lle4 ..): kd `nan` is not a finite number");
        let e = parse_agent("(lle4 1 0 50)", &effs()).unwrap_err();
        assert!(e.contains("got 3 values"), "{e}");
        assert!(parse_agent("(beam 1 2", &effs()).is_err());
        assert!(parse_agent("(init T1 x y)", &effs()).is_err());
    }

    #[test]
    fn monitor_commands_parse() {
        let c = parse_monitor(
            "(agent (unum 1) (team skillopt) (move3d -2 1 0.7 0.7071068 0 0 0.7071068))",
        )
        .unwrap();
        let MonitorCommand::PlaceAgent {
            unum,
            team,
            pos_m,
            quat_wxyz,
        } = &c[0]
        else {
            panic!("{c:?}")
        };
        assert_eq!(
            (*unum, team.as_str(), *pos_m),
            (1, "skillopt", [-2.0, 1.0, 0.7])
        );
        // The numbers as sent (7 digits), not FRAC_1_SQRT_2.
        let h = "0.7071068".parse::<f64>().unwrap();
        assert_eq!(*quat_wxyz, [h, 0.0, 0.0, h]);
        let c = parse_monitor("(agent (unum 2) (team Left) (move 1 2 0.3 90))").unwrap();
        let MonitorCommand::PlaceAgent { quat_wxyz: q, .. } = &c[0] else {
            panic!("{c:?}")
        };
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert!(
            (q[0] - h).abs() < 1e-12 && (q[3] - h).abs() < 1e-12,
            "{q:?}"
        );
        let c = parse_monitor("(agent (unum 2) (team Left) (pos 1 2 0.3))").unwrap();
        let MonitorCommand::PlaceAgent { quat_wxyz: q, .. } = &c[0] else {
            panic!("{c:?}")
        };
        assert_eq!(*q, [1.0, 0.0, 0.0, 0.0]);
        let c = parse_monitor(
            "(kickOff Left)(ball (pos 1 0 0.1))(ball (pos 1 2 3) (vel 4 5 6))(ball (vel 1 0 0))(dropBall)(killsim)",
        )
        .unwrap();
        assert_eq!(
            c,
            vec![
                MonitorCommand::KickOff { left: Some(true) },
                MonitorCommand::Ball {
                    pos_m: Some([1.0, 0.0, 0.1]),
                    vel_m_s: None
                },
                MonitorCommand::Ball {
                    pos_m: Some([1.0, 2.0, 3.0]),
                    vel_m_s: Some([4.0, 5.0, 6.0])
                },
                MonitorCommand::Ball {
                    pos_m: None,
                    vel_m_s: Some([1.0, 0.0, 0.0])
                },
                MonitorCommand::DropBall,
                MonitorCommand::KillSim
            ]
        );
        assert!(parse_monitor("(ball (pos 1 nan 0))").is_err());
        assert!(parse_monitor("(explode)").unwrap_err().contains("explode"));
        assert!(parse_monitor("(agent (team x) (pos 1 2 3))").is_err());
    }
}
