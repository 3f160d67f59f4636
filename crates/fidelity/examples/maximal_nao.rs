//! Experiment (docs/fidelity.md, "The feet: SimSpark's joints give"): the Nao in maximal
//! coordinates, as ODE has it: 23 rigid bodies held by rapier impulse joints (positions
//! integrated per body, joint errors corrected by a bias: ODE's ERP), not one multibody. The
//! bodies, colliders, joints, motors and limits are built as `World`'s `build_robot` builds
//! them; the FCP get-ups then run closed loop as `closed_loop_fcp` runs them (2010-player fall,
//! then FCP's procedure, one-cycle action delay, no noise).
//!
//!     cargo run --release -p skillopt-fidelity --example maximal_nao -- [TYPE] [back|front] [ERP] [PGS]
//!     (env ZETA: the joints' damping ratio, default 1; rapier ties the joints' CFM to it)
//!
//! Measured (session 8): rapier's PGS does not hold this robot up. Standing in the zero pose
//! with zero commands, the torso is at 0.204 m after 0.5 s with 32 iterations (ERP 0.99),
//! 0.260 m with 200, 0.3955 m with 1,000 (SimSpark: 0.3839 m), and with ODE's ERP 0.2 it
//! collapses or comes apart at any iteration count (ZETA 1: joints 0.1-1 m apart; ZETA 100,
//! 1,000 iterations: 0.326 m). ODE solves the same system exactly (`dWorldStep`), so an
//! ODE-like Nao needs a direct solver for the joint rows, not rapier's impulse joints.

use rapier3d::prelude::*;
use skillopt_fidelity::{fcp_dir, limits_of, repo_root};
use skillopt_sim::model::RobotModel;
use skillopt_sim::{StartState, World, WorldConfig};
use skillopt_skills::fcp::{FcpGetUp, GetUpObservation};
use skillopt_skills::{Behavior, Player, PlayerOptions};

const H: f32 = 0.02;

struct Nao {
    islands: IslandManager,
    broad: BroadPhaseBvh,
    narrow: NarrowPhase,
    bodies: RigidBodySet,
    colliders: ColliderSet,
    impulse: ImpulseJointSet,
    multi: MultibodyJointSet,
    pipeline: PhysicsPipeline,
    ccd: CCDSolver,
    params: IntegrationParameters,
    handles: Vec<RigidBodyHandle>,
    joints: Vec<ImpulseJointHandle>,
    /// per joint: parent, child body index, axis
    spec: Vec<(usize, usize, Vector)>,
    torso: usize,
    prev_v: Vector,
    feet: [ColliderHandle; 2],
}

