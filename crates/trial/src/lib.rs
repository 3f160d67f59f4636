//! A trial: one experiment of one skill on the simulator, the way the thesis's agent runs
//! it (5.7): start state and beam, preparation skill, wait until still, execute, wait,
//! measure.
//!
//! A trial is a pure function of (behaviour, robot type, scenario, seed, noise): the world
//! is reset from its cached start state and every random draw comes from the seed. A trial
//! whose physics diverges (NaN, a panic inside rapier) or whose skill commands non-finite
//! velocities comes back with `failed` set and [`ExperimentData::failed`] (the thesis's
//! timeout), and the runner rebuilds its world for the next trial.
//!
//! **Frames of the measurements.** `xdist`/`ydist` are the torso's displacement from where it
//! stood when the skill started, expressed in the robot's start frame: x forward, y left
//! (the robot's heading at that moment, so SimSpark's beam noise of +-10 deg does not leak
//! forward motion into `ydist`). `direction` is the heading change, degrees,
//! counter-clockwise (to the left) positive, wrapped to (-180, 180]. `bdistx`/`bdisty` are
//! the ball's displacement in the same frame.

pub mod executor;
mod fcp_getup;
pub mod physics;
pub mod scenario;
pub mod t1;

pub use executor::{DecodedTrial, SimExecutor, failed_outcome};
pub use fcp_getup::applies as plays_fcp_getup;
pub use scenario::{
    Preparation, ROTATE_RADIUS_M, Scenario, ScenarioSpec, StopRule, UnknownScenario, WALK_RAMP_S,
};
pub use t1::{T1TrialRunner, t1_is_up};

use serde::{Deserialize, Serialize};
use skillopt_output::{LinkPose, LinkShape};
use skillopt_sim::{
    NoiseConfig, Perception, PhysicsSettings, SimError, StartState, World, WorldConfig, WorldState,
};
use skillopt_skills::fcp::UpStreak;
use skillopt_skills::{
    Behavior, Command, ExperimentData, JointLimits, LegGeometry, Player, PlayerOptions,
};

/// Simulator cycle, s (SimSpark's 20 ms).
pub const CYCLE_S: f64 = skillopt_sim::CYCLE_S;
/// A torso centre below this height counts as "on the floor", m (issue 3: up = above 0.3 m).
pub const UP_MIN_TORSO_HEIGHT_M: f64 = 0.3;
/// The torso's up axis must have at least this world-z component to count as upright
/// (cos 45 deg; a robot sitting upright is caught by the height instead).
pub const UP_MIN_TORSO_UP_Z: f64 = 0.707;
/// The player's P gain in trials, fraction of the error per cycle (the player's default is
/// 0.8). The simulator applies a command one cycle after it is sent (SimSpark's action
/// delay), so the loop is `q[k+1] = q[k] + g (target - q[k-1])`: its poles are the roots of
/// z^2 - z + g, real (critically damped, double pole 0.5) for g = 0.25 and complex with
/// |z| = sqrt(g) above; 0.8 rings at |z| = 0.89, about 6 cycles per swing, which threw the
/// original get-ups (measured over 20 noisy seeds: GetUpBack up 35 % at 0.8, 80 % at 0.25;
/// GetUpFront 20 % and 90 %; docs/skills.md).
pub const TRIAL_GAIN_PER_CYCLE: f64 = 0.25;

const FALL_BACK_XML: &str = include_str!("../../../behaviors/common/FallBack.xml");
const FALL_FRONT_XML: &str = include_str!("../../../behaviors/common/FallFront.xml");

/// The preparation skill a scenario plays by default, as (file text, repository path): the
/// same files [`TrialRunner`] plays, for other simulators (`skillopt run --server`).
pub fn preparation_source(p: Preparation) -> Option<(&'static str, &'static str)> {
    match p {
        Preparation::None => None,
        Preparation::FallBack => Some((FALL_BACK_XML, "behaviors/common/FallBack.xml")),
        Preparation::FallFront => Some((FALL_FRONT_XML, "behaviors/common/FallFront.xml")),
    }
}

/// Which robot a trial runs: SimSpark's Nao (its types by `robot_type`) or RCSSServerMJ's
/// Booster T1 ([`t1`]). Named as on the command line (`--robot nao|t1`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Robot {
    #[default]
    Nao,
    T1,
}

impl Robot {
    pub fn name(self) -> &'static str {
        match self {
            Robot::Nao => "nao",
            Robot::T1 => "t1",
        }
    }

    /// The robot a behaviour is written for: a T1-dialect file is the T1's, every other
    /// dialect the Nao's.
    pub fn of(b: &Behavior) -> Robot {
        if b.dialect == skillopt_skills::Dialect::T1 {
            Robot::T1
        } else {
            Robot::Nao
        }
    }
}

