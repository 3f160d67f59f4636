//! The Booster T1 on RCSSServerMJ's rules (rcsssmj 0.2.1, MuJoCo 3.5.0), beside the Nao.
//!
//! The model is `robots/t1/t1.json`, converted from rcsssmj's `resources/robots/T1/robot.xml`
//! by `robots/t1/convert.py` (Apache-2.0, Booster Robotics; see `robots/t1/NOTICE`). Frames are
//! MuJoCo's body frames (x forward, y left, z up at the zero pose); a rapier body's frame is the
//! MuJoCo body frame, its centre of mass and principal inertia frame sit where MuJoCo's do.
//!
//! The world is the server's: a 20 ms cycle of 4 physics steps of 5 ms; per joint a PD command
//! `(q, dq, kp, kd, tau)` gives `torque = kp (q - q_now) + kd (dq - dq_now) + tau`, clamped to
//! the joint's force limit, recomputed at every 5 ms step (MuJoCo's position/velocity/motor
//! actuators); a command acts one cycle late by default (the server's parallel loop). The
//! perception is taken at the start of the last step, 5 ms before the end of the cycle, like
//! the server's sensors. Approximations are listed in `crates/sim/README.md` ("The Booster T1").

use crate::quat::{box_lowest_z, qmul, qrot};
use std::panic::{AssertUnwindSafe, catch_unwind};

use rapier3d::prelude::*;
use serde::Deserialize;

use crate::model::ModelError;
use crate::world::SimError;

mod ball;
pub use ball::{
    T1_BALL_FRICTION, T1_BALL_MASS_KG, T1_BALL_RADIUS_M, T1_BALL_RESTITUTION,
    T1_BALL_ROLLING_FRICTION_M, T1BallState,
};

/// The converted model, embedded so the binary needs no data files.
const T1_JSON: &str = include_str!("../../../robots/t1/t1.json");
const T1_SOURCE: &str = "robots/t1/t1.json";

/// One server cycle, s.
pub const T1_CYCLE_S: f64 = 0.02;
/// MuJoCo steps per cycle (`n_substeps`).
pub const T1_SUBSTEPS: usize = 4;
/// The server's beam height of the torso body origin (robot.xml's torso `pos`), m.
pub const T1_BEAM_HEIGHT_M: f64 = 0.6735;
pub const T1_GRAVITY_M_S2: f64 = 9.81;

/// One body, MuJoCo's compiled values.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct T1Body {
    pub name: String,
    /// Index of the parent in `bodies()`; parents come before children. `None`: the torso.
    pub parent: Option<usize>,
    /// Body frame in the parent's frame (the torso: at the zero pose in the world).
    pub pos_m: [f64; 3],
    pub quat_wxyz: [f64; 4],
    pub mass_kg: f64,
    /// Centre of mass in the body frame.
    pub com_m: [f64; 3],
    /// Principal moments about the centre of mass.
    pub inertia_principal_kg_m2: [f64; 3],
    /// Principal axes in the body frame.
    pub inertia_quat_wxyz: [f64; 4],
    /// The full tensor about the centre of mass in the body frame, row-major.
    pub inertia_kg_m2: [f64; 9],
    /// MuJoCo's `body_invweight0` (translational 1 / kg, rotational 1 / (kg m²)): the mean
    /// diagonal of `J M⁻¹ Jᵀ` at the body's centre of mass at the model's reference pose,
    /// computed by MuJoCo's compiler (`robots/t1/convert.py`); `mj_diagApprox`'s estimate for
    /// the contact rows of the body's geoms (`T1Physics::contact_diag_approx`).
    pub body_invweight0: [f64; 2],
}

/// One hinge (MuJoCo joint of the child body `body`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct T1Joint {
    /// MuJoCo joint name (`Left_Knee_Pitch`).
    pub name: String,
    /// The server's effector name (`lle4`).
    pub effector: String,
    /// The server's perceptor name (`llj4`, from the jointpos sensor `q_llj4`).
    pub perceptor: String,
    /// The child body; the parent is its parent.
    pub body: usize,
    /// Joint position in the child body frame.
    pub pos_m: [f64; 3],
    /// Unit axis in the child body frame; positive angle = right-handed about it.
    pub axis: [f64; 3],
    pub range_rad: [f64; 2],
    /// `actuatorfrcrange`: the PD torque is clamped to +- this.
    pub force_limit_nm: f64,
    pub armature_kg_m2: f64,
    pub damping_nm_s_rad: f64,
    pub frictionloss_nm: f64,
    /// MuJoCo's `solreflimit` of the joint's limit (time constant s, damping ratio); MuJoCo's
    /// default `0.02 1`.
    pub solreflimit: [f64; 2],
    /// MuJoCo's `solimplimit` (d_min, d_max, width rad, midpoint, power); default `0.9 0.95
    /// 0.001 0.5 2`.
    pub solimplimit: [f64; 5],
    /// MuJoCo's `dof_invweight0` of the hinge (the diagonal of `M⁻¹` at the model's reference
    /// pose, computed by MuJoCo's compiler: `robots/t1/convert.py`), 1 / (kg m²): the soft
    /// limit's regularisation scale (`T1Physics::soft_limits`).
    pub dof_invweight0: f64,
}

/// Collision primitive (MuJoCo sizes: half extents, radius, half length along z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum T1Shape {
    Box { half_extents_m: [f64; 3] },
    Sphere { radius_m: f64 },
    Capsule { radius_m: f64, half_length_m: f64 },
}

#[derive(Debug, Clone, PartialEq)]
pub struct T1Collider {
    pub name: String,
    pub body: usize,
    pub shape: T1Shape,
    /// Pose in the body frame.
    pub pos_m: [f64; 3],
    pub quat_wxyz: [f64; 4],
    /// MuJoCo's (sliding, torsional, rolling); only sliding is used.
    pub friction: [f64; 3],
    /// MuJoCo's `solref` (time constant s, damping ratio); MuJoCo's default `0.02 1`.
    pub solref: [f64; 2],
    /// MuJoCo's `solimp` (d_min, d_max, width m, midpoint, power); default `0.9 0.95 0.001 0.5 2`.
    pub solimp: [f64; 5],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCollider {
    name: String,
    body: usize,
    shape: String,
    half_extents_m: Option<[f64; 3]>,
    radius_m: Option<f64>,
    half_length_m: Option<f64>,
    pos_m: [f64; 3],
    quat_wxyz: [f64; 4],
    friction: [f64; 3],
    solimp: Option<Vec<f64>>,
    solref: Option<Vec<f64>>,
}

#[derive(Deserialize)]
struct RawFile {
    bodies: Vec<T1Body>,
    joints: Vec<T1Joint>,
    colliders: Vec<RawCollider>,
    contact_exclude: Vec<[String; 2]>,
}

/// The Booster T1 model.
#[derive(Debug, Clone, PartialEq)]
pub struct T1Model {
    bodies: Vec<T1Body>,
    /// In the server's effector order (he1, he2, lae1-4, rae1-4, te1, lle1-6, rle1-6).
    joints: Vec<T1Joint>,
    colliders: Vec<T1Collider>,
    /// Body pairs that never collide (MuJoCo `<contact><exclude>`).
    contact_exclude: Vec<[usize; 2]>,
}

/// `x > 0`, false for NaN.
fn positive(x: f64) -> bool {
    x > 0.0
}

/// `x >= 0`, false for NaN.
fn non_negative(x: f64) -> bool {
    x >= 0.0
}

fn unit_quat(q: [f64; 4]) -> Option<[f64; 4]> {
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    (n > 0.5 && n < 2.0 && n.is_finite()).then(|| q.map(|x| x / n))
}

fn rot(q: [f64; 4]) -> Rotation {
    Rotation::from_xyzw(q[1] as f32, q[2] as f32, q[3] as f32, q[0] as f32).normalize()
}

fn v3(a: [f64; 3]) -> Vector {
    Vector::new(a[0] as f32, a[1] as f32, a[2] as f32)
}

fn to_f64(v: Vector) -> [f64; 3] {
    [v.x as f64, v.y as f64, v.z as f64]
}

impl T1Model {
    /// The embedded T1 of rcsssmj 0.2.1.
    pub fn builtin() -> Result<T1Model, ModelError> {
        Self::from_json_str(T1_JSON, T1_SOURCE)
    }

