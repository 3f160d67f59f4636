//! The simulated world: ground, optional ball, Nao robot(s) as rapier multibodies, stepped in
//! SimSpark's 20 ms cycle. See the crate docs for frames and semantics.

use std::panic::{AssertUnwindSafe, catch_unwind};

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rapier3d::prelude::*;

use crate::model::{Geometry, ModelError, RobotModel};

/// One simulation cycle (SimSpark's `mSimStep`), s.
pub const CYCLE_S: f64 = 0.02;
/// Gravity, m/s^2 (`spark.rb`).
pub const GRAVITY_M_S2: f64 = 9.81;
/// SimSpark's beam height of the torso centre (`AgentRadius`), m.
pub const BEAM_HEIGHT_M: f64 = 0.4;
pub const BALL_RADIUS_M: f64 = 0.042;
pub const BALL_MASS_KG: f64 = 0.026;
/// A joint this close to a stop (rad) is "at" it for SimSpark's stop rule.
pub const STOP_EPS_RAD: f64 = 1e-5;

#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error("the physics diverged at t = {time_s:.2} s: {what}")]
    Diverged { time_s: f64, what: String },
    #[error("rapier panicked at t = {time_s:.2} s: {message}")]
    Panic { time_s: f64, message: String },
    #[error("expected {expected} joint commands, got {got}")]
    CommandCount { expected: usize, got: usize },
}

/// Seeded noise. Every field is the half-width of a uniform distribution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NoiseConfig {
    /// SimSpark's `BeamNoiseXY`, m.
    pub beam_xy_m: f64,
    /// SimSpark's `BeamNoiseAngle`, deg.
    pub beam_yaw_deg: f64,
    /// Added to every joint angle of the start state at reset, deg.
    pub initial_joint_deg: f64,
    /// Added to every sensed joint angle each cycle, deg (SimSpark prints 2 decimals).
    pub joint_sensing_deg: f64,
}

impl Default for NoiseConfig {
    fn default() -> Self {
        NoiseConfig {
            beam_xy_m: 0.05,
            beam_yaw_deg: 10.0,
            initial_joint_deg: 0.5,
            joint_sensing_deg: 0.05,
        }
    }
}

/// Solver and contact settings (defaults: the measured settings of rapier-notes.md).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicsSettings {
    /// rapier sub-steps per 20 ms cycle (`num_solver_iterations`).
    pub substeps: usize,
    /// PGS iterations per sub-step.
    pub pgs_iterations: usize,
    /// Coulomb friction of every robot collider (and of the ground and the ball while finite:
    /// [`PhysicsSettings::finite_friction`]), combined with `Max`; may be infinite.
    pub friction: f32,
    /// Velocity-motor gain (AccelerationBased "damping"): the motor row's softness is
    /// 1 / (dt * gain), so 1e6 is a hard velocity constraint like ODE's (1e4 let a held joint
    /// creep measurably under gravity).
    pub motor_gain: f32,
    /// Damping on each hinge DoF, N m per rad/s (SimSpark has per-body drag 0.01 instead).
    pub joint_damping: f32,
    /// Damping on the free root, per DoF (23 bodies x SimSpark's 0.01 drag).
    pub root_damping: f32,
    /// Rotor inertia added to each hinge DoF, kg m^2 (SimSpark has none; see the README).
    pub joint_armature: f32,
    /// Robot-ground contact softness (rapier's `static_contact_softness`): natural
    /// frequency, Hz, and damping ratio. SimSpark's foot contact is ERP 0.4 / CFM 1e-4 at
    /// 20 ms, i.e. k = 2e5 N/m and c = 6e3 N s/m per contact point.
    pub contact_hz: f32,
    pub contact_damping_ratio: f32,
    /// Solve contact friction in every PGS iteration (rapier's `friction_in_bias_pass`), not
    /// only in the one unbiased iteration per sub-step that rapier's default gives it.
    pub friction_every_iteration: bool,
    /// rapier's unbiased PGS iterations per sub-step (`num_internal_stabilization_iterations`,
    /// rapier's default 1): the only iterations that solve friction unless
    /// `friction_every_iteration`.
    pub stabilization_iterations: usize,
    /// ODE's force-dependent slip on every contact of a robot part (vendored rapier's
    /// `contact_slip`, VENDORED.md change 10), m/s of sliding per N of friction force; 0 = off.
    /// SimSpark's Nao: 5e-3 with friction mu = infinity (contactjointhandler.rsg).
    pub contact_slip_m_s_per_n: f32,
    /// Solve the hinge velocity motors of each robot exactly, as one boxed LCP with the
    /// multibody's inverse mass matrix (as ODE's `dWorldStep` does), contacts and limits still
    /// by PGS (vendored rapier's `exact_motors`, VENDORED.md change 12). On in the default
    /// ([`PhysicsSettings::with_simspark`]), off in [`PhysicsSettings::rapier`].
    pub exact_motors: bool,
    /// ODE's soft joint stops and motor-at-stop rule (vendored rapier's `ode_joint_stops`,
    /// VENDORED.md change 11) instead of rapier's hard stops; `None` = rapier's (the default).
    /// SimSpark's hinges: [`SIMSPARK_JOINT_STOPS`]. With it on, a command is taken exactly as
    /// SimSpark's hinge effector takes it: only while the angle is strictly inside the range.
    pub ode_stops: Option<OdeJointStops>,
    /// rapier's contact prediction distance, m (`normalized_prediction_distance`; the default
    /// 0.001, rapier's own 0.02 in [`PhysicsSettings::rapier`]): contacts are made this far
    /// before the shapes touch, so a landing foot
    /// is caught within the step it reaches the ground. ODE (SimSpark) makes a contact only
    /// once the shapes overlap at a step's start, so its feet land a step later and deeper.
    pub prediction_distance_m: f32,
    /// SimSpark's `DragController` on every robot body (rcssserver3d's
    /// `dragcontroller.rsg`: linear 0.01 N per m/s, angular 0.01 N m per rad/s), applied as
    /// it is there: each cycle, before the step, a force `-c v` at the body's centre and a
    /// torque `-c w` from the body's own (absolute) velocity. 0 = off, and then
    /// `root_damping` / `joint_damping` stand in for it.
    pub body_drag: f32,
    /// ODE's joint give emulated at this ERP (SimSpark's world ERP is 0.2; 0 = off, the
    /// default). ODE keeps each body in maximal coordinates, integrates its position linearly
    /// and its rotation by a finite turn, so a joint's two anchor points part by the
    /// centripetal term `h^2/2 (w_c x (w_c x r_c) - w_p x (w_p x r_p))` every step, of which
    /// the next step corrects this fraction (the correction is a velocity of the body away
    /// from where it parted to): a fast-turning chain stretches by millimetres (SimSpark's
    /// feet sit 7-9 mm below where its joint angles put them while FCP's back get-up rises,
    /// predicted by this model: `examples/give.rs`). skillopt's multibody joints are exact,
    /// so the world carries each joint's parting as state and lets it reach the contacts: a
    /// body parted by `e` towards the other shape is `(1 - ERP) e.n` closer to it in the
    /// solver (its place `e.n` closer, its correction velocity `ERP e.n / h` away), through a
    /// contact hook. Contacts are then made `GIVE_REACH_M` further out and kept only within
    /// `prediction_distance_m` of the shifted separation.
    pub ode_joint_erp: f32,
    /// rapier's contact recycling (its default, on): a collider pair with a contact whose
    /// relative pose moved less than 5 cm since its last full narrow-phase update keeps its
    /// contact points instead of recomputing them (stale features and distances up to that
    /// drift; pairs with contact hooks are never recycled). ODE computes every step's contacts
    /// afresh; off is SimSpark's way (docs/fidelity.md, session 11).
    pub contact_recycling: bool,
    /// rapier's speculative contacts (rapier's way, on; off in the default): a contact point beyond the
    /// prediction distance is still solved when the bodies' relative velocity would bring it
    /// within it during the step, so a body arriving fast is stopped at the surface. ODE makes
    /// contacts only on overlap and lets an arriving body sink in, then pushes it out: off is
    /// SimSpark's way (vendored rapier patch 29; docs/fidelity.md, session 11).
    pub speculative_contacts: bool,
    /// With [`PhysicsSettings::exact_motors`] and one sub-step: the contact rows condensed
    /// against the motor block (vendored rapier patch 32), so that PGS on the contacts sees
    /// the robot as its motors hold it and converges in the passes rapier's block
    /// Gauss-Seidel leaves unconverged (a standing Nao rocks at 32). Off in the default.
    pub condensed_motor_contacts: bool,
    /// ODE's soft contact `[ERP, CFM]` for the robot's contacts (vendored rapier patch 33;
    /// SimSpark's robot-ground pair: [`SIMSPARK_CONTACT_ERP_CFM`]) instead of rapier's
    /// mass-normalized one (`contact_hz`, `contact_damping_ratio`). Off (`None`) in the default.
    pub ode_contacts: Option<[f32; 2]>,
    /// ODE's contact surface layer, m (vendored rapier patch 34; SimSpark's spark.rb sets
    /// [`SIMSPARK_CONTACT_SURFACE_LAYER_M`]): the robot's contacts leave a penetration up to
    /// this depth uncorrected, so a resting robot sinks this far in. 0 in the default.
    pub contact_surface_layer_m: f32,
}

/// SimSpark's contact surface layer (`world.setContactSurfaceLayer(0.001)` in spark.rb;
/// nao-model.md 3.2).
pub const SIMSPARK_CONTACT_SURFACE_LAYER_M: f32 = 0.001;

/// SimSpark's world ERP: not set in spark.rb, so ODE's default (nao-model.md 3.2).
pub const SIMSPARK_WORLD_ERP: f32 = 0.2;

/// How much further out contacts are made with the joint give on
/// ([`PhysicsSettings::ode_joint_erp`]): the largest parting met (about 1 cm in FCP's get-ups).
pub const GIVE_REACH_M: f32 = 0.015;

/// SimSpark's hinge stops (rcssserver3d `rsg/agent/nao/hingejoint.rsg`): stop ERP 0.8, stop
/// CFM 1e-8, bounce 1, fudge factor 1e-5, played by ODE 0.16 (the system `libode`) with one
/// `dWorldStep` of 20 ms per cycle.
pub const SIMSPARK_JOINT_STOPS: OdeJointStops = OdeJointStops {
    stop_erp: 0.8,
    stop_cfm: 1e-8,
    bounce: 1.0,
    fudge_factor: 1e-5,
};

