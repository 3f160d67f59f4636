//! A trial of the Booster T1 on skillopt's `T1World` (RCSSServerMJ's rules): the Nao's
//! experiment (thesis 5.7) with the T1's own start, falls and up rule.
//!
//! 1. Reset and beam (the server's: all joints 0, torso origin at 0.6735 m); with noise the
//!    beam is shifted by up to +-5 cm and turned by up to +-10 deg.
//! 2. The stand (`behaviors/t1/stand.xml`, Booster's prepare pose) for 1 s, plus up to 0.3 s
//!    with noise (so the fall starts from a different instant of the settling sway).
//! 3. The scenario's preparation: `behaviors/t1/fall_back.xml` or `fall_front.xml`, with
//!    noise every target angle moved by up to +-3 deg; then wait until still (gyro below
//!    the scenario's threshold for its cycles, at most its settle timeout), holding the
//!    preparation's last commands.
//! 4. The skill (a T1-dialect behaviour, played by `skills::t1::T1Player`) to its end or the
//!    run timeout, then `wait_after_s` holding its last commands, then the measurement:
//!    the same [`ExperimentData`] keys as the Nao's, in the robot's start frame.
//!
//! **Up rule.** The T1 stands with its torso origin at 0.664 m (the prepare stand, measured
//! on rcssservermj: `t1-facts.json`). It counts as up when the torso origin is at least
//! [`T1_UP_MIN_TORSO_HEIGHT_M`] = 0.5 m (3/4 of the stand's height; the Nao's 0.3 m is about
//! 3/4 of its 0.385 m crouch too) and the torso's up axis has a world z of at least
//! [`crate::UP_MIN_TORSO_UP_Z`] (cos 45 deg, as the Nao). Sitting (torso about 0.3-0.35 m)
//! and kneeling upright (about 0.45 m) are below the height; a deep squat with the trunk
//! bent over is caught by the up axis.
//!
//! Every random draw comes from a ChaCha8 generator seeded with the trial's seed; the
//! physics has no randomness of its own, so a trial is a pure function of (skill, scenario,
//! seed, noise). A trial whose physics diverges comes back `failed` with
//! [`ExperimentData::failed`] (scored as the thesis's timeout).

use super::{
    EndPose, Phase, PrepKey, Preparation, PreparedStates, ScenarioSpec, StopRule, TrialError,
    TrialInput, TrialReport, UP_MIN_TORSO_UP_Z, caught_report, cycles, failed_report,
    heading_frame, measured_report, settle, wrap_deg,
};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use skillopt_sim::{MotorCommand, SimError, T1Config, T1Env, T1Perception, T1World, T1WorldState};
use skillopt_skills::t1::{T1_CYCLE_S, T1Command, T1Player};
use skillopt_skills::{Behavior, BehaviorKind, Dialect, ExperimentData};

/// The prepare stand's torso origin height on rcssservermj, m (`t1-facts.json`).
pub const T1_PREPARE_TORSO_HEIGHT_M: f64 = 0.664;
/// Up: the torso origin at least this high, m (3/4 of the prepare stand's 0.664 m).
pub const T1_UP_MIN_TORSO_HEIGHT_M: f64 = 0.5;
/// How long the stand is held after the beam before anything else, s.
pub const T1_STAND_S: f64 = 1.0;

const STAND_XML: &str = include_str!("../../../behaviors/t1/stand.xml");
const FALL_BACK_XML: &str = include_str!("../../../behaviors/t1/fall_back.xml");
const FALL_FRONT_XML: &str = include_str!("../../../behaviors/t1/fall_front.xml");

/// The T1's preparation behaviours as (file text, repository path), for other simulators
/// (the rcssservermj client).
pub fn t1_preparation_source(p: Preparation) -> Option<(&'static str, &'static str)> {
    match p {
        Preparation::None => None,
        Preparation::FallBack => Some((FALL_BACK_XML, "behaviors/t1/fall_back.xml")),
        Preparation::FallFront => Some((FALL_FRONT_XML, "behaviors/t1/fall_front.xml")),
    }
}

/// The T1's stand (the prepare pose) as (file text, repository path).
pub fn t1_stand_source() -> (&'static str, &'static str) {
    (STAND_XML, "behaviors/t1/stand.xml")
}

