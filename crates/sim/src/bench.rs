//! Benchmark scenarios shared by `skillopt bench sim` and the criterion bench: one robot, one
//! thread, a fixed command pattern, timed after a warm-up.

use std::time::Instant;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::model::joint_id;
use crate::world::{CYCLE_S, SimError, StartState, World, WorldConfig};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scenario {
    /// Standing in the zero pose under holding commands.
    Standing,
    /// From lying on the back, a looping get-up-like keyframe motion (legs tuck, arms push,
    /// stretch): contacts change all the time, like a get-up trial.
    GetupBack,
    /// Uniform random commands within the speed limits, new every cycle.
    Random,
}

impl Scenario {
    pub fn name(self) -> &'static str {
        match self {
            Scenario::Standing => "standing",
            Scenario::GetupBack => "getup-back",
            Scenario::Random => "random",
        }
    }
    pub fn start(self) -> StartState {
        match self {
            Scenario::GetupBack => StartState::LyingBack,
            _ => StartState::StandingZero,
        }
    }
}

/// Keyframes of the get-up-like loop: (duration s, [(joint, deg)]); joints not named go to 0.
const GETUP_KEYS: [(f64, &[(&str, f64)]); 3] = [
    (
        0.4,
        &[
            ("llj3", 90.0),
            ("rlj3", 90.0),
            ("llj4", -120.0),
            ("rlj4", -120.0),
            ("llj5", 60.0),
            ("rlj5", 60.0),
            ("laj1", -90.0),
            ("raj1", -90.0),
        ],
    ),
    (
        0.4,
        &[
            ("llj3", 40.0),
            ("rlj3", 40.0),
            ("llj4", -60.0),
            ("rlj4", -60.0),
            ("laj1", 60.0),
            ("raj1", 60.0),
            ("laj2", 30.0),
            ("raj2", -30.0),
        ],
    ),
    (0.4, &[]),
];

/// Produces the command of each cycle for a scenario.
pub struct Driver {
    scenario: Scenario,
    rng: ChaCha8Rng,
    cmd: Vec<f64>,
    targets: Vec<Vec<f64>>,
    limits: Vec<f64>,
    cycle: usize,
}

impl Driver {
    pub fn new(scenario: Scenario, world: &World) -> Driver {
        let n = world.num_joints();
        let targets = GETUP_KEYS
            .iter()
            .map(|(_, moves)| {
                let mut t = vec![0.0; n];
                for (name, deg) in moves.iter() {
                    t[joint_id(name).expect("joint name")] = *deg;
                }
                t
            })
            .collect();
        Driver {
            scenario,
            rng: ChaCha8Rng::seed_from_u64(1),
            cmd: vec![0.0; n],
            targets,
            limits: world
                .model()
                .joints()
                .iter()
                .map(|j| j.max_speed_rad_s)
                .collect(),
            cycle: 0,
        }
    }

    /// The command for this cycle given the sensed joint angles (deg).
    pub fn next(&mut self, joint_deg: &[f64]) -> &[f64] {
        match self.scenario {
            Scenario::Standing => self.cmd.iter_mut().for_each(|c| *c = 0.0),
            Scenario::Random => {
                for (c, lim) in self.cmd.iter_mut().zip(&self.limits) {
                    *c = self.rng.random_range(-*lim..*lim);
                }
            }
            Scenario::GetupBack => {
                let period: f64 = GETUP_KEYS.iter().map(|k| k.0).sum();
                let mut t = (self.cycle as f64 * CYCLE_S) % period;
                let mut key = 0;
                while t >= GETUP_KEYS[key].0 && key + 1 < GETUP_KEYS.len() {
                    t -= GETUP_KEYS[key].0;
                    key += 1;
                }
                for (j, c) in self.cmd.iter_mut().enumerate() {
                    *c = (5.0 * (self.targets[key][j] - joint_deg[j]).to_radians())
                        .clamp(-self.limits[j], self.limits[j]);
                }
            }
        }
        self.cycle += 1;
        &self.cmd
    }
}

