//! The player: a behaviour + the sensed joint angles -> each cycle's joint targets and
//! velocity commands. No physics: the caller (crates/worker) sends the velocities to the
//! simulator and feeds back what it senses.
//!
//! Timing convention (all models): the command of cycle n (n = 0, 1, ...) aims at where the
//! joint should be at the *end* of that cycle, t = (n + 1) * cycle within the current slot,
//! step or pattern. This is the 2023 dialect's one-cycle look-ahead, applied to every model
//! so that a slot of k cycles ends exactly on its target angle in its last cycle.
//!
//! Velocity command per joint: PID on the error between the (clamped) target and the sensed
//! angle, `v = kp e + ki sum(e dt) + kd de/dt` (e in rad, v in rad/s), capped at the joint's
//! max speed (and a step move's `speed`). The default is P only with
//! `kp = DEFAULT_GAIN_PER_CYCLE / cycle_s` (0.8 / 0.02 s = 40 1/s): each cycle removes 80 %
//! of the remaining error. A gain of 1 per cycle would be dead-beat if the joint followed the
//! command exactly within the cycle, but the sensed angle lags the motor by up to a cycle
//! and gravity loads the joints, and with that lag a dead-beat gain overshoots and rings;
//! 0.8 keeps the tracking lag of a moving target at a quarter of a cycle while staying
//! clear of that.

use crate::joints::JointLimits;
use crate::model::*;
use crate::walk::{self, LegGeometry};
use serde::{Deserialize, Serialize};

/// The default P gain, as a fraction of the error removed per cycle (see the module doc).
pub const DEFAULT_GAIN_PER_CYCLE: f64 = 0.8;
/// Thesis 5.2: "joints move approximately with a maximum speed of 6 deg per simulation cycle".
pub const EXPEDITE_DEG_PER_CYCLE: f64 = 6.0;
/// Tolerance of time comparisons, s (cycle counts are computed from products, not sums).
const TIME_EPS_S: f64 = 1e-9;

/// One cycle's output.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Command {
    /// Target angle per skill id, degrees, clamped to the joint's range.
    pub targets_deg: Vec<f64>,
    /// Velocity command per skill id, rad/s, capped at the joint's max speed.
    pub velocities_rad_s: Vec<f64>,
    /// Whether the behaviour has driven the joint yet. Joints it never names hold the angle
    /// sensed in the first cycle (their velocity keeps them there); a caller may instead give
    /// them to something else (head tracking for a 2023 `auto_head` behaviour).
    pub active: Vec<bool>,
}

/// Tunables of the player.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlayerOptions {
    /// How long a CPG runs, in periods of its common period (`<delta>`). The thesis does not
    /// say; 8 periods give SideLeft (original, 0.25 s) 2 s, about the original GetUps' time.
    pub cpg_periods: f64,
    /// Default P gain, fraction of the error per cycle.
    pub gain_per_cycle: f64,
    /// ExpediteSlotBehavior's assumed joint speed, deg per cycle (thesis eq. 5.2).
    pub expedite_deg_per_cycle: f64,
    /// A CPG's amplitudes rise linearly from 0 over its first `cpg_ramp_s` and fall back to 0
    /// over its last (ours; 0, the default: the thesis's CPG, full amplitude from the first
    /// cycle). A walk started at full amplitude from a standing pose, or stopped mid-stride
    /// holding its last targets, topples; with the ramp it ends on its offsets (standing).
    #[serde(default)]
    pub cpg_ramp_s: f64,
    /// The legs the walk engine's inverse kinematics assumes (`WalkEngineBehavior`; the
    /// caller gives the robot type's, `LegGeometry::nao`); the default is the type-0 Nao's.
    #[serde(default)]
    pub leg: LegGeometry,
}

impl Default for PlayerOptions {
    fn default() -> Self {
        Self {
            cpg_periods: 8.0,
            gain_per_cycle: DEFAULT_GAIN_PER_CYCLE,
            expedite_deg_per_cycle: EXPEDITE_DEG_PER_CYCLE,
            cpg_ramp_s: 0.0,
            leg: LegGeometry::default(),
        }
    }
}

