//! `skillopt fidelity [--out DIR] [--closed-loop N] [--only a,b] [--json] [physics knobs]`:
//! skillopt's Nao against the SimSpark golden traces (docs/fidelity.md). Every trace's
//! recorded commands are replayed open loop; the FC Portugal get-ups are also played closed
//! loop on N noisy seeds. Prints the tables; writes table.md, table.json and per trace a
//! PNG + SVG plot (torso height, up-z and a few joints, SimSpark vs skillopt) to `--out`.

use skillopt_fidelity::report::{self, Options};
use skillopt_sim::PhysicsSettings;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// Writes table.md, table.json and the plots here.
    #[arg(long, default_value = "fidelity-report")]
    pub out: PathBuf,
    /// The golden traces (default: the repository's tests/golden/simspark).
    #[arg(long)]
    pub dir: Option<PathBuf>,
    /// Only traces whose name starts with one of these (comma-separated).
    #[arg(long, value_delimiter = ',')]
    pub only: Option<Vec<String>>,
    /// Noisy seeds per FC Portugal get-up played closed loop (0: none). Needs FCPCodebase's
    /// slot files in $FCP_SLOT_DIR (the directory holding r1/ r2/ r3/) or
    /// /tmp/fcp-slots/behaviors/slot; without them those rows say skipped.
    #[arg(long, default_value_t = 20)]
    pub closed_loop: u64,
    /// Prints the report as JSON instead of Markdown.
    #[arg(long)]
    pub json: bool,
    /// Logs the per-joint RMS error of every trace to stderr.
    #[arg(long)]
    pub per_joint: bool,
    /// Writes each replay as JSON into this directory.
    #[arg(long)]
    pub dump: Option<PathBuf>,
    #[command(flatten)]
    pub physics: PhysicsArgs,
}

/// Physics knobs to measure other choices against the traces (default: skillopt's physics).
#[derive(clap::Args)]
pub struct PhysicsArgs {
    /// The physics the knobs below start from, a variant text as `skillopt run --physics`
    /// takes it (default: `default`, skillopt's SimSpark-like physics; `rapier` for rapier's
    /// own settings, skillopt's default up to session 11).
    #[arg(long)]
    pub physics: Option<String>,
    /// Rotor inertia added to every hinge, kg m^2.
    #[arg(long)]
    pub armature: Option<f32>,
    /// Velocity-motor gain.
    #[arg(long)]
    pub gain: Option<f32>,
    /// Coulomb friction coefficient (`inf`: no Coulomb limit).
    #[arg(long)]
    pub friction: Option<f32>,
    /// Force-dependent slip of multibody contacts, m/s per N (ODE's; SimSpark's is 5e-3).
    #[arg(long)]
    pub slip: Option<f32>,
    /// rapier stabilization iterations per sub-step (where its contact friction is solved).
    #[arg(long)]
    pub stab_iters: Option<usize>,
    /// Contact friction solved in every PGS iteration, not only the stabilization ones.
    #[arg(long)]
    pub friction_every_iteration: Option<bool>,
    /// SimSpark's contacts emulated: slip 5e-3 m/s per N, infinite friction, friction in
    /// every iteration (applied before the other knobs).
    #[arg(long)]
    pub simspark_slip: bool,
    /// Hinge motors solved exactly (one boxed LCP per robot, vendored rapier change 12), not
    /// by PGS.
    #[arg(long)]
    pub exact_motors: Option<bool>,
    /// SimSpark's joint stops emulated: ODE's soft stop (stop ERP 0.8, CFM 1e-8, bounce 1)
    /// and motor-at-stop rule (fudge factor 1e-5), commands taken strictly inside the range
    /// (vendored rapier change 11; applied before the other knobs).
    #[arg(long)]
    pub ode_stops: bool,
    /// SimSpark's per-body drag (0.01 N per m/s and N m per rad/s on every body's own
    /// velocity) instead of the root and hinge damping (applied before the other knobs).
    #[arg(long)]
    pub simspark_drag: bool,
    /// ODE's joint give at this ERP (SimSpark's world ERP: 0.2): each joint's centripetal
    /// parting, corrected by that fraction per step, carried as state and let into the
    /// contacts (applied before the other knobs).
    #[arg(long)]
    pub ode_joint_erp: Option<f32>,
    /// ODE's stop ERP (implies --ode-stops).
    #[arg(long)]
    pub stop_erp: Option<f32>,
    /// ODE's stop CFM (implies --ode-stops).
    #[arg(long)]
    pub stop_cfm: Option<f32>,
    /// ODE's stop bounce, 0..1 (implies --ode-stops).
    #[arg(long)]
    pub stop_bounce: Option<f32>,
    /// ODE's fudge factor of a motor driven away from its stop, 0..1 (implies --ode-stops).
    #[arg(long)]
    pub stop_fudge: Option<f32>,
    /// rapier sub-steps per 20 ms cycle.
    #[arg(long)]
    pub substeps: Option<usize>,
    /// PGS iterations per sub-step.
    #[arg(long)]
    pub pgs: Option<usize>,
    /// Contact natural frequency, Hz.
    #[arg(long)]
    pub contact_hz: Option<f32>,
    /// Contact damping ratio.
    #[arg(long)]
    pub contact_zeta: Option<f32>,
    /// Damping per hinge, N m s.
    #[arg(long)]
    pub joint_damping: Option<f32>,
    /// Damping of the floating root.
    #[arg(long)]
    pub root_damping: Option<f32>,
    /// Contact prediction distance, m (rapier's default 0.02; ODE makes contacts only on
    /// overlap, ~0).
    #[arg(long)]
    pub prediction_m: Option<f32>,
    /// rapier's contact recycling (on by default: a pair with a contact keeps its points
    /// until it has moved 5 cm; ODE recomputes them every step).
    #[arg(long)]
    pub contact_recycling: Option<bool>,
    /// rapier's speculative contacts beyond the prediction distance (on by default; ODE's
    /// contacts start on overlap).
    #[arg(long)]
    pub speculative_contacts: Option<bool>,
    /// The contact rows condensed against the exact motor block (vendored rapier patch 32:
    /// PGS on the contacts sees the robot as its motors hold it; needs exact motors and one
    /// sub-step).
    #[arg(long)]
    pub condensed_motor_contacts: Option<bool>,
    /// ODE's soft contact for the robot's contacts (vendored rapier patch 33), SimSpark's
    /// robot-ground ERP 0.4 / CFM 1e-4 unless --ode-contact-erp / --ode-contact-cfm say
    /// otherwise.
    #[arg(long)]
    pub ode_contacts: bool,
    #[arg(long)]
    pub ode_contact_erp: Option<f32>,
    #[arg(long)]
    pub ode_contact_cfm: Option<f32>,
}