/// Result of one timed run.
#[derive(Debug, Clone, Copy)]
pub struct BenchResult {
    pub cycles: usize,
    pub wall_s: f64,
    /// CPU time of this thread over the timed cycles (Linux schedstat), if known: on a busy
    /// machine wall time includes waiting for a core, CPU time does not.
    pub cpu_s: Option<f64>,
    pub cycles_per_s: f64,
    pub realtime_factor: f64,
}

/// Runs `warmup_cycles` untimed, then `seconds` of simulated time timed. A scenario that
/// diverges is an error. The world is reset to the scenario's start first.
pub fn run(
    world: &mut World,
    scenario: Scenario,
    warmup_cycles: usize,
    seconds: f64,
) -> Result<BenchResult, SimError> {
    run_worlds(
        std::slice::from_mut(world),
        scenario,
        warmup_cycles,
        seconds,
    )
}

/// As [`run`], for several independent worlds stepped in turn on this thread (as a worker
/// with several trials per core would): each world runs `seconds` of simulated time, and
/// `cycles` counts the cycles of all worlds, so `cycles_per_s` is the thread's total and
/// `realtime_factor` the one of each world.
pub fn run_worlds(
    worlds: &mut [World],
    scenario: Scenario,
    warmup_cycles: usize,
    seconds: f64,
) -> Result<BenchResult, SimError> {
    assert!(!worlds.is_empty(), "run_worlds: no world");
    let mut drivers = Vec::with_capacity(worlds.len());
    let mut angles = Vec::with_capacity(worlds.len());
    for world in worlds.iter_mut() {
        world.reset(scenario.start(), 1);
        drivers.push(Driver::new(scenario, world));
        angles.push(world.perception().joint_deg.clone());
    }
    let mut step_all = |worlds: &mut [World]| -> Result<(), SimError> {
        for ((world, driver), angles) in worlds.iter_mut().zip(&mut drivers).zip(&mut angles) {
            let cmd = driver.next(angles);
            angles.copy_from_slice(&world.step(cmd)?.joint_deg);
        }
        Ok(())
    };
    for _ in 0..warmup_cycles {
        step_all(worlds)?;
    }
    let rounds = (seconds / CYCLE_S).round().max(1.0) as usize;
    let c0 = thread_cpu_s();
    let t0 = Instant::now();
    for _ in 0..rounds {
        step_all(worlds)?;
    }
    let wall_s = t0.elapsed().as_secs_f64();
    let cpu_s = c0.zip(thread_cpu_s()).map(|(a, b)| b - a);
    let cycles = rounds * worlds.len();
    Ok(BenchResult {
        cycles,
        wall_s,
        cpu_s,
        cycles_per_s: cycles as f64 / wall_s,
        realtime_factor: rounds as f64 * CYCLE_S / wall_s,
    })
}

/// Mean wall time of `reset` to `start`, s (after the start state was built once).
pub fn reset_time_s(world: &mut World, start: StartState, repeats: usize) -> f64 {
    world.reset(start, 0);
    let t0 = Instant::now();
    for k in 0..repeats {
        world.reset(start, k as u64);
    }
    t0.elapsed().as_secs_f64() / repeats.max(1) as f64
}

/// CPU time this thread has run, s (`/proc/thread-self/schedstat`, first field in ns).
pub fn thread_cpu_s() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// Resident set size of this process, MB (Linux `/proc/self/status`), if known.
pub fn resident_mb() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmRSS:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

/// A default one-robot world for benchmarks.
pub fn bench_world() -> Result<World, SimError> {
    World::new(&WorldConfig::default())
}

/// The T1's bench workloads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum T1Scenario {
    /// Booster's "prepare" stand from the server's beam.
    Standing,
    /// Laid on its back, then the get-up keyframe loop ([`T1GetupDriver`]).
    GetupBack,
}

impl T1Scenario {
    pub fn name(self) -> &'static str {
        match self {
            T1Scenario::Standing => "standing",
            T1Scenario::GetupBack => "getup-back",
        }
    }
}

/// The T1 (`T1World`) holding Booster's "prepare" stand from the server's beam: `warmup_cycles`
/// untimed, then `seconds` of simulated time timed.
pub fn run_t1_standing(
    world: &mut crate::t1::T1World,
    warmup_cycles: usize,
    seconds: f64,
) -> Result<BenchResult, SimError> {
    run_t1_worlds(
        std::slice::from_mut(world),
        T1Scenario::Standing,
        warmup_cycles,
        seconds,
    )
}

