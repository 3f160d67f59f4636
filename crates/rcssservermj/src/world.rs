//! [`ServerWorld`]: a [`Session`] as a [`T1Env`], so the T1 trial flow that runs on
//! skillopt's `T1World` (`skillopt_trial::t1`) plays unchanged on the real server.
//!
//! **Beam.** [`T1Env::reset_beam`] sends `(beam x y yaw)` with limp commands (kp = kd = 0:
//! what `T1World::reset` leaves pending) in one reply. The server applies both before its
//! next physics step (rcsssmj's `drop_at`: torso at 0.6735 m, every joint 0, at rest), so
//! that step runs limp from the beamed pose, as the first step after `T1World`'s beam does.
//! The perception that arrives with that reply was generated before the beam (the server
//! acts one cycle late), so the world's perception after `reset_beam` is the beamed pose
//! itself, which the beam defines exactly. The first step's perception is checked to show
//! the torso where it was beamed (a server past kick-off ignores beams).
//!
//! **Positions.** The trial's beam offsets are added to [`ORIGIN`] (the left half, where a
//! left-team beam may go; rcsssmj mirrors x to the team's own half); measurements are
//! differences, so the origin does not show in them. Time counts cycles from the beam (the
//! server's own clock is truncated to 10 ms), and each perception is checked to be one
//! 20 ms step after the last.
//!
//! **Units.** The server sends degrees (joints, gyro); [`T1Perception`] is SI (rad, rad/s).

use crate::client::{ClientError, Session};
use crate::joints::T1_JOINTS;
use crate::percept::Perception;
use skillopt_sim::t1::{T1_BEAM_HEIGHT_M, T1_CYCLE_S, T1_GRAVITY_M_S2};
use skillopt_sim::{MotorCommand, T1Env, T1Perception};

/// Where a trial's beam offsets are counted from: (x, y) of the left team's half, m (the
/// beam of the golden traces, `record::BEAM`).
pub const ORIGIN: (f64, f64) = (crate::record::BEAM.0, crate::record::BEAM.1);

/// A joined session played as a T1 world.
pub struct ServerWorld {
    session: Session,
    perception: T1Perception,
    /// Server time of the perception received with the beam reply, s (diagnostics).
    beam_server_time_s: f64,
    /// Server time of the last perception, s.
    last_server_time_s: f64,
    /// Cycles since the beam.
    cycles: u64,
    /// Where the last beam put the torso (x, y), until a perception has shown it.
    beam_check: Option<(f64, f64)>,
    limp: Vec<MotorCommand>,
}

impl ServerWorld {
    pub fn new(session: Session) -> ServerWorld {
        let last = session.perception().time_s;
        ServerWorld {
            session,
            perception: T1Perception::new(T1_JOINTS),
            beam_server_time_s: last,
            last_server_time_s: last,
            cycles: 0,
            beam_check: None,
            limp: vec![MotorCommand::default(); T1_JOINTS],
        }
    }

    pub fn session(&self) -> &Session {
        &self.session
    }

    pub fn into_session(self) -> Session {
        self.session
    }

    /// The server's clock at the last beam, s.
    pub fn beam_server_time_s(&self) -> f64 {
        self.beam_server_time_s
    }

    /// Cycles stepped since the last beam.
    pub fn cycles_since_beam(&self) -> u64 {
        self.cycles
    }
}

/// The beamed pose as a perception: torso origin at (x, y, 0.6735 m) facing `yaw_deg`, every
/// joint at 0, everything at rest, time 0.
pub fn beamed_perception(x_m: f64, y_m: f64, yaw_deg: f64) -> T1Perception {
    let mut p = T1Perception::new(T1_JOINTS);
    let half = yaw_deg.to_radians() / 2.0;
    p.torso_pos_m = [x_m, y_m, T1_BEAM_HEIGHT_M];
    p.torso_quat_wxyz = [half.cos(), 0.0, 0.0, half.sin()];
    p.torso_up_z = 1.0;
    p.accel_m_s2 = [0.0, 0.0, T1_GRAVITY_M_S2];
    p
}

/// Converts a server perception into `out` (SI units), or says what it lacks.
pub fn to_t1_perception(p: &Perception, time_s: f64, out: &mut T1Perception) -> Result<(), String> {
    if p.num_joints() != T1_JOINTS {
        return Err(format!(
            "the perception has {} of the T1's {T1_JOINTS} joints (missing {:?})",
            p.num_joints(),
            p.missing_joints()
        ));
    }
    let (Some(pos), Some(q)) = (p.torso_pos_m, p.torso_quat_wxyz) else {
        return Err("the perception carries no torso pose (`pos`, `quat`)".into());
    };
    out.time_s = time_s;
    out.joint_rad.resize(T1_JOINTS, 0.0);
    out.joint_vel_rad_s.resize(T1_JOINTS, 0.0);
    for j in 0..T1_JOINTS {
        out.joint_rad[j] = p.joint_deg[j].unwrap_or(0.0).to_radians();
        out.joint_vel_rad_s[j] = p.joint_vel_deg_s[j].unwrap_or(0.0).to_radians();
    }
    out.gyro_rad_s = p.gyro_deg_s.unwrap_or([0.0; 3]).map(f64::to_radians);
    out.accel_m_s2 = p.accel_m_s2.unwrap_or([0.0, 0.0, T1_GRAVITY_M_S2]);
    out.torso_pos_m = pos;
    out.torso_quat_wxyz = q;
    let [_, x, y, _] = q;
    out.torso_up_z = 1.0 - 2.0 * (x * x + y * y);
    Ok(())
}

