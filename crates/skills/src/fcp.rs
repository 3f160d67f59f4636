//! The 2023 dialect played the way FCPCodebase plays it (skill-formats.md section 2): its
//! delay-compensating joint controller, its slot engine, the "Zero" and "Zero_Bent_Knees"
//! poses and its get-up procedure, as pure per-cycle state machines. No physics: a caller
//! (skillopt's trial, or a SimSpark client) feeds in what the robot senses each cycle and
//! sends out the joint speeds it gets back.
//!
//! **Why a second player.** The 2010 [`crate::Player`] is the thesis's documented player (a
//! P controller). FCPCodebase's 2023 files were tuned against a different controller, which
//! compensates the simulator's one-cycle action delay and is dead-beat: a file played any
//! other way is not the skill its authors wrote. So this module follows FCPCodebase's
//! semantics literally, including its quirks (a slot's target may overshoot the slot's
//! angle for one cycle when its delta is not a multiple of 20 ms; joints a slot does not list
//! get speed 0, not a hold).
//!
//! **Conventions.** The world-facing side speaks the simulator's convention like the rest of
//! the project: sensed angles in degrees and commands in rad/s, both in SimSpark's raw sign
//! convention, indexed by skill id. Inside, the controller works in FCP's convention (ids 5,
//! 13, 17, 18 and 20 negated, [`FLIPPED_IDS`]), as FCPCodebase does, so every number in here
//! can be compared with the reference one for one; targets given to
//! [`FcpController::set_targets`] and the [`Pose`] tables are in FCP's convention.
//!
//! **Cycle order** (as the reference harness `../shared/simspark/agent.py` runs it): each
//! cycle, [`FcpController::sense`] the newest perception, set targets (slot engine or pose),
//! then [`FcpController::command`] returns the speeds to send and remembers them as the
//! "last sent speed" the next cycle's prediction uses.

use crate::joints::JointLimits;
use crate::model::{Behavior, BehaviorKind, Interpolation};
use serde::{Deserialize, Serialize};

/// Ids whose FCP angle is the negative of the simulator's (skill-formats.md 2).
pub const FLIPPED_IDS: [usize; 5] = crate::reader::FLIPPED_2023;
/// Largest step per cycle, deg (SimSpark's cap 6.1395 rad/s = 7.03 deg per 20 ms step).
pub const MAX_STEP_DEG: f64 = 7.03;
/// The motion still to come from the speed sent one cycle ago, deg per rad/s.
pub const PREDICT_DEG_PER_RAD_S: f64 = 1.1459156;
/// Degrees per 20 ms step -> rad/s.
pub const RAD_S_PER_DEG_STEP: f64 = 0.87266463;
/// Done test of a slot's joints, deg (FCPCodebase's default tolerance).
pub const SLOT_TOLERANCE_DEG: f64 = 0.012;
/// Done test of a held pose, deg (the reference harness holds poses with 0.05).
pub const POSE_TOLERANCE_DEG: f64 = 0.05;
/// Control cycle, ms (the slot engine's clock counts whole milliseconds like FCPCodebase's).
pub const CYCLE_MS: f64 = 20.0;
/// Get-up: the Zero pose is held at least this many cycles ...
pub const ZERO_MIN_CYCLES: usize = 50;
/// ... and then until still, at most this many more.
pub const ZERO_MAX_EXTRA_CYCLES: usize = 150;
/// Still: every |gyro| component below this, deg/s ...
pub const STILL_GYRO_DEG_S: f64 = 10.0;
/// ... on this many consecutive cycles.
pub const STILL_CYCLES: usize = 4;
/// Lying on the back: FCP-frame accelerometer x above this, m/s^2 (front: below minus it).
pub const SIDE_ACC_M_S2: f64 = 4.0;
/// After the skill, Zero_Bent_Knees is held this many cycles (2 s); up is judged at the end.
pub const HOLD_CYCLES: usize = 100;
/// Up: torso centre above this, m ...
pub const UP_MIN_TORSO_HEIGHT_M: f64 = 0.30;
/// ... and the torso's up axis with world z above this (cos 30 deg).
pub const UP_MIN_TORSO_UP_Z: f64 = 0.866;

/// FCP's up test and up time, one judged cycle (row) at a time: up when the torso centre is
/// above [`UP_MIN_TORSO_HEIGHT_M`] and its up axis has world z above [`UP_MIN_TORSO_UP_Z`]; the
/// up time runs from the first skill cycle's start to the end of the first cycle from which
/// the test held until the last row. [`FcpGetUp`] judges its rows with it, and skillopt's
/// trials use it to give every get-up (either dialect, either simulator) FCP's `up_time`, so
/// their speed compares with FC Portugal's figures on one measure.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct UpStreak {
    rows: usize,
    last_not_up_row: usize,
    last_up: bool,
}

impl UpStreak {
    /// Judges the state after the next cycle (row 1 follows the first skill cycle).
    pub fn observe(&mut self, torso_height_m: f64, torso_up_z: f64) {
        self.rows += 1;
        self.last_up = torso_height_m > UP_MIN_TORSO_HEIGHT_M && torso_up_z > UP_MIN_TORSO_UP_Z;
        if !self.last_up {
            self.last_not_up_row = self.rows;
        }
    }

    /// Rows judged so far.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Whether the last row judged was up (false before any).
    pub fn up(&self) -> bool {
        self.rows > 0 && self.last_up
    }

    /// The up time, s, when the last row was up (None otherwise).
    pub fn up_time_s(&self) -> Option<f64> {
        self.up()
            .then(|| (self.last_not_up_row + 1) as f64 * CYCLE_MS / 1000.0)
    }
}

/// +1, or -1 for the ids FCP writes negated. Converts either way: `fcp = sign * sim`.
pub fn fcp_sign(id: usize) -> f64 {
    if FLIPPED_IDS.contains(&id) { -1.0 } else { 1.0 }
}

/// A simulator-convention angle (or speed) of joint `id` in FCP's convention, and back.
pub fn sim_to_fcp(id: usize, v: f64) -> f64 {
    fcp_sign(id) * v
}