/// As [`run_worlds`] for T1 worlds: each set up for `scenario`, then stepped in turn on this
/// thread, `warmup_cycles` untimed and `seconds` of simulated time each timed; `cycles` counts
/// the cycles of all worlds (`cycles_per_s` is the thread's total, `realtime_factor` each
/// world's).
pub fn run_t1_worlds(
    worlds: &mut [crate::t1::T1World],
    scenario: T1Scenario,
    warmup_cycles: usize,
    seconds: f64,
) -> Result<BenchResult, SimError> {
    assert!(!worlds.is_empty(), "run_t1_worlds: no world");
    enum Commands {
        Fixed(Vec<crate::t1::MotorCommand>),
        Getup(T1GetupDriver),
    }
    let mut drivers = Vec::with_capacity(worlds.len());
    for world in worlds.iter_mut() {
        drivers.push(match scenario {
            T1Scenario::Standing => {
                world.reset();
                Commands::Fixed(crate::t1::prepare_stand_commands())
            }
            T1Scenario::GetupBack => Commands::Getup(T1GetupDriver::start(world)?),
        });
    }
    let mut step_all = |worlds: &mut [crate::t1::T1World]| -> Result<(), SimError> {
        for (world, d) in worlds.iter_mut().zip(&mut drivers) {
            let cmds = match d {
                Commands::Fixed(c) => &c[..],
                Commands::Getup(g) => g.next_commands(),
            };
            world.step(cmds)?;
        }
        Ok(())
    };
    for _ in 0..warmup_cycles {
        step_all(worlds)?;
    }
    let rounds = (seconds / crate::t1::T1_CYCLE_S).round().max(1.0) as usize;
    let c0 = thread_cpu_s();
    let t0 = Instant::now();
    for _ in 0..rounds {
        step_all(worlds)?;
    }
    let wall_s = t0.elapsed().as_secs_f64();
    let cpu_s = c0.zip(thread_cpu_s()).map(|(a, b)| b - a);
    let cycles = rounds * worlds.len();
    Ok(BenchResult {
        cycles,
        wall_s,
        cpu_s,
        cycles_per_s: cycles as f64 / wall_s,
        realtime_factor: rounds as f64 * crate::t1::T1_CYCLE_S / wall_s,
    })
}

