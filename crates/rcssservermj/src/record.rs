//! Scripted T1 motions and their recording on a server into a [`Trace`].
//!
//! A [`Script`] gives the commands of every cycle from the beam on as a pure function of the
//! cycle index (open loop), so the committed commands can be checked against it and a
//! replay needs nothing but the file. Closed-loop players (get-ups that read the
//! perception) use [`record_closed_loop`].

use crate::client::{ClientError, Session};
use crate::effector::{WireCommand, wire_commands};
use crate::percept::Perception;
use crate::trace::{Trace, TraceRow};
use skillopt_sim::MotorCommand;
use skillopt_sim::t1::PREPARE_STAND;

/// Where every trace beams the robot: (x, y, yaw_deg), the left team's half, facing +x.
pub const BEAM: (f64, f64, f64) = (-5.0, 0.0, 0.0);

/// The prepare stand's gains with other targets: `q_rad` in effector order.
fn prepare_gains(q_rad: &[f64]) -> Vec<MotorCommand> {
    PREPARE_STAND
        .iter()
        .zip(q_rad)
        .map(|(&(_, kp, kd), &q)| MotorCommand::pd(q, kp, kd))
        .collect()
}

fn prepare_q() -> Vec<f64> {
    PREPARE_STAND.iter().map(|s| s.0).collect()
}

// Effector indices of the legs (T1_EFFECTORS).
const L_HIP_PITCH: usize = 11;
const L_KNEE: usize = 14;
const L_ANKLE_PITCH: usize = 15;
const R_HIP_PITCH: usize = 17;
const R_KNEE: usize = 20;
const R_ANKLE_PITCH: usize = 21;

/// An open-loop motion: `cycles` rows, the commands and phase name of cycle `k`.
#[derive(Debug, Clone, Copy)]
pub struct Script {
    pub name: &'static str,
    pub what: &'static str,
    pub cycles: u32,
    pub commands: fn(u32) -> (&'static str, Vec<MotorCommand>),
}

fn stand(_k: u32) -> (&'static str, Vec<MotorCommand>) {
    ("stand", skillopt_sim::t1::prepare_stand_commands())
}

/// `shared/rcssservermj/agent.py`'s squat: knee = 0.6 + 0.4 sin(pi t) rad, hip pitch = ankle
/// pitch = -knee / 2, t = 0.02 k, the rest at the prepare pose, prepare gains.
fn squat(k: u32) -> (&'static str, Vec<MotorCommand>) {
    let t = k as f64 * 0.02;
    let knee = 0.6 + 0.4 * (2.0 * std::f64::consts::PI * t / 2.0).sin();
    let mut q = prepare_q();
    for (hip, kn, ank) in [
        (L_HIP_PITCH, L_KNEE, L_ANKLE_PITCH),
        (R_HIP_PITCH, R_KNEE, R_ANKLE_PITCH),
    ] {
        q[hip] = -knee / 2.0;
        q[kn] = knee;
        q[ank] = -knee / 2.0;
    }
    ("squat", prepare_gains(&q))
}

/// Stand 1 s, push with both ankles to `ankle_rad` for 0.6 s, then limp (kp 0, kd 0.5
/// everywhere) for the rest.
fn push_then_limp(k: u32, ankle_rad: f64) -> (&'static str, Vec<MotorCommand>) {
    if k < 50 {
        return ("stand", skillopt_sim::t1::prepare_stand_commands());
    }
    let mut q = prepare_q();
    q[L_ANKLE_PITCH] = ankle_rad;
    q[R_ANKLE_PITCH] = ankle_rad;
    if k < 80 {
        return ("push", prepare_gains(&q));
    }
    (
        "limp",
        q.iter().map(|&q| MotorCommand::pd(q, 0.0, 0.5)).collect(),
    )
}

fn fall_back(k: u32) -> (&'static str, Vec<MotorCommand>) {
    // Toes up: the ankles tip the robot backwards.
    push_then_limp(k, 0.35)
}

fn fall_front(k: u32) -> (&'static str, Vec<MotorCommand>) {
    // Toes down (the ankle pitch's lower limit): forwards.
    push_then_limp(k, -0.87)
}

/// The committed traces' scripts.
pub const SCRIPTS: &[Script] = &[
    Script {
        name: "stand",
        what: "Booster's prepare stand (shared/rcssservermj/agent.py, skillopt_sim::t1::PREPARE_STAND) from the beam, 10 s",
        cycles: 500,
        commands: stand,
    },
    Script {
        name: "squat",
        what: "agent.py's squat: knee = 0.6 + 0.4 sin(pi t) rad, hip pitch = ankle pitch = -knee/2, t = 0.02 k, the rest at the prepare pose, prepare gains, 10 s",
        cycles: 500,
        commands: squat,
    },
    Script {
        name: "fall_back",
        what: "prepare stand 1 s; both ankle pitches to +0.35 rad (toes up) with prepare gains for 0.6 s; then limp (kp 0, kd 0.5 on every joint, targets kept) to 6 s: falls on its back",
        cycles: 300,
        commands: fall_back,
    },
    Script {
        name: "fall_front",
        what: "prepare stand 1 s; both ankle pitches to -0.87 rad (toes down, the joint's limit) with prepare gains for 0.6 s; then limp (kp 0, kd 0.5 on every joint, targets kept) to 6 s: falls on its front",
        cycles: 300,
        commands: fall_front,
    },
];

pub fn script(name: &str) -> Option<&'static Script> {
    SCRIPTS.iter().find(|s| s.name == name)
}