/// The noise of a T1 trial (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct T1Noise {
    pub beam_xy_m: f64,
    pub beam_yaw_deg: f64,
    /// Added to the stand time, uniform in [0, this], s (whole cycles).
    pub extra_stand_s: f64,
    /// Added to every target angle of the preparation behaviour, uniform +-, deg.
    pub prepare_angle_deg: f64,
}

impl Default for T1Noise {
    fn default() -> Self {
        T1Noise {
            beam_xy_m: 0.05,
            beam_yaw_deg: 10.0,
            extra_stand_s: 0.3,
            prepare_angle_deg: 3.0,
        }
    }
}

/// What an observer of a T1 trial sees after each cycle (and once after the beam). `W` is the
/// world the trial plays on: skillopt's [`T1World`], or a server's (`T1Env`).
pub struct T1CycleView<'w, W: ?Sized = T1World> {
    pub phase: Phase,
    pub world: &'w W,
    /// The commands sent this cycle (None after the beam).
    pub commands: Option<&'w [T1Command]>,
}

/// The behaviours a T1 trial plays besides the skill: the stand and the falls (parsed once).
#[derive(Debug, Clone)]
pub struct T1Fixtures {
    pub stand: Behavior,
    pub fall_back: Behavior,
    pub fall_front: Behavior,
}

impl T1Fixtures {
    /// `behaviors/t1/stand.xml`, `fall_back.xml`, `fall_front.xml` as compiled in.
    pub fn builtin() -> Result<T1Fixtures, TrialError> {
        Ok(T1Fixtures {
            stand: parse_t1(STAND_XML, "behaviors/t1/stand.xml")?,
            fall_back: parse_t1(FALL_BACK_XML, "behaviors/t1/fall_back.xml")?,
            fall_front: parse_t1(FALL_FRONT_XML, "behaviors/t1/fall_front.xml")?,
        })
    }

    /// The preparation behaviour a scenario uses by default.
    pub fn preparation(&self, p: Preparation) -> Option<&Behavior> {
        match p {
            Preparation::None => None,
            Preparation::FallBack => Some(&self.fall_back),
            Preparation::FallFront => Some(&self.fall_front),
        }
    }
}

/// Why a T1 trial on a [`T1Env`] stopped: the world failed (`World`: diverged physics, a
/// server that died) or the trial itself (`Trial`: a skill the T1 cannot play, a
/// non-finite command). Callers decide which of the two is a failed trial and which an error.
#[derive(Debug, thiserror::Error)]
pub enum T1TrialError<E: std::error::Error + 'static> {
    #[error(transparent)]
    World(E),
    #[error(transparent)]
    Trial(#[from] TrialError),
}

/// Prepared states shared by the T1 runners of one process (see [`super::PreparedCache`]).
pub type T1PreparedCache = PreparedStates<T1WorldState>;

/// Runs T1 trials, reusing one world.
pub struct T1TrialRunner {
    noise: Option<T1Noise>,
    config: T1Config,
    world: Option<T1World>,
    fixtures: T1Fixtures,
    motor: Vec<MotorCommand>,
    prepared: T1PreparedCache,
    prepared_hits: u64,
}

fn parse_t1(xml: &str, name: &str) -> Result<Behavior, TrialError> {
    let b = Behavior::from_str(xml, name).map_err(|e| TrialError::Skill(e.to_string()))?;
    if b.dialect != Dialect::T1 {
        return Err(TrialError::Skill(format!("{name}: not a T1 behaviour")));
    }
    Ok(b)
}

/// Torso yaw from the torso quaternion (w x y z), deg, counter-clockwise from world +x.
pub fn t1_yaw_deg(q: [f64; 4]) -> f64 {
    let [w, x, y, z] = q;
    (2.0 * (w * z + x * y))
        .atan2(1.0 - 2.0 * (y * y + z * z))
        .to_degrees()
}

/// The T1's up rule (module doc).
pub fn t1_is_up(p: &T1Perception) -> bool {
    p.torso_up_z >= UP_MIN_TORSO_UP_Z && p.torso_pos_m[2] >= T1_UP_MIN_TORSO_HEIGHT_M
}