    /// Reads a model in the format of `robots/t1/t1.json`; `source_name` names the file in
    /// error messages (with line and column for malformed JSON).
    pub fn from_json_str(text: &str, source_name: &str) -> Result<T1Model, ModelError> {
        let raw: RawFile = serde_json::from_str(text).map_err(|e| ModelError::Parse {
            source_name: format!("{source_name}:{}:{}", e.line(), e.column()),
            message: format!("expected the T1 model format of robots/t1/t1.json: {e}"),
        })?;
        let invalid = |message: String| ModelError::Invalid {
            source_name: source_name.to_string(),
            message,
        };
        let nb = raw.bodies.len();
        if nb == 0 || raw.bodies[0].parent.is_some() {
            return Err(invalid("expected the root body (parent null) first".into()));
        }
        let mut bodies = raw.bodies;
        for (i, b) in bodies.iter_mut().enumerate() {
            if i > 0 && b.parent.is_none_or(|p| p >= i) {
                return Err(invalid(format!(
                    "body `{}`: expected a parent index below {i} (parents first)",
                    b.name
                )));
            }
            if !positive(b.mass_kg) || !b.inertia_principal_kg_m2.iter().all(|x| positive(*x)) {
                return Err(invalid(format!(
                    "body `{}`: expected a positive mass and principal inertia",
                    b.name
                )));
            }
            if !b.body_invweight0.iter().all(|x| positive(*x)) {
                return Err(invalid(format!(
                    "body `{}`: expected a positive body_invweight0 (MuJoCo's compiled \
                     translational and rotational inverse weights)",
                    b.name
                )));
            }
            b.quat_wxyz = unit_quat(b.quat_wxyz)
                .ok_or_else(|| invalid(format!("body `{}`: expected a unit quat_wxyz", b.name)))?;
            b.inertia_quat_wxyz = unit_quat(b.inertia_quat_wxyz).ok_or_else(|| {
                invalid(format!(
                    "body `{}`: expected a unit inertia_quat_wxyz",
                    b.name
                ))
            })?;
        }
        let mut jointed = vec![false; nb];
        let mut joints = raw.joints;
        for j in joints.iter_mut() {
            if j.body == 0 || j.body >= nb || std::mem::replace(&mut jointed[j.body], true) {
                return Err(invalid(format!(
                    "joint `{}`: expected a non-root body index below {nb} with one joint",
                    j.name
                )));
            }
            let n = j.axis.iter().map(|x| x * x).sum::<f64>().sqrt();
            if !positive(n) {
                return Err(invalid(format!("joint `{}`: zero axis", j.name)));
            }
            j.axis = j.axis.map(|x| x / n);
            // Written so that NaN fails every check.
            if !positive(j.range_rad[1] - j.range_rad[0])
                || !positive(j.force_limit_nm)
                || !non_negative(j.armature_kg_m2)
                || !non_negative(j.damping_nm_s_rad)
                || !non_negative(j.frictionloss_nm)
            {
                return Err(invalid(format!(
                    "joint `{}`: expected range min < max, force limit > 0, armature, damping \
                     and friction loss >= 0",
                    j.name
                )));
            }
        }
        if let Some(b) = (1..nb).find(|b| !jointed[*b]) {
            return Err(invalid(format!(
                "body `{}`: expected one hinge to its parent (welded bodies are not supported)",
                bodies[b].name
            )));
        }
        let mut colliders = Vec::with_capacity(raw.colliders.len());
        for c in raw.colliders {
            if c.body >= nb {
                return Err(invalid(format!(
                    "collider `{}`: body index {} out of range",
                    c.name, c.body
                )));
            }
            let missing = |what: &str| invalid(format!("collider `{}`: expected {what}", c.name));
            let shape = match c.shape.as_str() {
                "box" => T1Shape::Box {
                    half_extents_m: c.half_extents_m.ok_or_else(|| missing("half_extents_m"))?,
                },
                "sphere" => T1Shape::Sphere {
                    radius_m: c.radius_m.ok_or_else(|| missing("radius_m"))?,
                },
                "capsule" => T1Shape::Capsule {
                    radius_m: c.radius_m.ok_or_else(|| missing("radius_m"))?,
                    half_length_m: c.half_length_m.ok_or_else(|| missing("half_length_m"))?,
                },
                other => {
                    return Err(invalid(format!(
                        "collider `{}`: expected shape box, sphere or capsule, found `{other}`",
                        c.name
                    )));
                }
            };
            // MuJoCo's defaults where the file has none; a given one must be complete.
            let solref = match c.solref.as_deref() {
                None => [0.02, 1.0],
                Some(&[t, z]) if positive(t) && positive(z) => [t, z],
                Some(_) => return Err(missing("solref [timeconst > 0, dampratio > 0]")),
            };
            let solimp = match c.solimp.as_deref() {
                None => [0.9, 0.95, 0.001, 0.5, 2.0],
                Some(&[d0, d1, w, m, p])
                    if (0.0..=1.0).contains(&d0)
                        && (0.0..=1.0).contains(&d1)
                        && non_negative(w)
                        && (0.0..=1.0).contains(&m)
                        && p >= 1.0 =>
                {
                    [d0, d1, w, m, p]
                }
                Some(_) => {
                    return Err(missing(
                        "solimp [d_min, d_max in 0..1, width >= 0, midpoint in 0..1, power >= 1]",
                    ));
                }
            };
            colliders.push(T1Collider {
                quat_wxyz: unit_quat(c.quat_wxyz).ok_or_else(|| missing("a unit quat_wxyz"))?,
                solref,
                solimp,
                name: c.name,
                body: c.body,
                shape,
                pos_m: c.pos_m,
                friction: c.friction,
            });
        }
        let index = |n: &str| bodies.iter().position(|b| b.name == n);
        let mut contact_exclude = Vec::new();
        for [a, b] in &raw.contact_exclude {
            match (index(a), index(b)) {
                (Some(i), Some(k)) => contact_exclude.push([i, k]),
                _ => {
                    return Err(invalid(format!("contact_exclude [{a}, {b}]: unknown body")));
                }
            }
        }
        Ok(T1Model {
            bodies,
            joints,
            colliders,
            contact_exclude,
        })
    }

    pub fn bodies(&self) -> &[T1Body] {
        &self.bodies
    }
    /// In the server's effector order.
    pub fn joints(&self) -> &[T1Joint] {
        &self.joints
    }
    pub fn colliders(&self) -> &[T1Collider] {
        &self.colliders
    }
    pub fn contact_exclude(&self) -> &[[usize; 2]] {
        &self.contact_exclude
    }
    pub fn total_mass_kg(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass_kg).sum()
    }
    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }
    /// Index of a joint by its MuJoCo name, effector name or perceptor name.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints
            .iter()
            .position(|j| j.name == name || j.effector == name || j.perceptor == name)
    }

    /// World pose (position, quaternion w x y z) of every body frame with all joints at `q_rad`
    /// and the torso frame at the origin, upright.
    pub fn body_frames(&self, q_rad: &[f64]) -> Vec<([f64; 3], [f64; 4])> {
        let mut angle = vec![0.0; self.bodies.len()];
        let mut axis = vec![[0.0, 0.0, 1.0]; self.bodies.len()];
        for (j, spec) in self.joints.iter().enumerate() {
            angle[spec.body] = q_rad.get(j).copied().unwrap_or(0.0);
            axis[spec.body] = spec.axis;
        }
        let mut out: Vec<([f64; 3], [f64; 4])> = Vec::with_capacity(self.bodies.len());
        for (i, b) in self.bodies.iter().enumerate() {
            let Some(parent) = b.parent else {
                // The root: at the origin, upright (its `pos_m` is where robot.xml puts it).
                out.push(([0.0; 3], [1.0, 0.0, 0.0, 0.0]));
                continue;
            };
            let (pp, pq) = out[parent];
            let off = qrot(pq, b.pos_m);
            let (s, c) = (angle[i] / 2.0).sin_cos();
            let a = axis[i];
            let hinge = [c, s * a[0], s * a[1], s * a[2]];
            let q = qmul(qmul(pq, b.quat_wxyz), hinge);
            out.push(([pp[0] + off[0], pp[1] + off[1], pp[2] + off[2]], q));
        }
        out
    }

    /// Height of the torso body origin above the lowest collider point at the zero pose (the
    /// feet's soles): how high the torso stands on rigid ground with all joints at 0.
    pub fn standing_torso_height_m(&self) -> f64 {
        let frames = self.body_frames(&[]);
        let mut low = f64::MAX;
        for c in &self.colliders {
            let (bp, bq) = frames[c.body];
            let q = qmul(bq, c.quat_wxyz);
            let o = qrot(bq, c.pos_m);
            let centre = [bp[0] + o[0], bp[1] + o[1], bp[2] + o[2]];
            let z = match c.shape {
                T1Shape::Sphere { radius_m } => centre[2] - radius_m,
                T1Shape::Capsule {
                    radius_m,
                    half_length_m,
                } => centre[2] - qrot(q, [0.0, 0.0, half_length_m])[2].abs() - radius_m,
                T1Shape::Box { half_extents_m: h } => box_lowest_z(centre, q, h),
            };
            low = low.min(z);
        }
        -low
    }
}

/// One joint's command, the server's `(<effector> q dq kp kd tau)` in SI units. The default
/// (all zero) is a limp joint.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MotorCommand {
    pub q_rad: f64,
    pub dq_rad_s: f64,
    /// N m / rad.
    pub kp: f64,
    /// N m s / rad.
    pub kd: f64,
    pub tau_nm: f64,
}

impl MotorCommand {
    pub fn pd(q_rad: f64, kp: f64, kd: f64) -> MotorCommand {
        MotorCommand {
            q_rad,
            kp,
            kd,
            ..MotorCommand::default()
        }
    }
    /// Non-finite fields count as 0 rather than poisoning the solver.
    fn sanitized(self) -> MotorCommand {
        let f = |x: f64| if x.is_finite() { x } else { 0.0 };
        MotorCommand {
            q_rad: f(self.q_rad),
            dq_rad_s: f(self.dq_rad_s),
            kp: f(self.kp),
            kd: f(self.kd),
            tau_nm: f(self.tau_nm),
        }
    }
}