/// skillopt's Nao physics: [`PhysicsSettings::rapier`] made SimSpark-like
/// ([`PhysicsSettings::with_simspark`]), the setting that matched the real SimSpark best on
/// every measure taken (docs/fidelity.md, "The default made SimSpark's (session 12)").
impl Default for PhysicsSettings {
    fn default() -> Self {
        PhysicsSettings::rapier().with_simspark()
    }
}

/// SimSpark's robot-ground contact `[soft ERP, soft CFM]` (../shared/reference/nao-model.md
/// section 3.4: the robot parts' 0.6 / 1e-4 and the field's 0.2 averaged; the field's CFM mode
/// is never enabled).
pub const SIMSPARK_CONTACT_ERP_CFM: [f32; 2] = [0.4, 1e-4];

impl PhysicsSettings {
    /// rapier's own way, skillopt's default up to session 11 (kept to compare against, variant
    /// term `rapier`): one sub-step of 32 PGS iterations, Coulomb friction 1, hinge and root
    /// damping for SimSpark's drag, armature 0.005 kg m^2, rapier's contact softness,
    /// prediction distance and speculative contacts, motors solved by PGS.
    pub fn rapier() -> Self {
        PhysicsSettings {
            substeps: 1,
            pgs_iterations: 32,
            friction: 1.0,
            motor_gain: 1e6,
            joint_damping: 0.01,
            root_damping: 0.23,
            joint_armature: 0.005,
            // rapier's defaults for contacts with a fixed body.
            contact_hz: 60.0,
            contact_damping_ratio: 10.0,
            friction_every_iteration: false,
            stabilization_iterations: 1,
            contact_slip_m_s_per_n: 0.0,
            exact_motors: false,
            ode_stops: None,
            prediction_distance_m: 0.02,
            body_drag: 0.0,
            ode_joint_erp: 0.0,
            contact_recycling: true,
            speculative_contacts: true,
            condensed_motor_contacts: false,
            ode_contacts: None,
            contact_surface_layer_m: 0.0,
        }
    }

    /// SimSpark's ways where they were measured to matter (docs/fidelity.md, sessions 4-12):
    /// ODE's force-dependent slip with mu = infinity ([`PhysicsSettings::with_simspark_slip`]),
    /// the per-body drag ([`PhysicsSettings::with_simspark_drag`]), contacts made within 1 mm
    /// only and never speculatively (ODE makes them on overlap; patch 29), the motors solved
    /// exactly as ODE's `dWorldStep` does, and armature 0.0005 kg m^2 (SimSpark's hinges have
    /// none; rapier's multibody needs a little to stay stable at 20 ms, and 0.0005 is where
    /// the one-step rows and the closed-loop get-ups came closest to SimSpark's).
    pub fn with_simspark(self) -> Self {
        PhysicsSettings {
            prediction_distance_m: 0.001,
            exact_motors: true,
            joint_armature: 0.0005,
            speculative_contacts: false,
            ..self.with_simspark_slip().with_simspark_drag()
        }
    }

    /// SimSpark's contact friction emulated (VENDORED.md change 10, docs/fidelity.md): ODE's
    /// force-dependent slip 5e-3 m/s per N with mu = infinity (rcssserver3d's
    /// `contactjointhandler.rsg`; the field's own handler asks for 0.1 but passes two values
    /// to a one-value setter, so the default 5e-3 stays), friction solved in every PGS
    /// iteration so that it converges. Part of [`PhysicsSettings::with_simspark`] (alone, on
    /// [`PhysicsSettings::rapier`], it reproduced SimSpark's fall to the front but felled
    /// FCP's front get-ups: docs/fidelity.md).
    pub fn with_simspark_slip(self) -> Self {
        PhysicsSettings {
            friction: f32::INFINITY,
            contact_slip_m_s_per_n: 5e-3,
            friction_every_iteration: true,
            ..self
        }
    }

    /// SimSpark's joint stops emulated (VENDORED.md change 11, docs/fidelity.md "Soft
    /// stops"): ODE's soft stop row with [`SIMSPARK_JOINT_STOPS`] (a joint can pass its stop
    /// within a cycle and is pushed back, bouncing, from the next), a motor at a stop driven
    /// away from it applies 1e-5 of its force, and commands are taken only strictly inside
    /// the range (hingeeffector.cpp), without the stop tolerance rapier's hard stop needs.
    pub fn with_ode_stops(self) -> Self {
        PhysicsSettings {
            ode_stops: Some(SIMSPARK_JOINT_STOPS),
            ..self
        }
    }

    /// SimSpark's per-body drag ([`PhysicsSettings::body_drag`] 0.01) in place of the root
    /// and hinge damping that stood in for it. Those act on generalized velocities: the
    /// root's 0.23 (23 bodies x 0.01) is right only while the whole robot turns as one, and
    /// decelerated a sitting-up torso whose legs and arms barely turn by about 1.3 N m more
    /// than SimSpark's drag does (docs/fidelity.md, "The drag").
    pub fn with_simspark_drag(self) -> Self {
        PhysicsSettings {
            body_drag: 0.01,
            root_damping: 0.0,
            joint_damping: 0.0,
            ..self
        }
    }

    /// ODE's joint give at SimSpark's world ERP ([`PhysicsSettings::ode_joint_erp`]).
    pub fn with_ode_joint_give(self) -> Self {
        PhysicsSettings {
            ode_joint_erp: SIMSPARK_WORLD_ERP,
            ..self
        }
    }