/// Torso origin height at which [`t1_standing_quality`] starts above 0, m (sitting: the
/// torso is at about 0.30-0.35 m).
pub const T1_QUALITY_FLOOR_M: f64 = 0.30;

/// How near to standing one perception is, in [0, 1]: the torso origin's height from
/// [`T1_QUALITY_FLOOR_M`] (0) to the prepare stand's [`T1_PREPARE_TORSO_HEIGHT_M`] (1), times
/// the up axis's world z (clamped to [0, 1]). Lying: 0; sitting upright: about 0-0.1; the deep
/// squat (0.39 m): 0.25; the stand: 1. Half its best value from the skill's start plus half
/// its mean over the hold after the skill is [`ExperimentData::standing`] (the
/// `get_up_shaped` objective's partial credit).
pub fn t1_standing_quality(p: &T1Perception) -> f64 {
    let h = ((p.torso_pos_m[2] - T1_QUALITY_FLOOR_M)
        / (T1_PREPARE_TORSO_HEIGHT_M - T1_QUALITY_FLOOR_M))
        .clamp(0.0, 1.0);
    h * p.torso_up_z.clamp(0.0, 1.0)
}

/// Magnitude of the torso's angular velocity, deg/s.
pub fn t1_gyro_norm_deg_s(p: &T1Perception) -> f64 {
    p.gyro_rad_s
        .iter()
        .map(|g| g * g)
        .sum::<f64>()
        .sqrt()
        .to_degrees()
}

/// A player for a behaviour the T1 plays (slot behaviours of the T1 dialect).
fn t1_player(b: &Behavior) -> Result<T1Player, TrialError> {
    if matches!(b.kind, BehaviorKind::Param(_)) {
        return Err(TrialError::Skill(format!(
            "behaviour `{}` is a ParamBehavior; the T1 plays slot behaviours",
            b.name
        )));
    }
    T1Player::new(b).map_err(|e| TrialError::Skill(e.to_string()))
}

/// The skill's player for a trial, or why the T1 cannot play this input (a ball scenario,
/// a scenario that does not end with the skill, a skill that is not a T1 slot behaviour).
pub fn t1_skill_player(input: &TrialInput) -> Result<T1Player, TrialError> {
    let spec = &input.spec;
    if spec.ball_rel_m.is_some() {
        return Err(TrialError::Skill(
            "the T1 world has no ball yet: the T1 kick scenario is not available".into(),
        ));
    }
    if !matches!(spec.stop, StopRule::Finished) {
        return Err(TrialError::Skill(
            "the T1 plays only scenarios that end when the skill ends (stand, getup-back, getup-front)".into(),
        ));
    }
    t1_player(input.behavior)
}

/// One T1 trial on any [`T1Env`] (module doc, steps 1-4): no cache, every phase played.
/// `noise`: the seeded noise ([`T1Noise::default`] as the sim's trials use), `None` for
/// none. `motor`: a scratch buffer of the joint count.
pub fn run_t1_trial<W: T1Env>(
    world: &mut W,
    input: &TrialInput,
    fixtures: &T1Fixtures,
    noise: Option<T1Noise>,
    observer: &mut dyn FnMut(&T1CycleView<W>),
) -> Result<TrialReport, T1TrialError<W::Error>> {
    let mut skill = t1_skill_player(input)?;
    let mut motor = vec![MotorCommand::default(); skillopt_skills::t1::T1_JOINT_COUNT];
    let settled = t1_prepare(world, input, fixtures, noise, &mut motor, observer)?;
    t1_play_skill(
        world,
        &mut skill,
        &input.spec,
        settled,
        &mut motor,
        observer,
    )
}

impl T1TrialRunner {
    /// `noise`: [`T1Noise::default`] seeded per trial.
    pub fn new(noise: bool) -> Result<T1TrialRunner, TrialError> {
        Self::with_config(noise, T1Config::default())
    }