impl std::fmt::Display for Robot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Robot {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "nao" => Ok(Robot::Nao),
            "t1" => Ok(Robot::T1),
            other => Err(format!("unknown robot `{other}`; expected nao or t1")),
        }
    }
}

/// What to run.
#[derive(Debug, Clone)]
pub struct TrialInput<'a> {
    pub behavior: &'a Behavior,
    /// The scenario's numbers (from [`Scenario::spec`], possibly adjusted, e.g. a job's
    /// `max_sim_time_s`).
    pub spec: ScenarioSpec,
    pub seed: u64,
    /// Replace the scenario's own preparation skill (e.g. `skillopt run --prepare`).
    pub prepare: Option<&'a Behavior>,
}

impl<'a> TrialInput<'a> {
    pub fn new(behavior: &'a Behavior, scenario: Scenario, seed: u64) -> Self {
        TrialInput {
            behavior,
            spec: scenario.spec(),
            seed,
            prepare: None,
        }
    }
}

/// Which part of the experiment a cycle belongs to (thesis 5.7 steps 3-6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// The state right after reset and beam (no cycle stepped yet).
    Start,
    /// The preparation skill (e.g. FallBack) is playing.
    Prepare,
    /// Waiting until the robot is still (step 4).
    Settle,
    /// The skill under test (step 5).
    Skill,
    /// Holding the skill's last targets before measuring (step 6).
    WaitAfter,
}

impl Phase {
    pub fn name(self) -> &'static str {
        match self {
            Phase::Start => "start",
            Phase::Prepare => "prepare",
            Phase::Settle => "settle",
            Phase::Skill => "skill",
            Phase::WaitAfter => "wait_after",
        }
    }
}

/// What an observer sees after each cycle (and once before the first one).
pub struct CycleView<'w> {
    pub phase: Phase,
    pub world: &'w World,
    /// The command sent this cycle (None for [`Phase::Start`] and cycles without a player).
    pub command: Option<&'w Command>,
}

impl CycleView<'_> {
    /// Largest |target - sensed| over the joints the player drives, deg (0 without a
    /// command): the joint tracking error of this cycle.
    pub fn tracking_error_deg(&self) -> f64 {
        let Some(c) = self.command else { return 0.0 };
        let sensed = &self.world.perception().joint_deg;
        c.targets_deg
            .iter()
            .zip(sensed)
            .zip(&c.active)
            .filter(|(_, a)| **a)
            .map(|((t, s), _)| (t - s).abs())
            .fold(0.0, f64::max)
    }
}

/// The joint limits of `model` indexed by skill id, as the player and the decision space
/// take them: the one builder (trials and the optimizer's bounds use the same numbers). The
/// model's ids are dense (0-21, 0-23 with toes); an id it lacks, should there be one, gets
/// no limit (+-180 deg, 7 rad/s) rather than shifting the others.
pub fn joint_limits(model: &skillopt_sim::RobotModel) -> Vec<JointLimits> {
    let n = model.joints().iter().map(|j| j.id + 1).max().unwrap_or(0);
    let mut out = vec![
        JointLimits {
            min_deg: -180.0,
            max_deg: 180.0,
            max_speed_rad_s: 7.0,
        };
        n
    ];
    for j in model.joints() {
        out[j.id] = JointLimits {
            min_deg: j.min_deg,
            max_deg: j.max_deg,
            max_speed_rad_s: j.max_speed_rad_s,
        };
    }
    out
}

/// The robot's bodies as MCAP link shapes, in the order of `World::link_poses`.
pub fn link_shapes(model: &skillopt_sim::RobotModel) -> Vec<LinkShape> {
    model
        .bodies()
        .iter()
        .map(|b| LinkShape {
            name: b.name.clone(),
            kind: b.geometry,
        })
        .collect()
}

/// One MCAP motion frame of a cycle: simulated time and every link's pose, in the order of
/// `World::link_poses` (that of [`link_shapes`]). The one place a cycle's poses are
/// recorded (`skillopt run --mcap`, the driver's motion re-runs).
pub fn motion_frame(view: &CycleView) -> (f64, Vec<LinkPose>) {
    (
        view.world.perception().time_s,
        view.world
            .link_poses()
            .enumerate()
            .map(|(i, (_, p, q))| (i, p, q))
            .collect(),
    )
}

/// A trial with its motion: the links' shapes and one frame after reset and beam, then
/// one per simulated cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordedMotion {
    pub report: TrialReport,
    pub shapes: Vec<LinkShape>,
    pub frames: Vec<(f64, Vec<LinkPose>)>,
}