/// Solver and contact settings of the T1 world.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct T1Physics {
    /// rapier steps per 20 ms cycle (the server: 4 MuJoCo steps of 5 ms). The PD torque is
    /// recomputed before each.
    pub substeps: usize,
    /// PGS iterations per rapier step.
    pub pgs_iterations: usize,
    /// Coulomb friction of the ground (combined with `Max` with the robot's, 1.0).
    pub ground_friction: f32,
    /// Gain of the velocity motor that models MuJoCo's friction loss (a zero-velocity motor
    /// whose torque is capped at the joint's `frictionloss`); 1e6 makes it a hard constraint
    /// within that cap, i.e. dry friction.
    pub frictionloss_gain: f32,
    /// Contacts between the robot's own parts (MuJoCo: on, except parent-child pairs and the
    /// `<exclude>` pairs).
    pub self_contacts: bool,
    /// Natural frequency of rapier's contact softness (both `contact_softness` and
    /// `static_contact_softness`), Hz. MuJoCo's T1 feet are very soft (`solimp 0.015 1 0.015`:
    /// the soles sink about 7 mm standing); rapier's defaults (30 / 60 Hz) make them rigid, and
    /// then agent.py's squat walks forward and falls. 15 Hz sinks the soles 5.7 mm and follows
    /// the squat reference (crates/sim/README.md, "The Booster T1").
    pub contact_hz: f32,
    /// Damping ratio of that softness (rapier's default 10).
    pub contact_damping_ratio: f32,
    /// Force-dependent slip of every contact (vendored rapier's `contact_slip`, ODE's
    /// `dContactSlip`), m/s of sliding per N of friction force; 0 = rigid Coulomb friction.
    /// MuJoCo's contacts are soft in the tangent directions too (a friction row reaches only
    /// the impedance's fraction of its reference acceleration), so its feet creep under shear.
    /// 1e-3 (measured from MuJoCo's states, `scripts/t1_fidelity.py`: joints RMS 10 cycles
    /// after a get-up state 2.90 -> 1.51 deg, torso 15 -> 13 mm; stand, squat, falls
    /// unchanged within 0.02 deg).
    pub contact_slip_m_s_per_n: f32,
    /// Give the torso's rapier body its frame at the torso's centre of mass (MuJoCo's torso
    /// frame moved by its `com_m`, 12 cm; every readout still reports MuJoCo's torso frame).
    /// rapier's multibody treats its free root's linear velocity as the velocity of the
    /// root's centre of mass in the dynamics but integrates it at the root's frame origin, so
    /// with the two apart a tumbling robot's centre of mass drifts in free flight (0.7 m/s
    /// per 0.5 s at 4 rad/s, `tests/t1.rs`); with them together the two agree. Off: the
    /// frames of sessions 4-5.
    pub root_frame_at_com: bool,
    /// MuJoCo's soft normal contact (vendored rapier patch 24, `SoftNormalContact`): each
    /// robot collider's normal rows follow MuJoCo's regularised constraint with its `solref`
    /// and `solimp` (the robot's geoms have priority over the floor on the server, so theirs
    /// apply), instead of rapier's rigid rows with their position bias and softness
    /// (`contact_hz`, `contact_damping_ratio` then act on no robot contact).
    pub soft_normal: bool,
    /// MuJoCo's soft friction (vendored rapier patch 25, `SoftNormalContact::
    /// pyramidal_friction`; needs `soft_normal`): each robot collider's contact points are
    /// MuJoCo's pyramidal cone (rcsssmj's `cone`, condim 3, `impratio` 1), four soft edge rows
    /// `J_n ± μ J_t` with the point's impedance, reference `-b J_e v - k d r`, regularisation
    /// `2 μ² (1 - d) / d · (1 + μ²) A_n` and the pyramid's Coulomb cap, in place of rapier's
    /// friction rows and their constant slip (`contact_slip_m_s_per_n` then acts on no robot
    /// contact).
    pub soft_friction: bool,
    /// MuJoCo's soft joint limits (vendored rapier patch 28, `SoftJointLimit`): a hinge beyond
    /// its range at a step's start gets MuJoCo's soft limit row (each joint's `solreflimit`,
    /// `solimplimit`, `dof_invweight0` from `robots/t1/t1.json`: `a_ref = -b v - k d(r) r`,
    /// `R = (1 - d) / d · dof_invweight0`, no position bias) instead of rapier's hard limit
    /// row, and its friction-loss motor is not clamped to the range. Off: rapier's hard limits
    /// of sessions 4-10.
    pub soft_limits: bool,
    /// MuJoCo's `diagApprox` in the pyramid's regularisation (vendored rapier patch 30,
    /// `SoftNormalContact::body_invweight0`; acts with `soft_friction`): `R = 2 μ² (1 - d) /
    /// d · (1 + μ²) tran` with MuJoCo's `tran = body_invweight0` of the collider's body
    /// (`robots/t1/t1.json`, from the compiled model; plus the ball's `1 / m` against the
    /// ball, 0 against the floor), as `mj_diagApprox` does, instead of the point's exact `A_n
    /// = J_n M⁻¹ J_nᵀ`. Only `R` changes; the edges are still solved with their exact `J_e
    /// M⁻¹ J_eᵀ`.
    pub contact_diag_approx: bool,
}