impl PlayerOptions {
    /// These options with a periodic behaviour (a CPG, the walk engine) played for
    /// `duration_s` (a scenario's fixed skill time) instead of `cpg_periods` periods; None, a
    /// behaviour without a period or a period of 0 keeps them as they are.
    pub fn for_duration(mut self, b: &Behavior, duration_s: Option<f64>) -> PlayerOptions {
        if let (Some(d), Some(period_s)) = (duration_s, b.period_s())
            && period_s > 0.0
        {
            self.cpg_periods = d / period_s;
        }
        self
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlayerError {
    #[error("behaviour `{behavior}` moves joint {joint}, but the robot has only {count} joints (limits given for ids 0-{})", count.saturating_sub(1))]
    MissingJoint {
        behavior: String,
        joint: usize,
        count: usize,
    },
    #[error("behaviour `{0}` is a ParamBehavior: play the sub-behaviour chosen with get(a, b)")]
    Param(String),
    #[error("cycle time must be positive, got {0} s")]
    BadCycle(f64),
    #[error(
        "behaviour `{0}` is not a T1 slot behaviour (robot=\"T1\"); the T1 player plays only those"
    )]
    NotT1(String),
    #[error("behaviour `{0}` is a T1 behaviour: play it with skills::t1::T1Player")]
    T1(String),
}

#[derive(Debug, Clone, Copy)]
struct Gains {
    kp: f64,
    ki: f64,
    kd: f64,
    /// rad/s; the joint's own cap applies as well.
    speed_cap: f64,
}

/// Per-joint interpolation of the current slot (sine).
#[derive(Debug, Clone, Copy, Default)]
struct SineSeg {
    amplitude: f64,
    offset: f64,
    phase_i: f64,
    phase_f: f64,
    target: f64,
    degenerate: bool,
}

#[derive(Debug, Clone)]
enum State {
    NotStarted,
    /// Sine slots / steps: index of the current slot, cycles done in it, its cycle count.
    Seq {
        index: usize,
        done: usize,
        cycles: usize,
        delta_s: f64,
    },
    /// Sine slots / steps: the next cycle begins the first non-skipped unit at this index
    /// (entered then, so that its start angles are the ones sensed in that cycle).
    SeqNext(usize),
    /// 2023 linear slots: slot index and that slot's start time, s since the first cycle.
    Linear {
        index: usize,
        start_s: f64,
    },
    Cpg,
    Finished,
}

/// Plays one behaviour, one cycle per [`Player::step`].
#[derive(Debug, Clone)]
pub struct Player {
    behavior: Behavior,
    limits: Vec<JointLimits>,
    cycle_s: f64,
    opts: PlayerOptions,
    state: State,
    /// Cycles played since the first step.
    cycle: usize,
    cmd: Command,
    gains: Vec<Gains>,
    integral: Vec<f64>,
    prev_err: Vec<f64>,
    /// Slot start angles (sine: this slot's; linear: the 2023 "start" per joint).
    start: Vec<f64>,
    seg: Vec<SineSeg>,
    cpg_cycles: usize,
    /// The torso's angular velocity the caller last gave ([`Player::set_gyro`]), deg/s.
    gyro_deg_s: [f64; 3],
}

impl Player {
    /// Panics on a ParamBehavior or a joint the limits lack; see [`Player::try_new`].
    pub fn new(behavior: &Behavior, limits: &[JointLimits], cycle_s: f64) -> Player {
        Self::try_new(behavior, limits, cycle_s, PlayerOptions::default())
            .unwrap_or_else(|e| panic!("{e}"))
    }