impl TrialRunner {
    /// [`TrialRunner::run`] with every cycle's link poses recorded ([`motion_frame`]).
    pub fn run_with_motion(&mut self, input: &TrialInput) -> Result<RecordedMotion, TrialError> {
        let model = skillopt_sim::RobotModel::nao(self.robot_type).map_err(SimError::from)?;
        let shapes = link_shapes(&model);
        let mut frames = Vec::new();
        let report = self.run_observed(input, &mut |view| frames.push(motion_frame(view)));
        Ok(RecordedMotion {
            report,
            shapes,
            frames,
        })
    }
}

/// What a trial produced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrialReport {
    pub data: ExperimentData,
    /// Torso centre height at the end, m.
    pub torso_height_m: f64,
    /// World z of the torso's up axis at the end (1 upright).
    pub torso_up_z: f64,
    /// Torso upright and above [`UP_MIN_TORSO_HEIGHT_M`] at the end.
    pub upright: bool,
    /// Simulated time the preparation and the wait for stillness took, s.
    pub prepare_s: f64,
    /// Whether the robot became still (gyro below the scenario's threshold) before the
    /// settle timeout.
    pub settled: bool,
    /// Why the trial could not produce real data (diverged physics, bad skill).
    pub failed: Option<String>,
    /// A 2023-dialect get-up played FCP's way ([`plays_fcp_getup`]): the procedure's
    /// outcome (side read, cycles, FCP's up rule, `up_time_s`). Then `upright` and `fall`
    /// follow FCP's up rule, not [`is_up`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fcp_getup: Option<skillopt_skills::GetUpOutcome>,
}

#[derive(Debug, thiserror::Error)]
pub enum TrialError {
    // Transparent: the simulator's message says what failed; a "simulator: {0}" wrapper
    // with the error as its source too made `{:#}` print that message twice.
    #[error(transparent)]
    Sim(#[from] SimError),
    #[error("skill: {0}")]
    Skill(String),
}

/// The player options every trial uses: the thesis-free defaults of `skillopt_skills` with
/// the scenario's duration of a periodic skill (a CPG, the walk engine) and the robot type's
/// legs for the walk engine (also what `skillopt run --server` plays with on SimSpark).
pub fn player_options(spec: &ScenarioSpec, b: &Behavior, robot_type: u8) -> PlayerOptions {
    PlayerOptions {
        gain_per_cycle: TRIAL_GAIN_PER_CYCLE,
        cpg_ramp_s: spec.cpg_ramp_s,
        leg: LegGeometry::nao(robot_type).unwrap_or_default(),
        ..PlayerOptions::default()
    }
    .for_duration(b, spec.cpg_duration_s)
}

/// Runs trials for one robot type, reusing its worlds (no model re-parsing per trial).
pub struct TrialRunner {
    robot_type: u8,
    noise: bool,
    /// The physics every trial of this runner plays on ([`physics`]: the default, or a
    /// variant of physics-robust scoring).
    physics: PhysicsSettings,
    world: Option<World>,
    world_with_ball: Option<World>,
    limits: Vec<JointLimits>,
    fall_back: Behavior,
    fall_front: Behavior,
    /// Scratch: the velocity command sent to the sim (no allocation per cycle).
    commands: Vec<f64>,
    /// The world right after preparation and settling, by what decides it (see
    /// [`PrepKey`]): every candidate of an iteration runs on the same experiment seeds, and
    /// the robot's fall and settling do not depend on the candidate, so only the first
    /// trial of a seed plays them. Restoring is bit for bit (`World::save_state`), so a
    /// trial's result does not depend on whether it hit the cache (tested).
    prepared: PreparedCache,
    prepared_hits: u64,
}

/// The prepared states of [`TrialRunner`], shareable between the runners of one process
/// ([`TrialRunner::with_prepared_cache`]): the worker threads of a process then play each
/// seed's preparation once between them, not once each. Only runners of one robot type,
/// noise setting and physics may share one (the key does not hold them).
pub type PreparedCache = PreparedStates<WorldState>;

/// Prepared states of one robot's runners, `S` its world's saved state ([`PreparedCache`]
/// for the Nao, [`t1::T1PreparedCache`] for the T1): at most 32 (`PREPARED_CAPACITY`), the
/// oldest dropped first.
pub struct PreparedStates<S> {
    entries: std::sync::Arc<std::sync::Mutex<PreparedQueue<S>>>,
}

/// Oldest first.
type PreparedQueue<S> = std::collections::VecDeque<(PrepKey, Prepared<S>)>;

impl<S> Clone for PreparedStates<S> {
    fn clone(&self) -> Self {
        PreparedStates {
            entries: self.entries.clone(),
        }
    }
}

impl<S> Default for PreparedStates<S> {
    fn default() -> Self {
        PreparedStates {
            entries: Default::default(),
        }
    }
}

impl<S> PreparedStates<S> {
    fn lock(
        &self,
    ) -> std::sync::MutexGuard<'_, std::collections::VecDeque<(PrepKey, Prepared<S>)>> {
        self.entries.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// If a state is kept for `key`: `restore(state)`, and whether the robot had settled.
    fn restore(&self, key: PrepKey, restore: impl FnOnce(&S)) -> Option<bool> {
        let entries = self.lock();
        let (_, p) = entries.iter().find(|(k, _)| *k == key)?;
        restore(&p.state);
        Some(p.settled)
    }

