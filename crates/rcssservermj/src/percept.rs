//! The agent's perception, one message per cycle (rcsssmj 0.2.1, `wire-capture.txt`):
//!
//! ```text
//! (time (now 218.57))(GS (t 0.0)(pm BeforeKickOff)(tl skillopt)(sl 0)(sr 0))
//! (quat (n torso_quat) (q 0.707 -0.0 0.0 -0.707))(pos (n torso_pos) (p -2.999 21.0 0.672))
//! (GYR (n torso_gyro) (rt -0.0 -0.0 -0.0))(ACC (n torso_acc) (a -0.0 0.0 0.47))
//! (HJ (n q_hj1)(ax -0.0)(vx -0.0)) ... (HJ (n q_rlj6)(ax 0.0)(vx 0.0))(See ...)
//! ```
//!
//! The server truncates (not rounds) what it sends: torso position and quaternion to 3
//! decimals, joint angles (deg), joint velocities (deg/s), gyro (deg/s) and accelerometer
//! (m/s^2) to 2. The values are those of the start of the cycle's last 5 ms MuJoCo step.
//! Ground-truth torso pose is part of every perception; `See` (every 2nd cycle) is skipped.

use crate::joints::{T1_JOINTS, perceptor_index};
use skillopt_simspark::sexp::{self, Limits, Sexp, SexpError};

#[derive(Debug, Clone, PartialEq, Default)]
pub struct Perception {
    /// Server time (`(time (now t))`), s: advances 0.02 per cycle.
    pub time_s: f64,
    /// Game time (`(GS (t ..))`), s: frozen before kick-off.
    pub game_time_s: Option<f64>,
    /// `(GS (pm ..))`, e.g. `BeforeKickOff`.
    pub play_mode: Option<String>,
    /// `(GS (tl ..))`: the left team's name.
    pub team_left: Option<String>,
    /// `(quat (n torso_quat) (q w x y z))`: torso frame -> world.
    pub torso_quat_wxyz: Option<[f64; 4]>,
    /// `(pos (n torso_pos) (p x y z))`: the torso body origin, world, m.
    pub torso_pos_m: Option<[f64; 3]>,
    /// `GYR`, torso frame, deg/s.
    pub gyro_deg_s: Option<[f64; 3]>,
    /// `ACC`, torso frame, m/s^2 (about +9.81 on z standing still).
    pub accel_m_s2: Option<[f64; 3]>,
    /// `HJ ax` by effector index, deg.
    pub joint_deg: [Option<f64>; T1_JOINTS],
    /// `HJ vx` by effector index, deg/s.
    pub joint_vel_deg_s: [Option<f64>; T1_JOINTS],
    /// `HJ` entries whose name is not a T1 joint (another robot model?).
    pub unknown_joints: usize,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PerceptError {
    #[error("perception: {0}")]
    Syntax(#[from] SexpError),
    #[error("perception: `{name}` expected {expected}, got `{got}`")]
    Field {
        name: String,
        expected: &'static str,
        got: String,
    },
    #[error(
        "perception has no `(time (now t))`: not an RCSSServerMJ agent message? starts with `{0}`"
    )]
    NoTime(String),
}

fn field<const N: usize>(
    parent: &Sexp,
    name: &str,
    what: &'static str,
) -> Result<[f64; N], PerceptError> {
    parent
        .numbers_of::<N>(name)
        .map_err(|m| PerceptError::Field {
            name: m.name,
            expected: what,
            got: m.got,
        })
}

fn atom_of<'a>(s: &Sexp<'a>, key: &str) -> Option<&'a str> {
    s.find(key)?.list()?.get(1)?.atom()
}

impl Perception {
    pub fn parse(text: &str) -> Result<Perception, PerceptError> {
        let items = sexp::parse(text, Limits::AGENT)?;
        let mut p = Perception::default();
        let mut have_time = false;
        for it in &items {
            match it.head() {
                Some("time") => {
                    p.time_s = field::<1>(it, "now", "(now seconds)")?[0];
                    have_time = true;
                }
                Some("GS") => {
                    if it.find("t").is_some() {
                        p.game_time_s = Some(field::<1>(it, "t", "(t seconds)")?[0]);
                    }
                    p.play_mode = atom_of(it, "pm").map(String::from);
                    p.team_left = atom_of(it, "tl").map(String::from);
                }
                Some("quat") => p.torso_quat_wxyz = Some(field::<4>(it, "q", "(q w x y z)")?),
                Some("pos") => p.torso_pos_m = Some(field::<3>(it, "p", "(p x y z)")?),
                Some("GYR") => p.gyro_deg_s = Some(field::<3>(it, "rt", "(rt x y z)")?),
                Some("ACC") => p.accel_m_s2 = Some(field::<3>(it, "a", "(a x y z)")?),
                Some("HJ") => {
                    let ax = field::<1>(it, "ax", "(ax degrees)")?[0];
                    let vx = field::<1>(it, "vx", "(vx degrees/s)")?[0];
                    match atom_of(it, "n").and_then(perceptor_index) {
                        Some(i) => {
                            p.joint_deg[i] = Some(ax);
                            p.joint_vel_deg_s[i] = Some(vx);
                        }
                        None => p.unknown_joints += 1,
                    }
                }
                _ => {}
            }
        }
        if !have_time {
            let mut start: String = text.chars().take(60).collect();
            if text.len() > start.len() {
                start.push_str("...");
            }
            return Err(PerceptError::NoTime(start));
        }
        Ok(p)
    }