/// FCP's two fixed poses the get-up procedure uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Pose {
    /// Every joint 0 except shoulder pitch (14, 15) = -90 and arm roll (18, 19) = +90, FCP
    /// convention.
    Zero,
    /// Zero plus hip pitch (6, 7) = 30, knees (8, 9) = -60, ankle pitch (10, 11) = 30.
    ZeroBentKnees,
}

impl Pose {
    /// The pose's angle of joint `id`, deg, FCP convention (0 for ids past 21, the toes).
    pub fn fcp_deg(self, id: usize) -> f64 {
        let zero = match id {
            14 | 15 => -90.0,
            18 | 19 => 90.0,
            _ => 0.0,
        };
        match (self, id) {
            (Pose::ZeroBentKnees, 6 | 7 | 10 | 11) => 30.0,
            (Pose::ZeroBentKnees, 8 | 9) => -60.0,
            _ => zero,
        }
    }

    /// The pose's angle of joint `id`, deg, simulator convention.
    pub fn sim_deg(self, id: usize) -> f64 {
        sim_to_fcp(id, self.fcp_deg(id))
    }
}

/// What one [`FcpController::set_targets`] call found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TargetStatus {
    /// Every joint within the tolerance and nothing still coming from the last command:
    /// speed 0 sent for them.
    Done,
    /// Cycles still needed at 7.03 deg per cycle (ceil(max |step| / 7.03)).
    Remaining(u32),
}

/// Errors building the FCP players.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FcpError {
    #[error(
        "behaviour `{0}` is not a linear-slot (2023 dialect) behaviour: FCP's slot engine plays only those"
    )]
    NotLinearSlots(String),
    #[error("behaviour `{behavior}` moves joint {joint}, but the robot has only {count} joints")]
    MissingJoint {
        behavior: String,
        joint: usize,
        count: usize,
    },
    #[error(
        "behaviour `{behavior}` slot {slot}: delta must be a positive number of seconds, got {delta_s}"
    )]
    BadDelta {
        behavior: String,
        slot: usize,
        delta_s: f64,
    },
    #[error("behaviour `{0}` has no slots")]
    Empty(String),
    #[error("joint limits given for {limits} joints, the controller has {joints}")]
    LimitsLength { limits: usize, joints: usize },
}

/// FCPCodebase's joint controller: targets (deg) -> speeds (rad/s), compensating the
/// one-cycle action delay. Per joint and cycle, FCP convention (skill-formats.md 2):
/// clamp the target to the range; `predicted = last_sent * 1.1459156` clamped to +-7.03;
/// done when every joint is within the tolerance and nothing is predicted; else
/// `step = target - angle - predicted`, clipped to +-7.03 (slots) or all divided by
/// ceil(max|step| / 7.03) (poses, harmonized); `speed = step * 0.87266463`.
#[derive(Debug, Clone)]
pub struct FcpController {
    /// Joint range, FCP convention, deg (infinite without limits).
    min_deg: Vec<f64>,
    max_deg: Vec<f64>,
    /// Sensed angles, FCP convention, deg.
    pos_deg: Vec<f64>,
    /// This cycle's speeds, FCP convention, rad/s (0 for joints not set this cycle).
    speed_rad_s: Vec<f64>,
    /// The speeds sent last cycle, FCP convention, rad/s.
    last_speed_rad_s: Vec<f64>,
    /// The command handed out, simulator convention, rad/s.
    out_rad_s: Vec<f64>,
    /// Scratch: per-joint steps of one set_targets call (no allocation per cycle).
    step_deg: Vec<f64>,
    /// Commands issued so far, in ms (the slot engine's clock).
    time_ms: u64,
}

impl FcpController {
    /// A controller for `joints` joints, without range clamping.
    pub fn new(joints: usize) -> FcpController {
        FcpController {
            min_deg: vec![f64::NEG_INFINITY; joints],
            max_deg: vec![f64::INFINITY; joints],
            pos_deg: vec![0.0; joints],
            speed_rad_s: vec![0.0; joints],
            last_speed_rad_s: vec![0.0; joints],
            out_rad_s: vec![0.0; joints],
            step_deg: Vec::with_capacity(joints),
            time_ms: 0,
        }
    }

    /// A controller clamping targets to `limits` (simulator convention, by skill id; one
    /// per joint). Only the ranges are used: FCP's step cap is its own 7.03 deg per cycle.
    pub fn with_limits(limits: &[JointLimits]) -> FcpController {
        let mut c = FcpController::new(limits.len());
        for (id, l) in limits.iter().enumerate() {
            let (lo, hi) = (l.min_deg.min(l.max_deg), l.max_deg.max(l.min_deg));
            // A flipped joint's range is mirrored: [lo, hi] -> [-hi, -lo].
            (c.min_deg[id], c.max_deg[id]) = if fcp_sign(id) > 0.0 {
                (lo, hi)
            } else {
                (-hi, -lo)
            };
        }
        c
    }

    pub fn joints(&self) -> usize {
        self.pos_deg.len()
    }

    /// Milliseconds of commands issued so far.
    pub fn time_ms(&self) -> u64 {
        self.time_ms
    }

    /// Takes in the sensed angles (simulator convention, deg, by skill id; missing ids keep
    /// their last value).
    pub fn sense(&mut self, sensed_sim_deg: &[f64]) {
        for (id, (p, s)) in self.pos_deg.iter_mut().zip(sensed_sim_deg).enumerate() {
            *p = sim_to_fcp(id, *s);
        }
    }

    /// The sensed angle of joint `id`, FCP convention, deg.
    pub fn angle_fcp_deg(&self, id: usize) -> f64 {
        self.pos_deg[id]
    }