    /// Keeps `state()` for `key`, unless one is kept already.
    fn keep(&self, key: PrepKey, settled: bool, state: impl FnOnce() -> S) {
        let mut entries = self.lock();
        if !entries.iter().any(|(k, _)| *k == key) {
            if entries.len() >= PREPARED_CAPACITY {
                entries.pop_front();
            }
            entries.push_back((
                key,
                Prepared {
                    state: state(),
                    settled,
                },
            ));
        }
    }
}

/// Everything the world's state after steps 3-4 (start, beam, preparation, settling)
/// depends on, besides the runner's robot type and noise switch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct PrepKey {
    ball: bool,
    start: StartState,
    preparation: Preparation,
    seed: u64,
    still_gyro_bits: u64,
    still_cycles: usize,
    settle_timeout_bits: u64,
    run_timeout_bits: u64,
}

impl PrepKey {
    fn of(input: &TrialInput) -> PrepKey {
        let spec = &input.spec;
        PrepKey {
            ball: spec.ball_rel_m.is_some(),
            start: spec.start,
            preparation: spec.preparation,
            seed: input.seed,
            still_gyro_bits: spec.still_gyro_deg_s.to_bits(),
            still_cycles: spec.still_cycles,
            settle_timeout_bits: spec.settle_timeout_s.to_bits(),
            run_timeout_bits: spec.run_timeout_s.to_bits(),
        }
    }
}

struct Prepared<S> {
    state: S,
    settled: bool,
}

/// Prepared states kept (an iteration uses at most `num_exp` seeds; the thesis's largest is 14).
const PREPARED_CAPACITY: usize = 32;

impl TrialRunner {
    /// `noise`: SimSpark-like beam, initial-pose and sensing noise, seeded per trial.
    pub fn new(robot_type: u8, noise: bool) -> Result<TrialRunner, TrialError> {
        Self::with_physics(robot_type, noise, PhysicsSettings::default())
    }

    /// [`TrialRunner::new`] on the given physics (a variant of physics-robust scoring).
    pub fn with_physics(
        robot_type: u8,
        noise: bool,
        physics: PhysicsSettings,
    ) -> Result<TrialRunner, TrialError> {
        let world = World::new(&Self::config(robot_type, noise, &physics, false))?;
        let limits = joint_limits(world.model());
        let parse = |xml: &str, name: &str| {
            Behavior::from_str(xml, name).map_err(|e| TrialError::Skill(e.to_string()))
        };
        Ok(TrialRunner {
            robot_type,
            noise,
            physics,
            world: Some(world),
            world_with_ball: None,
            commands: vec![0.0; limits.len()],
            limits,
            fall_back: parse(FALL_BACK_XML, "behaviors/common/FallBack.xml")?,
            fall_front: parse(FALL_FRONT_XML, "behaviors/common/FallFront.xml")?,
            prepared: PreparedCache::default(),
            prepared_hits: 0,
        })
    }

    /// [`TrialRunner::new`] sharing `cache` with other runners of the same robot type and
    /// noise setting.
    pub fn with_prepared_cache(
        robot_type: u8,
        noise: bool,
        cache: PreparedCache,
    ) -> Result<TrialRunner, TrialError> {
        let mut r = Self::new(robot_type, noise)?;
        r.prepared = cache;
        Ok(r)
    }

    fn config(robot_type: u8, noise: bool, physics: &PhysicsSettings, ball: bool) -> WorldConfig {
        WorldConfig {
            robot_type,
            ball,
            noise: noise.then(NoiseConfig::default),
            physics: *physics,
            ..WorldConfig::default()
        }
    }

    /// The physics this runner's trials play on.
    pub fn physics(&self) -> &PhysicsSettings {
        &self.physics
    }