impl PhysicsArgs {
    fn settings(&self) -> anyhow::Result<PhysicsSettings> {
        let mut ps = super::physics_arg(
            self.physics.as_deref(),
            skillopt_trial::physics::parse_variant,
        )?;
        if self.simspark_slip {
            ps = ps.with_simspark_slip();
        }
        if self.simspark_drag {
            ps = ps.with_simspark_drag();
        }
        if self.ode_contacts || self.ode_contact_erp.is_some() || self.ode_contact_cfm.is_some() {
            let [erp, cfm] = skillopt_sim::SIMSPARK_CONTACT_ERP_CFM;
            ps.ode_contacts = Some([
                self.ode_contact_erp.unwrap_or(erp),
                self.ode_contact_cfm.unwrap_or(cfm),
            ]);
        }
        if let Some(erp) = self.ode_joint_erp {
            ps.ode_joint_erp = erp;
        }
        let stop_knob =
            self.stop_erp.is_some() || self.stop_cfm.is_some() || self.stop_bounce.is_some();
        if self.ode_stops || stop_knob || self.stop_fudge.is_some() {
            ps = ps.with_ode_stops();
            let stops = ps.ode_stops.as_mut().expect("set just above");
            macro_rules! stop {
                ($($arg:ident => $field:ident),*) => {
                    $(if let Some(v) = self.$arg { stops.$field = v; })*
                };
            }
            stop!(stop_erp => stop_erp, stop_cfm => stop_cfm, stop_bounce => bounce,
                  stop_fudge => fudge_factor);
        }
        macro_rules! set {
            ($($arg:ident => $field:ident),*) => {
                $(if let Some(v) = self.$arg { ps.$field = v; })*
            };
        }
        set!(armature => joint_armature, gain => motor_gain, friction => friction,
             substeps => substeps, pgs => pgs_iterations, contact_hz => contact_hz,
             contact_zeta => contact_damping_ratio, joint_damping => joint_damping,
             root_damping => root_damping, slip => contact_slip_m_s_per_n,
             stab_iters => stabilization_iterations,
             friction_every_iteration => friction_every_iteration,
             exact_motors => exact_motors, prediction_m => prediction_distance_m,
             contact_recycling => contact_recycling,
             speculative_contacts => speculative_contacts,
             condensed_motor_contacts => condensed_motor_contacts);
        Ok(ps)
    }
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let opts = Options {
        dir: args.dir.unwrap_or_else(skillopt_fidelity::golden_dir),
        only: args.only,
        physics: args.physics.settings()?,
        closed_loop_seeds: args.closed_loop,
        out: Some(args.out.clone()),
        dump: args.dump,
        per_joint: args.per_joint,
    };
    let r = report::run(&opts, &mut std::io::stderr())?;
    if args.json {
        println!("{}", serde_json::to_string(&r)?);
    } else {
        print!("{}", r.markdown());
        eprintln!("wrote {}", args.out.display());
    }
    Ok(())
}