    /// [`T1TrialRunner::new`] on a world built with `config` (other physics settings, for
    /// sensitivity studies: `examples/t1_physics.rs`).
    pub fn with_config(noise: bool, config: T1Config) -> Result<T1TrialRunner, TrialError> {
        Ok(T1TrialRunner {
            noise: noise.then(T1Noise::default),
            world: Some(T1World::new(&config)?),
            config,
            fixtures: T1Fixtures::builtin()?,
            motor: vec![MotorCommand::default(); skillopt_skills::t1::T1_JOINT_COUNT],
            prepared: T1PreparedCache::default(),
            prepared_hits: 0,
        })
    }

    /// [`T1TrialRunner::with_config`] sharing `cache` with other runners of the same noise
    /// setting and physics (the executor's worker threads).
    pub fn with_prepared_cache(
        noise: bool,
        config: T1Config,
        cache: T1PreparedCache,
    ) -> Result<T1TrialRunner, TrialError> {
        let mut r = Self::with_config(noise, config)?;
        r.prepared = cache;
        Ok(r)
    }

    pub fn noise(&self) -> bool {
        self.noise.is_some()
    }

    pub fn prepared_hits(&self) -> u64 {
        self.prepared_hits
    }

    /// The preparation behaviour a scenario uses by default.
    pub fn default_preparation(&self, p: Preparation) -> Option<&Behavior> {
        self.fixtures.preparation(p)
    }

    /// Runs one trial; a diverging simulation or a bad skill comes back `failed`.
    pub fn run(&mut self, input: &TrialInput) -> TrialReport {
        self.run_guarded(input, &mut |_| {}, true)
    }

    /// [`T1TrialRunner::run`] with an observer after the beam and after every cycle (the
    /// preparation is then played, not restored).
    pub fn run_observed(
        &mut self,
        input: &TrialInput,
        observer: &mut dyn FnMut(&T1CycleView),
    ) -> TrialReport {
        self.run_guarded(input, observer, false)
    }

    fn run_guarded(
        &mut self,
        input: &TrialInput,
        observer: &mut dyn FnMut(&T1CycleView),
        use_prepared: bool,
    ) -> TrialReport {
        let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            self.run_inner(input, observer, use_prepared)
        }));
        caught_report(caught).unwrap_or_else(|why| {
            self.world = None;
            failed_report(why)
        })
    }

    fn run_inner(
        &mut self,
        input: &TrialInput,
        observer: &mut dyn FnMut(&T1CycleView),
        use_prepared: bool,
    ) -> Result<TrialReport, TrialError> {
        let world_err = |e: T1TrialError<SimError>| match e {
            T1TrialError::World(e) => TrialError::Sim(e),
            T1TrialError::Trial(e) => e,
        };
        let mut skill = t1_skill_player(input)?;
        if self.world.is_none() {
            self.world = Some(T1World::new(&self.config)?);
        }
        let key = (use_prepared && input.prepare.is_none()).then(|| PrepKey::of(input));
        let world = self.world.as_mut().expect("just built");
        let motor = &mut self.motor;
        let cached = key.and_then(|k| self.prepared.restore(k, |s| world.restore_state(s)));
        let settled = if let Some(settled) = cached {
            self.prepared_hits += 1;
            settled
        } else {
            let settled = t1_prepare(world, input, &self.fixtures, self.noise, motor, observer)
                .map_err(world_err)?;
            if let Some(k) = key {
                self.prepared.keep(k, settled, || world.save_state());
            }
            settled
        };
        t1_play_skill(world, &mut skill, &input.spec, settled, motor, observer).map_err(world_err)
    }
}

/// Steps 1-3 of the module doc on any [`T1Env`]: the beam (with noise shifted and turned),
/// the stand, the scenario's preparation (or `input.prepare`; with noise its angles
/// jittered), the wait until still. Every draw from a ChaCha8 generator seeded with
/// `input.seed`. Returns whether the robot became still.
pub fn t1_prepare<W: T1Env>(
    world: &mut W,
    input: &TrialInput,
    fixtures: &T1Fixtures,
    noise: Option<T1Noise>,
    motor: &mut [MotorCommand],
    observer: &mut dyn FnMut(&T1CycleView<W>),
) -> Result<bool, T1TrialError<W::Error>> {
    let spec = &input.spec;
    let mut rng = ChaCha8Rng::seed_from_u64(input.seed);
    let prep_b = input.prepare.or(fixtures.preparation(spec.preparation));
    let prep_b = match (prep_b, noise) {
        (Some(b), Some(n)) => Some(jittered(b, n.prepare_angle_deg, &mut rng)),
        (Some(b), None) => Some(b.clone()),
        (None, _) => None,
    };
    let mut prep = prep_b.as_ref().map(t1_player).transpose()?;
    let mut stand = t1_player(&fixtures.stand)?;
    prepare_and_settle(
        world,
        spec,
        noise,
        &mut rng,
        &mut stand,
        prep.as_mut(),
        motor,
        observer,
    )
}

