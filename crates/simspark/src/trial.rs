//! One experiment on a running SimSpark, the way skillopt's sim trial runs it (thesis 5.7:
//! start pose, preparation such as a fall, wait until still, the skill, wait, measure), and
//! the same measured quantities ([`ExperimentData`] + torso height / up-z / upright).
//!
//! The caller maps its scenario onto [`ServerTrial`] (this crate does not know skillopt's
//! scenario table). Each trial starts with a reset (zero pose, BeforeKickOff, beam, wake,
//! stand), so a session can run many; but a reused robot carries its history into the next
//! trial, so for repeatable trials use [`run_trial_fresh_agent`] (a new agent each time). Noise: SimSpark is deterministic in sync mode; the seed shifts the
//! fall's timing by holding the start pose `seed % 11` extra cycles before the preparation.
//!
//! A 2023-dialect skill (FCPCodebase slot file) is played by FC Portugal's get-up
//! procedure (`skills::fcp`: its controller, Zero until still, the file, 2 s of
//! Zero_Bent_Knees) instead of the 2010 player, for whichever side the robot lies on, and
//! the report carries its `up_time_s`.
//! A ball scenario switches to PlayOn after settling (before kick-off the referee holds the
//! ball at the centre), puts the ball (trainer `ball pos`) relative to where the robot
//! stands, in its frame, and measures the ball's displacement from the monitor.

use crate::client::ClientError;
use crate::monitor::{BodyPose, trainer};
use crate::record::{CYCLE_S, Recorder};
use crate::trace::TraceRow;
use skillopt_skills::fcp::{FcpGetUp, UpStreak};
use skillopt_skills::model::Dialect;
use skillopt_skills::{Behavior, ExperimentData, PlayerOptions};

/// skillopt's trial judges "up" like this (crates/worker trial: UP_MIN_*).
pub const UP_MIN_TORSO_HEIGHT_M: f64 = 0.3;
pub const UP_MIN_TORSO_UP_Z: f64 = 0.707;

/// Asymmetric perturbations skillopt's noisy trials have and SimSpark lacks, played on the
/// agent's side: SimSpark in sync mode is deterministic and keeps a mirror-symmetric robot
/// mirror-symmetric (one exact LCP per step), so its seeds alone only shift the fall's timing.
/// The same numbers as skillopt's `NoiseConfig` (uniform, +-).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AgentNoise {
    /// Each joint's start-pose target offset, deg (skillopt adds it to the start state).
    pub initial_joint_deg: f64,
    /// Added to every sensed joint angle the controllers read, every cycle, deg.
    pub joint_sensing_deg: f64,
}

/// Cycles the start pose with its offsets is held before the preparation (the P hold at
/// gain 0.5 closes 1 - 0.5^10 of the offset).
const NOISY_START_CYCLES: usize = 10;

/// SimSpark's ball radius (naosoccersim.rb `BallRadius`).
pub const BALL_RADIUS_M: f64 = 0.042;

/// Where on the field trials run (own half, away from the ball at the centre).
pub const BEAM_X_M: f64 = -5.0;

#[derive(Debug, Clone)]
pub struct ServerTrial<'a> {
    pub skill: &'a Behavior,
    /// Played (to its end) to reach the start pose, e.g. behaviors/common/ZeroWalk.xml;
    /// `None`: the zero pose.
    pub start: Option<&'a Behavior>,
    /// The preparation (e.g. FallBack.xml), played to its end.
    pub prepare: Option<&'a Behavior>,
    pub seed: u64,
    pub still_gyro_deg_s: f64,
    pub still_cycles: usize,
    pub settle_timeout_s: f64,
    pub run_timeout_s: f64,
    pub wait_after_s: f64,
    /// CPG skills run this long (`PlayerOptions::cpg_periods` from the period).
    pub cpg_duration_s: Option<f64>,
    /// Put the ball this far (forward, left; m) from the torso after settling.
    pub ball_rel_m: Option<[f64; 2]>,
    /// Stop when the heading changed by this much (deg, + = left), else when finished.
    pub stop_heading_deg: Option<f64>,
    /// The 2010 player's options (gain etc.).
    pub player: PlayerOptions,
    /// skillopt's start-pose and sensing noise on the agent's side, seeded by `seed`
    /// (`None`: SimSpark as it is).
    pub noise: Option<AgentNoise>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ServerTrialReport {
    pub data: ExperimentData,
    pub torso_height_m: f64,
    pub torso_up_z: f64,
    pub upright: bool,
    /// Server time from the beam to the first skill cycle, s.
    pub prepare_s: f64,
    pub settled: bool,
}