    /// The friction of the ground and the ball: `friction`, or 1 when that is infinite. A
    /// robot part's contact takes the larger of the two (`Max`), so an infinite `friction`
    /// (ODE's mu = dInfinity) reaches every robot contact, which rapier solves as multibody
    /// contacts (safe with an infinite coefficient), and never the ball-ground contact, whose
    /// rigid-body solver would turn `inf * 0` into NaN.
    pub fn finite_friction(&self) -> f32 {
        if self.friction.is_finite() {
            self.friction
        } else {
            1.0
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct WorldConfig {
    /// Heterogeneous type 0-4.
    pub robot_type: u8,
    /// Number of robots (robot i starts at y = -i m).
    pub robots: usize,
    pub ball: bool,
    /// `None` = no noise (default).
    pub noise: Option<NoiseConfig>,
    /// SimSpark's one-cycle action delay (nao-model.md 3.1): the command given to `step` k is
    /// applied in step k+1.
    pub action_delay: bool,
    pub physics: PhysicsSettings,
}

impl Default for WorldConfig {
    fn default() -> Self {
        WorldConfig {
            robot_type: 0,
            robots: 1,
            ball: false,
            noise: None,
            action_delay: true,
            physics: PhysicsSettings::default(),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum StartState {
    /// All joints 0, standing.
    StandingZero,
    /// FC Portugal's ZeroWalk crouch: hip pitch 28.44, knee -46.33, ankle pitch 31, shoulder
    /// pitch -90 deg.
    StandingZeroWalk,
    /// On the back, face up, arms along the body (shoulder pitch -90).
    LyingBack,
    /// On the front, face down, arms along the body.
    LyingFront,
}

impl StartState {
    pub const ALL: [StartState; 4] = [
        StartState::StandingZero,
        StartState::StandingZeroWalk,
        StartState::LyingBack,
        StartState::LyingFront,
    ];
    fn index(self) -> usize {
        self as usize
    }
}

/// Force resistance perceptor of one foot (or toe): sum of the contact forces on it and their
/// force-weighted centre, both in the foot body's frame (SimSpark's FRP).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FootForce {
    pub force_n: [f64; 3],
    pub centre_m: [f64; 3],
}

/// What the robot senses after a cycle, plus ground truth.
#[derive(Debug, Clone, PartialEq)]
pub struct Perception {
    pub time_s: f64,
    /// Joint angles by skill id, deg (with sensing noise if on).
    pub joint_deg: Vec<f64>,
    /// Torso angular velocity in the torso frame, deg/s.
    pub gyro_deg_s: [f64; 3],
    /// (v_now - v_prev)/dt - g in the torso frame, m/s^2 (standing: about (0, 0, +9.81)).
    pub accel_m_s2: [f64; 3],
    /// Left, right foot. `None` while the foot touches nothing.
    pub foot_force: [Option<FootForce>; 2],
    /// Left, right toe (type 4 only).
    pub toe_force: [Option<FootForce>; 2],
    /// Torso centre, world, m.
    pub torso_pos_m: [f64; 3],
    /// Torso orientation (torso frame -> world), quaternion x, y, z, w.
    pub torso_quat: [f64; 4],
    /// World z of the torso's up axis: 1 upright, 0 lying.
    pub torso_up_z: f64,
    /// Heading of the robot's forward axis in the world, deg (0 = facing +x).
    pub torso_yaw_deg: f64,
    pub ball_pos_m: Option<[f64; 3]>,
}

impl Perception {
    fn new(n: usize) -> Self {
        Perception {
            time_s: 0.0,
            joint_deg: vec![0.0; n],
            gyro_deg_s: [0.0; 3],
            accel_m_s2: [0.0; 3],
            foot_force: [None; 2],
            toe_force: [None; 2],
            torso_pos_m: [0.0; 3],
            torso_quat: [0.0, 0.0, 0.0, 1.0],
            torso_up_z: 1.0,
            torso_yaw_deg: 0.0,
            ball_pos_m: None,
        }
    }
}

/// The rapier state that a snapshot holds.
#[derive(Clone)]
struct Physics {
    islands: IslandManager,
    broad_phase: BroadPhaseBvh,
    narrow_phase: NarrowPhase,
    bodies: RigidBodySet,
    colliders: ColliderSet,
    impulse_joints: ImpulseJointSet,
    multibody_joints: MultibodyJointSet,
    soft_bodies: SoftBodySet,
}

/// Handles of one robot (the same in every snapshot: they are indices).
#[derive(Clone)]
struct RobotHandles {
    bodies: Vec<RigidBodyHandle>,
    torso: RigidBodyHandle,
    multibody: MultibodyIndex,
    /// Multibody link id per skill id.
    links: Vec<usize>,
    /// Left/right foot and toe colliders.
    feet: [ColliderHandle; 2],
    toes: Option<[ColliderHandle; 2]>,
    foot_bodies: [RigidBodyHandle; 2],
    toe_bodies: Option<[RigidBodyHandle; 2]>,
    /// Per model body: its multibody link id.
    body_links: Vec<usize>,
    /// Per model body: the joints from the torso down to it (model order).
    chains: Vec<Vec<usize>>,
    /// Per model body: its collider, if any.
    body_colliders: Vec<Option<ColliderHandle>>,
}

/// Per-robot control state (part of a snapshot).
#[derive(Clone)]
struct RobotControl {
    /// The velocity each motor is currently driven at (SimSpark's persisting dParamVel), rad/s.
    motor_vel: Vec<f64>,
    /// The command received last cycle, applied this cycle when the action delay is on.
    pending: Vec<f64>,
    prev_torso_vel: [f64; 3],
    /// Per joint (model order): how far its child's anchor point has parted from its
    /// parent's, world axes, m ([`PhysicsSettings::ode_joint_erp`]; zero when off).
    joint_give_m: Vec<Vector>,
    /// Per model body: the partings of the joints from the torso down to it, summed.
    body_give_m: Vec<Vector>,
    /// Per model body: its angular velocity this step (the give's scratch, kept to not
    /// allocate per step).
    body_omega: Vec<Vector>,
}

#[derive(Clone)]
struct Snapshot {
    phys: Physics,
    control: Vec<RobotControl>,
}

/// A robot's kinematic state in world axes ([`World::set_state`]): what SimSpark's monitor
/// and perceptors give of a cycle, plus the velocities recovered from two of them.
#[derive(Debug, Clone, PartialEq)]
pub struct KinematicState {
    /// Torso centre, m.
    pub torso_pos_m: [f64; 3],
    /// Torso orientation (torso frame x right, y forward, z up, to world), w first.
    pub torso_quat_wxyz: [f64; 4],
    pub torso_linvel_m_s: [f64; 3],
    /// Torso angular velocity, world axes.
    pub torso_angvel_rad_s: [f64; 3],
    /// Per joint (skill id order).
    pub joint_rad: Vec<f64>,
    pub joint_rad_s: Vec<f64>,
    /// The velocity each motor holds (SimSpark: the last command the joint took).
    pub motor_rad_s: Vec<f64>,
}

/// A saved world state ([`World::save_state`]); opaque.
#[derive(Clone)]
pub struct WorldState {
    phys: Physics,
    control: Vec<RobotControl>,
    perceptions: Vec<Perception>,
    rng: ChaCha8Rng,
    time_s: f64,
    diverged: bool,
    gravity_on: bool,
}

pub struct World {
    cfg: WorldConfig,
    model: RobotModel,
    params: IntegrationParameters,
    pipeline: PhysicsPipeline,
    ccd: CCDSolver,
    phys: Physics,
    handles: Vec<RobotHandles>,
    control: Vec<RobotControl>,
    perceptions: Vec<Perception>,
    ball: Option<RigidBodyHandle>,
    /// The world as built (all robots in the zero pose in the air).
    fresh: Snapshot,
    starts: [Option<Snapshot>; 4],
    rng: ChaCha8Rng,
    time_s: f64,
    /// Set after an error; cleared by `reset`.
    diverged: bool,
    gravity_on: bool,
    /// Scratch buffers (no allocation in `step`).
    applied: Vec<f64>,
    hold: Vec<f64>,
}

fn v3(a: [f64; 3]) -> Vector {
    Vector::new(a[0] as f32, a[1] as f32, a[2] as f32)
}

fn to_f64(v: Vector) -> [f64; 3] {
    [v.x as f64, v.y as f64, v.z as f64]
}

/// A foot's collision box in the world ([`World::foot_boxes_of`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FootBox {
    pub center_m: [f64; 3],
    pub quat_wxyz: [f64; 4],
    pub half_extents_m: [f64; 3],
}

/// Moves the colliders of `bodies` to where those bodies now are. rapier moves a collider
/// with its body only inside a step (after the solve), so after a teleport (a beam, a
/// placement, `set_state`, new joint angles) the next step's collision detection would see
/// the colliders at the old pose; their relative poses being unchanged there, rapier's contact
/// recycling then reuses the old contacts with their world-space anchors, metres from the
/// bodies. Found when a beam after a step yawed the Nao by 13 deg in its first cycle
/// (`skillopt serve`; `tests/teleport.rs`).
pub(crate) fn sync_colliders(
    bodies: &RigidBodySet,
    colliders: &mut ColliderSet,
    handles: &[RigidBodyHandle],
) {
    for hb in handles {
        let rb = &bodies[*hb];
        let pose = *rb.position();
        for c in rb.colliders() {
            let col = &mut colliders[*c];
            let rel = col.position_wrt_parent().copied().unwrap_or(Pose::IDENTITY);
            col.set_position(pose * rel);
        }
    }
}

/// World rotation of the torso for a heading (robot forward along world +x at 0), SimSpark's
/// Rz(rot - 90 deg).
fn heading_rotation(yaw_deg: f64) -> Rotation {
    Rotation::from_rotation_z(((yaw_deg - 90.0) as f32).to_radians())
}

/// Heading of a torso orientation, deg: the forward axis's direction, or (when it points
/// up/down, lying) the right axis's direction + 90.
fn heading_deg(rot: &Rotation) -> f64 {
    let fwd = *rot * Vector::Y;
    let right = *rot * Vector::X;
    let (hf, hr) = (fwd.x.hypot(fwd.y), right.x.hypot(right.y));
    let deg = if hf >= hr {
        (fwd.y as f64).atan2(fwd.x as f64).to_degrees()
    } else {
        (right.y as f64).atan2(right.x as f64).to_degrees() + 90.0
    };
    wrap_deg(deg)
}

fn wrap_deg(mut d: f64) -> f64 {
    while d > 180.0 {
        d -= 360.0;
    }
    while d <= -180.0 {
        d += 360.0;
    }
    d
}

impl World {
    pub fn new(cfg: &WorldConfig) -> Result<World, SimError> {
        let model = RobotModel::nao(cfg.robot_type)?;
        let n = model.joints().len();
        let mut phys = Physics {
            islands: IslandManager::new(),
            broad_phase: BroadPhaseBvh::new(),
            narrow_phase: NarrowPhase::new(),
            bodies: RigidBodySet::new(),
            colliders: ColliderSet::new(),
            impulse_joints: ImpulseJointSet::new(),
            multibody_joints: MultibodyJointSet::new(),
            soft_bodies: SoftBodySet::new(),
        };
        let ps = cfg.physics;
        // Ground: SimSpark's plane z = 0, as a thick box (robust against deep penetration).
        let ground = phys
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(Vector::new(0.0, 0.0, -0.5)));
        let ground_col = ColliderBuilder::cuboid(50.0, 50.0, 0.5)
            .friction(ps.finite_friction())
            .friction_combine_rule(CoefficientCombineRule::Max);
        phys.colliders
            .insert_with_parent(ground_col, ground, &mut phys.bodies);

        let mut handles = Vec::with_capacity(cfg.robots.max(1));
        for r in 0..cfg.robots.max(1) {
            handles.push(build_robot(
                &mut phys,
                &model,
                &ps,
                [0.0, -(r as f64), 1.0],
            )?);
        }
        let ball = cfg.ball.then(|| {
            // ball.rsg: drag 0.01 N/(m/s) and 5e-5 N m/(rad/s); rapier damping is per unit mass
            // (inertia), so divide.
            let inertia = 0.4 * BALL_MASS_KG * BALL_RADIUS_M * BALL_RADIUS_M;
            let h = phys.bodies.insert(
                RigidBodyBuilder::dynamic()
                    .translation(Vector::new(0.0, 0.0, BALL_RADIUS_M as f32))
                    .linear_damping((0.01 / BALL_MASS_KG) as f32)
                    .angular_damping((5e-5 / inertia) as f32)
                    .can_sleep(false),
            );
            let c = ColliderBuilder::ball(BALL_RADIUS_M as f32)
                .mass(BALL_MASS_KG as f32)
                .friction(ps.finite_friction())
                .friction_combine_rule(CoefficientCombineRule::Max)
                .restitution(0.8)
                .restitution_combine_rule(CoefficientCombineRule::Max);
            phys.colliders.insert_with_parent(c, h, &mut phys.bodies);
            h
        });

        let params = IntegrationParameters {
            dt: CYCLE_S as f32,
            num_solver_iterations: ps.substeps.max(1),
            num_internal_pgs_iterations: ps.pgs_iterations.max(1),
            static_contact_softness: SpringCoefficients::new(
                ps.contact_hz,
                ps.contact_damping_ratio,
            ),
            friction_in_bias_pass: ps.friction_every_iteration,
            num_internal_stabilization_iterations: ps.stabilization_iterations,
            contact_slip: ps.contact_slip_m_s_per_n.max(0.0),
            exact_motors: ps.exact_motors,
            contact_recycling: ps.contact_recycling,
            speculative_contacts: ps.speculative_contacts,
            condensed_motor_contacts: ps.condensed_motor_contacts,
            ode_contacts: ps.ode_contacts.map(|[erp, cfm]| (erp, cfm)),
            contact_surface_layer: ps.contact_surface_layer_m.max(0.0),
            ode_joint_stops: ps.ode_stops,
            normalized_prediction_distance: ps.prediction_distance_m
                + if ps.ode_joint_erp > 0.0 {
                    GIVE_REACH_M
                } else {
                    0.0
                },
            ..Default::default()
        };
        let control: Vec<RobotControl> = (0..handles.len())
            .map(|_| RobotControl {
                motor_vel: vec![0.0; n],
                pending: vec![0.0; n],
                prev_torso_vel: [0.0; 3],
                joint_give_m: vec![Vector::ZERO; model.joints().len()],
                body_give_m: vec![Vector::ZERO; model.bodies().len()],
                body_omega: vec![Vector::ZERO; model.bodies().len()],
            })
            .collect();
        let fresh = Snapshot {
            phys: phys.clone(),
            control: control.clone(),
        };
        let mut w = World {
            cfg: cfg.clone(),
            perceptions: (0..handles.len()).map(|_| Perception::new(n)).collect(),
            model,
            params,
            pipeline: PhysicsPipeline::new(),
            ccd: CCDSolver::new(),
            phys,
            handles,
            control,
            ball,
            fresh,
            starts: [None, None, None, None],
            rng: ChaCha8Rng::seed_from_u64(0),
            time_s: 0.0,
            diverged: false,
            gravity_on: true,
            applied: vec![0.0; n],
            hold: vec![0.0; n],
        };
        w.reset(StartState::StandingZero, 0);
        Ok(w)
    }

    pub fn model(&self) -> &RobotModel {
        &self.model
    }
    pub fn config(&self) -> &WorldConfig {
        &self.cfg
    }
    pub fn num_joints(&self) -> usize {
        self.model.joints().len()
    }
    pub fn num_robots(&self) -> usize {
        self.handles.len()
    }
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Puts the world into a settled start state (built once per state, then restored from a
    /// snapshot) and seeds the noise. The ball, if any, goes back to (0, 0).
    pub fn reset(&mut self, start: StartState, seed: u64) {
        if self.starts[start.index()].is_none() {
            let snap = self.build_start(start);
            self.starts[start.index()] = Some(snap);
        }
        let snap = self.starts[start.index()].as_ref().expect("just built");
        self.phys.clone_from(&snap.phys);
        self.control.clone_from(&snap.control);
        self.rng = ChaCha8Rng::seed_from_u64(seed);
        self.time_s = 0.0;
        self.diverged = false;
        self.gravity_on = true;
        if let Some(noise) = self.cfg.noise
            && noise.initial_joint_deg > 0.0
        {
            let n = self.num_joints();
            for r in 0..self.handles.len() {
                let mut q = self.joint_angles_rad(r);
                for v in q.iter_mut().take(n) {
                    *v += self.rng.random_range(-1.0..=1.0) * noise.initial_joint_deg.to_radians();
                }
                self.set_joint_angles_rad(r, &q);
            }
        }
        for r in 0..self.handles.len() {
            self.update_perception(r, true);
        }
    }

    /// One 20 ms cycle for robot 0 (other robots keep their motor velocities).
    pub fn step(&mut self, commands_rad_s: &[f64]) -> Result<&Perception, SimError> {
        self.apply_commands(0, commands_rad_s)?;
        for r in 1..self.handles.len() {
            let hold = std::mem::take(&mut self.hold);
            let res = self.apply_commands(r, &hold);
            self.hold = hold;
            res?;
        }
        self.advance()?;
        Ok(&self.perceptions[0])
    }

    /// One cycle with a command vector per robot.
    pub fn step_robots(&mut self, commands_rad_s: &[&[f64]]) -> Result<(), SimError> {
        for r in 0..self.handles.len() {
            match commands_rad_s.get(r) {
                Some(c) => self.apply_commands(r, c)?,
                None => {
                    let hold = std::mem::take(&mut self.hold);
                    let res = self.apply_commands(r, &hold);
                    self.hold = hold;
                    res?;
                }
            }
        }
        self.advance()
    }

    pub fn perception(&self) -> &Perception {
        &self.perceptions[0]
    }
    pub fn perception_of(&self, robot: usize) -> &Perception {
        &self.perceptions[robot]
    }

    /// Hinge effector semantics (hingeeffector.cpp): clamp to the joint's max speed, and a
    /// joint at or beyond a stop ignores the new command and keeps its old velocity.
    fn apply_commands(&mut self, r: usize, commands: &[f64]) -> Result<(), SimError> {
        let n = self.num_joints();
        if commands.len() != n {
            return Err(SimError::CommandCount {
                expected: n,
                got: commands.len(),
            });
        }
        if self.diverged {
            return Err(SimError::Diverged {
                time_s: self.time_s,
                what: "stepped after an error; reset first".into(),
            });
        }
        let ctl = &mut self.control[r];
        if self.cfg.action_delay {
            self.applied.copy_from_slice(&ctl.pending);
            ctl.pending.copy_from_slice(commands);
        } else {
            self.applied.copy_from_slice(commands);
        }
        let h = &self.handles[r];
        let gain = self.cfg.physics.motor_gain;
        let ode_stops = self.cfg.physics.ode_stops.is_some();
        let mb = self
            .phys
            .multibody_joints
            .get_multibody_mut(h.multibody)
            .expect("robot multibody");
        for (id, spec) in self.model.joints().iter().enumerate() {
            let link = mb.link_mut(h.links[id]).expect("link");
            let q = link.joint.coords()[3] as f64;
            let lo = spec.min_deg.to_radians();
            let hi = spec.max_deg.to_radians();
            // SimSpark applies a command only while the angle is strictly inside (min, max).
            // rapier's motor stops a joint exactly at its limit (a joint within STOP_EPS_RAD
            // counts as at it) and holds it there; ODE's soft stop (ERP 0.2) instead kicks
            // the joint back inside within a cycle or two, where the next command is taken
            // (golden trace arm_swing_t1 rows 44-75: shoulder pitch reaches -120.72, bounces
            // to -116.8, and follows the reversed command off the stop). So a joint at a stop
            // takes a command that does not push it further in; one that does keeps the old
            // velocity (into the stop either way).
            let c = self.applied[id];
            // NaN commands are treated as 0 rather than poisoning the solver.
            let c = if c.is_finite() { c } else { 0.0 };
            // With ODE's stops (`PhysicsSettings::ode_stops`) a joint is never glued to its
            // stop, so SimSpark's rule applies as it is.
            let take = if ode_stops {
                q > lo && q < hi
            } else {
                let inside = q > lo + STOP_EPS_RAD && q < hi - STOP_EPS_RAD;
                let off_low = q <= lo + STOP_EPS_RAD && c >= 0.0;
                let off_high = q >= hi - STOP_EPS_RAD && c <= 0.0;
                inside || off_low || off_high
            };
            if take {
                ctl.motor_vel[id] = c.clamp(-spec.max_speed_rad_s, spec.max_speed_rad_s);
            }
            link.joint
                .data
                .set_motor_velocity(JointAxis::AngX, ctl.motor_vel[id] as f32, gain);
        }
        Ok(())
    }

    /// Steps the physics once, checks it, updates time and perceptions.
    fn advance(&mut self) -> Result<(), SimError> {
        if self.cfg.physics.body_drag > 0.0 {
            self.apply_body_drag();
        }
        let g = if self.gravity_on {
            GRAVITY_M_S2 as f32
        } else {
            0.0
        };
        let gravity = Vector::new(0.0, 0.0, -g);
        let Physics {
            islands,
            broad_phase,
            narrow_phase,
            bodies,
            colliders,
            impulse_joints,
            multibody_joints,
            soft_bodies,
        } = &mut self.phys;
        let pipeline = &mut self.pipeline;
        let ccd = &mut self.ccd;
        let params = &self.params;
        let give = GiveHooks {
            handles: &self.handles,
            control: &self.control,
            erp: self.cfg.physics.ode_joint_erp,
            keep_m: self.cfg.physics.prediction_distance_m,
        };
        let hooks: &dyn PhysicsHooks = if give.erp > 0.0 { &give } else { &() };
        let res = catch_unwind(AssertUnwindSafe(|| {
            pipeline.step(
                gravity,
                params,
                islands,
                broad_phase,
                narrow_phase,
                bodies,
                colliders,
                impulse_joints,
                multibody_joints,
                soft_bodies,
                ccd,
                hooks,
                &(),
            )
        }));
        self.time_s += CYCLE_S;
        if let Err(p) = res {
            self.diverged = true;
            // The pipeline's scratch state may be inconsistent after a panic.
            self.pipeline = PhysicsPipeline::new();
            let message = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            return Err(SimError::Panic {
                time_s: self.time_s,
                message,
            });
        }
        for (_, rb) in self.phys.bodies.iter() {
            let p = rb.translation();
            let v = rb.linvel();
            if !(p.is_finite()
                && v.is_finite()
                && rb.rotation().is_finite()
                && rb.angvel().is_finite())
            {
                self.diverged = true;
                return Err(SimError::Diverged {
                    time_s: self.time_s,
                    what: "non-finite body state".into(),
                });
            }
            if p.length() > 1.0e3 {
                self.diverged = true;
                return Err(SimError::Diverged {
                    time_s: self.time_s,
                    what: format!("a body flew to {p:?}"),
                });
            }
        }
        if self.cfg.physics.ode_joint_erp > 0.0 {
            self.update_joint_give();
        }
        for r in 0..self.handles.len() {
            self.update_perception(r, false);
        }
        Ok(())
    }

    /// ODE's joint give ([`PhysicsSettings::ode_joint_erp`]), after a step: each joint's
    /// anchor parting decays by the ERP and grows by this step's centripetal drift (from the
    /// links' angular velocities now, body Jacobian times the generalized velocity: the rigid
    /// bodies' own lag a step); each body's is the sum down its chain.
    fn update_joint_give(&mut self) {
        let erp = self.cfg.physics.ode_joint_erp;
        let h2 = 0.5 * self.params.dt * self.params.dt;
        let Physics {
            bodies,
            multibody_joints,
            ..
        } = &self.phys;
        for (h, ctl) in self.handles.iter().zip(self.control.iter_mut()) {
            let Some(mb) = multibody_joints.get_multibody(h.multibody) else {
                continue;
            };
            let qdot = mb.generalized_velocity();
            // Each body's angular velocity once (a body is the parent of several joints).
            for (w, link) in ctl.body_omega.iter_mut().zip(&h.body_links) {
                let j = mb.body_jacobian(*link);
                *w = Vector::ZERO;
                for (col, qd) in qdot.iter().enumerate() {
                    *w += Vector::new(j[(3, col)], j[(4, col)], j[(5, col)]) * *qd;
                }
            }
            for (spec, e) in self.model.joints().iter().zip(ctl.joint_give_m.iter_mut()) {
                let (pb, cb) = (spec.parent_body, spec.child_body);
                let ca = self.model.bodies()[cb].pos_m;
                let a = spec.anchor_m;
                let child = bodies[h.bodies[cb]].position();
                let parent_x = bodies[h.bodies[pb]].translation();
                let local = Vector::new(
                    (a[0] - ca[0]) as f32,
                    (a[1] - ca[1]) as f32,
                    (a[2] - ca[2]) as f32,
                );
                let anchor = child.transform_point(local);
                let (rc, rp) = (anchor - child.translation, anchor - parent_x);
                let (wc, wp) = (ctl.body_omega[cb], ctl.body_omega[pb]);
                let drift = (wc.cross(wc.cross(rc)) - wp.cross(wp.cross(rp))) * h2;
                *e = *e * (1.0 - erp) + drift;
            }
            for (b, chain) in h.chains.iter().enumerate() {
                ctl.body_give_m[b] = chain.iter().map(|&j| ctl.joint_give_m[j]).sum();
            }
        }
    }

    /// Robot r's joint give per model body ([`PhysicsSettings::ode_joint_erp`]): how far
    /// each body has parted from where its joint angles put it, world axes, m (zero with
    /// the give off; diagnostics and tests).
    pub fn joint_give_of(&self, robot: usize) -> Vec<[f64; 3]> {
        self.control[robot]
            .body_give_m
            .iter()
            .map(|v| to_f64(*v))
            .collect()
    }

    /// Robot r's joint give back to none.
    fn clear_joint_give(&mut self, r: usize) {
        self.control[r].joint_give_m.fill(Vector::ZERO);
        self.control[r].body_give_m.fill(Vector::ZERO);
    }

    /// SimSpark's DragController ([`PhysicsSettings::body_drag`]): each robot body's own
    /// velocity (its body Jacobian times the multibody's generalized velocity, current after
    /// the last step, a placement or `set_state`; the rigid bodies' velocity fields lag a
    /// step) sets this step's force and torque on it.
    fn apply_body_drag(&mut self) {
        let c = self.cfg.physics.body_drag;
        let Physics {
            bodies,
            multibody_joints,
            ..
        } = &mut self.phys;
        for h in &self.handles {
            let Some(mb) = multibody_joints.get_multibody(h.multibody) else {
                continue;
            };
            let qdot = mb.generalized_velocity();
            for (i, link) in mb.links().enumerate() {
                let j = mb.body_jacobian(i);
                let mut v = [0.0f32; 6];
                for (col, qd) in qdot.iter().enumerate() {
                    if *qd == 0.0 {
                        continue;
                    }
                    for (r, vr) in v.iter_mut().enumerate() {
                        *vr += j[(r, col)] * qd;
                    }
                }
                let rb = &mut bodies[link.rigid_body_handle()];
                rb.reset_forces(false);
                rb.reset_torques(false);
                rb.add_force(Vector::new(v[0], v[1], v[2]) * -c, false);
                rb.add_torque(Vector::new(v[3], v[4], v[5]) * -c, false);
            }
        }
    }

    fn update_perception(&mut self, r: usize, at_reset: bool) {
        let h = &self.handles[r];
        let torso = &self.phys.bodies[h.torso];
        let rot = *torso.rotation();
        let inv = rot.inverse();
        let mb = &self.phys.multibody_joints[h.multibody];
        // The torso's velocity from the multibody's own (the free root's generalized velocity,
        // world axes: its centre of mass is its origin). rapier writes the links' velocities
        // into their rigid bodies only at the start of the next step, so after a step
        // `torso.linvel()`/`angvel()` still hold the velocity the step started from: read
        // there, GYR and ACC lagged SimSpark's by one cycle (found by the one-step comparison,
        // `skillopt fidelity --one-step`).
        let (vel, angvel) = {
            let v = mb.generalized_velocity();
            if v.len() >= 6 {
                (
                    [v[0] as f64, v[1] as f64, v[2] as f64],
                    Vector::new(v[3], v[4], v[5]),
                )
            } else {
                (to_f64(torso.linvel()), torso.angvel())
            }
        };
        let ctl = &mut self.control[r];
        let p = &mut self.perceptions[r];
        p.time_s = self.time_s;
        let sense = self.cfg.noise.map(|n| n.joint_sensing_deg).unwrap_or(0.0);
        for (id, l) in h.links.iter().enumerate() {
            let q = (mb.link(*l).expect("link").joint.coords()[3] as f64).to_degrees();
            p.joint_deg[id] = if sense > 0.0 {
                q + self.rng.random_range(-1.0..=1.0) * sense
            } else {
                q
            };
        }
        p.gyro_deg_s = to_f64(inv * angvel).map(|w| w.to_degrees());
        let g = if self.gravity_on { GRAVITY_M_S2 } else { 0.0 };
        let acc_world = if at_reset {
            [0.0, 0.0, g]
        } else {
            let pv = ctl.prev_torso_vel;
            [
                (vel[0] - pv[0]) / CYCLE_S,
                (vel[1] - pv[1]) / CYCLE_S,
                (vel[2] - pv[2]) / CYCLE_S + g,
            ]
        };
        ctl.prev_torso_vel = vel;
        p.accel_m_s2 = to_f64(inv * v3(acc_world));
        p.torso_pos_m = to_f64(torso.translation());
        p.torso_quat = [rot.x as f64, rot.y as f64, rot.z as f64, rot.w as f64];
        p.torso_up_z = (rot * Vector::Z).z as f64;
        p.torso_yaw_deg = heading_deg(&rot);
        p.ball_pos_m = self.ball.map(|b| to_f64(self.phys.bodies[b].translation()));
        let dt = self.params.dt;
        for side in 0..2 {
            p.foot_force[side] = contact_force(&self.phys, h.feet[side], h.foot_bodies[side], dt);
            p.toe_force[side] = match (h.toes, h.toe_bodies) {
                (Some(c), Some(b)) => contact_force(&self.phys, c[side], b[side], dt),
                _ => None,
            };
        }
    }

    /// Places robot 0 at (x, y) facing `yaw_deg` (0 = +x), keeping its joint angles, its torso
    /// height and its tilt, with all velocities zeroed. With noise on, SimSpark's beam noise
    /// is added. Unlike SimSpark (see [`World::beam_simspark`]) the torso is not uprighted and
    /// not dropped from 0.4 m, so a settled start state stays settled.
    pub fn beam(&mut self, x_m: f64, y_m: f64, yaw_deg: f64) {
        self.beam_robot(0, x_m, y_m, yaw_deg, false);
    }

    /// SimSpark's beam exactly: torso centre at (x, y, 0.4 m) with a pure yaw (uprights a
    /// fallen robot), joint angles kept, velocities zeroed, beam noise if on.
    pub fn beam_simspark(&mut self, x_m: f64, y_m: f64, yaw_deg: f64) {
        self.beam_robot(0, x_m, y_m, yaw_deg, true);
    }

    pub fn beam_robot(&mut self, robot: usize, x_m: f64, y_m: f64, yaw_deg: f64, simspark: bool) {
        let (mut x, mut y, mut yaw) = (x_m, y_m, yaw_deg);
        if let Some(n) = self.cfg.noise {
            x += self.rng.random_range(-1.0..=1.0) * n.beam_xy_m;
            y += self.rng.random_range(-1.0..=1.0) * n.beam_xy_m;
            yaw += self.rng.random_range(-1.0..=1.0) * n.beam_yaw_deg;
        }
        let torso = *self.phys.bodies[self.handles[robot].torso].position();
        let new_pose = if simspark {
            Pose::from_parts(
                Vector::new(x as f32, y as f32, BEAM_HEIGHT_M as f32),
                heading_rotation(yaw),
            )
        } else {
            let turn = Rotation::from_rotation_z(
                ((yaw - heading_deg(&torso.rotation)) as f32).to_radians(),
            );
            Pose::from_parts(
                Vector::new(x as f32, y as f32, torso.translation.z),
                turn * torso.rotation,
            )
        };
        self.set_root_pose(robot, new_pose);
        self.control[robot].prev_torso_vel = [0.0; 3];
        self.update_perception(robot, true);
    }

    /// Moves the ball to (x, y) on the ground, at rest.
    pub fn place_ball(&mut self, x_m: f64, y_m: f64) {
        if let Some(b) = self.ball {
            let rb = &mut self.phys.bodies[b];
            rb.set_translation(
                Vector::new(x_m as f32, y_m as f32, BALL_RADIUS_M as f32),
                true,
            );
            rb.set_linvel(Vector::ZERO, true);
            rb.set_angvel(Vector::ZERO, true);
            self.perceptions[0].ball_pos_m = Some([x_m, y_m, BALL_RADIUS_M]);
        }
    }

    /// SimSpark's trainer `(ball (pos x y z))`: the centre moved there, its velocities kept
    /// (ODE's `SetPosition`). Non-finite numbers: nothing happens.
    pub fn set_ball_position(&mut self, pos_m: [f64; 3]) {
        if let Some(b) = self.ball
            && pos_m.iter().all(|v| v.is_finite())
        {
            self.phys.bodies[b].set_translation(v3(pos_m), true);
            self.perceptions[0].ball_pos_m = Some(pos_m);
        }
    }

    /// SimSpark's trainer `(ball (vel vx vy vz))`: that linear velocity, no spin
    /// (`SetVelocity`, `SetAngularVelocity(0)`). Non-finite numbers: nothing happens.
    pub fn set_ball_velocity(&mut self, vel_m_s: [f64; 3]) {
        if let Some(b) = self.ball
            && vel_m_s.iter().all(|v| v.is_finite())
        {
            let rb = &mut self.phys.bodies[b];
            rb.set_linvel(v3(vel_m_s), true);
            rb.set_angvel(Vector::ZERO, true);
        }
    }

    /// World pose of every body of robot 0: (name, centre, quaternion x y z w).
    pub fn link_poses(&self) -> impl Iterator<Item = (&str, [f64; 3], [f64; 4])> {
        self.link_poses_of(0)
    }

    pub fn link_poses_of(&self, robot: usize) -> impl Iterator<Item = (&str, [f64; 3], [f64; 4])> {
        let h = &self.handles[robot];
        self.model
            .bodies()
            .iter()
            .zip(h.bodies.iter())
            .map(move |(b, hb)| {
                let rb = &self.phys.bodies[*hb];
                let q = rb.rotation();
                (
                    b.name.as_str(),
                    to_f64(rb.translation()),
                    [q.x as f64, q.y as f64, q.z as f64, q.w as f64],
                )
            })
    }

    /// The ground's contact force on each body of robot r after the last step: (body name,
    /// force in the world frame, N), bodies without contact left out (diagnostics: which
    /// body carries the robot; fidelity examples).
    pub fn ground_contact_forces_of(&self, robot: usize) -> Vec<(&str, [f64; 3])> {
        let h = &self.handles[robot];
        let dt = self.params.dt;
        let mut out = Vec::new();
        for (b, hb) in self.model.bodies().iter().zip(h.bodies.iter()) {
            let mut total = Vector::ZERO;
            for c in self.phys.bodies[*hb].colliders() {
                for pair in self.phys.narrow_phase.contact_pairs_with(*c) {
                    let other = if pair.collider1 == *c {
                        pair.collider2
                    } else {
                        pair.collider1
                    };
                    // Only the ground (the one fixed body's collider).
                    let ground = self.phys.colliders[other]
                        .parent()
                        .is_some_and(|p| self.phys.bodies[p].is_fixed());
                    if !ground {
                        continue;
                    }
                    let sign = if pair.collider1 == *c { -1.0 } else { 1.0 };
                    for m in pair.solver_manifolds() {
                        for pt in &m.points {
                            total += m.data.normal * (sign * pt.data.impulse);
                        }
                    }
                }
            }
            if total != Vector::ZERO {
                out.push((b.name.as_str(), to_f64(total / dt)));
            }
        }
        out
    }

    /// Every ground contact point of robot r after the last step: (body name, the point on
    /// the body in the world, signed distance m, normal force N), in the narrow phase's order
    /// (diagnostics: a mirror-symmetric pose should give mirrored points).
    pub fn ground_contact_points_of(&self, robot: usize) -> Vec<(&str, [f64; 3], f64, f64)> {
        let h = &self.handles[robot];
        let dt = self.params.dt;
        let mut out = Vec::new();
        for (b, hb) in self.model.bodies().iter().zip(h.bodies.iter()) {
            for c in self.phys.bodies[*hb].colliders() {
                let col_pose = *self.phys.colliders[*c].position();
                for pair in self.phys.narrow_phase.contact_pairs_with(*c) {
                    let is_1 = pair.collider1 == *c;
                    for m in pair.manifolds() {
                        for pt in &m.points {
                            let local = if is_1 { pt.local_p1 } else { pt.local_p2 };
                            out.push((
                                b.name.as_str(),
                                to_f64(col_pose.transform_point(local)),
                                pt.dist as f64,
                                (pt.data.impulse / dt) as f64,
                            ));
                        }
                    }
                }
            }
        }
        out
    }

    /// Joint velocities of robot 0 by skill id, rad/s (ground truth).
    /// Robot r's left and right foot boxes, computed from the foot bodies' current poses
    /// (valid right after a placement too), as SimSpark's monitor reports its foot Transforms
    /// (fidelity: geometry against the real server's).
    pub fn foot_boxes_of(&self, robot: usize) -> [FootBox; 2] {
        let h = &self.handles[robot];
        [0, 1].map(|s| {
            let col = &self.phys.colliders[h.feet[s]];
            let pose = *self.phys.bodies[h.foot_bodies[s]].position()
                * *col.position_wrt_parent().unwrap_or(&Pose::IDENTITY);
            let q = pose.rotation;
            let half = col
                .shape()
                .as_cuboid()
                .map_or([f64::NAN; 3], |c| to_f64(c.half_extents));
            FootBox {
                center_m: to_f64(pose.translation),
                quat_wxyz: [q.w as f64, q.x as f64, q.y as f64, q.z as f64],
                half_extents_m: half,
            }
        })
    }

    pub fn joint_velocities_rad_s(&self) -> Vec<f64> {
        let h = &self.handles[0];
        let mb = &self.phys.multibody_joints[h.multibody];
        h.links
            .iter()
            .map(|l| mb.joint_velocity(mb.link(*l).expect("link"))[0] as f64)
            .collect()
    }

    /// Joint angles of robot 0 by skill id, deg, without sensing noise (ground truth).
    pub fn true_joint_deg(&self) -> Vec<f64> {
        self.joint_angles_rad(0)
            .into_iter()
            .map(f64::to_degrees)
            .collect()
    }

    /// `(min_deg, max_deg, max_speed_rad_s)` per skill id.
    pub fn joint_limits(&self) -> Vec<(f64, f64, f64)> {
        self.model.joint_limits()
    }

    /// Everything that decides how the world goes on from here (rapier's sets with their
    /// contact and warm-start state, the motors' persisting velocities, the pending delayed
    /// command, the perceptions, the noise generator, the time), for [`World::restore_state`].
    /// Restoring it into this world, or into another world built from the same
    /// [`WorldConfig`], continues bit for bit as if nothing had happened in between.
    pub fn save_state(&self) -> WorldState {
        WorldState {
            phys: self.phys.clone(),
            control: self.control.clone(),
            perceptions: self.perceptions.clone(),
            rng: self.rng.clone(),
            time_s: self.time_s,
            diverged: self.diverged,
            gravity_on: self.gravity_on,
        }
    }

    /// Puts the world back into a state from [`World::save_state`] (of a world with the same
    /// configuration: the handles are indices and must match).
    pub fn restore_state(&mut self, state: &WorldState) {
        self.phys.clone_from(&state.phys);
        self.control.clone_from(&state.control);
        self.perceptions.clone_from(&state.perceptions);
        self.rng.clone_from(&state.rng);
        self.time_s = state.time_s;
        self.diverged = state.diverged;
        self.gravity_on = state.gravity_on;
    }

    /// FNV-1a over the bits of every body's pose and velocity (and the ball's).
    pub fn state_hash(&self) -> u64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let mut eat = |x: f32| {
            for b in x.to_bits().to_le_bytes() {
                h ^= b as u64;
                h = h.wrapping_mul(0x0000_0100_0000_01b3);
            }
        };
        for (_, rb) in self.phys.bodies.iter() {
            let p = rb.position();
            for v in [p.translation, rb.linvel(), rb.angvel()] {
                eat(v.x);
                eat(v.y);
                eat(v.z);
            }
            for q in [p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w] {
                eat(q);
            }
        }
        h
    }

    /// Replaces the solver settings (sub-steps, PGS iterations) for experiments.
    pub fn set_solver(&mut self, substeps: usize, pgs_iterations: usize) {
        self.params.num_solver_iterations = substeps.max(1);
        self.params.num_internal_pgs_iterations = pgs_iterations.max(1);
    }

    /// Robot 0's rapier multibody, for tests and benchmarks of the vendored rapier's
    /// mass-matrix code (vendor/rapier3d/VENDORED.md).
    #[doc(hidden)]
    pub fn multibody(&self) -> &Multibody {
        self.phys
            .multibody_joints
            .get_multibody(self.handles[0].multibody)
            .expect("robot 0's multibody")
    }

    /// Robot 0's rapier multibody with the world's rigid bodies, for tests of the vendored
    /// rapier's mass-matrix assembly (`Multibody::skillopt_assemble_mass_matrices`).
    #[doc(hidden)]
    pub fn multibody_and_bodies(&self) -> (&Multibody, &RigidBodySet) {
        (self.multibody(), &self.phys.bodies)
    }

    /// Mutable rapier integration parameters, for experiments (benchmarks, tuning).
    pub fn integration_parameters_mut(&mut self) -> &mut IntegrationParameters {
        &mut self.params
    }

    /// Sets every motor's max torque of robot 0 (0 = limp), for experiments and tests. Not a
    /// SimSpark feature: its motors always hold with 10 N m.
    pub fn set_max_torque(&mut self, torque_nm: f64) {
        self.for_each_hinge(0, |joint| {
            joint.set_motor_max_force(JointAxis::AngX, torque_nm as f32);
        });
    }

    /// Applies `f` to the joint data of every hinge of robot r (the live data inside the
    /// multibody: editing a copy would have no effect, rapier issue #344).
    fn for_each_hinge(&mut self, r: usize, mut f: impl FnMut(&mut GenericJoint)) {
        let h = &self.handles[r];
        let mb = self
            .phys
            .multibody_joints
            .get_multibody_mut(h.multibody)
            .expect("multibody");
        for l in &h.links {
            f(&mut mb.link_mut(*l).expect("link").joint.data);
        }
    }

    /// Zeroes the linear and angular velocity of every body of robot r.
    fn zero_body_velocities(&mut self, r: usize) {
        for hb in &self.handles[r].bodies {
            let rb = &mut self.phys.bodies[*hb];
            rb.set_linvel(Vector::ZERO, true);
            rb.set_angvel(Vector::ZERO, true);
        }
    }

    /// Rigidly rotates robot 0 about the horizontal axis through its lowest collider point, so
    /// that its torso pitches forward by `pitch_deg` (tests: "tilted 20 deg forward").
    pub fn tilt_forward(&mut self, pitch_deg: f64) {
        let h = &self.handles[0];
        let torso = *self.phys.bodies[h.torso].position();
        let right_world = torso.rotation * Vector::X;
        // A positive turn about the right axis lifts forward (+y) toward up, i.e. tips the
        // robot backward; forward is the negative turn.
        let rot =
            Rotation::from_axis_angle(right_world.normalize(), -(pitch_deg as f32).to_radians());
        // Pivot: the front-bottom of the feet, at the ground.
        let fwd = torso.rotation * Vector::Y;
        let pivot = Vector::new(torso.translation.x, torso.translation.y, 0.0) + fwd * 0.105;
        let new_t = pivot + rot * (torso.translation - pivot);
        self.set_root_pose(0, Pose::from_parts(new_t, rot * torso.rotation));
        self.update_perception(0, true);
    }

    /// Lifts robot 0 rigidly so its torso is at height `z_m` and switches gravity off: the
    /// robot floats, so joint motions can be checked in the torso frame without contacts.
    /// (Making the multibody root a fixed body instead doubled the joint speeds in rapier
    /// 0.36.1.) `reset` switches gravity back on.
    pub fn float_weightless(&mut self, z_m: f64) {
        let h = self.handles[0].torso;
        let mut p = *self.phys.bodies[h].position();
        p.translation.z = z_m as f32;
        self.set_root_pose(0, p);
        self.gravity_on = false;
        self.update_perception(0, true);
    }

    /// Puts robot 0 into a full kinematic state (pose and velocities of the torso and every
    /// joint), as read off a SimSpark trace, for one-step comparisons (`skillopt fidelity
    /// --one-step`): SimSpark steps ODE once per cycle with its exact LCP solver and keeps no
    /// solver state between steps, so positions and velocities are all it carries from one
    /// cycle to the next. The motors keep their velocity targets; rapier's contact warm start
    /// is whatever the last step left (the one thing this cannot reproduce).
    pub fn set_state(&mut self, state: &KinematicState) {
        // A placed state carries no joint give (PhysicsSettings::ode_joint_erp).
        self.clear_joint_give(0);
        let q = &state.joint_rad;
        let n = self.num_joints();
        assert_eq!(q.len(), n, "joint_rad: one angle per joint");
        assert_eq!(
            state.joint_rad_s.len(),
            n,
            "joint_rad_s: one speed per joint"
        );
        assert_eq!(
            state.motor_rad_s.len(),
            n,
            "motor_rad_s: one target per joint"
        );
        let [qw, qx, qy, qz] = state.torso_quat_wxyz;
        let rot = Rotation::from_xyzw(qx as f32, qy as f32, qz as f32, qw as f32).normalize();
        let [x, y, z] = state.torso_pos_m;
        self.set_joint_angles_rad(0, q);
        self.set_root_pose(
            0,
            Pose::from_parts(Vector::new(x as f32, y as f32, z as f32), rot),
        );
        let h = &self.handles[0];
        let mb = self
            .phys
            .multibody_joints
            .get_multibody_mut(h.multibody)
            .expect("multibody");
        // The free root's generalized velocity is the torso's (its centre of mass is its
        // origin) in world axes: linear, then angular.
        {
            let mut v = mb.generalized_velocity_mut();
            for i in 0..3 {
                v[i] = state.torso_linvel_m_s[i] as f32;
                v[3 + i] = state.torso_angvel_rad_s[i] as f32;
            }
        }
        let ids: Vec<usize> = h
            .links
            .iter()
            .map(|l| mb.link(*l).expect("link").assembly_id())
            .collect();
        {
            let mut v = mb.generalized_velocity_mut();
            for (id, a) in ids.iter().enumerate() {
                v[*a] = state.joint_rad_s[id] as f32;
            }
        }
        // Every body's velocity from the body Jacobians (contacts and sensors read them).
        let qdot: Vec<f32> = mb.generalized_velocity().iter().copied().collect();
        let mut vels = Vec::with_capacity(mb.num_links());
        for (i, link) in mb.links().enumerate() {
            let j = mb.body_jacobian(i);
            let mut out = [0.0f32; 6];
            for (r, o) in out.iter_mut().enumerate() {
                *o = (0..qdot.len()).map(|c| j[(r, c)] * qdot[c]).sum();
            }
            vels.push((link.rigid_body_handle(), out));
        }
        for (hb, v) in vels {
            let rb = &mut self.phys.bodies[hb];
            rb.set_linvel(Vector::new(v[0], v[1], v[2]), true);
            rb.set_angvel(Vector::new(v[3], v[4], v[5]), true);
        }
        self.control[0]
            .motor_vel
            .copy_from_slice(&state.motor_rad_s);
        self.control[0].prev_torso_vel = state.torso_linvel_m_s;
        self.update_perception(0, true);
    }

    /// Test hook: poisons robot 0's torso velocity with NaN, as a diverging solver would.
    #[doc(hidden)]
    pub fn inject_nan_for_tests(&mut self) {
        let h = self.handles[0].torso;
        self.phys.bodies[h].set_linvel(Vector::new(f32::NAN, 0.0, 0.0), true);
    }

    // ----- internals -----

    fn joint_angles_rad(&self, r: usize) -> Vec<f64> {
        let h = &self.handles[r];
        let mb = &self.phys.multibody_joints[h.multibody];
        h.links
            .iter()
            .map(|l| mb.link(*l).expect("link").joint.coords()[3] as f64)
            .collect()
    }

    /// Sets the joint coordinates of robot r (keeping the root pose), zeroes velocities.
    fn set_joint_angles_rad(&mut self, r: usize, q: &[f64]) {
        let h = &self.handles[r];
        let mb = self
            .phys
            .multibody_joints
            .get_multibody_mut(h.multibody)
            .expect("multibody");
        let mut disp = vec![0.0f32; mb.ndofs()];
        for (id, l) in h.links.iter().enumerate() {
            let link = mb.link(*l).expect("link");
            disp[link.assembly_id()] = (q[id] - link.joint.coords()[3] as f64) as f32;
        }
        mb.apply_displacements(&disp);
        mb.generalized_velocity_mut().fill(0.0);
        mb.forward_kinematics(&self.phys.bodies, false);
        mb.update_rigid_bodies(&mut self.phys.bodies, true);
        self.zero_body_velocities(r);
        self.sync_colliders(r);
    }

    /// Moves robot r rigidly so its torso has `pose`; zeroes all velocities.
    fn set_root_pose(&mut self, r: usize, pose: Pose) {
        let h = &self.handles[r];
        self.phys.bodies[h.torso].set_position(pose, true);
        let mb = self
            .phys
            .multibody_joints
            .get_multibody_mut(h.multibody)
            .expect("multibody");
        mb.generalized_velocity_mut().fill(0.0);
        mb.forward_kinematics(&self.phys.bodies, true);
        mb.update_rigid_bodies(&mut self.phys.bodies, true);
        self.zero_body_velocities(r);
        self.sync_colliders(r);
    }

    /// Moves robot r's colliders to where its bodies now are ([`sync_colliders`]).
    fn sync_colliders(&mut self, r: usize) {
        sync_colliders(
            &self.phys.bodies,
            &mut self.phys.colliders,
            &self.handles[r].bodies,
        );
    }

    /// Lowest point of robot r's colliders, world z.
    fn lowest_z(&self, r: usize) -> f32 {
        let h = &self.handles[r];
        let mut z = f32::MAX;
        for hb in &h.bodies {
            for c in self.phys.bodies[*hb].colliders() {
                let col = &self.phys.colliders[*c];
                // The collider's world pose follows the body only after a step; compute it.
                let pose = *self.phys.bodies[*hb].position()
                    * *col.position_wrt_parent().unwrap_or(&Pose::IDENTITY);
                z = z.min(col.shape().compute_aabb(&pose).mins.z);
            }
        }
        z
    }

    fn build_start(&mut self, start: StartState) -> Snapshot {
        self.phys.clone_from(&self.fresh.phys);
        self.control.clone_from(&self.fresh.control);
        self.pipeline = PhysicsPipeline::new();
        self.time_s = 0.0;
        self.diverged = false;
        let n = self.num_joints();
        let mut target = vec![0.0f64; n];
        let set = |t: &mut [f64], id: usize, deg: f64| t[id] = deg.to_radians();
        let (settle_cycles, tilt) = match start {
            StartState::StandingZero => (50, None),
            StartState::StandingZeroWalk => {
                set(&mut target, 6, 28.44);
                set(&mut target, 7, 28.44);
                set(&mut target, 8, -46.33);
                set(&mut target, 9, -46.33);
                set(&mut target, 10, 31.0);
                set(&mut target, 11, 31.0);
                set(&mut target, 14, -90.0);
                set(&mut target, 15, -90.0);
                (60, None)
            }
            StartState::LyingBack => {
                set(&mut target, 14, -90.0);
                set(&mut target, 15, -90.0);
                (75, Some(90.0f32))
            }
            StartState::LyingFront => {
                set(&mut target, 14, -90.0);
                set(&mut target, 15, -90.0);
                (75, Some(-90.0f32))
            }
        };
        let foot_index = self.model.body_index("lfoot").expect("lfoot");
        for r in 0..self.handles.len() {
            let base = Vector::new(0.0, -(r as f32), 1.0);
            self.set_root_pose(r, Pose::from_parts(base, heading_rotation(0.0)));
            self.set_joint_angles_rad(r, &target);
            let root_rot = match tilt {
                // Lying: rotate about the robot's right axis; +90 turns forward to up (back down).
                Some(deg) => heading_rotation(0.0) * Rotation::from_rotation_x(deg.to_radians()),
                None => {
                    // Standing: orient the torso so the foot is flat on the ground.
                    let torso_rot = *self.phys.bodies[self.handles[r].torso].rotation();
                    let foot_rot = *self.phys.bodies[self.handles[r].bodies[foot_index]].rotation();
                    let foot_in_torso = torso_rot.inverse() * foot_rot;
                    heading_rotation(0.0) * foot_in_torso.inverse()
                }
            };
            self.set_root_pose(r, Pose::from_parts(base, root_rot));
            let dz = self.lowest_z(r) - 0.002;
            self.set_root_pose(
                r,
                Pose::from_parts(base - Vector::new(0.0, 0.0, dz), root_rot),
            );
        }
        // Settle: drive each joint toward its target (P control on velocity) so the pose is
        // held exactly, then hold.
        let mut cmd = vec![0.0f64; n];
        let saved_delay = self.cfg.action_delay;
        self.cfg.action_delay = false;
        for _ in 0..settle_cycles {
            for r in 0..self.handles.len() {
                let q = self.joint_angles_rad(r);
                for id in 0..n {
                    cmd[id] = 10.0 * (target[id] - q[id]);
                }
                // Errors while settling would be a model bug.
                self.apply_commands(r, &cmd).expect("settling commands");
            }
            self.advance().expect("settling a start state diverged");
        }
        self.cfg.action_delay = saved_delay;
        for r in 0..self.handles.len() {
            // Centre the robot again: at (0, -r), heading 0, at rest.
            let torso = *self.phys.bodies[self.handles[r].torso].position();
            let turn =
                Rotation::from_rotation_z(-(heading_deg(&torso.rotation) as f32).to_radians());
            let pose = Pose::from_parts(
                Vector::new(0.0, -(r as f32), torso.translation.z),
                turn * torso.rotation,
            );
            self.set_root_pose(r, pose);
            let ctl = &mut self.control[r];
            ctl.motor_vel.iter_mut().for_each(|v| *v = 0.0);
            ctl.pending.iter_mut().for_each(|v| *v = 0.0);
            ctl.prev_torso_vel = [0.0; 3];
            // Hold: motors at 0 rad/s.
            let gain = self.cfg.physics.motor_gain;
            self.for_each_hinge(r, |joint| {
                joint.set_motor_velocity(JointAxis::AngX, 0.0, gain);
            });
        }
        if let Some(b) = self.ball {
            let rb = &mut self.phys.bodies[b];
            rb.set_translation(Vector::new(0.0, 0.0, BALL_RADIUS_M as f32), true);
            rb.set_linvel(Vector::ZERO, true);
            rb.set_angvel(Vector::ZERO, true);
        }
        Snapshot {
            phys: self.phys.clone(),
            control: self.control.clone(),
        }
    }
}

/// The joint give's contact hook ([`PhysicsSettings::ode_joint_erp`]): a robot body parted by
/// `e` is `(1 - ERP) e.n` closer to the other shape in the solver; contacts then further than
/// `keep_m` apart are dropped (the narrow phase made them `GIVE_REACH_M` further out).
struct GiveHooks<'a> {
    handles: &'a [RobotHandles],
    control: &'a [RobotControl],
    erp: f32,
    keep_m: f32,
}

impl GiveHooks<'_> {
    fn give_of(&self, c: ColliderHandle) -> Vector {
        for (h, ctl) in self.handles.iter().zip(self.control) {
            if let Some(b) = h.body_colliders.iter().position(|x| *x == Some(c)) {
                return ctl.body_give_m[b];
            }
        }
        Vector::ZERO
    }
}

impl PhysicsHooks for GiveHooks<'_> {
    fn modify_solver_contacts(&self, ctx: &mut ContactModificationContext) {
        let (g1, g2) = (self.give_of(ctx.collider1), self.give_of(ctx.collider2));
        let Some(m) = ctx.rigid_mut() else { return };
        // The normal points from collider 1 to collider 2.
        let closer = (g1 - g2).dot(*m.normal) * (1.0 - self.erp);
        let keep = self.keep_m;
        m.solver_contacts.retain_mut(|c| {
            c.dist -= closer;
            c.dist <= keep
        });
    }
}