impl Default for T1Physics {
    fn default() -> Self {
        T1Physics {
            substeps: T1_SUBSTEPS,
            pgs_iterations: 8,
            ground_friction: 1.0,
            frictionloss_gain: 1e6,
            self_contacts: true,
            contact_hz: 15.0,
            contact_damping_ratio: 10.0,
            contact_slip_m_s_per_n: 1e-3,
            root_frame_at_com: true,
            soft_normal: true,
            soft_friction: true,
            soft_limits: true,
            contact_diag_approx: true,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct T1Config {
    /// The server's default (parallel) loop: the command given to `step` k acts in step k+1.
    /// Off: it acts in step k (`--sequential`, and rcsssmj driven in-process).
    pub action_delay: bool,
    pub physics: T1Physics,
}

impl Default for T1Config {
    fn default() -> Self {
        T1Config {
            action_delay: true,
            physics: T1Physics::default(),
        }
    }
}

/// What the T1 senses after a cycle (the server's perception: values of the start of the
/// cycle's last 5 ms step), plus ground truth of the same instant.
#[derive(Debug, Clone, PartialEq)]
pub struct T1Perception {
    /// Simulation time at the end of the cycle (the server's `(time (now t))`), s.
    pub time_s: f64,
    /// Joint angles in effector order, rad (`HJ ax`, which the server sends in deg).
    pub joint_rad: Vec<f64>,
    /// Joint velocities, rad/s (`HJ vx`).
    pub joint_vel_rad_s: Vec<f64>,
    /// Torso angular velocity in the torso frame, rad/s (`GYR`).
    pub gyro_rad_s: [f64; 3],
    /// Torso-origin acceleration minus gravity in the torso frame, m/s^2 (`ACC`; standing:
    /// about (0, 0, +9.81)). A finite difference over one 5 ms step.
    pub accel_m_s2: [f64; 3],
    /// Torso body origin (the `torso` site), world, m.
    pub torso_pos_m: [f64; 3],
    /// Torso orientation (torso frame -> world), w x y z (`torso_quat`).
    pub torso_quat_wxyz: [f64; 4],
    /// World z of the torso's up axis: 1 upright, 0 lying.
    pub torso_up_z: f64,
}

impl T1Perception {
    /// At rest, upright at the origin, `n` joints at 0, time 0.
    pub fn new(n: usize) -> Self {
        T1Perception {
            time_s: 0.0,
            joint_rad: vec![0.0; n],
            joint_vel_rad_s: vec![0.0; n],
            gyro_rad_s: [0.0; 3],
            accel_m_s2: [0.0, 0.0, T1_GRAVITY_M_S2],
            torso_pos_m: [0.0; 3],
            torso_quat_wxyz: [1.0, 0.0, 0.0, 0.0],
            torso_up_z: 1.0,
        }
    }
}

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

/// The T1's mechanical state in MuJoCo's coordinates: its free joint (torso body origin and
/// orientation, the origin's linear velocity and the angular velocity, both in the world frame;
/// MuJoCo's `qvel` has the angular one in the torso frame) and the 23 hinges in effector order.
#[derive(Debug, Clone, PartialEq)]
pub struct T1MechState {
    pub torso_pos_m: [f64; 3],
    pub torso_quat_wxyz: [f64; 4],
    pub torso_linvel_m_s: [f64; 3],
    pub torso_angvel_rad_s: [f64; 3],
    pub joint_rad: Vec<f64>,
    pub joint_vel_rad_s: Vec<f64>,
}

/// One robot's part of a saved world state.
#[derive(Clone)]
struct RobotSaved {
    commands: Vec<MotorCommand>,
    pending: Vec<MotorCommand>,
    perception: T1Perception,
    prev_origin_vel: [f64; 3],
}

/// A saved T1 world state ([`T1World::save_state`]); opaque.
#[derive(Clone)]
pub struct T1WorldState {
    phys: Physics,
    robots: Vec<RobotSaved>,
    time_s: f64,
    diverged: bool,
}

/// The most robots one world holds: the collision groups give each robot one bit beside the
/// bits of the model's excluded bodies (6 for the T1), 32 bits in all.
pub const T1_MAX_ROBOTS: usize = 26;

/// One T1 of a world: its rapier handles, its commands and its perception.
struct Robot {
    bodies: Vec<RigidBodyHandle>,
    torso: RigidBodyHandle,
    multibody: MultibodyIndex,
    /// Multibody link id per joint.
    links: Vec<usize>,
    /// Per joint: (parent body handle, child body handle).
    joint_bodies: Vec<(RigidBodyHandle, RigidBodyHandle)>,
    /// The last commands given ([`T1World::set_robot_commands`]); sticky.
    commands: Vec<MotorCommand>,
    /// With the action delay: the commands that act in the next step.
    pending: Vec<MotorCommand>,
    perception: T1Perception,
    prev_origin_vel: [f64; 3],
    /// Scratch (no allocation in `step`).
    applied: Vec<MotorCommand>,
    torque: Vec<f64>,
}

/// One T1, or a team of N T1s, on a flat ground, stepped in the server's 20 ms cycle. A team
/// is one rapier world ([`T1World::with_robots`]): the robots collide with each other (every
/// part with every part of another robot, as rcsssmj's MuJoCo world, where all collision geoms
/// have `contype`/`conaffinity` 1) and with the ball; each has its own commands, perception and
/// placement. The one-robot methods (`step`, `beam`, `perception`, ...) act on robot 0; the
/// `robot_*` ones take a robot index.
pub struct T1World {
    cfg: T1Config,
    model: T1Model,
    params: IntegrationParameters,
    pipeline: PhysicsPipeline,
    ccd: CCDSolver,
    phys: Physics,
    /// The world as built (zero pose, at the beam height, at rest).
    fresh: Physics,
    robots: Vec<Robot>,
    /// Where the torso's rapier frame sits in MuJoCo's torso frame (its centre of mass, or 0:
    /// `T1Physics::root_frame_at_com`); the rapier frame has MuJoCo's orientation.
    root_offset: Vector,
    time_s: f64,
    diverged: bool,
    /// RCSSServerMJ's ball, after [`T1World::add_ball`] (`t1/ball.rs`).
    ball: Option<ball::Ball>,
}

/// The collision groups of the model's excluded bodies (MuJoCo `<contact><exclude>`), per
/// robot: each excluded body kind has a bit, each robot a bit. An excluded body of robot `r`
/// is a member of its kind's bit and of `r`'s bit, and filters out its partners' kind bits
/// and `r`'s bit: so two partners of one robot share no (member, filter) bit and never touch,
/// while a pair across robots always has the other robot's bit in common, and non-partners of
/// one robot their kind bits. With one robot these decide every pair as the kind bits alone
/// did (sessions 1-7).
struct ExcludeGroups {
    /// Per body: its kind's bit.
    kind_bit: Vec<Option<u32>>,
    /// The first robot bit.
    robot_bit0: u32,
}

impl ExcludeGroups {
    fn new(model: &T1Model) -> ExcludeGroups {
        let mut kind_bit = vec![None; model.bodies().len()];
        let mut next_bit = 0u32;
        for pair in model.contact_exclude() {
            for b in pair {
                if kind_bit[*b].is_none() && next_bit < 32 {
                    kind_bit[*b] = Some(1u32 << next_bit);
                    next_bit += 1;
                }
            }
        }
        ExcludeGroups {
            kind_bit,
            robot_bit0: next_bit,
        }
    }

    fn max_robots(&self) -> usize {
        (32 - self.robot_bit0) as usize
    }

    /// The groups of a collider of `body` on robot `r`.
    fn groups(&self, model: &T1Model, body: usize, r: usize) -> InteractionGroups {
        let mut filter = Group::ALL;
        let mut member = Group::ALL;
        if let Some(bit) = self.kind_bit[body] {
            let robot = 1u32 << (self.robot_bit0 + r as u32);
            member = Group::from_bits_truncate(bit | robot);
            filter &= !Group::from_bits_truncate(robot);
            for [a, b] in model.contact_exclude() {
                let other = if *a == body {
                    Some(*b)
                } else if *b == body {
                    Some(*a)
                } else {
                    None
                };
                if let Some(bit) = other.and_then(|o| self.kind_bit[o]) {
                    filter &= !Group::from_bits_truncate(bit);
                }
            }
        }
        InteractionGroups::new(member, filter, InteractionTestMode::And)
    }
}

/// Inserts robot `r` into `phys`, its torso origin at (x, y, beam height), upright, facing +x,
/// all joints at 0, at rest.
fn build_robot(
    phys: &mut Physics,
    model: &T1Model,
    ps: &T1Physics,
    groups: &ExcludeGroups,
    root_offset: Vector,
    r: usize,
    at: [f64; 2],
) -> Result<Robot, SimError> {
    let frames = model.body_frames(&[]);
    // Body i's frame offset in its MuJoCo frame (only the torso's moves).
    let offset = |i: usize| if i == 0 { root_offset } else { Vector::ZERO };
    let mut bodies = Vec::with_capacity(model.bodies().len());
    for (i, b) in model.bodies().iter().enumerate() {
        let (p, q) = frames[i];
        let pos = v3([p[0] + at[0], p[1] + at[1], p[2] + T1_BEAM_HEIGHT_M]) + rot(q) * offset(i);
        let mprops = MassProperties::with_principal_inertia_frame(
            v3(b.com_m) - offset(i),
            b.mass_kg as f32,
            v3(b.inertia_principal_kg_m2),
            rot(b.inertia_quat_wxyz),
        );
        let h = phys.bodies.insert(
            RigidBodyBuilder::dynamic()
                .pose(Pose::from_parts(pos, rot(q)))
                .additional_mass_properties(mprops)
                .can_sleep(false),
        );
        bodies.push(h);
    }
    for c in model.colliders() {
        let builder = match c.shape {
            T1Shape::Box { half_extents_m: h } => {
                ColliderBuilder::cuboid(h[0] as f32, h[1] as f32, h[2] as f32)
            }
            T1Shape::Sphere { radius_m } => ColliderBuilder::ball(radius_m as f32),
            T1Shape::Capsule {
                radius_m,
                half_length_m,
            } => ColliderBuilder::capsule_z(half_length_m as f32, radius_m as f32),
        };
        let mut col = builder
            .position(Pose::from_parts(
                v3(c.pos_m) - offset(c.body),
                rot(c.quat_wxyz),
            ))
            .density(0.0)
            .friction(c.friction[0] as f32)
            .friction_combine_rule(CoefficientCombineRule::Max)
            .collision_groups(groups.groups(model, c.body, r))
            .build();
        if ps.soft_normal {
            col.set_soft_normal(Some(SoftNormalContact {
                timeconst: c.solref[0] as f32,
                dampratio: c.solref[1] as f32,
                solimp: c.solimp.map(|x| x as f32),
                pyramidal_friction: ps.soft_friction,
                body_invweight0: ps
                    .contact_diag_approx
                    .then(|| model.bodies()[c.body].body_invweight0[0] as f32),
            }));
        }
        phys.colliders
            .insert_with_parent(col, bodies[c.body], &mut phys.bodies);
    }
    // Each body's mass properties now (rapier would derive them from the colliders and the
    // additional ones at the first step only; `set_mech_state` reads them before that).
    for h in &bodies {
        phys.bodies[*h].recompute_mass_properties_from_colliders(&phys.colliders);
    }
    // Joints in body order (parents first).
    let mut joint_handles = Vec::with_capacity(model.joints().len());
    let mut joint_bodies = Vec::with_capacity(model.joints().len());
    let mut order: Vec<usize> = (0..model.joints().len()).collect();
    order.sort_by_key(|&j| model.joints()[j].body);
    let mut handle_of = vec![None; model.joints().len()];
    for j in order {
        let s = &model.joints()[j];
        let child = &model.bodies()[s.body];
        let parent = child
            .parent
            .expect("validated: jointed bodies have parents");
        // rapier's free axis is the joint frame's x: frames that map x to the hinge axis.
        let f = Rotation::from_rotation_arc(Vector::X, v3(s.axis).normalize());
        // Parent side: the child's frame at the zero angle, then the joint position.
        let cq = rot(child.quat_wxyz);
        let frame1 = Pose::from_parts(v3(child.pos_m) + cq * v3(s.pos_m) - offset(parent), cq * f);
        let frame2 = Pose::from_parts(v3(s.pos_m), f);
        let joint = GenericJointBuilder::new(JointAxesMask::LOCKED_REVOLUTE_AXES)
            .local_frame1(frame1)
            .local_frame2(frame2)
            .limits(
                JointAxis::AngX,
                [s.range_rad[0] as f32, s.range_rad[1] as f32],
            )
            .motor_model(JointAxis::AngX, MotorModel::AccelerationBased)
            .motor_velocity(JointAxis::AngX, 0.0, ps.frictionloss_gain)
            .motor_max_force(JointAxis::AngX, s.frictionloss_nm as f32)
            .contacts_enabled(false)
            .soft_limits(ps.soft_limits.then(|| SoftJointLimit {
                timeconst: s.solreflimit[0] as f32,
                dampratio: s.solreflimit[1] as f32,
                solimp: s.solimplimit.map(|x| x as f32),
                invweight0: s.dof_invweight0 as f32,
            }))
            .build();
        let h = phys
            .multibody_joints
            .insert(bodies[parent], bodies[s.body], joint, true)
            .ok_or_else(|| ModelError::Invalid {
                source_name: T1_SOURCE.into(),
                message: format!("joint `{}` would close a loop", s.name),
            })?;
        handle_of[j] = Some(h);
    }
    for (j, s) in model.joints().iter().enumerate() {
        let parent = model.bodies()[s.body].parent.expect("validated");
        joint_bodies.push((bodies[parent], bodies[s.body]));
        joint_handles.push(handle_of[j].expect("inserted"));
    }
    let torso = bodies[0];
    let multibody = phys
        .multibody_joints
        .rigid_body_link(torso)
        .expect("torso in the multibody")
        .multibody;
    let links: Vec<usize> = joint_handles
        .iter()
        .map(|h| phys.multibody_joints.get(*h).expect("joint").1)
        .collect();
    let mb = phys
        .multibody_joints
        .get_multibody_mut(multibody)
        .expect("multibody");
    mb.set_self_contacts_enabled(ps.self_contacts);
    // MuJoCo's per-DoF damping (implicit in rapier as in MuJoCo's Euler integrator) and
    // armature (added to the mass matrix diagonal, as MuJoCo does). The free root has none
    // (rapier's default is 0.1 on every angular DoF).
    mb.damping_mut().fill(0.0);
    mb.armature_mut().fill(0.0);
    for (j, s) in model.joints().iter().enumerate() {
        let dof = mb.link(links[j]).expect("link").assembly_id();
        mb.damping_mut()[dof] = s.damping_nm_s_rad as f32;
        mb.armature_mut()[dof] = s.armature_kg_m2 as f32;
    }
    mb.forward_kinematics(&phys.bodies, true);
    mb.update_rigid_bodies(&mut phys.bodies, true);
    let n = model.joints().len();
    Ok(Robot {
        bodies,
        torso,
        multibody,
        links,
        joint_bodies,
        commands: vec![MotorCommand::default(); n],
        pending: vec![MotorCommand::default(); n],
        perception: T1Perception::new(n),
        prev_origin_vel: [0.0; 3],
        applied: vec![MotorCommand::default(); n],
        torque: vec![0.0; n],
    })
}

impl Robot {
    /// The torso's velocity now, world: (its rapier frame origin's linear velocity, its
    /// angular velocity), from the multibody's free-root generalized velocity. rapier writes
    /// the links' velocities into their rigid bodies only at the start of the next step, so
    /// after a step `rb.linvel()`/`angvel()` still hold the velocity of the last 5 ms step's
    /// start: read there, GYR and ACC lagged MuJoCo's by one step (the Nao's one-cycle lag,
    /// `World::update_perception`, was the same).
    fn torso_velocity(&self, phys: &Physics) -> (Vector, Vector) {
        let v = phys.multibody_joints[self.multibody].generalized_velocity();
        (Vector::new(v[0], v[1], v[2]), Vector::new(v[3], v[4], v[5]))
    }

    /// Velocity of the torso body origin (the `torso` site), world.
    fn origin_vel(&self, phys: &Physics, root_offset: Vector) -> [f64; 3] {
        let rb = &phys.bodies[self.torso];
        let (lin, w) = self.torso_velocity(phys);
        let r = self.torso_origin(phys, root_offset) - rb.translation();
        to_f64(lin + w.cross(r))
    }

    /// The torso body origin (MuJoCo's torso frame, the `torso` site), world.
    fn torso_origin(&self, phys: &Physics, root_offset: Vector) -> Vector {
        let rb = &phys.bodies[self.torso];
        rb.translation() - *rb.rotation() * root_offset
    }

    fn update_perception(
        &mut self,
        phys: &Physics,
        root_offset: Vector,
        dt: f64,
        time_s: f64,
        at_rest: bool,
    ) {
        let rb = &phys.bodies[self.torso];
        let r = *rb.rotation();
        let inv = r.inverse();
        let vel = self.origin_vel(phys, root_offset);
        let angvel = self.torso_velocity(phys).1;
        let origin = self.torso_origin(phys, root_offset);
        let p = &mut self.perception;
        p.time_s = time_s;
        let mb = &phys.multibody_joints[self.multibody];
        for (j, l) in self.links.iter().enumerate() {
            let link = mb.link(*l).expect("link");
            p.joint_rad[j] = link.joint.coords()[3] as f64;
            p.joint_vel_rad_s[j] = mb.joint_velocity(link)[0] as f64;
        }
        p.gyro_rad_s = to_f64(inv * angvel);
        let acc = if at_rest {
            [0.0, 0.0, T1_GRAVITY_M_S2]
        } else {
            let pv = self.prev_origin_vel;
            [
                (vel[0] - pv[0]) / dt,
                (vel[1] - pv[1]) / dt,
                (vel[2] - pv[2]) / dt + T1_GRAVITY_M_S2,
            ]
        };
        p.accel_m_s2 = to_f64(inv * v3(acc));
        p.torso_pos_m = to_f64(origin);
        p.torso_quat_wxyz = [r.w as f64, r.x as f64, r.y as f64, r.z as f64];
        p.torso_up_z = (r * Vector::Z).z as f64;
        self.prev_origin_vel = vel;
    }

    /// PD torques from the current state, clamped, applied as equal and opposite torques on
    /// the joint's child and parent bodies (a pure generalized force on the hinge DoF).
    fn apply_pd_torques(&mut self, phys: &mut Physics, model: &T1Model) {
        let mb = &phys.multibody_joints[self.multibody];
        for (j, spec) in model.joints().iter().enumerate() {
            let link = mb.link(self.links[j]).expect("link");
            let q = link.joint.coords()[3] as f64;
            let dq = mb.joint_velocity(link)[0] as f64;
            let c = &self.applied[j];
            let t = c.kp * (c.q_rad - q) + c.kd * (c.dq_rad_s - dq) + c.tau_nm;
            self.torque[j] = t.clamp(-spec.force_limit_nm, spec.force_limit_nm);
        }
        for h in &self.bodies {
            phys.bodies[*h].reset_torques(false);
        }
        for (j, spec) in model.joints().iter().enumerate() {
            let (parent, child) = self.joint_bodies[j];
            let axis = *phys.bodies[child].rotation() * v3(spec.axis);
            let t = axis * self.torque[j] as f32;
            phys.bodies[child].add_torque(t, false);
            phys.bodies[parent].add_torque(-t, false);
        }
    }

    fn joint_rad(&self, phys: &Physics) -> Vec<f64> {
        let mb = &phys.multibody_joints[self.multibody];
        self.links
            .iter()
            .map(|l| mb.link(*l).expect("link").joint.coords()[3] as f64)
            .collect()
    }

    fn saved(&self) -> RobotSaved {
        RobotSaved {
            commands: self.commands.clone(),
            pending: self.pending.clone(),
            perception: self.perception.clone(),
            prev_origin_vel: self.prev_origin_vel,
        }
    }

    fn restore(&mut self, s: &RobotSaved) {
        self.commands.clone_from(&s.commands);
        self.pending.clone_from(&s.pending);
        self.perception.clone_from(&s.perception);
        self.prev_origin_vel = s.prev_origin_vel;
    }
}

impl T1World {
    pub fn new(cfg: &T1Config) -> Result<T1World, SimError> {
        Self::with_model(T1Model::builtin()?, cfg)
    }

    /// One T1.
    pub fn with_model(model: T1Model, cfg: &T1Config) -> Result<T1World, SimError> {
        Self::with_robots(model, cfg, 1)
    }

    /// A team of `n` T1s (1 to [`T1_MAX_ROBOTS`]) in one world, the ball's world when
    /// [`T1World::add_ball`] is called. Robot `r` starts (and [`T1World::reset`] returns it)
    /// at (0, `r` m), upright at the beam height, facing +x; place them where they belong with
    /// [`T1World::beam_robot`] or [`T1World::place_robot`]. With `n` = 1 this is the one-robot
    /// world of [`T1World::with_model`], bit for bit.
    pub fn with_robots(model: T1Model, cfg: &T1Config, n: usize) -> Result<T1World, SimError> {
        let ps = cfg.physics;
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
        // The server's field is a plane at z = 0: a thick box here (robust against deep
        // penetration).
        let ground = phys
            .bodies
            .insert(RigidBodyBuilder::fixed().translation(Vector::new(0.0, 0.0, -0.5)));
        phys.colliders.insert_with_parent(
            ColliderBuilder::cuboid(50.0, 50.0, 0.5)
                .friction(ps.ground_friction)
                .friction_combine_rule(CoefficientCombineRule::Max),
            ground,
            &mut phys.bodies,
        );
        let groups = ExcludeGroups::new(&model);
        let max = groups.max_robots().min(T1_MAX_ROBOTS);
        if n == 0 || n > max {
            return Err(SimError::from(ModelError::Invalid {
                source_name: T1_SOURCE.into(),
                message: format!("a T1 world holds 1 to {max} robots, asked for {n}"),
            }));
        }
        let root_offset = if ps.root_frame_at_com {
            v3(model.bodies()[0].com_m)
        } else {
            Vector::ZERO
        };
        let mut robots = Vec::with_capacity(n);
        for r in 0..n {
            robots.push(build_robot(
                &mut phys,
                &model,
                &ps,
                &groups,
                root_offset,
                r,
                [0.0, r as f64],
            )?);
        }

        let mut params = IntegrationParameters {
            dt: (T1_CYCLE_S / ps.substeps.max(1) as f64) as f32,
            num_solver_iterations: 1,
            num_internal_pgs_iterations: ps.pgs_iterations.max(1),
            contact_slip: ps.contact_slip_m_s_per_n.max(0.0),
            ..IntegrationParameters::default()
        };
        for soft in [
            &mut params.contact_softness,
            &mut params.static_contact_softness,
        ] {
            soft.natural_frequency = ps.contact_hz;
            soft.damping_ratio = ps.contact_damping_ratio;
        }

        let mut w = T1World {
            cfg: cfg.clone(),
            params,
            pipeline: PhysicsPipeline::new(),
            ccd: CCDSolver::new(),
            fresh: phys.clone(),
            phys,
            robots,
            root_offset,
            time_s: 0.0,
            diverged: false,
            ball: None,
            model,
        };
        w.reset();
        Ok(w)
    }

    pub fn model(&self) -> &T1Model {
        &self.model
    }
    pub fn config(&self) -> &T1Config {
        &self.cfg
    }
    pub fn num_joints(&self) -> usize {
        self.model.joints().len()
    }
    /// The robots in this world.
    pub fn num_robots(&self) -> usize {
        self.robots.len()
    }
    pub fn time_s(&self) -> f64 {
        self.time_s
    }
    /// Robot 0's perception.
    pub fn perception(&self) -> &T1Perception {
        &self.robots[0].perception
    }
    /// Robot `r`'s perception (after the last step or placement). Panics if `r` is not a robot
    /// of this world, as every `robot_*` method.
    pub fn robot_perception(&self, r: usize) -> &T1Perception {
        &self.robots[r].perception
    }

    /// The start of a trial: the server's beam to (0, 0) facing +x (all joints 0, torso origin
    /// at 0.6735 m, everything at rest), no command pending (limp joints until the first one
    /// acts), time 0. A team: every robot back to its start (robot `r` at (0, `r` m)).
    pub fn reset(&mut self) {
        self.phys.clone_from(&self.fresh);
        self.pipeline = PhysicsPipeline::new();
        self.time_s = 0.0;
        self.diverged = false;
        if let Some(b) = self.ball.as_mut() {
            b.reset_sensed();
        }
        let dt = self.params.dt as f64;
        for robot in &mut self.robots {
            robot.commands.fill(MotorCommand::default());
            robot.pending.fill(MotorCommand::default());
            robot.prev_origin_vel = [0.0; 3];
            robot.update_perception(&self.phys, self.root_offset, dt, 0.0, true);
        }
    }

    /// The server's beam: torso origin at (x, y, 0.6735 m), upright, facing `yaw_deg`
    /// (0 = +x); all joint angles and every velocity zeroed. The pending command is kept.
    pub fn beam(&mut self, x_m: f64, y_m: f64, yaw_deg: f64) {
        self.beam_robot(0, x_m, y_m, yaw_deg);
    }

    /// [`T1World::beam`] for robot `r`.
    pub fn beam_robot(&mut self, r: usize, x_m: f64, y_m: f64, yaw_deg: f64) {
        self.place_pose(
            r,
            Pose::from_parts(
                Vector::new(x_m as f32, y_m as f32, T1_BEAM_HEIGHT_M as f32),
                Rotation::from_rotation_z((yaw_deg as f32).to_radians()),
            ),
        );
    }

    /// The monitor's placement (rcsssmj's `place_at` + `init_joints`): torso origin at `pos_m`
    /// with orientation `quat_wxyz` (torso -> world; normalised, identity if degenerate), e.g.
    /// lying for a get-up; all joint angles and every velocity zeroed. The pending command is
    /// kept. Non-finite numbers: nothing happens.
    pub fn place(&mut self, pos_m: [f64; 3], quat_wxyz: [f64; 4]) {
        self.place_robot(0, pos_m, quat_wxyz);
    }

    /// [`T1World::place`] for robot `r`.
    pub fn place_robot(&mut self, r: usize, pos_m: [f64; 3], quat_wxyz: [f64; 4]) {
        if !pos_m.iter().chain(&quat_wxyz).all(|v| v.is_finite()) {
            return;
        }
        let q = unit_quat(quat_wxyz).unwrap_or([1.0, 0.0, 0.0, 0.0]);
        self.place_pose(r, Pose::from_parts(v3(pos_m), rot(q)));
    }

    /// `pose` is the torso origin's (MuJoCo's torso frame); the rapier body sits at the
    /// torso's centre of mass (`root_offset`, see `T1Physics::root_frame_at_com`).
    fn place_pose(&mut self, r: usize, origin: Pose) {
        let pose = Pose::from_parts(
            origin.translation + origin.rotation * self.root_offset,
            origin.rotation,
        );
        let robot = &mut self.robots[r];
        self.phys.bodies[robot.torso].set_position(pose, true);
        let mb = self
            .phys
            .multibody_joints
            .get_multibody_mut(robot.multibody)
            .expect("multibody");
        let mut disp = vec![0.0f32; mb.ndofs()];
        for l in &robot.links {
            let link = mb.link(*l).expect("link");
            disp[link.assembly_id()] = -link.joint.coords()[3];
        }
        mb.apply_displacements(&disp);
        mb.generalized_velocity_mut().fill(0.0);
        mb.forward_kinematics(&self.phys.bodies, true);
        mb.update_rigid_bodies(&mut self.phys.bodies, true);
        for h in &robot.bodies {
            let rb = &mut self.phys.bodies[*h];
            rb.set_linvel(Vector::ZERO, true);
            rb.set_angvel(Vector::ZERO, true);
        }
        self.sync_colliders(r);
        self.sense_placed(r, [0.0; 3]);
    }

    /// Robot `r`'s perception of a state just placed (no step taken), `prev_origin_vel` being
    /// the velocity its accelerometer differences against.
    fn sense_placed(&mut self, r: usize, prev_origin_vel: [f64; 3]) {
        let robot = &mut self.robots[r];
        robot.prev_origin_vel = prev_origin_vel;
        robot.update_perception(
            &self.phys,
            self.root_offset,
            self.params.dt as f64,
            self.time_s,
            true,
        );
    }

    /// Moves robot `r`'s colliders to where its bodies now are, after a teleport (see
    /// `World::sync_colliders`: rapier moves colliders with their bodies only inside a step,
    /// and its contact recycling would reuse the old pose's contacts).
    fn sync_colliders(&mut self, r: usize) {
        crate::world::sync_colliders(
            &self.phys.bodies,
            &mut self.phys.colliders,
            &self.robots[r].bodies,
        );
    }

    /// One 20 ms cycle with one command per joint (effector order) for robot 0; the other
    /// robots of a team keep their last commands ([`T1World::set_robot_commands`]).
    pub fn step(&mut self, commands: &[MotorCommand]) -> Result<&T1Perception, SimError> {
        self.set_robot_commands(0, commands)?;
        self.step_team()?;
        Ok(&self.robots[0].perception)
    }

    /// Robot `r`'s commands from the next [`T1World::step_team`] on (sticky: they stay until
    /// the next call; with the action delay they act one step later). One per joint; non-finite
    /// fields count as 0.
    pub fn set_robot_commands(
        &mut self,
        r: usize,
        commands: &[MotorCommand],
    ) -> Result<(), SimError> {
        let n = self.num_joints();
        if commands.len() != n {
            return Err(SimError::CommandCount {
                expected: n,
                got: commands.len(),
            });
        }
        for (p, c) in self.robots[r].commands.iter_mut().zip(commands) {
            *p = c.sanitized();
        }
        Ok(())
    }

    /// One 20 ms cycle of the whole world, every robot on its commands
    /// ([`T1World::set_robot_commands`]); the perceptions are then
    /// [`T1World::robot_perception`].
    pub fn step_team(&mut self) -> Result<(), SimError> {
        if self.diverged {
            return Err(SimError::Diverged {
                time_s: self.time_s,
                what: "stepped after an error; reset first".into(),
            });
        }
        let delay = self.cfg.action_delay;
        for robot in &mut self.robots {
            if delay {
                robot.applied.copy_from_slice(&robot.pending);
                robot.pending.copy_from_slice(&robot.commands);
            } else {
                robot.applied.copy_from_slice(&robot.commands);
            }
        }
        let substeps = self.cfg.physics.substeps.max(1);
        let dt = self.params.dt as f64;
        for s in 0..substeps {
            if s + 1 == substeps {
                // The server's sensors are evaluated at the start of the last step.
                for robot in &mut self.robots {
                    robot.update_perception(&self.phys, self.root_offset, dt, self.time_s, false);
                }
            }
            self.ball_substep(s + 1 == substeps);
            for robot in &mut self.robots {
                robot.apply_pd_torques(&mut self.phys, &self.model);
            }
            self.advance()?;
        }
        for robot in &mut self.robots {
            robot.perception.time_s = self.time_s;
        }
        Ok(())
    }

    /// Mutable rapier integration parameters, for experiments (contact softness, solver).
    pub fn integration_parameters_mut(&mut self) -> &mut IntegrationParameters {
        &mut self.params
    }

    /// The last PD torques applied to robot 0, N m, effector order.
    pub fn joint_torques_nm(&self) -> &[f64] {
        &self.robots[0].torque
    }

    /// The last PD torques applied to robot `r`, N m, effector order.
    pub fn robot_joint_torques_nm(&self, r: usize) -> &[f64] {
        &self.robots[r].torque
    }

    fn advance(&mut self) -> Result<(), SimError> {
        let gravity = Vector::new(0.0, 0.0, -T1_GRAVITY_M_S2 as f32);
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
                &(),
                &(),
            )
        }));
        self.time_s += T1_CYCLE_S / self.cfg.physics.substeps.max(1) as f64;
        if let Err(p) = res {
            self.diverged = true;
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
        for (r, robot) in self.robots.iter().enumerate() {
            for h in &robot.bodies {
                let rb = &self.phys.bodies[*h];
                let p = rb.translation();
                if !(p.is_finite()
                    && rb.linvel().is_finite()
                    && rb.rotation().is_finite()
                    && rb.angvel().is_finite())
                {
                    self.diverged = true;
                    return Err(SimError::Diverged {
                        time_s: self.time_s,
                        what: Self::whose(r, "non-finite body state"),
                    });
                }
                if p.length() > 1.0e3 {
                    self.diverged = true;
                    return Err(SimError::Diverged {
                        time_s: self.time_s,
                        what: Self::whose(r, &format!("a body flew to {p:?}")),
                    });
                }
            }
        }
        Ok(())
    }