/// The T1's get-up-back workload: the keyframes of `behaviors/t1/getup_back.xml`'s first three
/// slots (sit up with straight legs, fold the knees with the hands behind, lift the hips), then
/// back to lying flat, in a loop: (duration s, kp, kd, [(joint, deg, kp, kd)]); a move's gains of
/// 0 take the slot's. Joints not named are held at 0 with kp 50, kd 1. As the Nao's
/// [`Scenario::GetupBack`], a get-up-like motion whose contacts (back, hands, feet, hips) change
/// all the time, for instruction counts and `bench sim`; not a get-up that succeeds.
type T1Key = (f64, f64, f64, &'static [(&'static str, f64, f64, f64)]);
const T1_GETUP_KEYS: [T1Key; 4] = [
    (
        0.475,
        350.0,
        6.0,
        &[
            ("Left_Hip_Pitch", -101.65, 0.0, 0.0),
            ("Right_Hip_Pitch", -101.65, 0.0, 0.0),
            ("Left_Knee_Pitch", 0.0, 0.0, 0.0),
            ("Right_Knee_Pitch", 0.0, 0.0, 0.0),
            ("Left_Ankle_Pitch", 0.0, 0.0, 0.0),
            ("Right_Ankle_Pitch", 0.0, 0.0, 0.0),
            ("Left_Shoulder_Pitch", -98.35, 80.0, 1.5),
            ("Right_Shoulder_Pitch", -98.35, 80.0, 1.5),
            ("Left_Shoulder_Roll", -80.0, 80.0, 1.5),
            ("Right_Shoulder_Roll", 80.0, 80.0, 1.5),
        ],
    ),
    (
        0.296,
        400.0,
        6.0,
        &[
            ("Left_Hip_Pitch", 0.0, 0.0, 0.0),
            ("Right_Hip_Pitch", 0.0, 0.0, 0.0),
            ("Left_Knee_Pitch", 134.0, 0.0, 0.0),
            ("Right_Knee_Pitch", 134.0, 0.0, 0.0),
            ("Left_Ankle_Pitch", -49.52, 0.0, 0.0),
            ("Right_Ankle_Pitch", -49.52, 0.0, 0.0),
            ("Left_Shoulder_Pitch", 69.28, 80.0, 1.5),
            ("Right_Shoulder_Pitch", 69.28, 80.0, 1.5),
            ("Left_Shoulder_Roll", -63.21, 80.0, 1.5),
            ("Right_Shoulder_Roll", 63.21, 80.0, 1.5),
        ],
    ),
    (
        0.362,
        400.0,
        6.0,
        &[
            ("Left_Hip_Pitch", 18.66, 0.0, 0.0),
            ("Right_Hip_Pitch", 18.66, 0.0, 0.0),
            ("Left_Knee_Pitch", 133.61, 0.0, 0.0),
            ("Right_Knee_Pitch", 133.61, 0.0, 0.0),
            ("Left_Ankle_Pitch", -50.0, 0.0, 0.0),
            ("Right_Ankle_Pitch", -50.0, 0.0, 0.0),
            ("Left_Shoulder_Pitch", 67.38, 80.0, 1.5),
            ("Right_Shoulder_Pitch", 67.38, 80.0, 1.5),
            ("Left_Shoulder_Roll", -63.21, 80.0, 1.5),
            ("Right_Shoulder_Roll", 63.21, 80.0, 1.5),
        ],
    ),
    (0.6, 100.0, 3.0, &[]),
];

/// Commands of the T1's get-up-back workload (the keyframes above, `T1_GETUP_KEYS`), cycle by
/// cycle.
pub struct T1GetupDriver {
    keys: Vec<Vec<crate::t1::MotorCommand>>,
    /// The loop's length, s (the keys' durations summed once).
    period_s: f64,
    cycle: usize,
}

impl T1GetupDriver {
    /// Resets `world` and lays it on its back (torso origin 0.3 m up, front facing up, every
    /// joint at 0), then holds every joint at 0 for 50 cycles (it drops and settles); the
    /// driver's commands follow.
    pub fn start(world: &mut crate::t1::T1World) -> Result<T1GetupDriver, SimError> {
        use crate::t1::MotorCommand;
        world.reset();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        world.place([0.0, 0.0, 0.3], [h, 0.0, -h, 0.0]);
        let n = world.num_joints();
        let hold = vec![MotorCommand::pd(0.0, 50.0, 1.0); n];
        for _ in 0..50 {
            world.step(&hold)?;
        }
        let keys = T1_GETUP_KEYS
            .iter()
            .map(|(_, kp, kd, moves)| {
                let mut cmds = vec![MotorCommand::pd(0.0, 50.0, 1.0); n];
                if moves.is_empty() {
                    cmds.fill(MotorCommand::pd(0.0, *kp, *kd));
                }
                for (name, deg, mkp, mkd) in moves.iter() {
                    let j = world.model().joint_index(name).expect("T1 joint name");
                    let (p, d) = if *mkp > 0.0 { (*mkp, *mkd) } else { (*kp, *kd) };
                    cmds[j] = MotorCommand::pd(deg.to_radians(), p, d);
                }
                cmds
            })
            .collect();
        Ok(T1GetupDriver {
            keys,
            period_s: T1_GETUP_KEYS.iter().map(|k| k.0).sum(),
            cycle: 0,
        })
    }

    /// The command of the next cycle.
    pub fn next_commands(&mut self) -> &[crate::t1::MotorCommand] {
        let mut t = (self.cycle as f64 * crate::t1::T1_CYCLE_S) % self.period_s;
        let mut key = 0;
        while t >= T1_GETUP_KEYS[key].0 && key + 1 < T1_GETUP_KEYS.len() {
            t -= T1_GETUP_KEYS[key].0;
            key += 1;
        }
        self.cycle += 1;
        &self.keys[key]
    }
}