fn cycles(s: f64) -> usize {
    if s > 0.0 && s.is_finite() {
        (s / CYCLE_S).round() as usize
    } else {
        0
    }
}

/// Heading of the torso's forward axis (SimSpark torso frame: y forward), deg from world +x.
pub fn heading_deg(t: &BodyPose) -> f64 {
    let [w, x, y, z] = t.quat_wxyz;
    // R * (0, 1, 0): the second column of the rotation matrix
    let fx = 2.0 * (x * y - w * z);
    let fy = 1.0 - 2.0 * (x * x + z * z);
    fy.atan2(fx).to_degrees()
}

pub fn wrap_deg(a: f64) -> f64 {
    let mut a = a % 360.0;
    if a > 180.0 {
        a -= 360.0;
    } else if a <= -180.0 {
        a += 360.0;
    }
    a
}

fn torso(rec: &Recorder) -> Result<BodyPose, ClientError> {
    rec.session_ref().torso().ok_or_else(|| {
        ClientError::Protocol("no torso pose from the monitor (is --monitor given?)".into())
    })
}

/// Plays one trial on `rec`'s session (see the module doc).
pub fn run_trial(rec: &mut Recorder, t: &ServerTrial) -> Result<ServerTrialReport, ClientError> {
    let n = rec.num_joints();
    let zero = vec![0.0; n];
    // Reset: stand in the zero pose wherever the last trial left the robot, then beam it
    // upright, wake it and let it stand still.
    if rec.percept().play_mode.as_deref() != Some("BeforeKickOff") {
        rec.session()
            .trainer(&trainer::play_mode("BeforeKickOff"))?;
    }
    rec.hold(&zero, 0.5, 25, "reset")?;
    if rec.percept().play_mode.as_deref() != Some("BeforeKickOff") {
        return Err(ClientError::Protocol(format!(
            "play mode is {:?}, not BeforeKickOff: the beam would be ignored",
            rec.percept().play_mode
        )));
    }
    let t_beam = rec.percept().time_s;
    rec.beam_and_settle(BEAM_X_M, 0.0, 0.0, 45)?;
    rec.hold(&zero, 0.5, (t.seed % 11) as usize, "reset")?;
    rec.set_sensing_noise(t.seed, 0.0);
    if let Some(noise) = t.noise {
        use rand::{RngExt, SeedableRng};
        // Its own stream for the offsets, another for the sensing (seed + 1), both from the
        // trial's seed.
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(t.seed);
        let start: Vec<f64> = zero
            .iter()
            .map(|z| z + rng.random_range(-1.0..=1.0) * noise.initial_joint_deg)
            .collect();
        rec.hold(&start, 0.5, NOISY_START_CYCLES, "reset")?;
        rec.set_sensing_noise(t.seed.wrapping_add(1), noise.joint_sensing_deg);
    }
    let max_cycles = cycles(t.run_timeout_s);
    let opts = t.player;
    let mut settled = true;
    if let Some(b) = t.start {
        let mut p = rec.player(b, opts)?;
        rec.play(&mut p, max_cycles, "start")?;
        settled = rec.settle(
            &mut p,
            t.still_gyro_deg_s,
            t.still_cycles.max(1),
            cycles(t.settle_timeout_s),
            "settle",
        )?;
    }
    // The preparation and waiting until still, holding its last targets (or the pose).
    let mut hold = rec.player(
        &Behavior::from_str(
            r#"<behavior name="Hold" type="SlotBehavior"></behavior>"#,
            "hold",
        )
        .map_err(|e| ClientError::Protocol(e.to_string()))?,
        PlayerOptions::default(),
    )?;
    let mut prep = match t.prepare {
        Some(b) => Some(rec.player(b, opts)?),
        None => None,
    };
    if let Some(p) = prep.as_mut() {
        rec.play(p, max_cycles, "prepare")?;
    }
    let p = prep.as_mut().unwrap_or(&mut hold);
    settled &= rec.settle(
        p,
        t.still_gyro_deg_s,
        t.still_cycles.max(1),
        cycles(t.settle_timeout_s),
        "settle",
    )?;
    let prepare_s = rec.percept().time_s - t_beam;

    let start = torso(rec)?;
    let yaw0 = heading_deg(&start);
    let (sin0, cos0) = yaw0.to_radians().sin_cos();
    let mut start_ball = None;
    if let Some([fwd, left]) = t.ball_rel_m {
        let pos = [
            start.pos_m[0] + cos0 * fwd - sin0 * left,
            start.pos_m[1] + sin0 * fwd + cos0 * left,
            BALL_RADIUS_M,
        ];
        // Before kick-off the referee keeps the ball at the centre: play on for the rest of
        // the trial (the next trial's reset sets BeforeKickOff again; with play on, the
        // referee's self-collision fouls are live, as in a game).
        rec.session().trainer(&trainer::play_mode("PlayOn"))?;
        rec.session().trainer(&trainer::ball_pos(pos))?;
        // The move happens in the next step; the paired monitor state shows it one later.
        let p = prep.as_mut().unwrap_or(&mut hold);
        for _ in 0..2 {
            let v = rec.command(p);
            rec.step(&v, "", "ball")?;
        }
        start_ball = Some(
            rec.session_ref()
                .ball()
                .ok_or_else(|| ClientError::Protocol("no ball in the monitor's scene".into()))?,
        );
    }
    let mut timed_out = true;
    let mut up_time_s = None;
    let skill_cycles;
    if t.skill.dialect == Dialect::Fcp2023 {
        let mut g = FcpGetUp::new(rec.limits(), Some(t.skill), Some(t.skill))
            .map_err(|e| ClientError::Protocol(format!("{}: {e}", t.skill.name)))?;
        let o = rec.fcp_getup(&mut g)?;
        up_time_s = o.up_time_s;
        skill_cycles = o.skill_cycles;
        timed_out = !o.played;
    } else {
        let mut p = rec.player(t.skill, opts.for_duration(t.skill, t.cpg_duration_s))?;
        // FCP's up test after every cycle from the first skill cycle: a get-up's up time
        // (skillopt's trial reports the same; crates/trial `getup_up_time_s`).
        let mut streak = UpStreak::default();
        let mut k = 0;
        while k < max_cycles {
            let v = rec.command(&mut p);
            rec.step(&v, "", "skill")?;
            k += 1;
            let now = torso(rec)?;
            streak.observe(now.pos_m[2], now.up_z);
            if let Some(deg) = t.stop_heading_deg {
                let turned = wrap_deg(heading_deg(&now) - yaw0);
                if (deg >= 0.0 && turned >= deg) || (deg < 0.0 && turned <= deg) {
                    timed_out = false;
                    break;
                }
                if now.pos_m[2] < UP_MIN_TORSO_HEIGHT_M {
                    // fallen while turning: measured as it lies, not a timeout
                    timed_out = false;
                    break;
                }
            }
            if p.finished() {
                timed_out = t.stop_heading_deg.is_some();
                break;
            }
        }
        skill_cycles = k;
        for _ in 0..cycles(t.wait_after_s) {
            let v = rec.command(&mut p);
            rec.step(&v, "", "wait")?;
            let now = torso(rec)?;
            streak.observe(now.pos_m[2], now.up_z);
        }
        if t.prepare.is_some() && !timed_out {
            // A get-up (the scenario falls first); kept below only if it ends upright.
            up_time_s = streak.up_time_s();
        }
    }
    let end = torso(rec)?;
    let upright = end.up_z >= UP_MIN_TORSO_UP_Z && end.pos_m[2] >= UP_MIN_TORSO_HEIGHT_M;
    let up_time_s = up_time_s.filter(|_| upright);
    let (s, c) = (sin0, cos0);
    let (dx, dy) = (end.pos_m[0] - start.pos_m[0], end.pos_m[1] - start.pos_m[1]);
    let (bdx, bdy) = match (start_ball, rec.session_ref().ball()) {
        (Some(b0), Some(b1)) => (b1.pos_m[0] - b0.pos_m[0], b1.pos_m[1] - b0.pos_m[1]),
        _ => (0.0, 0.0),
    };
    let data = ExperimentData {
        time_s: if timed_out {
            ExperimentData::TIMEOUT_S
        } else {
            skill_cycles as f64 * CYCLE_S
        },
        fall: !upright,
        xdist_m: c * dx + s * dy,
        ydist_m: -s * dx + c * dy,
        direction_deg: wrap_deg(heading_deg(&end) - yaw0),
        bdistx_m: c * bdx + s * bdy,
        bdisty_m: -s * bdx + c * bdy,
        standing: None,
        // A get-up's up time by FCP's rule (None: not up). A 2023-dialect file: FCP's
        // procedure's; a thesis-dialect get-up (a trial with a preparation): the same test
        // on the skill's cycles and the wait after ([`UpStreak`]).
        up_time_s,
    };
    Ok(ServerTrialReport {
        data,
        torso_height_m: end.pos_m[2],
        torso_up_z: end.up_z,
        upright,
        prepare_s,
        settled,
    })
}