/// Sum of the contact forces on one foot collider (normal and friction, as SimSpark's
/// `ForceResistancePerceptor` sums its contact joints' feedback) and their centre weighted by
/// each point's force magnitude, foot frame. With the normal alone (before session 10) a foot
/// on its edge in FCP's get-up read (-3, 0, 13) N where SimSpark's read (-40, -1, 8): the legs
/// closing against friction.
fn contact_force(
    phys: &Physics,
    collider: ColliderHandle,
    body: RigidBodyHandle,
    dt: f32,
) -> Option<FootForce> {
    let mut total = Vector::ZERO;
    let mut moment = Vector::ZERO;
    let mut sum_mag = 0.0f32;
    for pair in phys.narrow_phase.contact_pairs_with(collider) {
        let foot_is_1 = pair.collider1 == collider;
        for m in pair.solver_manifolds() {
            for pt in &m.points {
                // The normal points from collider 1 to collider 2; the normal impulse pushes
                // them apart, the friction impulse (patch 26) is the one on collider 1's body.
                let on_1 = -m.data.normal * pt.data.impulse + pt.data.tangent_impulse_world;
                let imp = if foot_is_1 { on_1 } else { -on_1 };
                let mag = imp.length();
                if pt.data.impulse <= 0.0 && mag == 0.0 {
                    continue;
                }
                let local = if foot_is_1 { pt.local_p1 } else { pt.local_p2 };
                total += imp;
                moment += local * mag;
                sum_mag += mag;
            }
        }
    }
    if sum_mag <= 0.0 {
        return None;
    }
    let rot = *phys.bodies[body].rotation();
    let f_local = rot.inverse() * (total / dt);
    Some(FootForce {
        force_n: to_f64(f_local),
        centre_m: to_f64(moment / sum_mag),
    })
}