/// A closed-loop player: given the perception of the state before cycle `k`'s step (as the
/// agent sees it then, two cycles old: the server acts one cycle late) returns the phase and
/// the commands for cycle `k`, or `None` when done.
pub trait Player {
    fn command(&mut self, k: u32, seen: &Perception) -> Option<(String, Vec<MotorCommand>)>;
}

/// Plays an open-loop [`Script`] as a [`Player`].
pub struct ScriptPlayer(pub &'static Script);

impl Player for ScriptPlayer {
    fn command(&mut self, k: u32, _seen: &Perception) -> Option<(String, Vec<MotorCommand>)> {
        (k < self.0.cycles).then(|| {
            let (ph, c) = (self.0.commands)(k);
            (ph.to_string(), c)
        })
    }
}

/// How a recorded trial starts.
#[derive(Debug, Clone)]
pub enum Start {
    /// The beam to [`BEAM`], sent with cycle 0's commands in the first reply.
    Beam,
    /// The beam with `hold` in the first reply, then the monitor places the torso at
    /// `pos_m` / `quat_wxyz` (every joint reset to 0; `Session::place` waits to see it), then
    /// `settle_cycles` more cycles of `hold`; the player's cycle 0 follows.
    Placed {
        pos_m: [f64; 3],
        quat_wxyz: [f64; 4],
        hold: Vec<MotorCommand>,
        settle_cycles: u32,
    },
}

impl Start {
    /// Lying on the back (`back`) or the front, facing +x, dropped from 0.2 m with every
    /// joint limp-damped (kp 0, kd 0.5) for 1 s: the get-up scenarios' start.
    pub fn lying(back: bool) -> Start {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        Start::Placed {
            pos_m: [BEAM.0, BEAM.1, 0.2],
            // -90 deg about y puts the torso's up axis to -x (on the back), +90 to +x.
            quat_wxyz: [h, 0.0, if back { -h } else { h }, 0.0],
            hold: vec![MotorCommand::pd(0.0, 0.0, 0.5); crate::joints::T1_JOINTS],
            settle_cycles: 50,
        }
    }
}

/// Plays `player` on a session just joined: the first reply beams to [`BEAM`] with cycle 0's
/// commands; each later perception is answered with the next cycle's. Rows are aligned to
/// the physics (`trace.rs`): the perception received after sending cycle k+1's reply shows
/// the state cycle k's command produced. Checks that row 0 is at the beam (the alignment).
pub fn record_closed_loop(
    session: &mut Session,
    player: &mut dyn Player,
    max_cycles: u32,
    meta: Vec<(String, String)>,
) -> Result<Trace, ClientError> {
    play(session, player, max_cycles, &Start::Beam, meta)
}

/// [`record_closed_loop`] from any [`Start`]: row 0 is checked to be within 0.1 m of where
/// the robot was put.
pub fn play(
    session: &mut Session,
    player: &mut dyn Player,
    max_cycles: u32,
    start: &Start,
    meta: Vec<(String, String)>,
) -> Result<Trace, ClientError> {
    let put_xy = match start {
        Start::Beam => [BEAM.0, BEAM.1],
        Start::Placed {
            pos_m,
            quat_wxyz,
            hold,
            settle_cycles,
        } => {
            session.step(Some(hold), Some(BEAM))?;
            session.place(*pos_m, *quat_wxyz, 20)?;
            for _ in 0..*settle_cycles {
                session.step(None, None)?;
            }
            [pos_m[0], pos_m[1]]
        }
    };
    let beam_first = matches!(start, Start::Beam);
    let mut t_prev = session.perception().time_s;
    let mut sent: Vec<(String, Vec<WireCommand>)> = Vec::new();
    let mut rows = Vec::new();
    let mut k = 0u32;
    loop {
        let seen = session.perception().clone();
        let next = if k < max_cycles {
            player.command(k, &seen)
        } else {
            None
        };
        let p = match &next {
            Some((phase, cmds)) => {
                let beam = (k == 0 && beam_first).then_some(BEAM);
                let w = wire_commands(cmds)?;
                let p = session.step(Some(cmds), beam)?.clone();
                sent.push((phase.clone(), w));
                p
            }
            None if k == 0 => {
                return Err(ClientError::Protocol("the player gave no commands".into()));
            }
            None => session.step(None, None)?.clone(),
        };
        // One perception per 20 ms step, none skipped (the server's clock is truncated to
        // 10 ms and starts whenever the server did, so it is only checked, not recorded).
        let dt = p.time_s - t_prev;
        if !(0.005..=0.035).contains(&dt) {
            return Err(ClientError::Protocol(format!(
                "cycle {k}: the server's time went from {t_prev} to {} s, expected one 0.02 s step",
                p.time_s
            )));
        }
        t_prev = p.time_s;
        // This perception shows the state produced by the command sent one reply earlier.
        if k >= 1 {
            let j = (k - 1) as usize;
            let (phase, cmd) = &sent[j];
            let time_s = ((j + 1) as f64 * 2.0).round() / 100.0;
            rows.push(TraceRow::new(j as u32, time_s, phase, cmd, &p));
        }
        if next.is_none() {
            break;
        }
        k += 1;
    }
    let r0 = &rows[0];
    let d =
        ((r0.torso_pos_m[0] - put_xy[0]).powi(2) + (r0.torso_pos_m[1] - put_xy[1]).powi(2)).sqrt();
    if d.is_nan() || d > 0.1 {
        return Err(ClientError::Protocol(format!(
            "row 0's torso is at {:?}, {d:.2} m from where it was put {put_xy:?}: the server did not act one cycle late (`--sequential`?)",
            r0.torso_pos_m
        )));
    }
    let mut meta = meta;
    meta.push(("beam".into(), format!("{} {} {}", BEAM.0, BEAM.1, BEAM.2)));
    if let Start::Placed {
        pos_m,
        quat_wxyz,
        settle_cycles,
        ..
    } = start
    {
        meta.push((
            "placed".into(),
            format!(
                "{} {} {} {} {} {} {} then {settle_cycles} cycles limp (kp 0, kd 0.5)",
                pos_m[0],
                pos_m[1],
                pos_m[2],
                quat_wxyz[0],
                quat_wxyz[1],
                quat_wxyz[2],
                quat_wxyz[3]
            ),
        ));
    }
    Ok(Trace { meta, rows })
}

/// Plays `script` open loop.
pub fn record_script(
    session: &mut Session,
    script: &'static Script,
    meta: Vec<(String, String)>,
) -> Result<Trace, ClientError> {
    record_closed_loop(session, &mut ScriptPlayer(script), script.cycles, meta)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scripts_have_all_joints_and_their_phases() {
        for s in SCRIPTS {
            for k in [0, s.cycles / 2, s.cycles - 1] {
                let (_, c) = (s.commands)(k);
                assert_eq!(c.len(), 23, "{} cycle {k}", s.name);
                assert!(wire_commands(&c).is_ok());
            }
        }
        assert_eq!((fall_back(79).0, fall_back(80).0), ("push", "limp"));
        let (_, c) = squat(25);
        // t = 0.5 s: knee at its maximum 1.0 rad.
        assert!((c[L_KNEE].q_rad - 1.0).abs() < 1e-12);
        assert!((c[R_ANKLE_PITCH].q_rad + 0.5).abs() < 1e-12);
        assert!(script("stand").is_some() && script("walk").is_none());
    }
}