    /// A divergence message, naming the robot in a team.
    fn whose(r: usize, what: &str) -> String {
        if r == 0 {
            what.to_string()
        } else {
            format!("robot {r}: {what}")
        }
    }

    /// Joint angles now (ground truth, not 5 ms old), rad.
    pub fn true_joint_rad(&self) -> Vec<f64> {
        self.robots[0].joint_rad(&self.phys)
    }

    /// Robot `r`'s joint angles now (ground truth), rad.
    pub fn robot_true_joint_rad(&self, r: usize) -> Vec<f64> {
        self.robots[r].joint_rad(&self.phys)
    }

    /// Torso origin now (ground truth), world, m.
    pub fn true_torso_pos_m(&self) -> [f64; 3] {
        self.robot_true_torso_pos_m(0)
    }

    /// Robot `r`'s torso origin now (ground truth), world, m.
    pub fn robot_true_torso_pos_m(&self, r: usize) -> [f64; 3] {
        to_f64(self.robots[r].torso_origin(&self.phys, self.root_offset))
    }

    /// World pose of every body frame now: (name, origin, quaternion w x y z).
    pub fn body_poses(&self) -> impl Iterator<Item = (&str, [f64; 3], [f64; 4])> {
        self.robot_body_poses(0)
    }

    /// [`T1World::body_poses`] of robot `r`.
    pub fn robot_body_poses(&self, r: usize) -> impl Iterator<Item = (&str, [f64; 3], [f64; 4])> {
        self.model.bodies().iter().enumerate().map(move |(i, b)| {
            let (p, q) = self.robot_body_pose(r, i);
            (b.name.as_str(), p, q)
        })
    }