    /// How many trials started from a cached prepared state instead of playing the
    /// preparation and settling.
    pub fn prepared_hits(&self) -> u64 {
        self.prepared_hits
    }

    pub fn robot_type(&self) -> u8 {
        self.robot_type
    }

    pub fn noise(&self) -> bool {
        self.noise
    }

    /// The joint limits by skill id, as the player needs them.
    pub fn limits(&self) -> &[JointLimits] {
        &self.limits
    }

    /// The preparation skill a scenario uses by default.
    pub fn default_preparation(&self, p: Preparation) -> Option<&Behavior> {
        match p {
            Preparation::None => None,
            Preparation::FallBack => Some(&self.fall_back),
            Preparation::FallFront => Some(&self.fall_front),
        }
    }

    /// Runs one trial. Never panics on a diverging simulation: that comes back as
    /// `failed` with [`ExperimentData::failed`].
    pub fn run(&mut self, input: &TrialInput) -> TrialReport {
        self.run_guarded(input, &mut |_| {}, true)
    }

    /// [`TrialRunner::run`], calling `observer` once after reset and beam and then after
    /// every simulated cycle (for traces and motion logs). A panic in the observer is caught
    /// like one in the physics.
    pub fn run_observed(
        &mut self,
        input: &TrialInput,
        observer: &mut dyn FnMut(&CycleView),
    ) -> TrialReport {
        // An observer sees every cycle, so the preparation is played, not restored.
        self.run_guarded(input, observer, false)
    }

    fn run_guarded(
        &mut self,
        input: &TrialInput,
        observer: &mut dyn FnMut(&CycleView),
        use_prepared: bool,
    ) -> TrialReport {
        let ball = input.spec.ball_rel_m.is_some();
        let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            if fcp_getup::applies(input) {
                self.run_fcp_getup(input, observer)
            } else {
                self.run_inner(input, observer, use_prepared)
            }
        }));
        caught_report(caught).unwrap_or_else(|why| {
            // The world may be half-stepped: build a fresh one for the next trial.
            self.discard_world(ball);
            failed_report(why)
        })
    }

    fn discard_world(&mut self, ball: bool) {
        // The cached states are independent of this world (restoring one into a rebuilt
        // world is exact), so a failed trial does not invalidate them.
        if ball {
            self.world_with_ball = None;
        } else {
            self.world = None;
        }
    }

    fn run_inner(
        &mut self,
        input: &TrialInput,
        observer: &mut dyn FnMut(&CycleView),
        use_prepared: bool,
    ) -> Result<TrialReport, TrialError> {
        let spec = &input.spec;
        let robot_type = self.robot_type;
        let player = |b: &Behavior, limits: &[JointLimits]| {
            Player::try_new(b, limits, CYCLE_S, player_options(spec, b, robot_type))
                .map_err(|e| TrialError::Skill(e.to_string()))
        };
        let mut skill = player(input.behavior, &self.limits)?;
        let prepare = input
            .prepare
            .or_else(|| self.default_preparation(spec.preparation));
        let mut prep = match prepare {
            Some(p) => Some(player(p, &self.limits)?),
            None => None,
        };

        let ball = spec.ball_rel_m.is_some();
        let (robot_type, noise) = (self.robot_type, self.noise);
        let physics = &self.physics;
        let slot = if ball {
            &mut self.world_with_ball
        } else {
            &mut self.world
        };
        if slot.is_none() {
            *slot = Some(World::new(&Self::config(robot_type, noise, physics, ball))?);
        }
        let world = slot.as_mut().expect("just built");
        let commands = &mut self.commands;

        // A custom preparation skill is not part of the key: never cached.
        let key = (use_prepared && input.prepare.is_none()).then(|| PrepKey::of(input));
        let cached = key.and_then(|k| self.prepared.restore(k, |s| world.restore_state(s)));
        let settled = if let Some(settled) = cached {
            self.prepared_hits += 1;
            settled
        } else {
            let settled = prepare_and_settle(
                world,
                input,
                prep.as_mut(),
                &self.limits,
                commands,
                observer,
            )?;
            if let Some(k) = key {
                self.prepared.keep(k, settled, || world.save_state());
            }
            settled
        };
        let prepare_s = world.perception().time_s;
        let start = world.perception().clone();
        let start_ball = place_ball(world, spec, &start);
        // FCP's up test on every cycle from the first skill cycle, for the get-ups' up time.
        let mut streak = UpStreak::default();
        let timed_out = run_skill(
            world,
            &mut skill,
            commands,
            spec,
            &start,
            &mut streak,
            observer,
        )?;
        let skill_time_s = skill.cycles() as f64 * CYCLE_S;
        // Step 6: wait, holding the skill's last targets.
        for _ in 0..cycles(spec.wait_after_s) {
            drive(world, &mut skill, commands, Phase::WaitAfter, observer)?;
            observe_up(&mut streak, world.perception());
        }
        let time_s = if timed_out {
            ExperimentData::TIMEOUT_S
        } else {
            skill_time_s
        };
        let mut report = measure(
            world.perception(),
            &start,
            start_ball,
            time_s,
            prepare_s,
            settled,
        )?;
        report.data.up_time_s = getup_up_time_s(spec, &report, &streak);
        Ok(report)
    }
}