    pub fn try_new(
        behavior: &Behavior,
        limits: &[JointLimits],
        cycle_s: f64,
        opts: PlayerOptions,
    ) -> Result<Player, PlayerError> {
        if !(cycle_s > 0.0 && cycle_s.is_finite()) {
            return Err(PlayerError::BadCycle(cycle_s));
        }
        let n = limits.len();
        let check = |j: usize| {
            if j >= n {
                Err(PlayerError::MissingJoint {
                    behavior: behavior.name.clone(),
                    joint: j,
                    count: n,
                })
            } else {
                Ok(())
            }
        };
        if behavior.dialect == Dialect::T1 {
            return Err(PlayerError::T1(behavior.name.clone()));
        }
        match &behavior.kind {
            BehaviorKind::Param(_) => return Err(PlayerError::Param(behavior.name.clone())),
            BehaviorKind::Slot(s) => s
                .slots
                .iter()
                .flat_map(|s| &s.moves)
                .try_for_each(|m| check(m.joint))?,
            BehaviorKind::Step(s) => s
                .steps
                .iter()
                .flat_map(|s| &s.moves)
                .try_for_each(|m| check(m.joint))?,
            BehaviorKind::Cpg(c) => c.patterns.iter().try_for_each(|p| check(p.joint))?,
            BehaviorKind::Walk(_) => walk::LEFT_LEG_IDS
                .iter()
                .map(|j| j + 1)
                .chain([walk::LEFT_SHOULDER_PITCH_ID + 1])
                .try_for_each(check)?,
        }
        let kp = opts.gain_per_cycle / cycle_s;
        let gains = limits
            .iter()
            .map(|l| Gains {
                kp,
                ki: 0.0,
                kd: 0.0,
                speed_cap: l.max_speed_rad_s,
            })
            .collect();
        let cpg_cycles = behavior
            .period_s()
            .map_or(0, |p| cycles_for(opts.cpg_periods * p, cycle_s));
        Ok(Player {
            behavior: behavior.clone(),
            limits: limits.to_vec(),
            cycle_s,
            opts,
            state: State::NotStarted,
            cycle: 0,
            cmd: Command {
                targets_deg: vec![0.0; n],
                velocities_rad_s: vec![0.0; n],
                active: vec![false; n],
            },
            gains,
            integral: vec![0.0; n],
            prev_err: vec![0.0; n],
            start: vec![0.0; n],
            seg: vec![SineSeg::default(); n],
            cpg_cycles,
            gyro_deg_s: [0.0; 3],
        })
    }

    /// The behaviour has issued its last cycle's command (later steps hold the last targets).
    pub fn finished(&self) -> bool {
        matches!(self.state, State::Finished)
    }

    /// Cycles played so far.
    pub fn cycles(&self) -> usize {
        self.cycle
    }

    /// The last command.
    pub fn command(&self) -> &Command {
        &self.cmd
    }

    /// The torso's angular velocity (the gyro perceptor, deg/s in the torso frame) for the
    /// next [`Player::step`]. Only the walk engine's feedback uses it; a caller that never
    /// gives it plays the engine open loop (a gyro of zero).
    pub fn set_gyro(&mut self, gyro_deg_s: [f64; 3]) {
        self.gyro_deg_s = gyro_deg_s;
    }

    /// One control cycle: `sensed_deg` holds the sensed angle per skill id (degrees).
    pub fn step(&mut self, sensed_deg: &[f64]) -> &Command {
        let sensed =
            |j: usize, cmd: &Command| sensed_deg.get(j).copied().unwrap_or(cmd.targets_deg[j]);
        if matches!(self.state, State::NotStarted) {
            for j in 0..self.limits.len() {
                let s = sensed(j, &self.cmd);
                self.cmd.targets_deg[j] = s;
                self.start[j] = s;
            }
            self.state = match &self.behavior.kind {
                BehaviorKind::Slot(s) if s.interpolation == Interpolation::Linear => {
                    State::Linear {
                        index: 0,
                        start_s: 0.0,
                    }
                }
                BehaviorKind::Cpg(_) | BehaviorKind::Walk(_) => State::Cpg,
                _ => State::SeqNext(0),
            };
        }
        if let State::SeqNext(i) = self.state {
            self.enter_seq(i, sensed_deg);
        }
        match self.state.clone() {
            State::Seq {
                index,
                done,
                cycles,
                delta_s,
            } => self.cycle_seq(index, done, cycles, delta_s),
            State::Linear { index, start_s } => self.cycle_linear(index, start_s),
            State::Cpg => self.cycle_cpg(),
            State::NotStarted | State::SeqNext(_) | State::Finished => {}
        }
        self.control(sensed_deg);
        self.cycle += 1;
        &self.cmd
    }