    /// World pose of body `body` (model index) of robot `r` now: (origin, w x y z).
    pub fn robot_body_pose(&self, r: usize, body: usize) -> ([f64; 3], [f64; 4]) {
        let robot = &self.robots[r];
        let h = robot.bodies[body];
        let rb = &self.phys.bodies[h];
        let q = rb.rotation();
        let origin = if h == robot.torso {
            robot.torso_origin(&self.phys, self.root_offset)
        } else {
            rb.translation()
        };
        (
            to_f64(origin),
            [q.w as f64, q.x as f64, q.y as f64, q.z as f64],
        )
    }

    /// Everything that decides how the world goes on; [`T1World::restore_state`] continues
    /// bit for bit.
    pub fn save_state(&self) -> T1WorldState {
        T1WorldState {
            phys: self.phys.clone(),
            robots: self.robots.iter().map(Robot::saved).collect(),
            time_s: self.time_s,
            diverged: self.diverged,
        }
    }

    /// Continues from `s`, a state saved from this world (the same robots).
    pub fn restore_state(&mut self, s: &T1WorldState) {
        self.phys.clone_from(&s.phys);
        for (robot, saved) in self.robots.iter_mut().zip(&s.robots) {
            robot.restore(saved);
        }
        self.time_s = s.time_s;
        self.diverged = s.diverged;
    }