    /// Sets this cycle's speeds of the joints `ids` to reach `targets_fcp_deg` (FCP
    /// convention, one per id). `harmonize`: poses (every joint arrives together); else
    /// slots (each step clipped to 7.03 deg). Joints not set before [`Self::command`] get
    /// speed 0. Ids past the controller's joints are ignored.
    pub fn set_targets(
        &mut self,
        ids: &[usize],
        targets_fcp_deg: &[f64],
        harmonize: bool,
        tolerance_deg: f64,
    ) -> TargetStatus {
        let n = self.joints();
        let ids = &ids[..ids.len().min(targets_fcp_deg.len())];
        self.step_deg.clear();
        let mut all_within = true;
        for (&id, &t) in ids.iter().zip(targets_fcp_deg) {
            if id >= n {
                continue;
            }
            let target = t.clamp(self.min_deg[id], self.max_deg[id]);
            let pred = (self.last_speed_rad_s[id] * PREDICT_DEG_PER_RAD_S)
                .clamp(-MAX_STEP_DEG, MAX_STEP_DEG);
            let dist = target - self.pos_deg[id];
            if !(dist.abs() < tolerance_deg && pred.abs() < tolerance_deg) {
                all_within = false;
            }
            self.step_deg.push(dist - pred);
        }
        let in_range = ids.iter().filter(|&&id| id < n);
        if all_within {
            for &id in in_range {
                self.speed_rad_s[id] = 0.0;
            }
            return TargetStatus::Done;
        }
        let max_step = self.step_deg.iter().fold(0.0f64, |m, s| m.max(s.abs()));
        let remaining = (max_step / MAX_STEP_DEG).ceil();
        if remaining == 0.0 {
            for &id in in_range {
                self.speed_rad_s[id] = 0.0;
            }
            return TargetStatus::Remaining(0);
        }
        for (&id, &s) in in_range.zip(&self.step_deg) {
            let step = if harmonize {
                s / remaining
            } else {
                s.clamp(-MAX_STEP_DEG, MAX_STEP_DEG)
            };
            self.speed_rad_s[id] = step * RAD_S_PER_DEG_STEP;
        }
        TargetStatus::Remaining(remaining.min(u32::MAX as f64) as u32)
    }

    /// Holds `pose` on every joint (harmonized, [`POSE_TOLERANCE_DEG`]).
    pub fn set_pose(&mut self, pose: Pose) -> TargetStatus {
        // The pose table as (ids, targets) without allocating: 24 joints at most.
        let n = self.joints().min(24);
        let ids: [usize; 24] = std::array::from_fn(|i| i);
        let targets: [f64; 24] = std::array::from_fn(|i| pose.fcp_deg(i));
        self.set_targets(&ids[..n], &targets[..n], true, POSE_TOLERANCE_DEG)
    }

    /// This cycle's command, simulator convention, rad/s by skill id. Remembers it as the
    /// last sent speed, clears the speeds for the next cycle and advances the clock 20 ms.
    pub fn command(&mut self) -> &[f64] {
        for (id, ((o, s), last)) in self
            .out_rad_s
            .iter_mut()
            .zip(&mut self.speed_rad_s)
            .zip(&mut self.last_speed_rad_s)
            .enumerate()
        {
            *o = sim_to_fcp(id, *s);
            *last = *s;
            *s = 0.0;
        }
        self.time_ms += CYCLE_MS as u64;
        &self.out_rad_s
    }

    /// The speeds of the last [`Self::command`], FCP convention, rad/s.
    pub fn last_sent_fcp_rad_s(&self) -> &[f64] {
        &self.last_speed_rad_s
    }
}

/// One slot as FCP's engine holds it: delta in ms, listed ids and their angles (FCP
/// convention, as written in the file).
#[derive(Debug, Clone, PartialEq)]
struct FcpSlot {
    delta_ms: f64,
    ids: Vec<usize>,
    angles_fcp_deg: Vec<f64>,
}

/// FCPCodebase's slot engine: linear interpolation with one-cycle look-ahead,
/// `progress = (elapsed + 20 ms) / delta` (not capped), `target = (angle - start) *
/// progress + start`, each joint's step clipped to 7.03 deg (`harmonize = False`).
/// When `elapsed >= delta` the listed joints' start angles become the slot's angles and the
/// next slot begins (elapsed 0, whole cycles: no carry-over). Finished on the cycle where
/// `elapsed + 20 >= delta` of the last slot. `auto_head` is not acted on (no head tracking
/// here): every listed joint is played, as the reference harness does.
#[derive(Debug, Clone)]
pub struct FcpSlotPlayer {
    name: String,
    slots: Vec<FcpSlot>,
    index: usize,
    t0_ms: u64,
    /// Interpolation start per joint, FCP convention.
    start_deg: Vec<f64>,
    /// Scratch: this cycle's targets (no allocation per cycle).
    targets_deg: Vec<f64>,
    cycles: usize,
    finished: bool,
}