/// Step 4 of the module doc on any [`T1Env`]: the skill to its end (at most the scenario's
/// run timeout), `wait_after_s` holding its last commands, the measurement in the robot's
/// frame at the skill's start.
pub fn t1_play_skill<W: T1Env>(
    world: &mut W,
    skill: &mut T1Player,
    spec: &ScenarioSpec,
    settled: bool,
    motor: &mut [MotorCommand],
    observer: &mut dyn FnMut(&T1CycleView<W>),
) -> Result<TrialReport, T1TrialError<W::Error>> {
    let prepare_s = world.perception().time_s;
    let start = world.perception().clone();
    let mut timed_out = true;
    // Cycles since the skill's start at the end of which the robot was up and stayed up.
    let mut up_since: Option<usize> = None;
    let mut n = 0usize;
    let mut track_up = |p: &T1Perception, n: &mut usize| {
        *n += 1;
        if !t1_is_up(p) {
            up_since = None;
        } else if up_since.is_none() {
            up_since = Some(*n);
        }
    };
    // The best standing quality from the skill's start (ExperimentData::standing).
    let mut peak = 0.0f64;
    for _ in 0..cycles(spec.run_timeout_s) {
        drive(world, skill, motor, Phase::Skill, observer)?;
        track_up(world.perception(), &mut n);
        peak = peak.max(t1_standing_quality(world.perception()));
        if skill.finished() {
            timed_out = false;
            break;
        }
    }
    let skill_time_s = skill.cycles() as f64 * T1_CYCLE_S;
    let (mut hold_sum, mut hold_n) = (0.0, 0usize);
    for _ in 0..cycles(spec.wait_after_s) {
        drive(world, skill, motor, Phase::WaitAfter, observer)?;
        track_up(world.perception(), &mut n);
        let q = t1_standing_quality(world.perception());
        peak = peak.max(q);
        hold_sum += q;
        hold_n += 1;
    }
    if hold_n == 0 {
        hold_sum = t1_standing_quality(world.perception());
        hold_n = 1;
    }
    let time_s = if timed_out {
        ExperimentData::TIMEOUT_S
    } else {
        skill_time_s
    };
    let mut report = t1_measure(world.perception(), &start, time_s, prepare_s, settled)?;
    if report.upright {
        report.data.up_time_s = up_since.map(|k| k as f64 * T1_CYCLE_S);
    }
    if report.failed.is_none() {
        // Half the peak (how high it got), half the hold's mean (how long it stayed).
        let m = 0.5 * peak + 0.5 * hold_sum / hold_n as f64;
        report.data.standing = m.is_finite().then_some(m.clamp(0.0, 1.0));
    }
    Ok(report)
}

/// A copy of `b` with every move's angle moved by a uniform draw in +-`deg`.
fn jittered(b: &Behavior, deg: f64, rng: &mut ChaCha8Rng) -> Behavior {
    let mut b = b.clone();
    if let BehaviorKind::Slot(s) = &mut b.kind {
        for m in s.slots.iter_mut().flat_map(|s| s.moves.iter_mut()) {
            m.angle_deg.value += rng.random_range(-1.0..=1.0) * deg;
        }
    }
    b
}