/// [`run_trial`] with a robot of its own: connects an agent (a new robot), plays the trial
/// and disconnects (the server removes the robot). Trials repeat to ~1e-9 m this way on one
/// server (measured), while a robot reused across trials carries its history into the next
/// one (the same thesis get-up twice: heading change -18.1 then -7.9 deg).
pub fn run_trial_fresh_agent(
    cfg: crate::SessionConfig,
    t: &ServerTrial,
) -> Result<ServerTrialReport, ClientError> {
    let mut rec = Recorder::new(crate::Session::connect(cfg)?)?;
    run_trial(&mut rec, t)
}

/// [`run_trial_fresh_agent`], also returning SimSpark's state after every cycle from the
/// reset on (monitor ground truth, each row labelled with its phase: reset, settle, prepare,
/// skill, wait, ...; `skillopt run --server --trace`). The last row, "end", is one cycle
/// after the measurement, holding still.
pub fn run_trial_fresh_agent_traced(
    cfg: crate::SessionConfig,
    t: &ServerTrial,
) -> Result<(ServerTrialReport, Vec<TraceRow>), ClientError> {
    let mut rec = Recorder::new(crate::Session::connect(cfg)?)?;
    rec.start_recording();
    let report = run_trial(&mut rec, t)?;
    let hold = vec![0.0; rec.num_joints()];
    Ok((report, rec.finish(&hold)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heading_of_a_torso_facing_plus_x_is_zero() {
        // SimSpark's torso after (beam -5 0 0): yaw -90 deg about z (its y axis = world +x)
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let mut p = BodyPose {
            pos_m: [0.0; 3],
            quat_wxyz: [h, 0.0, 0.0, -h],
            up_z: 1.0,
            exact: true,
        };
        assert!(heading_deg(&p).abs() < 1e-9, "{}", heading_deg(&p));
        p.quat_wxyz = [1.0, 0.0, 0.0, 0.0]; // facing world +y: 90 deg left
        assert!((heading_deg(&p) - 90.0).abs() < 1e-9);
        assert_eq!(wrap_deg(270.0), -90.0);
    }
}