    /// The T1's rapier multibody with the world's rigid bodies, for tests of the vendored
    /// rapier's mass-matrix assembly (`Multibody::skillopt_assemble_mass_matrices`).
    #[doc(hidden)]
    pub fn multibody_and_bodies(&self) -> (&Multibody, &RigidBodySet) {
        let mb = self
            .phys
            .multibody_joints
            .get_multibody(self.robots[0].multibody)
            .expect("the T1's multibody");
        (mb, &self.phys.bodies)
    }

    /// The mechanical state now, in MuJoCo's coordinates (the free joint and the 23 hinges).
    pub fn mech_state(&self) -> T1MechState {
        self.robot_mech_state(0)
    }

    /// [`T1World::mech_state`] of robot `r`.
    pub fn robot_mech_state(&self, r: usize) -> T1MechState {
        let robot = &self.robots[r];
        let rb = &self.phys.bodies[robot.torso];
        let q = rb.rotation();
        let mb = &self.phys.multibody_joints[robot.multibody];
        T1MechState {
            torso_pos_m: to_f64(robot.torso_origin(&self.phys, self.root_offset)),
            torso_quat_wxyz: [q.w as f64, q.x as f64, q.y as f64, q.z as f64],
            torso_linvel_m_s: robot.origin_vel(&self.phys, self.root_offset),
            torso_angvel_rad_s: to_f64(robot.torso_velocity(&self.phys).1),
            joint_rad: robot.joint_rad(&self.phys),
            joint_vel_rad_s: robot
                .links
                .iter()
                .map(|l| mb.joint_velocity(mb.link(*l).expect("link"))[0] as f64)
                .collect(),
        }
    }

    /// Puts the robot in `s` (e.g. MuJoCo's state of the same instant, for a step-by-step
    /// comparison: `scripts/t1_fidelity.py`): the torso pose and velocity, every joint angle
    /// (clamped to its range with rapier's hard limits, `T1Physics::soft_limits` off; as given
    /// with MuJoCo's soft ones) and velocity; every body's pose and velocity follow. The pending
    /// command, the time and the perception's accelerometer history are kept; the perception
    /// is refreshed (accelerometer at rest). Fails on a wrong joint count or a non-finite value.
    pub fn set_mech_state(&mut self, s: &T1MechState) -> Result<(), SimError> {
        self.set_robot_mech_state(0, s)
    }