    /// Begins the first non-skipped slot/step at or after `index` (sine slots, steps).
    fn enter_seq(&mut self, mut index: usize, sensed_deg: &[f64]) {
        let cycle_s = self.cycle_s;
        loop {
            let (count, delta) = match &self.behavior.kind {
                BehaviorKind::Slot(s) => {
                    let Some(slot) = s.slots.get(index) else {
                        break;
                    };
                    let delta = if s.expedite && index == 0 {
                        // Eq. 5.1-5.2: the largest distance any of the slot's joints has to go,
                        // at the thesis's 6 deg per cycle. (The thesis writes the signed
                        // difference; a distance is meant, so its absolute value is used.)
                        let max_dist = slot
                            .moves
                            .iter()
                            .map(|m| {
                                let target = clamp(m.angle_deg.value, &self.limits[m.joint]);
                                let now = sensed_deg.get(m.joint).copied().unwrap_or(target);
                                (target - now).abs()
                            })
                            .fold(0.0, f64::max);
                        max_dist / self.opts.expedite_deg_per_cycle * cycle_s
                    } else {
                        slot.delta_s.value
                    };
                    (s.slots.len(), delta)
                }
                BehaviorKind::Step(s) => {
                    let Some(st) = s.steps.get(index) else { break };
                    (s.steps.len(), st.wait_s.value)
                }
                _ => unreachable!(),
            };
            let expedite_first =
                matches!(&self.behavior.kind, BehaviorKind::Slot(s) if s.expedite && index == 0);
            if delta <= 0.0 && !expedite_first {
                // Thesis 6.2.5: a negative (or zero) delta skips the slot; it has no effect.
                index += 1;
                if index >= count {
                    break;
                }
                continue;
            }
            let cycles = cycles_for(delta, cycle_s);
            self.begin_unit(index, delta, sensed_deg);
            if cycles == 0 {
                // An expedite slot whose joints are already there: its targets are set,
                // it takes no time.
                index += 1;
                if index >= count {
                    break;
                }
                continue;
            }
            self.state = State::Seq {
                index,
                done: 0,
                cycles,
                delta_s: delta,
            };
            return;
        }
        self.state = State::Finished;
    }

    /// Sets up the per-joint segments and gains of slot/step `index`.
    fn begin_unit(&mut self, index: usize, delta_s: f64, sensed_deg: &[f64]) {
        let base_kp = self.opts.gain_per_cycle / self.cycle_s;
        match &self.behavior.kind {
            BehaviorKind::Slot(s) => {
                for m in &s.slots[index].moves {
                    let j = m.joint;
                    let theta_i = sensed_deg
                        .get(j)
                        .copied()
                        .unwrap_or(self.cmd.targets_deg[j]);
                    let theta_f = m.angle_deg.value;
                    let phase_i = m
                        .phase_i_rad
                        .as_ref()
                        .map_or(-std::f64::consts::FRAC_PI_2, |v| v.value);
                    let phase_f = m
                        .phase_f_rad
                        .as_ref()
                        .map_or(std::f64::consts::FRAC_PI_2, |v| v.value);
                    let seg = sine_segment(theta_i, theta_f, phase_i, phase_f);
                    self.seg[j] = seg;
                    self.start[j] = theta_i;
                    self.cmd.active[j] = true;
                    if delta_s <= 0.0 {
                        self.cmd.targets_deg[j] = theta_f;
                    }
                    self.gains[j] = Gains {
                        kp: m.kp.as_ref().map_or(base_kp, |v| v.value),
                        ki: m.ki.as_ref().map_or(0.0, |v| v.value),
                        kd: m.kd.as_ref().map_or(0.0, |v| v.value),
                        speed_cap: self.limits[j].max_speed_rad_s,
                    };
                    self.integral[j] = 0.0;
                }
            }
            BehaviorKind::Step(s) => {
                let st = &s.steps[index];
                let kp = match st.controller {
                    StepController::Fast => 1.0 / self.cycle_s,
                    StepController::Normal => {
                        let power = st.power.as_ref().map_or(1.0, |v| v.value);
                        let add = st.add_power.as_ref().map_or(0.0, |v| v.value);
                        (self.opts.gain_per_cycle * power + add) / self.cycle_s
                    }
                };
                for m in &st.moves {
                    let j = m.joint;
                    self.cmd.targets_deg[j] = m.angle_deg.value;
                    self.cmd.active[j] = true;
                    let cap = m
                        .speed_deg_s
                        .as_ref()
                        .map_or(f64::INFINITY, |v| v.value.to_radians().abs());
                    self.gains[j] = Gains {
                        kp,
                        ki: 0.0,
                        kd: 0.0,
                        speed_cap: cap.min(self.limits[j].max_speed_rad_s),
                    };
                    self.integral[j] = 0.0;
                }
            }
            _ => unreachable!(),
        }
    }