impl FcpSlotPlayer {
    /// A player of a 2023-dialect (linear slot) behaviour for a robot of `joints` joints.
    pub fn new(behavior: &Behavior, joints: usize) -> Result<FcpSlotPlayer, FcpError> {
        let BehaviorKind::Slot(sb) = &behavior.kind else {
            return Err(FcpError::NotLinearSlots(behavior.name.clone()));
        };
        if sb.interpolation != Interpolation::Linear {
            return Err(FcpError::NotLinearSlots(behavior.name.clone()));
        }
        if sb.slots.is_empty() {
            return Err(FcpError::Empty(behavior.name.clone()));
        }
        let mut slots = Vec::with_capacity(sb.slots.len());
        for (i, s) in sb.slots.iter().enumerate() {
            let delta_s = s.delta_s.value;
            if !(delta_s > 0.0 && delta_s.is_finite()) {
                return Err(FcpError::BadDelta {
                    behavior: behavior.name.clone(),
                    slot: i,
                    delta_s,
                });
            }
            if let Some(m) = s.moves.iter().find(|m| m.joint >= joints) {
                return Err(FcpError::MissingJoint {
                    behavior: behavior.name.clone(),
                    joint: m.joint,
                    count: joints,
                });
            }
            slots.push(FcpSlot {
                // As FCPCodebase reads it: float(delta) * 1000.
                delta_ms: delta_s * 1000.0,
                ids: s.moves.iter().map(|m| m.joint).collect(),
                // The model holds simulator-convention angles; negation back is exact.
                angles_fcp_deg: s
                    .moves
                    .iter()
                    .map(|m| sim_to_fcp(m.joint, m.angle_deg.value))
                    .collect(),
            });
        }
        let most = slots.iter().map(|s| s.ids.len()).max().unwrap_or(0);
        Ok(FcpSlotPlayer {
            name: behavior.name.clone(),
            slots,
            index: 0,
            t0_ms: 0,
            start_deg: vec![0.0; joints],
            targets_deg: Vec::with_capacity(most),
            cycles: 0,
            finished: false,
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// Starts (or restarts) the skill from the controller's sensed angles and clock: call
    /// after [`FcpController::sense`] of the first skill cycle.
    pub fn reset(&mut self, ctl: &FcpController) {
        self.index = 0;
        self.t0_ms = ctl.time_ms();
        for (id, s) in self.start_deg.iter_mut().enumerate() {
            *s = if id < ctl.joints() {
                ctl.angle_fcp_deg(id)
            } else {
                0.0
            };
        }
        self.cycles = 0;
        self.finished = false;
    }

    /// One cycle: sets the current slot's targets on `ctl` (after its `sense`, before its
    /// `command`). Returns true on the skill's last cycle (its command is still to be sent).
    pub fn execute(&mut self, ctl: &mut FcpController) -> bool {
        if self.finished {
            return true;
        }
        self.cycles += 1;
        let mut elapsed = (ctl.time_ms() - self.t0_ms) as f64;
        if elapsed >= self.slots[self.index].delta_ms {
            let s = &self.slots[self.index];
            for (&id, &a) in s.ids.iter().zip(&s.angles_fcp_deg) {
                self.start_deg[id] = a;
            }
            if self.index + 1 == self.slots.len() {
                self.finished = true;
                return true;
            }
            self.index += 1;
            elapsed = 0.0;
            self.t0_ms = ctl.time_ms();
        }
        let s = &self.slots[self.index];
        let progress = (elapsed + CYCLE_MS) / s.delta_ms;
        self.targets_deg.clear();
        for (&id, &a) in s.ids.iter().zip(&s.angles_fcp_deg) {
            let st = self.start_deg[id];
            self.targets_deg.push((a - st) * progress + st);
        }
        ctl.set_targets(&s.ids, &self.targets_deg, false, SLOT_TOLERANCE_DEG);
        self.finished = elapsed + CYCLE_MS >= s.delta_ms && self.index + 1 == self.slots.len();
        self.finished
    }

    /// The ids and targets (FCP convention, deg, before clamping) of the last cycle.
    pub fn last_targets_fcp_deg(&self) -> (&[usize], &[f64]) {
        let ids = self.slots.get(self.index).map_or(&[][..], |s| &s.ids[..]);
        (
            &ids[..self.targets_deg.len().min(ids.len())],
            &self.targets_deg,
        )
    }

    /// Cycles played since the last reset.
    pub fn cycles(&self) -> usize {
        self.cycles
    }

    pub fn finished(&self) -> bool {
        self.finished
    }
}

/// Which way the robot lies, from FCP's reading of the accelerometer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    Back,
    Front,
    /// Neither: on a side, or (nearly) upright.
    Other,
}

impl Side {
    /// FCP's choice from the torso accelerometer given in the simulator's torso frame
    /// (SimSpark's and skillopt's: x right, y forward, z up), m/s^2. In FCP's frame (x
    /// forward, y left) lying on the back reads x ~ +9.8, on the front x ~ -9.8. As the
    /// reference harness does, front also needs |y| < 2 and |z| < 3 (FCP frame); back only
    /// x > 4.
    pub fn from_accel(accel_sim_m_s2: [f64; 3]) -> Side {
        let (ax, ay, az) = (accel_sim_m_s2[1], -accel_sim_m_s2[0], accel_sim_m_s2[2]);
        if ax < -SIDE_ACC_M_S2 && ay.abs() < 2.0 && az.abs() < 3.0 {
            Side::Front
        } else if ax > SIDE_ACC_M_S2 {
            Side::Back
        } else {
            Side::Other
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Side::Back => "back",
            Side::Front => "front",
            Side::Other => "other",
        }
    }
}

/// What the get-up procedure sees each cycle: the newest perception.
#[derive(Debug, Clone, Copy)]
pub struct GetUpObservation<'a> {
    /// Sensed joint angles, simulator convention, deg, by skill id.
    pub joint_deg: &'a [f64],
    /// Torso angular velocity, deg/s (any frame: only the largest |component| is used).
    pub gyro_deg_s: [f64; 3],
    /// Torso accelerometer, simulator torso frame (x right, y forward, z up), m/s^2.
    pub accel_m_s2: [f64; 3],
    /// Torso centre height, m (ground truth; used only to judge the outcome).
    pub torso_height_m: f64,
    /// World z of the torso's up axis (ground truth; used only to judge the outcome).
    pub torso_up_z: f64,
}

/// Where the get-up procedure is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GetUpPhase {
    /// Holding Zero: at least 50 cycles, then until still (at most 150 more).
    Zero,
    /// Playing the get-up file chosen by the side.
    Skill,
    /// Holding Zero_Bent_Knees for 2 s.
    Hold,
    /// Finished: [`FcpGetUp::outcome`] is set.
    Done,
}

/// The get-up's result.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GetUpOutcome {
    /// The side read from the accelerometer when the Zero phase ended.
    pub side: Side,
    /// Whether a file was played (false when none was given for that side).
    pub played: bool,
    /// Cycles of the Zero phase (50-200).
    pub zero_cycles: usize,
    /// Whether the robot was still (|gyro| < 10 deg/s on 4 consecutive cycles) when the Zero
    /// phase ended (false: its 200-cycle limit ended it).
    pub still: bool,
    /// Cycles the file played.
    pub skill_cycles: usize,
    /// Up at the end of the 2 s hold: torso centre above 0.30 m and up-axis world z above
    /// 0.866.
    pub up: bool,
    /// From the first skill cycle's start to the end of the first cycle from which the up
    /// test held until the end, s (None when not up).
    pub up_time_s: Option<f64>,
}