    /// [`T1World::set_mech_state`] for robot `r`.
    pub fn set_robot_mech_state(&mut self, r: usize, s: &T1MechState) -> Result<(), SimError> {
        let n = self.num_joints();
        if s.joint_rad.len() != n || s.joint_vel_rad_s.len() != n {
            return Err(SimError::CommandCount {
                expected: n,
                got: s.joint_rad.len().min(s.joint_vel_rad_s.len()),
            });
        }
        let finite = s.torso_pos_m.iter().all(|x| x.is_finite())
            && s.torso_linvel_m_s.iter().all(|x| x.is_finite())
            && s.torso_angvel_rad_s.iter().all(|x| x.is_finite())
            && s.joint_rad
                .iter()
                .chain(&s.joint_vel_rad_s)
                .all(|x| x.is_finite());
        let Some(quat) = unit_quat(s.torso_quat_wxyz).filter(|_| finite) else {
            return Err(SimError::Diverged {
                time_s: self.time_s,
                what: "set_mech_state: a non-finite value or a zero quaternion".into(),
            });
        };
        let r_q = rot(quat);
        let robot = &self.robots[r];
        self.phys.bodies[robot.torso].set_position(
            Pose::from_parts(v3(s.torso_pos_m) + r_q * self.root_offset, r_q),
            true,
        );
        let mb = self
            .phys
            .multibody_joints
            .get_multibody_mut(robot.multibody)
            .expect("multibody");
        let mut disp = vec![0.0f32; mb.ndofs()];
        // With MuJoCo's soft limits a joint beyond its range is a state MuJoCo has (the soft
        // limit lets it pass); rapier's hard limits need it inside.
        let soft_limits = self.cfg.physics.soft_limits;
        for (j, l) in robot.links.iter().enumerate() {
            let link = mb.link(*l).expect("link");
            let [lo, hi] = self.model.joints()[j].range_rad;
            let q = if soft_limits {
                s.joint_rad[j]
            } else {
                s.joint_rad[j].clamp(lo, hi)
            };
            disp[link.assembly_id()] = q as f32 - link.joint.coords()[3];
        }
        mb.apply_displacements(&disp);
        mb.forward_kinematics(&self.phys.bodies, true);
        mb.update_rigid_bodies(&mut self.phys.bodies, true);
        self.sync_colliders(r);
        let robot = &self.robots[r];
        let mb = self
            .phys
            .multibody_joints
            .get_multibody_mut(robot.multibody)
            .expect("multibody");
        // Generalized velocity: the free root's first 3 DoFs are the velocity of the torso's
        // rapier frame origin (world), the next 3 its angular velocity (world); one DoF per
        // hinge.
        let mut v = vec![0.0f32; mb.ndofs()];
        let w = v3(s.torso_angvel_rad_s);
        let lin = v3(s.torso_linvel_m_s) + w.cross(r_q * self.root_offset);
        v[..3].copy_from_slice(&[lin.x, lin.y, lin.z]);
        v[3..6].copy_from_slice(&[w.x, w.y, w.z]);
        for (j, l) in robot.links.iter().enumerate() {
            v[mb.link(*l).expect("link").assembly_id()] = s.joint_vel_rad_s[j] as f32;
        }
        mb.generalized_velocity_mut()
            .iter_mut()
            .zip(&v)
            .for_each(|(a, b)| *a = *b);
        // Each body's velocity from its Jacobian (linear: of its centre of mass; the root's
        // row is its origin's, as rapier's own velocity update writes it).
        let gv = mb.generalized_velocity().into_owned();
        let mut vels = Vec::with_capacity(mb.num_links());
        for link in mb.links() {
            let jv = mb.body_jacobian(link.link_id()) * &gv;
            vels.push((
                link.rigid_body_handle(),
                Vector::new(jv[0], jv[1], jv[2]),
                Vector::new(jv[3], jv[4], jv[5]),
            ));
        }
        for (h, lin, ang) in vels {
            let rb = &mut self.phys.bodies[h];
            rb.set_linvel(lin, true);
            rb.set_angvel(ang, true);
        }
        let v = self.robots[r].origin_vel(&self.phys, self.root_offset);
        self.sense_placed(r, v);
        Ok(())
    }

    /// Which robot and body a collider belongs to (`None`: the ground or the ball).
    fn owner(&self, c: ColliderHandle) -> Option<(usize, usize)> {
        let parent = self.phys.colliders.get(c).and_then(|c| c.parent())?;
        self.robots.iter().enumerate().find_map(|(r, robot)| {
            robot
                .bodies
                .iter()
                .position(|h| *h == parent)
                .map(|b| (r, b))
        })
    }

    /// A contact party's name: robot 0's bodies by their names, another robot's as
    /// `r<index>/<name>` (`r1/Trunk`), else `ball` or `ground`.
    fn contact_party_name(&self, c: ColliderHandle) -> String {
        match self.owner(c) {
            Some((0, b)) => self.model.bodies()[b].name.clone(),
            Some((r, b)) => format!("r{r}/{}", self.model.bodies()[b].name),
            None if Some(c) == self.ball.map(|b| b.collider_handle()) => "ball".to_string(),
            None => "ground".to_string(),
        }
    }

    /// Normal force of every contact pair touching a robot now, N, as (body, body or
    /// `ground`/`ball`, force): the impulses of the last 5 ms step over its length. Robot 0's
    /// bodies by their names, another robot's as `r<index>/<name>` (`r1/Trunk`).
    pub fn contact_normal_forces(&self) -> Vec<(String, String, f64)> {
        let name = |c| self.contact_party_name(c);
        let dt = self.params.dt as f64;
        self.phys
            .narrow_phase
            .contact_pairs()
            .filter(|p| p.has_any_active_contact())
            .filter(|p| self.owner(p.collider1).is_some() || self.owner(p.collider2).is_some())
            .map(|p| {
                let f = p.total_impulse_magnitude() as f64 / dt;
                (name(p.collider1), name(p.collider2), f)
            })
            .collect()
    }

    /// Every contact point of a pair touching a robot in the last 5 ms step, as (body, body or
    /// `ground`/`ball`, signed distance at the step's start in m (negative: penetrating),
    /// normal force N: the point's normal impulse over the step's length), named as in
    /// [`Self::contact_normal_forces`]; the points of a pair with no active contact are left
    /// out.
    pub fn contact_points(&self) -> Vec<(String, String, f64, f64)> {
        let name = |c| self.contact_party_name(c);
        let dt = self.params.dt as f64;
        let mut out = Vec::new();
        for p in self
            .phys
            .narrow_phase
            .contact_pairs()
            .filter(|p| p.has_any_active_contact())
            .filter(|p| self.owner(p.collider1).is_some() || self.owner(p.collider2).is_some())
        {
            let (a, b) = (name(p.collider1), name(p.collider2));
            for m in p.solver_manifolds() {
                for pt in &m.points {
                    out.push((
                        a.clone(),
                        b.clone(),
                        pt.dist as f64,
                        pt.data.impulse as f64 / dt,
                    ));
                }
            }
        }
        out
    }

    /// The total normal force between robots `a` and `b` (a != b) over the last 5 ms step, N:
    /// the sum over the contact pairs of a part of one with a part of the other.
    pub fn robot_contact_force_n(&self, a: usize, b: usize) -> f64 {
        let dt = self.params.dt as f64;
        self.phys
            .narrow_phase
            .contact_pairs()
            .filter(|p| p.has_any_active_contact())
            .filter(|p| {
                let (o1, o2) = (self.owner(p.collider1), self.owner(p.collider2));
                matches!((o1, o2), (Some((r1, _)), Some((r2, _)))
                    if (r1 == a && r2 == b) || (r1 == b && r2 == a))
            })
            .map(|p| p.total_impulse_magnitude() as f64 / dt)
            .sum()
    }

    /// FNV-1a over the bits of every body's pose and velocity (every robot's and the ball's).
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
}

/// A T1 world a trial can be played on: beamed, stepped one 20 ms cycle at a time with one
/// PD command per joint, read through a [`T1Perception`]. skillopt's [`T1World`] is one;
/// a session with the real RCSSServerMJ (`skillopt_rcssservermj::ServerWorld`) is the other,
/// so the T1 trial flow (`skillopt_trial::t1`) is written once for both.
pub trait T1Env {
    /// What can go wrong stepping it (diverged physics, a server that stops answering).
    type Error: std::error::Error + Send + Sync + 'static;

    /// The start of a trial: the robot beamed to `(x_m, y_m)` facing `yaw_deg` (0 = the
    /// world's +x; a server adds its own origin), every joint at 0 and at rest, limp
    /// until the first command acts; [`T1Perception::time_s`] counts from here (0).
    fn reset_beam(&mut self, x_m: f64, y_m: f64, yaw_deg: f64) -> Result<(), Self::Error>;

    /// One cycle with one command per joint (effector order); the perception after it.
    /// The command acts one cycle late (the server's default loop).
    fn step_cycle(&mut self, commands: &[MotorCommand]) -> Result<&T1Perception, Self::Error>;

    /// The last perception (after [`T1Env::reset_beam`]: the beamed pose).
    fn perception(&self) -> &T1Perception;
}

impl T1Env for T1World {
    type Error = SimError;

    fn reset_beam(&mut self, x_m: f64, y_m: f64, yaw_deg: f64) -> Result<(), SimError> {
        self.reset();
        self.beam(x_m, y_m, yaw_deg);
        Ok(())
    }

    fn step_cycle(&mut self, commands: &[MotorCommand]) -> Result<&T1Perception, SimError> {
        self.step(commands)
    }

    fn perception(&self) -> &T1Perception {
        T1World::perception(self)
    }
}

/// Booster Robotics' "prepare" stand (booster_gym deploy/configs/T1.yaml, as quoted by
/// shared/rcssservermj/agent.py): target angles (rad), kp (N m/rad), kd (N m s/rad) per joint in
/// effector order.
pub const PREPARE_STAND: [(f64, f64, f64); 23] = [
    (0.0, 5.0, 0.1),
    (0.0, 5.0, 0.1),
    (0.25, 40.0, 0.5),
    (-1.4, 50.0, 1.5),
    (0.0, 20.0, 0.2),
    (-0.5, 10.0, 0.2),
    (0.25, 40.0, 0.5),
    (1.4, 50.0, 1.5),
    (0.0, 20.0, 0.2),
    (0.5, 10.0, 0.2),
    (0.0, 100.0, 5.0),
    (-0.1, 350.0, 7.5),
    (0.0, 350.0, 7.5),
    (0.0, 180.0, 3.0),
    (0.2, 350.0, 5.5),
    (-0.1, 450.0, 0.5),
    (0.0, 450.0, 0.5),
    (-0.1, 350.0, 7.5),
    (0.0, 350.0, 7.5),
    (0.0, 180.0, 3.0),
    (0.2, 350.0, 5.5),
    (-0.1, 450.0, 0.5),
    (0.0, 450.0, 0.5),
];

/// The prepare stand as commands.
pub fn prepare_stand_commands() -> Vec<MotorCommand> {
    PREPARE_STAND
        .iter()
        .map(|&(q, kp, kd)| MotorCommand::pd(q, kp, kd))
        .collect()
}