/// Inserts one robot (bodies, colliders, multibody) with its torso at `torso_pos` and heading 0.
/// A Nao body's collision shape as rapier's builder (ODE's capsule convention: `length_m` is
/// the cylinder part, along the body's z axis).
pub fn collider_builder(geometry: &Geometry) -> ColliderBuilder {
    match *geometry {
        Geometry::Box { size_m } => ColliderBuilder::cuboid(
            size_m[0] as f32 / 2.0,
            size_m[1] as f32 / 2.0,
            size_m[2] as f32 / 2.0,
        ),
        Geometry::Sphere { radius_m } => ColliderBuilder::ball(radius_m as f32),
        Geometry::Capsule { radius_m, length_m } => {
            ColliderBuilder::capsule_z(length_m as f32 / 2.0, radius_m as f32)
        }
    }
}

fn build_robot(
    phys: &mut Physics,
    model: &RobotModel,
    ps: &PhysicsSettings,
    torso_pos: [f64; 3],
) -> Result<RobotHandles, SimError> {
    let base_rot = heading_rotation(0.0);
    let base = v3(torso_pos);
    let mut bodies = Vec::with_capacity(model.bodies().len());
    let mut colliders: Vec<Option<ColliderHandle>> = Vec::with_capacity(model.bodies().len());
    for b in model.bodies() {
        let pos = base + base_rot * v3(b.pos_m);
        let mprops = MassProperties::new(Vector::ZERO, b.mass_kg as f32, v3(b.inertia_kg_m2));
        let h = phys.bodies.insert(
            RigidBodyBuilder::dynamic()
                .pose(Pose::from_parts(pos, base_rot))
                .additional_mass_properties(mprops)
                .can_sleep(false),
        );
        let col = b.collider.then(|| {
            let c = collider_builder(&b.geometry)
                .density(0.0)
                .friction(ps.friction)
                .friction_combine_rule(CoefficientCombineRule::Max);
            phys.colliders.insert_with_parent(c, h, &mut phys.bodies)
        });
        bodies.push(h);
        colliders.push(col);
    }
    // Insert joints parents first (depth order), so each parent is already in the multibody.
    let depth = |mut i: usize| {
        let mut d = 0;
        while let Some(p) = model.bodies()[i].parent {
            i = p;
            d += 1;
        }
        d
    };
    let mut order: Vec<usize> = (0..model.joints().len()).collect();
    order.sort_by_key(|&j| (depth(model.joints()[j].child_body), j));
    let mut joint_handles = vec![None; model.joints().len()];
    for j in order {
        let s = &model.joints()[j];
        let pa = model.bodies()[s.parent_body].pos_m;
        let ca = model.bodies()[s.child_body].pos_m;
        let a = s.anchor_m;
        let joint = RevoluteJointBuilder::new(v3(s.axis).normalize())
            .local_anchor1(v3([a[0] - pa[0], a[1] - pa[1], a[2] - pa[2]]))
            .local_anchor2(v3([a[0] - ca[0], a[1] - ca[1], a[2] - ca[2]]))
            .limits([s.min_deg.to_radians() as f32, s.max_deg.to_radians() as f32])
            .motor_model(MotorModel::AccelerationBased)
            .motor_velocity(0.0, ps.motor_gain)
            .motor_max_force(s.max_torque_nm as f32)
            .contacts_enabled(false);
        let h = phys
            .multibody_joints
            .insert(bodies[s.parent_body], bodies[s.child_body], joint, true)
            .ok_or_else(|| ModelError::Invalid {
                source_name: format!("nao type {}", model.robot_type()),
                message: format!("joint `{}` would close a loop", s.name),
            })?;
        joint_handles[j] = Some(h);
    }
    let torso_index = model.body_index("torso").expect("torso");
    let torso = bodies[torso_index];
    let link_id = *phys
        .multibody_joints
        .rigid_body_link(torso)
        .expect("torso in multibody");
    let multibody = link_id.multibody;
    let mut links = Vec::with_capacity(joint_handles.len());
    for h in &joint_handles {
        let (_, l) = phys
            .multibody_joints
            .get(h.expect("inserted"))
            .expect("joint");
        links.push(l);
    }
    let mb = phys
        .multibody_joints
        .get_multibody_mut(multibody)
        .expect("multibody");
    // Robot parts never collide with each other (SimSpark's disableInnerCollision).
    mb.set_self_contacts_enabled(false);
    // Explicit damping (rapier's default is 0.1 on every angular DoF).
    let root_dofs = mb.root().joint().ndofs();
    let damping = mb.damping_mut();
    for (i, d) in damping.iter_mut().enumerate() {
        *d = if i < root_dofs {
            ps.root_damping
        } else {
            ps.joint_damping
        };
    }
    for (i, a) in mb.armature_mut().iter_mut().enumerate() {
        *a = if i < root_dofs {
            0.0
        } else {
            ps.joint_armature
        };
    }
    mb.forward_kinematics(&phys.bodies, true);
    mb.update_rigid_bodies(&mut phys.bodies, true);
    let coll = |name: &str| model.body_index(name).and_then(|i| colliders[i]);
    let body = |name: &str| model.body_index(name).map(|i| bodies[i]);
    let feet = [
        coll("lfoot").expect("lfoot collider"),
        coll("rfoot").expect("rfoot collider"),
    ];
    let foot_bodies = [body("lfoot").expect("lfoot"), body("rfoot").expect("rfoot")];
    let toes = coll("ltoe").zip(coll("rtoe")).map(|(a, b)| [a, b]);
    let toe_bodies = body("ltoe").zip(body("rtoe")).map(|(a, b)| [a, b]);
    let body_links = bodies
        .iter()
        .map(|b| {
            phys.multibody_joints
                .rigid_body_link(*b)
                .expect("every robot body is a link")
                .id
        })
        .collect();
    let chains = (0..model.bodies().len())
        .map(|mut b| {
            let mut chain = Vec::new();
            while let Some(j) = model.joints().iter().position(|s| s.child_body == b) {
                chain.push(j);
                b = model.joints()[j].parent_body;
            }
            chain
        })
        .collect();
    if ps.ode_joint_erp > 0.0 {
        for c in colliders.iter().flatten() {
            phys.colliders[*c].set_active_hooks(ActiveHooks::MODIFY_SOLVER_CONTACTS);
        }
    }
    Ok(RobotHandles {
        bodies,
        torso,
        multibody,
        links,
        feet,
        toes,
        foot_bodies,
        toe_bodies,
        body_links,
        chains,
        body_colliders: colliders,
    })
}