/// FCP's get-up procedure as a state machine: Zero until still -> the file for the side ->
/// Zero_Bent_Knees for 2 s -> judged. Feed [`Self::cycle`] the newest observation each cycle
/// and send the command it returns; it returns None once the outcome is known (after the
/// observation that follows the last hold command).
#[derive(Debug, Clone)]
pub struct FcpGetUp {
    ctl: FcpController,
    back: Option<FcpSlotPlayer>,
    front: Option<FcpSlotPlayer>,
    playing: Option<Side>,
    phase: GetUpPhase,
    zero_cycles: usize,
    still_count: usize,
    side: Side,
    skill_cycles: usize,
    hold_cycles: usize,
    /// Cycles (rows) judged since the first skill cycle.
    judged: UpStreak,
    /// What the last command returned by [`Self::cycle`] was for.
    last_command: GetUpPhase,
    outcome: Option<GetUpOutcome>,
}

impl FcpGetUp {
    /// `limits`: the robot's joints (simulator convention; their count is the robot's).
    /// `back`/`front`: the get-up files for each side (2023 dialect); a side without one
    /// ends the procedure unplayed (not up).
    pub fn new(
        limits: &[JointLimits],
        back: Option<&Behavior>,
        front: Option<&Behavior>,
    ) -> Result<FcpGetUp, FcpError> {
        let n = limits.len();
        let player = |b: Option<&Behavior>| b.map(|b| FcpSlotPlayer::new(b, n)).transpose();
        Ok(FcpGetUp {
            ctl: FcpController::with_limits(limits),
            back: player(back)?,
            front: player(front)?,
            playing: None,
            phase: GetUpPhase::Zero,
            zero_cycles: 0,
            still_count: 0,
            side: Side::Other,
            skill_cycles: 0,
            hold_cycles: 0,
            judged: UpStreak::default(),
            last_command: GetUpPhase::Zero,
            outcome: None,
        })
    }

    pub fn phase(&self) -> GetUpPhase {
        self.phase
    }

    /// What the last command [`Self::cycle`] returned was for: Zero, Skill (including the
    /// skill's last cycle, after which [`Self::phase`] already says Hold) or Hold.
    pub fn last_command(&self) -> GetUpPhase {
        self.last_command
    }

    pub fn controller(&self) -> &FcpController {
        &self.ctl
    }

    /// The outcome, once [`GetUpPhase::Done`].
    pub fn outcome(&self) -> Option<GetUpOutcome> {
        self.outcome
    }

    /// One cycle. Returns the joint speeds to send (simulator convention, rad/s), or None
    /// when the procedure is over.
    pub fn cycle(&mut self, obs: &GetUpObservation) -> Option<&[f64]> {
        if self.phase == GetUpPhase::Done {
            return None;
        }
        // Judge the state the last skill/hold command produced (row k = after cycle k).
        if self.judged.rows() < self.skill_cycles + self.hold_cycles {
            self.judged.observe(obs.torso_height_m, obs.torso_up_z);
        }
        self.ctl.sense(obs.joint_deg);
        if self.phase == GetUpPhase::Zero {
            // The still test counts from the first observation after cycle 51 (the first 50
            // are held unconditionally).
            if self.zero_cycles > ZERO_MIN_CYCLES {
                let max_gyro = obs.gyro_deg_s.iter().fold(0.0f64, |m, g| m.max(g.abs()));
                self.still_count = if max_gyro < STILL_GYRO_DEG_S {
                    self.still_count + 1
                } else {
                    0
                };
                if self.still_count >= STILL_CYCLES
                    || self.zero_cycles >= ZERO_MIN_CYCLES + ZERO_MAX_EXTRA_CYCLES
                {
                    self.side = Side::from_accel(obs.accel_m_s2);
                    self.playing = match self.side {
                        Side::Back if self.back.is_some() => Some(Side::Back),
                        Side::Front if self.front.is_some() => Some(Side::Front),
                        _ => None,
                    };
                    match self.playing {
                        Some(side) => {
                            let Self {
                                ctl, back, front, ..
                            } = self;
                            pick(back, front, side).reset(ctl);
                            self.phase = GetUpPhase::Skill;
                        }
                        None => {
                            self.finish(false);
                            return None;
                        }
                    }
                }
            }
            if self.phase == GetUpPhase::Zero {
                self.ctl.set_pose(Pose::Zero);
                self.zero_cycles += 1;
                self.last_command = GetUpPhase::Zero;
                return Some(self.ctl.command());
            }
        }
        if self.phase == GetUpPhase::Skill {
            let side = self.playing.expect("a skill is playing");
            let Self {
                ctl, back, front, ..
            } = self;
            let last = pick(back, front, side).execute(ctl);
            self.skill_cycles += 1;
            if last {
                self.phase = GetUpPhase::Hold;
            }
            self.last_command = GetUpPhase::Skill;
            return Some(self.ctl.command());
        }
        // Hold.
        if self.hold_cycles >= HOLD_CYCLES {
            self.finish(true);
            return None;
        }
        self.ctl.set_pose(Pose::ZeroBentKnees);
        self.hold_cycles += 1;
        self.last_command = GetUpPhase::Hold;
        Some(self.ctl.command())
    }

    fn finish(&mut self, played: bool) {
        let up = played && self.judged.up();
        self.phase = GetUpPhase::Done;
        self.outcome = Some(GetUpOutcome {
            side: self.side,
            played,
            zero_cycles: self.zero_cycles,
            still: self.still_count >= STILL_CYCLES,
            skill_cycles: self.skill_cycles,
            up,
            up_time_s: self.judged.up_time_s().filter(|_| played),
        });
    }
}

/// The player of `side` (Back for anything but Front); the procedure only plays a side
/// it has a player for.
fn pick<'a>(
    back: &'a mut Option<FcpSlotPlayer>,
    front: &'a mut Option<FcpSlotPlayer>,
    side: Side,
) -> &'a mut FcpSlotPlayer {
    match side {
        Side::Front => front.as_mut(),
        _ => back.as_mut(),
    }
    .expect("the chosen side has a player")
}

#[cfg(test)]
mod tests {
    use super::*;

    const K: f64 = RAD_S_PER_DEG_STEP;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    fn limits(n: usize) -> Vec<JointLimits> {
        (0..n)
            .map(|_| JointLimits {
                min_deg: -120.0,
                max_deg: 120.0,
                max_speed_rad_s: 6.1395,
            })
            .collect()
    }