/// Step 3b: places the ball (if the scenario has one) relative to where the robot now
/// stands, in its frame; returns the ball's start position.
fn place_ball(world: &mut World, spec: &ScenarioSpec, start: &Perception) -> Option<[f64; 3]> {
    if let Some([fwd, left]) = spec.ball_rel_m {
        let (s, c) = start.torso_yaw_deg.to_radians().sin_cos();
        world.place_ball(
            start.torso_pos_m[0] + c * fwd - s * left,
            start.torso_pos_m[1] + s * fwd + c * left,
        );
    }
    world.perception().ball_pos_m
}

/// FCP's up test on the state after a cycle ([`UpStreak`]).
fn observe_up(streak: &mut UpStreak, p: &Perception) {
    streak.observe(p.torso_pos_m[2], p.torso_up_z);
}

/// A get-up's `up_time` by FCP's rule (s from the first skill cycle to the first cycle from
/// which the torso stayed above 0.30 m with its up axis within 30 deg of vertical until the
/// trial's end), for the thesis's get-ups as for FCP's own: their speeds then compare on one
/// measure (the thesis's `time` is the skill's length; the optimized get-ups end it still
/// leaning and straighten in the wait, 0.14-0.22 s later). None for other scenarios, and when
/// the trial did not end up by both rules.
fn getup_up_time_s(spec: &ScenarioSpec, report: &TrialReport, streak: &UpStreak) -> Option<f64> {
    let getup = matches!(
        spec.preparation,
        Preparation::FallBack | Preparation::FallFront
    );
    let ended_up = getup && report.upright && report.data.time_s < ExperimentData::TIMEOUT_S;
    streak.up_time_s().filter(|_| ended_up)
}

/// Step 5, the experiment proper: plays the skill until the scenario's stop rule, the
/// skill's end or `run_timeout_s`. Returns whether it timed out (the thesis's 1000 s).
/// `streak` judges FCP's up test after every cycle.
fn run_skill(
    world: &mut World,
    skill: &mut Player,
    commands: &mut [f64],
    spec: &ScenarioSpec,
    start: &Perception,
    streak: &mut UpStreak,
    observer: &mut dyn FnMut(&CycleView),
) -> Result<bool, TrialError> {
    for _ in 0..cycles(spec.run_timeout_s) {
        drive(world, skill, commands, Phase::Skill, observer)?;
        observe_up(streak, world.perception());
        let turned = wrap_deg(world.perception().torso_yaw_deg - start.torso_yaw_deg);
        let reached = match spec.stop {
            StopRule::Finished => false,
            StopRule::HeadingReached { deg } if deg >= 0.0 => turned >= deg,
            StopRule::HeadingReached { deg } => turned <= deg,
        };
        if reached {
            return Ok(false);
        }
        if matches!(spec.stop, StopRule::HeadingReached { .. })
            && world.perception().torso_pos_m[2] < UP_MIN_TORSO_HEIGHT_M
        {
            // Fallen while turning: the turn is over (a lying robot's heading says
            // nothing); it is measured as it lies, `fall` set, not as a timeout.
            return Ok(false);
        }
        if skill.finished() {
            // A skill that ends before reaching the heading has not done its job: the
            // thesis's timeout (its agent would have kept waiting).
            return Ok(!matches!(spec.stop, StopRule::Finished));
        }
    }
    Ok(true)
}