    /// Whether a slot/step at or after `index` will take time or set targets.
    fn has_unit_from(&self, index: usize) -> bool {
        match &self.behavior.kind {
            BehaviorKind::Slot(s) => s
                .slots
                .iter()
                .enumerate()
                .skip(index)
                .any(|(i, sl)| (s.expedite && i == 0) || sl.delta_s.value > 0.0),
            BehaviorKind::Step(s) => s.steps.iter().skip(index).any(|st| st.wait_s.value > 0.0),
            _ => false,
        }
    }

    fn cycle_seq(&mut self, index: usize, done: usize, cycles: usize, delta_s: f64) {
        if let BehaviorKind::Slot(s) = &self.behavior.kind {
            // Thesis eq. 3.3 at the end of this cycle (clamped to the slot's end).
            let t = (((done + 1) as f64) * self.cycle_s).min(delta_s);
            for m in &s.slots[index].moves {
                let seg = &self.seg[m.joint];
                self.cmd.targets_deg[m.joint] = if done + 1 >= cycles || seg.degenerate {
                    seg.target
                } else {
                    seg.amplitude * ((seg.phase_f - seg.phase_i) * t / delta_s + seg.phase_i).sin()
                        + seg.offset
                };
            }
        }
        // Steps: the targets were set when the step began (a step function, eq. 3.1).
        let done = done + 1;
        if done >= cycles {
            self.state = if self.has_unit_from(index + 1) {
                State::SeqNext(index + 1)
            } else {
                State::Finished
            };
        } else {
            self.state = State::Seq {
                index,
                done,
                cycles,
                delta_s,
            };
        }
    }

    fn cycle_linear(&mut self, mut index: usize, mut start_s: f64) {
        let BehaviorKind::Slot(s) = &self.behavior.kind else {
            unreachable!()
        };
        let now = self.cycle as f64 * self.cycle_s;
        // Advance past every slot whose time is up: its listed joints' start angles become
        // its targets, and the next slot starts where it ended (carry-over keeps the timing
        // exact when deltas are not multiples of the cycle).
        while index < s.slots.len() && now + TIME_EPS_S >= start_s + s.slots[index].delta_s.value {
            for m in &s.slots[index].moves {
                self.start[m.joint] = m.angle_deg.value;
            }
            start_s += s.slots[index].delta_s.value;
            index += 1;
        }
        if index >= s.slots.len() {
            self.state = State::Finished;
            return;
        }
        let slot = &s.slots[index];
        let delta = slot.delta_s.value;
        // One-cycle look-ahead; capped at 1 so the target never passes the slot's angle
        // (a delta that is not a multiple of the cycle would overshoot it for a cycle).
        let progress = ((now - start_s + self.cycle_s) / delta).min(1.0);
        let auto_head = self.behavior.auto_head == Some(true);
        for m in &slot.moves {
            if auto_head && m.joint < 2 {
                continue;
            }
            let a = self.start[m.joint];
            self.cmd.targets_deg[m.joint] = a + (m.angle_deg.value - a) * progress;
            self.cmd.active[m.joint] = true;
        }
        let last = index + 1 == s.slots.len();
        self.state = if last && now + self.cycle_s + TIME_EPS_S >= start_s + delta {
            State::Finished
        } else {
            State::Linear { index, start_s }
        };
    }

    /// A CPG's or the walk engine's cycle (both periodic, played for `cpg_cycles`, with the
    /// ramp envelope).
    fn cycle_cpg(&mut self) {
        if self.cycle >= self.cpg_cycles {
            self.state = State::Finished;
            return;
        }
        let t = (self.cycle + 1) as f64 * self.cycle_s;
        let envelope = cpg_envelope(
            t,
            self.cpg_cycles as f64 * self.cycle_s,
            self.opts.cpg_ramp_s,
        );
        let c = match &self.behavior.kind {
            BehaviorKind::Cpg(c) => c,
            BehaviorKind::Walk(w) => {
                for (j, deg) in walk::targets(w, &self.opts.leg, t, envelope, self.gyro_deg_s) {
                    self.cmd.targets_deg[j] = deg;
                    self.cmd.active[j] = true;
                }
                if self.cycle + 1 >= self.cpg_cycles {
                    self.state = State::Finished;
                }
                return;
            }
            _ => unreachable!("State::Cpg is entered for CPGs and walk engines only"),
        };
        for p in &c.patterns {
            self.cmd.targets_deg[p.joint] = if envelope < 1.0 {
                p.offset_deg.value + envelope * (cpg_value(p, t) - p.offset_deg.value)
            } else {
                cpg_value(p, t)
            };
            self.cmd.active[p.joint] = true;
        }
        if self.cycle + 1 >= self.cpg_cycles {
            self.state = State::Finished;
        }
    }

