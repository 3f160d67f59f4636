//! `skillopt bench sim --scenario standing|getup-back|random --seconds S [--json]`

use skillopt_sim::bench::{self, Scenario};
use skillopt_sim::{World, WorldConfig};

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub what: BenchWhat,
}

#[derive(clap::Subcommand)]
pub enum BenchWhat {
    /// Speed of the simulator: one robot, one thread, after a warm-up.
    Sim(SimArgs),
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum ScenarioArg {
    Standing,
    GetupBack,
    Random,
}

#[derive(clap::Args)]
pub struct SimArgs {
    #[arg(long, value_enum, default_value = "standing")]
    pub scenario: ScenarioArg,
    /// Simulated seconds to time (after a 1 s warm-up).
    #[arg(long, default_value_t = 20.0)]
    pub seconds: f64,
    /// The Nao (SimSpark's rules) or the Booster T1 (RCSSServerMJ's rules; standing or
    /// getup-back).
    #[arg(long, value_enum, default_value = "nao")]
    pub robot: super::model::RobotArg,
    /// Heterogeneous robot type 0-4 (the Nao).
    #[arg(long, default_value_t = 0)]
    pub robot_type: u8,
    /// PGS iterations per sub-step (default: the world's, 32).
    #[arg(long)]
    pub pgs_iterations: Option<usize>,
    /// rapier sub-steps per 20 ms cycle (default: 1).
    #[arg(long)]
    pub substeps: Option<usize>,
    /// The Nao's physics, a variant text as `skillopt run --physics` takes it (default:
    /// `default`), e.g. `condensed_motor_contacts` (with `--pgs-iterations 8`);
    /// `--pgs-iterations` and `--substeps` apply after it.
    #[arg(long)]
    pub physics: Option<String>,
    /// Independent worlds stepped in turn on the one thread (several trials per core);
    /// `cycles_per_s` is then the thread's total over all worlds.
    #[arg(long, default_value_t = 1)]
    pub worlds: usize,
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let BenchWhat::Sim(a) = args.what;
    anyhow::ensure!(
        a.seconds > 0.0,
        "--seconds must be positive, got {}",
        a.seconds
    );
    anyhow::ensure!(a.worlds >= 1, "--worlds must be at least 1, got 0");
    if a.robot == super::model::RobotArg::T1 {
        return run_t1(&a);
    }
    let scenario = match a.scenario {
        ScenarioArg::Standing => Scenario::Standing,
        ScenarioArg::GetupBack => Scenario::GetupBack,
        ScenarioArg::Random => Scenario::Random,
    };
    let mut cfg = WorldConfig {
        robot_type: a.robot_type,
        physics: super::physics_arg(a.physics.as_deref(), skillopt_trial::physics::parse_variant)?,
        ..WorldConfig::default()
    };
    if let Some(p) = a.pgs_iterations {
        cfg.physics.pgs_iterations = p;
    }
    if let Some(s) = a.substeps {
        cfg.physics.substeps = s;
    }
    anyhow::ensure!(a.worlds >= 1, "--worlds must be at least 1, got 0");
    let mut worlds = (0..a.worlds)
        .map(|_| World::new(&cfg))
        .collect::<Result<Vec<_>, _>>()?;
    let r = bench::run_worlds(&mut worlds, scenario, 50, a.seconds)?;
    let reset_s = bench::reset_time_s(&mut worlds[0], scenario.start(), 200);
    let rss = bench::resident_mb();
    if a.json {
        let v = serde_json::json!({
            "scenario": scenario.name(),
            "robot_type": a.robot_type,
            "seconds": a.seconds,
            "worlds": a.worlds,
            "cycles": r.cycles,
            "wall_s": r.wall_s,
            "cpu_s": r.cpu_s,
            // Per world, like `realtime_factor` (with --worlds N the thread runs N worlds).
            "realtime_factor_per_cpu_s": r
                .cpu_s
                .map(|c| r.cycles as f64 / a.worlds as f64 * 0.02 / c),
            // All worlds together per CPU second of the thread: the figure per core.
            "cycles_per_cpu_s": r.cpu_s.map(|c| r.cycles as f64 / c),
            "cycles_per_s": r.cycles_per_s,
            "realtime_factor": r.realtime_factor,
            "reset_us": reset_s * 1e6,
            "reset_fraction_of_5s_trial": reset_s / (5.0 / r.realtime_factor),
            "resident_mb": rss,
            "substeps": cfg.physics.substeps,
            "pgs_iterations": cfg.physics.pgs_iterations,
            "physics": a.physics.as_deref().unwrap_or("default"),
        });
        println!("{v}");
    } else {
        println!(
            "{}: {} cycles in {:.3} s (CPU {:.3} s) = {:.0} cycles/s = {:.1}x real time; reset {:.0} us; resident {:.1} MB",
            scenario.name(),
            r.cycles,
            r.wall_s,
            r.cpu_s.unwrap_or(f64::NAN),
            r.cycles_per_s,
            r.realtime_factor,
            reset_s * 1e6,
            rss.unwrap_or(f64::NAN)
        );
    }
    Ok(())
}

/// `--robot t1`: the prepare stand or the get-up-back workload (`bench::T1GetupDriver`),
/// 4 x 5 ms steps per cycle.
fn run_t1(a: &SimArgs) -> anyhow::Result<()> {
    let scenario = match a.scenario {
        ScenarioArg::Standing => bench::T1Scenario::Standing,
        ScenarioArg::GetupBack => bench::T1Scenario::GetupBack,
        ScenarioArg::Random => anyhow::bail!("--robot t1 has --scenario standing or getup-back"),
    };
    let mut cfg = skillopt_sim::T1Config::default();
    if let Some(p) = a.pgs_iterations {
        cfg.physics.pgs_iterations = p;
    }
    if let Some(s) = a.substeps {
        cfg.physics.substeps = s;
    }
    let mut worlds = (0..a.worlds)
        .map(|_| skillopt_sim::T1World::new(&cfg))
        .collect::<Result<Vec<_>, _>>()?;
    let r = bench::run_t1_worlds(&mut worlds, scenario, 50, a.seconds)?;
    let world = &worlds[0];
    let scenario = scenario.name();
    let torso_z = world.perception().torso_pos_m[2];
    if a.json {
        let v = serde_json::json!({
            "robot": "t1",
            "scenario": scenario,
            "seconds": a.seconds,
            "worlds": a.worlds,
            "cycles": r.cycles,
            "wall_s": r.wall_s,
            "cpu_s": r.cpu_s,
            // Per world, like `realtime_factor`.
            "realtime_factor_per_cpu_s": r
                .cpu_s
                .map(|c| r.cycles as f64 / a.worlds as f64 * 0.02 / c),
            "cycles_per_s": r.cycles_per_s,
            "realtime_factor": r.realtime_factor,
            "resident_mb": bench::resident_mb(),
            "substeps": cfg.physics.substeps,
            "pgs_iterations": cfg.physics.pgs_iterations,
            "torso_z_m": torso_z,
        });
        println!("{v}");
    } else {
        println!(
            "t1 {scenario}: {} cycles in {:.3} s (CPU {:.3} s) = {:.0} cycles/s = {:.1}x real time; trunk at {:.4} m",
            r.cycles,
            r.wall_s,
            r.cpu_s.unwrap_or(f64::NAN),
            r.cycles_per_s,
            r.realtime_factor,
            torso_z
        );
    }
    Ok(())
}