/// Step 7: the experiment data in the robot's start frame (see the crate docs), or an
/// error if a measurement is not finite (diverged physics).
fn measure(
    end: &Perception,
    start: &Perception,
    start_ball: Option<[f64; 3]>,
    time_s: f64,
    prepare_s: f64,
    settled: bool,
) -> Result<TrialReport, TrialError> {
    let upright = is_up(end);
    let in_start_frame = heading_frame(start.torso_yaw_deg);
    let (xdist_m, ydist_m) = in_start_frame(
        end.torso_pos_m[0] - start.torso_pos_m[0],
        end.torso_pos_m[1] - start.torso_pos_m[1],
    );
    let (bdistx_m, bdisty_m) = match (end.ball_pos_m, start_ball) {
        (Some(e), Some(b)) => in_start_frame(e[0] - b[0], e[1] - b[1]),
        _ => (0.0, 0.0),
    };
    let data = ExperimentData {
        time_s,
        fall: !upright,
        xdist_m,
        ydist_m,
        direction_deg: wrap_deg(end.torso_yaw_deg - start.torso_yaw_deg),
        bdistx_m,
        bdisty_m,
        standing: None,
        up_time_s: None,
    };
    let check = [
        data.xdist_m,
        data.ydist_m,
        data.direction_deg,
        data.bdistx_m,
        data.bdisty_m,
        end.torso_pos_m[2],
    ];
    let end = EndPose {
        time_s: end.time_s,
        torso_height_m: end.torso_pos_m[2],
        torso_up_z: end.torso_up_z,
        upright,
    };
    measured_report(data, end, prepare_s, settled, &check)
}

/// Step 7's frame, the same for every robot: a world displacement `(dx, dy)` in the frame
/// of a robot heading `yaw_deg` (x forward, y to its left).
fn heading_frame(yaw_deg: f64) -> impl Fn(f64, f64) -> (f64, f64) {
    let (s, c) = yaw_deg.to_radians().sin_cos();
    move |dx, dy| (c * dx + s * dy, -s * dx + c * dy)
}

/// Where the robot ended a trial (for its report).
struct EndPose {
    time_s: f64,
    torso_height_m: f64,
    torso_up_z: f64,
    upright: bool,
}

/// A measured trial's report, or the divergence error if a value of `finite` (its
/// measurements) is not finite: diverged physics.
fn measured_report(
    data: ExperimentData,
    end: EndPose,
    prepare_s: f64,
    settled: bool,
    finite: &[f64],
) -> Result<TrialReport, TrialError> {
    if !finite.iter().all(|v| v.is_finite()) {
        return Err(TrialError::Sim(SimError::Diverged {
            time_s: end.time_s,
            what: "non-finite measurement".into(),
        }));
    }
    Ok(TrialReport {
        data,
        torso_height_m: end.torso_height_m,
        torso_up_z: end.torso_up_z,
        upright: end.upright,
        prepare_s,
        settled,
        failed: None,
        fcp_getup: None,
    })
}

/// Steps 3-4 of a trial: start state and beam, the preparation skill, waiting until still.
/// Returns whether the robot became still before the settle timeout.
fn prepare_and_settle(
    world: &mut World,
    input: &TrialInput,
    mut prep: Option<&mut Player>,
    limits: &[JointLimits],
    commands: &mut [f64],
    observer: &mut dyn FnMut(&CycleView),
) -> Result<bool, TrialError> {
    let spec = &input.spec;
    // Step 3: start state and beam (with noise: SimSpark's beam noise).
    world.reset(spec.start, input.seed);
    world.beam(0.0, 0.0, 0.0);
    observer(&CycleView {
        phase: Phase::Start,
        world,
        command: None,
    });

    // The preparation skill, played to its end (bounded by the run timeout).
    let max_cycles = cycles(spec.run_timeout_s);
    if let Some(prep) = prep.as_deref_mut() {
        for _ in 0..max_cycles {
            if prep.finished() {
                break;
            }
            drive(world, prep, commands, Phase::Prepare, observer)?;
        }
    }
    // Step 4: wait until still, holding the preparation's last targets (or the start
    // pose), at most the settle timeout.
    let mut hold = if prep.is_none() {
        Some(
            Player::try_new(&hold_behavior(), limits, CYCLE_S, PlayerOptions::default())
                .map_err(|e| TrialError::Skill(e.to_string()))?,
        )
    } else {
        None
    };
    settle(
        world,
        spec,
        |w| gyro_norm(w.perception()),
        |w| {
            let p = prep
                .as_deref_mut()
                .or(hold.as_mut())
                .expect("one of the two");
            drive(w, p, commands, Phase::Settle, observer)
        },
    )
}

/// Step 4's rule, the same for every robot: the robot is still once its gyro norm
/// (`gyro_deg_s(world)`) stayed below the scenario's `still_gyro_deg_s` for `still_cycles`
/// cycles in a row; `step(world)` plays one more cycle while it is not, at most
/// `settle_timeout_s`. Returns whether it became still.
fn settle<W: ?Sized, E>(
    world: &mut W,
    spec: &ScenarioSpec,
    gyro_deg_s: impl Fn(&W) -> f64,
    mut step: impl FnMut(&mut W) -> Result<(), E>,
) -> Result<bool, E> {
    let mut still_cycles = 0usize;
    for _ in 0..cycles(spec.settle_timeout_s) {
        if gyro_deg_s(world) < spec.still_gyro_deg_s {
            still_cycles += 1;
            if still_cycles >= spec.still_cycles.max(1) {
                return Ok(true);
            }
        } else {
            still_cycles = 0;
        }
        step(world)?;
    }
    Ok(false)
}