impl T1Env for ServerWorld {
    type Error = ClientError;

    fn reset_beam(&mut self, x_m: f64, y_m: f64, yaw_deg: f64) -> Result<(), ClientError> {
        let (bx, by) = (ORIGIN.0 + x_m, ORIGIN.1 + y_m);
        let t = self
            .session
            .step(Some(&self.limp), Some((bx, by, yaw_deg)))?
            .time_s;
        self.beam_server_time_s = t;
        self.last_server_time_s = t;
        self.cycles = 0;
        self.beam_check = Some((bx, by));
        self.perception = beamed_perception(bx, by, yaw_deg);
        Ok(())
    }

    fn step_cycle(&mut self, commands: &[MotorCommand]) -> Result<&T1Perception, ClientError> {
        if commands.len() != T1_JOINTS {
            return Err(ClientError::Protocol(format!(
                "expected {T1_JOINTS} joint commands, got {}",
                commands.len()
            )));
        }
        let cycle = self.session.cycles() + 1;
        let p = self.session.step(Some(commands), None)?;
        let dt = p.time_s - self.last_server_time_s;
        if !(0.005..=0.035).contains(&dt) {
            return Err(ClientError::Protocol(format!(
                "cycle {cycle}: the server's time went from {} to {} s, expected one 0.02 s step",
                self.last_server_time_s, p.time_s
            )));
        }
        self.last_server_time_s = p.time_s;
        self.cycles += 1;
        let time_s = ((self.cycles as f64 * T1_CYCLE_S) * 1e6).round() / 1e6;
        to_t1_perception(p, time_s, &mut self.perception)
            .map_err(|e| ClientError::Protocol(format!("cycle {cycle}: {e}")))?;
        if let Some((bx, by)) = self.beam_check.take() {
            let [x, y, _] = self.perception.torso_pos_m;
            let d = (x - bx).hypot(y - by);
            if d.is_nan() || d > 0.1 {
                return Err(ClientError::Protocol(format!(
                    "the beam to ({bx:.3}, {by:.3}) was not honoured: the torso is at ({x:.3}, {y:.3}), play mode {} (the server beams only before kick-off)",
                    p.play_mode.as_deref().unwrap_or("unknown")
                )));
            }
        }
        Ok(&self.perception)
    }

    fn perception(&self) -> &T1Perception {
        &self.perception
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MSG: &str = "(time (now 12.34))(GS (t 0.0)(pm BeforeKickOff)(tl skillopt)(sl 0)(sr 0))\
        (quat (n torso_quat) (q 0.707 0.0 -0.707 0.0))(pos (n torso_pos) (p -5.0 0.1 0.2))\
        (GYR (n torso_gyro) (rt 90.0 0.0 -180.0))(ACC (n torso_acc) (a 0.0 0.0 9.8))";

    fn message(with_joints: usize) -> String {
        let mut m = MSG.to_string();
        for p in crate::joints::T1_PERCEPTORS.iter().take(with_joints) {
            m.push_str(&format!("(HJ (n q_{p})(ax 90.0)(vx -45.0))"));
        }
        m
    }

    #[test]
    fn a_server_perception_becomes_si_units_with_the_up_axis() {
        let p = Perception::parse(&message(T1_JOINTS)).unwrap();
        let mut t = T1Perception::new(T1_JOINTS);
        to_t1_perception(&p, 0.04, &mut t).unwrap();
        assert_eq!(t.time_s, 0.04);
        assert!((t.joint_rad[14] - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((t.joint_vel_rad_s[3] + std::f64::consts::FRAC_PI_4).abs() < 1e-12);
        assert!((t.gyro_rad_s[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((t.gyro_rad_s[2] + std::f64::consts::PI).abs() < 1e-12);
        assert_eq!(t.torso_pos_m, [-5.0, 0.1, 0.2]);
        // Turned 90 deg about y (lying on the back): the up axis is horizontal.
        assert!(t.torso_up_z.abs() < 0.01, "{}", t.torso_up_z);
    }

    #[test]
    fn a_perception_without_every_joint_is_refused_by_name() {
        let p = Perception::parse(&message(20)).unwrap();
        let mut t = T1Perception::new(T1_JOINTS);
        let e = to_t1_perception(&p, 0.0, &mut t).unwrap_err();
        assert!(e.contains("20 of the T1's 23") && e.contains("rlj4"), "{e}");
    }

    #[test]
    fn the_beamed_pose_is_upright_at_the_beam_height_facing_the_yaw() {
        let p = beamed_perception(-5.0, 0.02, 90.0);
        assert_eq!(p.torso_pos_m, [-5.0, 0.02, T1_BEAM_HEIGHT_M]);
        let [w, x, y, z] = p.torso_quat_wxyz;
        let yaw = (2.0 * (w * z + x * y))
            .atan2(1.0 - 2.0 * (y * y + z * z))
            .to_degrees();
        assert!((yaw - 90.0).abs() < 1e-9);
        assert!(p.joint_rad.iter().all(|&q| q == 0.0) && p.time_s == 0.0);
    }
}