/// Steps 1-3 (module doc). Returns whether the robot became still.
#[allow(clippy::too_many_arguments)]
fn prepare_and_settle<W: T1Env>(
    world: &mut W,
    spec: &ScenarioSpec,
    noise: Option<T1Noise>,
    rng: &mut ChaCha8Rng,
    stand: &mut T1Player,
    mut prep: Option<&mut T1Player>,
    motor: &mut [MotorCommand],
    observer: &mut dyn FnMut(&T1CycleView<W>),
) -> Result<bool, T1TrialError<W::Error>> {
    let (mut x, mut y, mut yaw, mut extra_s) = (0.0, 0.0, 0.0, 0.0);
    if let Some(n) = noise {
        x = rng.random_range(-1.0..=1.0) * n.beam_xy_m;
        y = rng.random_range(-1.0..=1.0) * n.beam_xy_m;
        yaw = rng.random_range(-1.0..=1.0) * n.beam_yaw_deg;
        extra_s = rng.random_range(0.0..=1.0) * n.extra_stand_s;
    }
    world.reset_beam(x, y, yaw).map_err(T1TrialError::World)?;
    observer(&T1CycleView {
        phase: Phase::Start,
        world,
        commands: None,
    });
    for _ in 0..cycles(T1_STAND_S + extra_s) {
        drive(world, stand, motor, Phase::Prepare, observer)?;
    }
    if let Some(p) = prep.as_deref_mut() {
        for _ in 0..cycles(spec.run_timeout_s) {
            if p.finished() {
                break;
            }
            drive(world, p, motor, Phase::Prepare, observer)?;
        }
    }
    settle(
        world,
        spec,
        |w| t1_gyro_norm_deg_s(w.perception()),
        |w| {
            let p = match prep.as_deref_mut() {
                Some(p) => p,
                None => &mut *stand,
            };
            drive(w, p, motor, Phase::Settle, observer)
        },
    )
}

/// One cycle: the player's commands for the current perception, sent to the world.
fn drive<W: T1Env>(
    world: &mut W,
    player: &mut T1Player,
    motor: &mut [MotorCommand],
    phase: Phase,
    observer: &mut dyn FnMut(&T1CycleView<W>),
) -> Result<(), T1TrialError<W::Error>> {
    let cmds = player.step(&world.perception().joint_rad);
    for (j, (m, c)) in motor.iter_mut().zip(cmds).enumerate() {
        if ![c.q_rad, c.dq_rad_s, c.kp, c.kd, c.tau_nm]
            .iter()
            .all(|v| v.is_finite())
        {
            return Err(TrialError::Skill(format!(
                "non-finite command for joint {j} at t = {:.2} s: {c:?}",
                world.perception().time_s
            ))
            .into());
        }
        *m = MotorCommand {
            q_rad: c.q_rad,
            dq_rad_s: c.dq_rad_s,
            kp: c.kp,
            kd: c.kd,
            tau_nm: c.tau_nm,
        };
    }
    world.step_cycle(motor).map_err(T1TrialError::World)?;
    observer(&T1CycleView {
        phase,
        world,
        commands: Some(player.commands()),
    });
    Ok(())
}

/// The experiment data of a T1 trial in the robot's start frame (same keys and frames as
/// the Nao's, `crate` docs), or an error if a measurement is not finite.
pub fn t1_measure(
    end: &T1Perception,
    start: &T1Perception,
    time_s: f64,
    prepare_s: f64,
    settled: bool,
) -> Result<TrialReport, TrialError> {
    let upright = t1_is_up(end);
    let yaw0 = t1_yaw_deg(start.torso_quat_wxyz);
    let (xdist_m, ydist_m) = heading_frame(yaw0)(
        end.torso_pos_m[0] - start.torso_pos_m[0],
        end.torso_pos_m[1] - start.torso_pos_m[1],
    );
    let data = ExperimentData {
        time_s,
        fall: !upright,
        xdist_m,
        ydist_m,
        direction_deg: wrap_deg(t1_yaw_deg(end.torso_quat_wxyz) - yaw0),
        bdistx_m: 0.0,
        bdisty_m: 0.0,
        standing: None,
        up_time_s: None,
    };
    let check = [
        data.xdist_m,
        data.ydist_m,
        data.direction_deg,
        end.torso_pos_m[2],
        end.torso_up_z,
    ];
    let end = EndPose {
        time_s: end.time_s,
        torso_height_m: end.torso_pos_m[2],
        torso_up_z: end.torso_up_z,
        upright,
    };
    measured_report(data, end, prepare_s, settled, &check)
}