    /// Clamps the targets and turns them into velocity commands.
    fn control(&mut self, sensed_deg: &[f64]) {
        for j in 0..self.limits.len() {
            let l = &self.limits[j];
            let target = clamp(self.cmd.targets_deg[j], l);
            self.cmd.targets_deg[j] = target;
            let Some(&now) = sensed_deg.get(j) else {
                self.cmd.velocities_rad_s[j] = 0.0;
                continue;
            };
            let g = self.gains[j];
            let err = (target - now).to_radians();
            let first = self.cycle == 0;
            let derr = if first {
                0.0
            } else {
                (err - self.prev_err[j]) / self.cycle_s
            };
            self.prev_err[j] = err;
            let cap = g.speed_cap.min(l.max_speed_rad_s);
            if g.ki != 0.0 {
                // Anti-windup: the integral term alone never asks for more than the cap.
                let lim = cap / g.ki.abs();
                self.integral[j] = (self.integral[j] + err * self.cycle_s).clamp(-lim, lim);
            }
            let v = g.kp * err + g.ki * self.integral[j] + g.kd * derr;
            self.cmd.velocities_rad_s[j] = v.clamp(-cap, cap);
        }
    }
}

/// The CPG amplitude factor at `t_s` of a run of `total_s` with ramps of `ramp_s` at both
/// ends ([`PlayerOptions::cpg_ramp_s`]): linear from 0 to 1 and back, 1 without a ramp. Ramps
/// longer than half the run meet in the middle (the factor then peaks below 1).
pub fn cpg_envelope(t_s: f64, total_s: f64, ramp_s: f64) -> f64 {
    if !(ramp_s > 0.0 && ramp_s.is_finite()) {
        return 1.0;
    }
    (t_s / ramp_s).min((total_s - t_s) / ramp_s).clamp(0.0, 1.0)
}

/// Cycles a unit of `duration_s` takes: ceil(duration / cycle), with a tolerance so that
/// 0.1 s is 5 cycles of 0.02 s, not 6.
pub fn cycles_for(duration_s: f64, cycle_s: f64) -> usize {
    if duration_s <= 0.0 {
        return 0;
    }
    (duration_s / cycle_s - 1e-6).ceil().max(0.0) as usize
}

fn clamp(v: f64, l: &JointLimits) -> f64 {
    v.clamp(l.min_deg.min(l.max_deg), l.max_deg.max(l.min_deg))
}

fn sine_segment(theta_i: f64, theta_f: f64, phase_i: f64, phase_f: f64) -> SineSeg {
    let den = phase_f.sin() - phase_i.sin();
    if den.abs() < 1e-12 {
        return SineSeg {
            target: theta_f,
            degenerate: true,
            ..Default::default()
        };
    }
    let amplitude = (theta_f - theta_i) / den; // eq. 3.4
    SineSeg {
        amplitude,
        offset: theta_i - amplitude * phase_i.sin(), // eq. 3.5
        phase_i,
        phase_f,
        target: theta_f,
        degenerate: false,
    }
}

/// Thesis eq. 3.3-3.5: the sine interpolation from `theta_i` to `theta_f` over `delta_s`,
/// at time `t_s` in [0, delta]. A degenerate phase pair (sin equal) jumps to `theta_f`.
pub fn sine_interpolation(
    theta_i: f64,
    theta_f: f64,
    phase_i: f64,
    phase_f: f64,
    delta_s: f64,
    t_s: f64,
) -> f64 {
    let s = sine_segment(theta_i, theta_f, phase_i, phase_f);
    if s.degenerate {
        return theta_f;
    }
    s.amplitude * ((phase_f - phase_i) * t_s / delta_s + phase_i).sin() + s.offset
}

/// Thesis 3.2.3: `offset + amplitude sin(2 pi t / period + phase)` (a non-positive period
/// holds the t = 0 value).
pub fn cpg_value(p: &Pattern, t_s: f64) -> f64 {
    let w = if p.period_s.value > 0.0 {
        2.0 * std::f64::consts::PI * t_s / p.period_s.value
    } else {
        0.0
    };
    p.offset_deg.value + p.amplitude_deg.value * (w + p.phase_rad.value).sin()
}