/// Number of whole cycles in `duration_s` (rounded, so 1 s is 50 cycles).
fn cycles(duration_s: f64) -> usize {
    if duration_s > 0.0 && duration_s.is_finite() {
        (duration_s / CYCLE_S).round() as usize
    } else {
        0
    }
}

/// A behaviour that names no joint: its player holds the pose sensed in its first cycle.
fn hold_behavior() -> Behavior {
    Behavior::from_str(
        r#"<behavior name="Hold" type="SlotBehavior"></behavior>"#,
        "hold",
    )
    .expect("the empty slot behaviour parses")
}

/// One cycle: the player's command for the current perception, sent to the sim.
fn drive(
    world: &mut World,
    player: &mut Player,
    commands: &mut [f64],
    phase: Phase,
    observer: &mut dyn FnMut(&CycleView),
) -> Result<(), TrialError> {
    let p = world.perception();
    player.set_gyro(p.gyro_deg_s);
    let cmd = player.step(&p.joint_deg);
    if let Some((j, v)) = cmd
        .velocities_rad_s
        .iter()
        .enumerate()
        .find(|(_, v)| !v.is_finite())
    {
        return Err(TrialError::Skill(format!(
            "non-finite velocity command {v} for joint {j} at t = {:.2} s (target {} deg)",
            world.perception().time_s,
            cmd.targets_deg[j]
        )));
    }
    commands.copy_from_slice(&cmd.velocities_rad_s);
    world.step(commands)?;
    observer(&CycleView {
        phase,
        world,
        command: Some(player.command()),
    });
    Ok(())
}

/// A guarded trial's report, or why there is none: the trial's error or the panic it raised.
fn caught_report(
    caught: std::thread::Result<Result<TrialReport, TrialError>>,
) -> Result<TrialReport, String> {
    match caught {
        Ok(Ok(report)) => Ok(report),
        Ok(Err(e)) => Err(e.to_string()),
        Err(payload) => Err(format!(
            "trial panicked: {}",
            skillopt_net::panic_message(&*payload)
        )),
    }
}

/// The report of a trial that could not produce real data: the thesis's timeout data, `failed` set.
pub fn failed_report(why: String) -> TrialReport {
    TrialReport {
        data: ExperimentData::failed(),
        torso_height_m: 0.0,
        torso_up_z: 0.0,
        upright: false,
        prepare_s: 0.0,
        settled: false,
        failed: Some(why),
        fcp_getup: None,
    }
}

/// Magnitude of the torso's angular velocity, deg/s.
pub fn gyro_norm(p: &Perception) -> f64 {
    p.gyro_deg_s.iter().map(|g| g * g).sum::<f64>().sqrt()
}

/// Upright and above 0.3 m: the robot is up (not on the floor).
pub fn is_up(p: &Perception) -> bool {
    p.torso_up_z >= UP_MIN_TORSO_UP_Z && p.torso_pos_m[2] >= UP_MIN_TORSO_HEIGHT_M
}

/// Wraps an angle to (-180, 180] degrees.
pub fn wrap_deg(a: f64) -> f64 {
    let mut a = a % 360.0;
    if a > 180.0 {
        a -= 360.0;
    } else if a <= -180.0 {
        a += 360.0;
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_deg_stays_in_range() {
        assert_eq!(wrap_deg(190.0), -170.0);
        assert_eq!(wrap_deg(-190.0), 170.0);
        assert_eq!(wrap_deg(180.0), 180.0);
        assert_eq!(wrap_deg(-180.0), 180.0);
        assert_eq!(wrap_deg(725.0), 5.0);
    }

    #[test]
    fn scenario_names_round_trip_and_unknown_is_explained() {
        for s in Scenario::ALL {
            assert_eq!(s.name().parse::<Scenario>().unwrap(), s);
        }
        let e = "getup".parse::<Scenario>().unwrap_err();
        assert!(e.to_string().contains("getup-back"), "{e}");
    }

    #[test]
    fn cycles_round_to_whole_cycles() {
        assert_eq!(cycles(1.0), 50);
        assert_eq!(cycles(0.3), 15);
        assert_eq!(cycles(0.0), 0);
        assert_eq!(cycles(f64::NAN), 0);
    }

    #[test]
    fn the_hold_behaviour_parses() {
        let _ = hold_behavior();
    }
}