impl Nao {
    fn new(robot_type: u8, erp: f32, pgs: usize) -> Nao {
        let w = {
            let mut w = World::new(&WorldConfig {
                robot_type,
                ..WorldConfig::default()
            })
            .unwrap();
            w.reset(StartState::StandingZero, 0);
            w
        };
        let model: &RobotModel = w.model();
        let poses: Vec<([f64; 3], [f64; 4])> = w.link_poses().map(|(_, p, q)| (p, q)).collect();
        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let ground =
            bodies.insert(RigidBodyBuilder::fixed().translation(Vector::new(0.0, 0.0, -0.5)));
        colliders.insert_with_parent(
            ColliderBuilder::cuboid(50.0, 50.0, 0.5)
                .friction(1.0)
                .friction_combine_rule(CoefficientCombineRule::Max),
            ground,
            &mut bodies,
        );
        let v3 = |a: [f64; 3]| Vector::new(a[0] as f32, a[1] as f32, a[2] as f32);
        let mut handles = Vec::new();
        let mut cols = Vec::new();
        // Robot parts collide with the ground only (group 2 sees group 1).
        let groups =
            InteractionGroups::new(Group::GROUP_2, Group::GROUP_1, InteractionTestMode::And);
        for (b, (p, q)) in model.bodies().iter().zip(&poses) {
            let rot = Rotation::from_xyzw(q[0] as f32, q[1] as f32, q[2] as f32, q[3] as f32);
            let mprops = MassProperties::new(Vector::ZERO, b.mass_kg as f32, v3(b.inertia_kg_m2));
            let h = bodies.insert(
                RigidBodyBuilder::dynamic()
                    .pose(Pose::from_parts(v3(*p), rot))
                    .additional_mass_properties(mprops)
                    .linear_damping(0.0)
                    .angular_damping(0.0)
                    .can_sleep(false),
            );
            let c = b.collider.then(|| {
                let shape = skillopt_sim::world::collider_builder(&b.geometry);
                colliders.insert_with_parent(
                    shape
                        .density(0.0)
                        .friction(1.0)
                        .friction_combine_rule(CoefficientCombineRule::Max)
                        .collision_groups(groups),
                    h,
                    &mut bodies,
                )
            });
            handles.push(h);
            cols.push(c);
        }
        // ODE's ERP e per step as rapier's joint spring: erp = h w / (h w + 2 zeta), w = 2 pi f.
        let zeta: f32 = std::env::var("ZETA")
            .ok()
            .map_or(1.0, |v| v.parse().unwrap());
        let hz = 2.0 * zeta * erp / ((1.0 - erp) * H * std::f32::consts::TAU);
        let soft = SpringCoefficients::new(hz, zeta);
        let mut impulse = ImpulseJointSet::new();
        let mut joints = Vec::new();
        let mut spec = Vec::new();
        for s in model.joints() {
            let pa = model.bodies()[s.parent_body].pos_m;
            let ca = model.bodies()[s.child_body].pos_m;
            let a = s.anchor_m;
            let axis = v3(s.axis).normalize();
            let joint = RevoluteJointBuilder::new(axis)
                .local_anchor1(v3([a[0] - pa[0], a[1] - pa[1], a[2] - pa[2]]))
                .local_anchor2(v3([a[0] - ca[0], a[1] - ca[1], a[2] - ca[2]]))
                .limits([s.min_deg.to_radians() as f32, s.max_deg.to_radians() as f32])
                .motor_model(MotorModel::AccelerationBased)
                .motor_velocity(0.0, 1e6)
                .motor_max_force(s.max_torque_nm as f32)
                .softness(soft)
                .contacts_enabled(false);
            joints.push(impulse.insert(handles[s.parent_body], handles[s.child_body], joint, true));
            spec.push((s.parent_body, s.child_body, axis));
        }
        let lfoot = model
            .bodies()
            .iter()
            .position(|b| b.name == "lfoot")
            .unwrap();
        let rfoot = model
            .bodies()
            .iter()
            .position(|b| b.name == "rfoot")
            .unwrap();
        let torso = model
            .bodies()
            .iter()
            .position(|b| b.name == "torso")
            .unwrap();
        let params = IntegrationParameters {
            dt: H,
            num_solver_iterations: 1,
            num_internal_pgs_iterations: pgs,
            static_contact_softness: SpringCoefficients::new(60.0, 10.0),
            warmstart_joints: true,
            ..Default::default()
        };
        Nao {
            islands: IslandManager::new(),
            broad: BroadPhaseBvh::new(),
            narrow: NarrowPhase::new(),
            bodies,
            colliders,
            impulse,
            multi: MultibodyJointSet::new(),
            pipeline: PhysicsPipeline::new(),
            ccd: CCDSolver::new(),
            params,
            handles,
            joints,
            spec,
            torso,
            prev_v: Vector::ZERO,
            feet: [cols[lfoot].unwrap(), cols[rfoot].unwrap()],
        }
    }

    fn joint_deg(&self) -> Vec<f64> {
        self.spec
            .iter()
            .map(|&(p, c, axis)| {
                let qp = *self.bodies[self.handles[p]].rotation();
                let qc = *self.bodies[self.handles[c]].rotation();
                let r = qp.inverse() * qc;
                let v = Vector::new(r.x, r.y, r.z);
                (2.0 * (v.dot(axis)).atan2(r.w)).to_degrees() as f64
            })
            .map(|d| {
                if d > 180.0 {
                    d - 360.0
                } else if d < -180.0 {
                    d + 360.0
                } else {
                    d
                }
            })
            .collect()
    }

    fn step(&mut self, cmd_rad_s: &[f64]) {
        for (h, &v) in self.joints.iter().zip(cmd_rad_s) {
            let j = self.impulse.get_mut(*h, true).unwrap();
            j.data.set_motor_velocity(JointAxis::AngX, v as f32, 1e6);
        }
        self.prev_v = self.bodies[self.handles[self.torso]].linvel();
        self.pipeline.step(
            Vector::new(0.0, 0.0, -9.81),
            &self.params,
            &mut self.islands,
            &mut self.broad,
            &mut self.narrow,
            &mut self.bodies,
            &mut self.colliders,
            &mut self.impulse,
            &mut self.multi,
            &mut SoftBodySet::new(),
            &mut self.ccd,
            &(),
            &(),
        );
    }