    fn slots_xml(slots: &[(f64, &[(usize, f64)])]) -> Behavior {
        let mut x = String::from(r#"<behavior description="t" auto_head="0">"#);
        for (d, moves) in slots {
            x += &format!(r#"<slot delta="{d}">"#);
            for (id, a) in *moves {
                x += &format!(r#"<move id="{id}" angle="{a}"/>"#);
            }
            x += "</slot>";
        }
        x += "</behavior>";
        Behavior::from_str(&x, "t.xml").expect("test skill parses")
    }

    #[test]
    fn a_reachable_target_is_one_dead_beat_step_and_the_next_cycle_waits_for_it() {
        let mut c = FcpController::new(2);
        c.sense(&[0.0, 0.0]);
        assert_eq!(
            c.set_targets(&[0], &[5.0], false, SLOT_TOLERANCE_DEG),
            TargetStatus::Remaining(1)
        );
        let cmd = c.command().to_vec();
        assert!(close(cmd[0], 5.0 * 0.87266463), "{cmd:?}");
        assert_eq!(cmd[1], 0.0, "a joint not set gets speed 0");
        // One cycle later the joint has not moved yet (the action delay): the 5 deg still
        // to come are predicted (4.3633 rad/s * 1.1459156 = 5.0000 deg), nothing more sent.
        c.sense(&[0.0, 0.0]);
        c.set_targets(&[0], &[5.0], false, SLOT_TOLERANCE_DEG);
        let cmd = c.command().to_vec();
        let pred = 5.0 * 0.87266463 * 1.1459156;
        assert!(close(cmd[0], (5.0 - pred) * K), "{cmd:?}");
        assert!(cmd[0].abs() < 1e-6);
    }

    #[test]
    fn slot_steps_clip_at_7_03_deg_and_pose_steps_are_harmonized() {
        let mut c = FcpController::new(2);
        c.sense(&[0.0, 0.0]);
        c.set_targets(&[0, 1], &[10.0, 2.0], false, SLOT_TOLERANCE_DEG);
        let cmd = c.command().to_vec();
        assert!(close(cmd[0], 7.03 * K) && close(cmd[1], 2.0 * K), "{cmd:?}");
        assert!(close(cmd[0], 6.134832349), "the server's cap: {}", cmd[0]);

        let mut c = FcpController::new(2);
        c.sense(&[0.0, 0.0]);
        // ceil(10 / 7.03) = 2 cycles: both joints cover half their way now.
        assert_eq!(
            c.set_targets(&[0, 1], &[10.0, 2.0], true, POSE_TOLERANCE_DEG),
            TargetStatus::Remaining(2)
        );
        let cmd = c.command().to_vec();
        assert!(close(cmd[0], 5.0 * K) && close(cmd[1], 1.0 * K), "{cmd:?}");
        // The prediction is clamped to 7.03 deg: a large last speed counts as one full step.
        c.sense(&[0.0, 0.0]);
        let mut c2 = c.clone();
        c2.last_speed_rad_s[0] = 100.0;
        c2.set_targets(&[0], &[10.0], false, SLOT_TOLERANCE_DEG);
        assert!(close(c2.command()[0], (10.0 - 7.03) * K));
    }

    #[test]
    fn done_needs_every_joint_within_the_tolerance_and_nothing_predicted() {
        let mut c = FcpController::new(2);
        c.sense(&[4.989, -2.0]);
        assert_eq!(
            c.set_targets(&[0, 1], &[5.0, -2.011], false, SLOT_TOLERANCE_DEG),
            TargetStatus::Done
        );
        assert_eq!(c.command(), &[0.0, 0.0]);
        // 0.0121 away is not within: both joints move.
        c.sense(&[4.9879, -2.0]);
        assert_eq!(
            c.set_targets(&[0, 1], &[5.0, -2.011], false, SLOT_TOLERANCE_DEG),
            TargetStatus::Remaining(1)
        );
        let cmd = c.command().to_vec();
        assert!(
            close(cmd[0], 0.0121 * K) && close(cmd[1], -0.011 * K),
            "{cmd:?}"
        );
        // On target, but the last command is still arriving: not done.
        c.sense(&[5.0, -2.011]);
        assert_ne!(
            c.set_targets(&[0, 1], &[5.0, -2.011], false, SLOT_TOLERANCE_DEG),
            TargetStatus::Done
        );
    }

    #[test]
    fn flipped_ids_are_negated_at_the_simulator_boundary_and_ranges_mirror() {
        assert_eq!(
            (0..22).filter(|&i| fcp_sign(i) < 0.0).collect::<Vec<_>>(),
            vec![5, 13, 17, 18, 20]
        );
        // Right hip roll (5): simulator range [-45, 25] is FCP's [-25, 45].
        let mut l = limits(22);
        l[5] = JointLimits {
            min_deg: -45.0,
            max_deg: 25.0,
            max_speed_rad_s: 6.1395,
        };
        let mut c = FcpController::with_limits(&l);
        let mut sensed = vec![0.0; 22];
        sensed[5] = -3.0; // FCP +3
        sensed[4] = -3.0; // not flipped: FCP -3
        c.sense(&sensed);
        assert_eq!((c.angle_fcp_deg(5), c.angle_fcp_deg(4)), (3.0, -3.0));
        c.set_targets(&[4, 5], &[-1.0, 5.0], false, SLOT_TOLERANCE_DEG);
        let cmd = c.command().to_vec();
        // FCP steps +2 on both; the simulator gets +2 on joint 4 and -2 on joint 5.
        assert!(close(cmd[4], 2.0 * K) && close(cmd[5], -2.0 * K), "{cmd:?}");
        assert!(close(c.last_sent_fcp_rad_s()[5], 2.0 * K));
        // FCP target 50 on joint 5 is clamped to 45 (simulator -45).
        sensed[5] = -44.0;
        c.sense(&sensed);
        c.set_targets(&[5], &[50.0], false, SLOT_TOLERANCE_DEG);
        let pred = 2.0 * K * PREDICT_DEG_PER_RAD_S;
        assert!(close(c.command()[5], -(45.0 - 44.0 - pred) * K));
        // A 2023 file's angle on a flipped id plays in FCP's convention as written.
        let b = slots_xml(&[(0.02, &[(18, 4.0), (19, 4.0)])]);
        let mut p = FcpSlotPlayer::new(&b, 22).unwrap();
        let mut c = FcpController::new(22);
        c.sense(&[0.0; 22]);
        p.reset(&c);
        assert!(p.execute(&mut c));
        assert_eq!(
            p.last_targets_fcp_deg(),
            (&[18usize, 19][..], &[4.0, 4.0][..])
        );
        let cmd = c.command();
        assert!(close(cmd[18], -4.0 * K) && close(cmd[19], 4.0 * K));
    }

    #[test]
    fn the_poses_in_both_conventions() {
        let zero: Vec<f64> = (0..22).map(|i| Pose::Zero.fcp_deg(i)).collect();
        let mut want = vec![0.0; 22];
        want[14] = -90.0;
        want[15] = -90.0;
        want[18] = 90.0;
        want[19] = 90.0;
        assert_eq!(zero, want);
        assert_eq!(
            (Pose::Zero.sim_deg(18), Pose::Zero.sim_deg(19)),
            (-90.0, 90.0)
        );
        let bent: Vec<f64> = (6..12).map(|i| Pose::ZeroBentKnees.fcp_deg(i)).collect();
        assert_eq!(bent, vec![30.0, 30.0, -60.0, -60.0, 30.0, 30.0]);
        assert_eq!(Pose::ZeroBentKnees.fcp_deg(14), -90.0);
        assert_eq!(Pose::ZeroBentKnees.fcp_deg(23), 0.0);
    }

    #[test]
    fn the_slot_engine_steps_in_whole_cycles_with_look_ahead_and_no_cap() {
        // Slot 1: 50 ms from 0 to 10 on joints 0 and 1; slot 2: 40 ms, joint 0 to 20 only.
        let b = slots_xml(&[(0.05, &[(0, 10.0), (1, 10.0)]), (0.04, &[(0, 20.0)])]);
        let mut p = FcpSlotPlayer::new(&b, 2).unwrap();
        let mut c = FcpController::new(2);
        c.sense(&[0.0, 0.0]);
        p.reset(&c);
        let mut seen = Vec::new();
        loop {
            c.sense(&[0.0, 0.0]);
            let last = p.execute(&mut c);
            let (ids, t) = p.last_targets_fcp_deg();
            seen.push((ids.to_vec(), t.to_vec()));
            let cmd = c.command().to_vec();
            if ids == [0] {
                assert_eq!(cmd[1], 0.0, "joint 1 is not in slot 2: speed 0");
            }
            if last {
                break;
            }
            assert!(seen.len() < 10);
        }
        let t0: Vec<f64> = seen.iter().map(|(_, t)| t[0]).collect();
        // (elapsed + 20) / 50 = 0.4, 0.8, 1.2 (FCP does not cap: 12 for one cycle), then
        // slot 2 from 10: (0 + 20) / 40 = 0.5 -> 15, then 20 on its last cycle.
        let want = [4.0, 8.0, 12.0, 15.0, 20.0];
        assert_eq!(t0.len(), want.len(), "{t0:?}");
        for (a, b) in t0.iter().zip(want) {
            assert!(close(*a, b), "{t0:?}");
        }
        assert_eq!(p.cycles(), 5);
        assert!(p.finished());
    }

    #[test]
    fn slot_players_reject_what_fcp_cannot_play() {
        let b = slots_xml(&[(0.05, &[(22, 1.0)])]);
        assert!(matches!(
            FcpSlotPlayer::new(&b, 22),
            Err(FcpError::MissingJoint { joint: 22, .. })
        ));
        let mut b = slots_xml(&[(0.05, &[(0, 1.0)])]);
        if let BehaviorKind::Slot(s) = &mut b.kind {
            s.slots[0].delta_s.value = -0.1;
        }
        let e = FcpSlotPlayer::new(&b, 22).unwrap_err();
        assert!(e.to_string().contains("slot 0"), "{e}");
        let old = Behavior::from_str(
            r#"<behavior name="x" type="SlotBehavior"><slot delta="0.1"><move id="0" angle="1"/></slot></behavior>"#,
            "x.xml",
        )
        .unwrap();
        assert!(matches!(
            FcpSlotPlayer::new(&old, 22),
            Err(FcpError::NotLinearSlots(_))
        ));
    }

    #[test]
    fn side_from_the_accelerometer() {
        // Simulator torso frame: x right, y forward, z up.
        assert_eq!(Side::from_accel([0.0, 9.81, 0.0]), Side::Back);
        assert_eq!(Side::from_accel([0.0, -9.81, 0.0]), Side::Front);
        assert_eq!(Side::from_accel([0.0, -9.0, 4.0]), Side::Other);
        assert_eq!(Side::from_accel([5.0, 8.0, 0.0]), Side::Back);
        assert_eq!(Side::from_accel([9.81, 0.0, 0.0]), Side::Other);
        assert_eq!(Side::from_accel([0.0, 0.0, 9.81]), Side::Other);
        assert_eq!(Side::from_accel([0.0, 3.9, 9.0]), Side::Other);
    }

    /// Drives a get-up: gyro/accel/height per call index (commands sent before it).
    fn drive(
        g: &mut FcpGetUp,
        gyro: impl Fn(usize) -> f64,
        accel: [f64; 3],
        height: impl Fn(usize) -> f64,
    ) -> (Vec<GetUpPhase>, GetUpOutcome) {
        let joints = vec![0.0; 22];
        let mut phases = Vec::new();
        for k in 0..1000 {
            let obs = GetUpObservation {
                joint_deg: &joints,
                gyro_deg_s: [0.0, -gyro(k), 0.0],
                accel_m_s2: accel,
                torso_height_m: height(k),
                torso_up_z: 1.0,
            };
            if g.cycle(&obs).is_none() {
                return (phases, g.outcome().expect("done has an outcome"));
            }
            phases.push(g.last_command());
        }
        panic!("the get-up never ended");
    }

    fn count(phases: &[GetUpPhase], p: GetUpPhase) -> usize {
        phases.iter().filter(|x| **x == p).count()
    }

    #[test]
    fn get_up_waits_for_stillness_plays_the_side_then_holds_two_seconds() {
        let b = slots_xml(&[(0.06, &[(0, 10.0)])]); // 3 cycles
        let l = limits(22);
        // Moving until call 60, then still: still on calls 60-63, skill from call 63.
        let mut g = FcpGetUp::new(&l, Some(&b), None).unwrap();
        let (ph, out) = drive(
            &mut g,
            |k| if k < 60 { 50.0 } else { 9.9 },
            [0.0, 9.81, 0.0],
            |_| 0.5,
        );
        assert_eq!(count(&ph, GetUpPhase::Zero), 63);
        assert_eq!(count(&ph, GetUpPhase::Skill), 3);
        assert_eq!(count(&ph, GetUpPhase::Hold), HOLD_CYCLES);
        assert_eq!(g.phase(), GetUpPhase::Done);
        assert_eq!(
            (
                out.side,
                out.played,
                out.zero_cycles,
                out.still,
                out.skill_cycles
            ),
            (Side::Back, true, 63, true, 3)
        );
        assert!(out.up);
        assert!(
            close(out.up_time_s.unwrap(), 0.02),
            "up from row 1: {out:?}"
        );
        // Still from the start: 50 unconditional cycles, then 4 still ones.
        let mut g = FcpGetUp::new(&l, Some(&b), None).unwrap();
        let (_, out) = drive(&mut g, |_| 0.0, [0.0, 9.81, 0.0], |_| 0.5);
        assert_eq!(out.zero_cycles, 54);
        // Never still: 200 cycles, then on anyway.
        let mut g = FcpGetUp::new(&l, Some(&b), None).unwrap();
        let (_, out) = drive(&mut g, |_| 11.0, [0.0, 9.81, 0.0], |_| 0.5);
        assert_eq!((out.zero_cycles, out.still, out.played), (200, false, true));
    }

    #[test]
    fn the_zero_phase_sends_the_harmonized_zero_pose() {
        let l = limits(22);
        let b = slots_xml(&[(0.06, &[(0, 10.0)])]);
        let mut g = FcpGetUp::new(&l, Some(&b), None).unwrap();
        let mut joints: Vec<f64> = (0..22).map(|i| Pose::Zero.sim_deg(i)).collect();
        joints[14] += 7.53; // the farthest: ceil(7.53 / 7.03) = 2 cycles
        joints[19] = 89.0;
        joints[18] = -89.0; // FCP +89
        let obs = GetUpObservation {
            joint_deg: &joints,
            gyro_deg_s: [0.0; 3],
            accel_m_s2: [0.0, 9.81, 0.0],
            torso_height_m: 0.1,
            torso_up_z: 0.0,
        };
        let cmd = g.cycle(&obs).unwrap().to_vec();
        assert!(close(cmd[14], -7.53 / 2.0 * K), "{}", cmd[14]);
        assert!(close(cmd[19], 1.0 / 2.0 * K));
        // Id 18: FCP 89 -> 90 is +1, the simulator's -1: its speed is negative.
        assert!(close(cmd[18], -1.0 / 2.0 * K), "{}", cmd[18]);
        assert_eq!(cmd[0], 0.0);
    }

    #[test]
    fn get_up_picks_the_file_for_the_side_and_ends_unplayed_without_one() {
        let back = slots_xml(&[(0.06, &[(0, 10.0)])]);
        let front = slots_xml(&[(0.1, &[(0, -10.0)])]); // 5 cycles
        let l = limits(22);
        let mut g = FcpGetUp::new(&l, Some(&back), Some(&front)).unwrap();
        let (_, out) = drive(&mut g, |_| 0.0, [0.0, -9.81, 0.0], |_| 0.5);
        assert_eq!((out.side, out.skill_cycles), (Side::Front, 5));
        let mut g = FcpGetUp::new(&l, Some(&back), None).unwrap();
        let (ph, out) = drive(&mut g, |_| 0.0, [0.0, -9.81, 0.0], |_| 0.5);
        assert_eq!(ph.len(), 54, "only the Zero phase");
        assert_eq!(
            (out.side, out.played, out.up, out.up_time_s),
            (Side::Front, false, false, None)
        );
        let mut g = FcpGetUp::new(&l, Some(&back), Some(&front)).unwrap();
        let (_, out) = drive(&mut g, |_| 0.0, [9.81, 0.0, 0.0], |_| 0.5);
        assert_eq!((out.side, out.played), (Side::Other, false));
    }

    #[test]
    fn up_time_runs_to_the_first_cycle_of_the_final_up_streak() {
        let b = slots_xml(&[(0.06, &[(0, 10.0)])]);
        let l = limits(22);
        // Still from the start: skill from call 54; row r is judged at call 54 + r.
        let row = |k: usize| k.saturating_sub(54);
        let height = |k: usize| {
            let r = row(k);
            if r >= 30 && r != 50 { 0.35 } else { 0.1 }
        };
        let mut g = FcpGetUp::new(&l, Some(&b), None).unwrap();
        let (_, out) = drive(&mut g, |_| 0.0, [0.0, 9.81, 0.0], height);
        assert!(out.up);
        assert!(close(out.up_time_s.unwrap(), 51.0 * 0.02), "{out:?}");
        // The last row (103 = 3 skill + 100 hold) down: not up, no up time.
        let last = 3 + HOLD_CYCLES;
        let mut g = FcpGetUp::new(&l, Some(&b), None).unwrap();
        let (_, out) = drive(
            &mut g,
            |_| 0.0,
            [0.0, 9.81, 0.0],
            |k| {
                if row(k) == last { 0.1 } else { 0.4 }
            },
        );
        assert_eq!((out.up, out.up_time_s), (false, None));
        // Exactly 0.30 m is not above.
        let mut g = FcpGetUp::new(&l, Some(&b), None).unwrap();
        let (_, out) = drive(&mut g, |_| 0.0, [0.0, 9.81, 0.0], |_| UP_MIN_TORSO_HEIGHT_M);
        assert!(!out.up);
    }
}