    /// Joints the perception carried.
    pub fn num_joints(&self) -> usize {
        self.joint_deg.iter().filter(|a| a.is_some()).count()
    }

    /// Perceptor names of the T1 joints this perception lacks.
    pub fn missing_joints(&self) -> Vec<&'static str> {
        (0..T1_JOINTS)
            .filter(|&i| self.joint_deg[i].is_none())
            .map(|i| crate::joints::T1_PERCEPTORS[i])
            .collect()
    }

    /// World z of the torso's up axis (1 upright, 0 lying), from the quaternion.
    pub fn torso_up_z(&self) -> Option<f64> {
        self.torso_quat_wxyz
            .map(|[_, x, y, _]| 1.0 - 2.0 * (x * x + y * y))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The second perception of `shared/rcssservermj/wire-capture.txt`, verbatim.
    pub const CAPTURED: &str = "(time (now 218.57))(GS (t 0.0)(pm BeforeKickOff)(tl skillopt)(sl 0)(sr 0))(quat (n torso_quat) (q 0.707 -0.0 0.0 -0.707))(pos (n torso_pos) (p -2.999 21.0 0.672))(GYR (n torso_gyro) (rt -0.0 -0.0 -0.0))(ACC (n torso_acc) (a -0.0 0.0 0.47))(HJ (n q_hj1)(ax -0.0)(vx -0.0))(HJ (n q_hj2)(ax 0.0)(vx 0.0))(HJ (n q_laj1)(ax 0.0)(vx 0.0))(HJ (n q_laj2)(ax -0.0)(vx -0.03))(HJ (n q_laj3)(ax -0.0)(vx -0.0))(HJ (n q_laj4)(ax -0.0)(vx -0.0))(HJ (n q_raj1)(ax 0.0)(vx 0.0))(HJ (n q_raj2)(ax 0.0)(vx 0.03))(HJ (n q_raj3)(ax -0.0)(vx -0.0))(HJ (n q_raj4)(ax 0.0)(vx 0.0))(HJ (n q_tj1)(ax -0.0)(vx -0.0))(HJ (n q_llj1)(ax 0.0)(vx 0.0))(HJ (n q_llj2)(ax 0.0)(vx 0.0))(HJ (n q_llj3)(ax 0.0)(vx 0.0))(HJ (n q_llj4)(ax -0.0)(vx -0.01))(HJ (n q_llj5)(ax -0.0)(vx -0.1))(HJ (n q_llj6)(ax 0.0)(vx 0.0))(HJ (n q_rlj1)(ax 0.0)(vx 0.0))(HJ (n q_rlj2)(ax -0.0)(vx -0.0))(HJ (n q_rlj3)(ax -0.0)(vx -0.0))(HJ (n q_rlj4)(ax -0.0)(vx -0.01))(HJ (n q_rlj5)(ax -0.0)(vx -0.1))(HJ (n q_rlj6)(ax 0.0)(vx 0.0))";

    #[test]
    fn the_captured_perception_parses_completely() {
        let p = Perception::parse(CAPTURED).unwrap();
        assert_eq!(p.time_s, 218.57);
        assert_eq!(p.game_time_s, Some(0.0));
        assert_eq!(p.play_mode.as_deref(), Some("BeforeKickOff"));
        assert_eq!(p.team_left.as_deref(), Some("skillopt"));
        assert_eq!(p.torso_quat_wxyz, Some([0.707, -0.0, 0.0, -0.707]));
        assert_eq!(p.torso_pos_m, Some([-2.999, 21.0, 0.672]));
        assert_eq!(p.accel_m_s2, Some([-0.0, 0.0, 0.47]));
        assert_eq!(p.num_joints(), 23);
        assert!(p.missing_joints().is_empty());
        assert_eq!(p.unknown_joints, 0);
        // q_llj5 is effector index 15.
        assert_eq!(p.joint_vel_deg_s[15], Some(-0.1));
        assert!((p.torso_up_z().unwrap() - 1.0).abs() < 1e-9);
    }

    #[test]
    fn bad_fields_name_what_was_expected() {
        let e = Perception::parse("(time (now x))").unwrap_err();
        assert!(e.to_string().contains("time now"), "{e}");
        assert!(e.to_string().contains("(now seconds)"), "{e}");
        let e = Perception::parse("(time (now 1))(HJ (n q_hj1)(ax 1))").unwrap_err();
        assert!(e.to_string().contains("(vx degrees/s)"), "{e}");
        let e = Perception::parse("(GS (t 0))").unwrap_err();
        assert!(matches!(e, PerceptError::NoTime(_)), "{e}");
        let e = Perception::parse("(time (now 1)").unwrap_err();
        assert!(matches!(e, PerceptError::Syntax(_)), "{e}");
        let p = Perception::parse("(time (now 1))(HJ (n q_toe)(ax 1)(vx 2))").unwrap();
        assert_eq!(p.unknown_joints, 1);
        assert_eq!(p.missing_joints().len(), 23);
    }
}