    fn observe(&self) -> ([f64; 3], [f64; 3], f64, f64) {
        let t = &self.bodies[self.handles[self.torso]];
        let inv = t.rotation().inverse();
        let g = inv * t.angvel();
        let a = inv * ((t.linvel() - self.prev_v) / H + Vector::new(0.0, 0.0, 9.81));
        let up = (*t.rotation() * Vector::Z).z;
        (
            [g.x as f64, g.y as f64, g.z as f64].map(|w| w.to_degrees()),
            [a.x as f64, a.y as f64, a.z as f64],
            t.translation().z as f64,
            up as f64,
        )
    }

    /// Largest anchor separation over the joints, mm.
    fn worst_joint_gap_mm(&self) -> f64 {
        let mut worst = 0.0f64;
        for h in &self.joints {
            let j = &self.impulse.get(*h).unwrap();
            let p1 = self.bodies[j.body1()]
                .position()
                .transform_point(j.data.local_anchor1());
            let p2 = self.bodies[j.body2()]
                .position()
                .transform_point(j.data.local_anchor2());
            worst = worst.max(((p1 - p2).length() * 1000.0) as f64);
        }
        worst
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let robot_type: u8 = args.first().map_or(1, |a| a.parse().unwrap());
    let back = args.get(1).is_none_or(|s| s == "back");
    let erp: f32 = args.get(2).map_or(0.2, |a| a.parse().unwrap());
    let pgs: usize = args.get(3).map_or(32, |a| a.parse().unwrap());
    let limits = limits_of(robot_type).unwrap();
    let fall = Behavior::load(repo_root().join("behaviors/common").join(if back {
        "FallBack.xml"
    } else {
        "FallFront.xml"
    }))
    .unwrap();
    let getup = Behavior::load(fcp_dir().join(format!(
        "r{robot_type}/Get_Up_{}.xml",
        if back { "Back" } else { "Front" }
    )))
    .unwrap();
    let mut player = Player::try_new(
        &fall,
        &limits,
        0.02,
        PlayerOptions {
            gain_per_cycle: 0.8,
            ..PlayerOptions::default()
        },
    )
    .unwrap();
    let (b, f) = if back {
        (Some(&getup), None)
    } else {
        (None, Some(&getup))
    };
    let mut fcp = FcpGetUp::new(&limits, b, f).unwrap();
    let mut nao = Nao::new(robot_type, erp, pgs);
    // Settle standing (a maximal-coordinate robot starts with its joints exact).
    let zero = vec![0.0; limits.len()];
    for _ in 0..25 {
        nao.step(&zero);
    }
    let (_, _, z, _) = nao.observe();
    println!(
        "type {robot_type} {} erp {erp} pgs {pgs}: standing torso {z:.4} m, joint gap {:.2} mm",
        if back { "back" } else { "front" },
        nao.worst_joint_gap_mm()
    );
    let mut pending = zero.clone();
    let mut k = 0;
    let mut worst_gap = 0.0f64;
    while k < 500 && !player.finished() {
        let s = nao.joint_deg();
        let v = player.step(&s).velocities_rad_s.clone();
        nao.step(&pending);
        pending = v;
        k += 1;
    }
    let (_, _, z, up) = nao.observe();
    println!("after the fall ({k} cycles): torso {z:.3} m, up_z {up:.3}");
    let mut cycles = 0;
    for _ in 0..2000 {
        let (gyro, acc, z, up) = nao.observe();
        let jd = nao.joint_deg();
        let obs = GetUpObservation {
            joint_deg: &jd,
            gyro_deg_s: gyro,
            accel_m_s2: acc,
            torso_height_m: z,
            torso_up_z: up,
        };
        let Some(cmd) = fcp.cycle(&obs) else { break };
        let cmd = cmd.to_vec();
        nao.step(&pending);
        pending = cmd;
        worst_gap = worst_gap.max(nao.worst_joint_gap_mm());
        cycles += 1;
        if cycles % 10 == 0 {
            let (_, _, z, up) = nao.observe();
            let fz: Vec<String> = nao
                .feet
                .iter()
                .map(|c| format!("{:?}", nao.narrow.contact_pairs_with(*c).count()))
                .collect();
            println!(
                "  cycle {cycles:4}: torso {z:.3} m up_z {up:.3} gap {:.2} mm feet pairs {}",
                nao.worst_joint_gap_mm(),
                fz.join("/")
            );
        }
    }
    let o = fcp.outcome();
    println!(
        "outcome: {:?}; worst joint gap in the get-up {worst_gap:.1} mm",
        o.map(|o| (o.up, o.up_time_s, o.skill_cycles))
    );
}
