//! ODE's joint stops (vendored rapier's `ode_joint_stops`, VENDORED.md change 11), as
//! `PhysicsSettings::with_ode_stops` sets them for SimSpark's hinges (stop ERP 0.8, CFM 1e-8,
//! bounce 1, fudge factor 1e-5): checked on a single limited hinge against ODE's rule
//! (`dxJointLimitMotor::addLimot`), then on the Nao against SimSpark's golden trace
//! arm_swing_t1 (rows 43-46: the shoulder pitch passes its -120 deg stop by 0.72 deg within a
//! cycle and bounces back by the 3.9 deg it came in with).

use rapier3d::prelude::*;
use skillopt_sim::{
    OdeJointStops, PhysicsSettings, SIMSPARK_JOINT_STOPS, StartState, World, WorldConfig, joint_id,
};

const DT: f32 = 0.02;
const LIMITS: [f32; 2] = [-0.5, 0.5];

/// A weightless two-body multibody: a heavy free root and one hinge (z axis, limits +-0.5
/// rad, velocity motor with a 10 N m cap) to a 1 kg link.
struct Hinge {
    bodies: RigidBodySet,
    colliders: ColliderSet,
    multibodies: MultibodyJointSet,
    link: MultibodyJointHandle,
    params: IntegrationParameters,
    pipeline: PhysicsPipeline,
    islands: IslandManager,
    broad_phase: BroadPhaseBvh,
    narrow_phase: NarrowPhase,
    impulse_joints: ImpulseJointSet,
    soft_bodies: SoftBodySet,
    ccd: CCDSolver,
}

impl Hinge {
    fn new(stops: Option<OdeJointStops>, pos: f32, vel: f32, motor_vel: f32, fmax: f32) -> Self {
        let mut bodies = RigidBodySet::new();
        let colliders = ColliderSet::new();
        let mut multibodies = MultibodyJointSet::new();
        let root = bodies.insert(RigidBodyBuilder::dynamic().additional_mass_properties(
            MassProperties::new(Vector::ZERO, 1.0e3, Vector::new(1.0e3, 1.0e3, 1.0e3)),
        ));
        let child = bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(0.2, 0.0, 0.0))
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    1.0,
                    Vector::new(0.01, 0.01, 0.01),
                )),
        );
        let joint = RevoluteJointBuilder::new(Vector::Z)
            .local_anchor2(Vector::new(-0.2, 0.0, 0.0))
            .limits(LIMITS)
            .motor_model(MotorModel::AccelerationBased)
            .motor_velocity(motor_vel, 1e6)
            .motor_max_force(fmax);
        let link = multibodies.insert(root, child, joint, true).unwrap();
        let (mb, id) = multibodies.get_mut(link).unwrap();
        let dof = mb.link(id).unwrap().assembly_id();
        let mut disp = vec![0.0; mb.ndofs()];
        disp[dof] = pos;
        mb.apply_displacements(&disp);
        mb.generalized_velocity_mut()[dof] = vel;
        mb.forward_kinematics(&bodies, false);
        mb.update_rigid_bodies(&mut bodies, true);
        let params = IntegrationParameters {
            dt: DT,
            num_solver_iterations: 1,
            num_internal_pgs_iterations: 32,
            ode_joint_stops: stops,
            ..Default::default()
        };
        Hinge {
            bodies,
            colliders,
            multibodies,
            link,
            params,
            pipeline: PhysicsPipeline::new(),
            islands: IslandManager::new(),
            broad_phase: BroadPhaseBvh::new(),
            narrow_phase: NarrowPhase::new(),
            impulse_joints: ImpulseJointSet::new(),
            soft_bodies: SoftBodySet::new(),
            ccd: CCDSolver::new(),
        }
    }

    /// The hinge angle (rad) and rate (rad/s).
    fn state(&self) -> (f32, f32) {
        let (mb, id) = self.multibodies.get(self.link).unwrap();
        let l = mb.link(id).unwrap();
        (
            l.joint.coords()[3],
            mb.generalized_velocity()[l.assembly_id()],
        )
    }

    fn step(&mut self) -> (f32, f32) {
        self.pipeline.step(
            Vector::ZERO,
            &self.params,
            &mut self.islands,
            &mut self.broad_phase,
            &mut self.narrow_phase,
            &mut self.bodies,
            &mut self.colliders,
            &mut self.impulse_joints,
            &mut self.multibodies,
            &mut self.soft_bodies,
            &mut self.ccd,
            &(),
            &(),
        );
        self.state()
    }
}

fn stops(bounce: f32, fudge_factor: f32) -> Option<OdeJointStops> {
    Some(OdeJointStops {
        bounce,
        fudge_factor,
        ..SIMSPARK_JOINT_STOPS
    })
}

#[test]
fn a_joint_beyond_its_stop_is_pushed_back_by_the_stop_erp() {
    // 0.1 rad below the low stop, at rest, no motor: ODE's row drives the joint inward at
    // stop_erp / dt x 0.1 = 4 rad/s, so one step corrects 80 % of the error (bounce needs an
    // incoming velocity).
    let mut h = Hinge::new(stops(1.0, 1e-5), LIMITS[0] - 0.1, 0.0, 0.0, 0.0);
    let (q, v) = h.step();
    assert!((v - 4.0).abs() < 1e-3, "rate {v} rad/s, ODE 4");
    assert!((q - (LIMITS[0] - 0.02)).abs() < 1e-4, "angle {q}");
}

#[test]
fn a_joint_hitting_its_stop_bounces_with_the_stop_bounce() {
    // Just beyond the low stop, coming in at 3 rad/s: bounce 1 sends it back at 3 rad/s
    // (larger than the ERP's 0.04), bounce 0.5 at 1.5 rad/s.
    for (bounce, out) in [(1.0, 3.0), (0.5, 1.5)] {
        let mut h = Hinge::new(stops(bounce, 1e-5), LIMITS[0] - 0.001, -3.0, 0.0, 0.0);
        let (_, v) = h.step();
        assert!(
            (v - out).abs() < 2e-3,
            "bounce {bounce}: rate {v}, ODE {out}"
        );
    }
    // rapier's own stop stops the joint (its bias is removed from the velocity it keeps).
    let mut h = Hinge::new(None, LIMITS[0] - 0.001, -3.0, 0.0, 0.0);
    let (_, v) = h.step();
    assert!(v.abs() < 0.1, "rapier's stop: rate {v}");
}

#[test]
fn a_joint_inside_its_range_passes_the_stop_within_a_step() {
    // 0.01 rad inside, driven into the low stop at 6 rad/s by a motor strong enough to reach
    // it in one step: ODE's motor is not clamped to the limits and no stop row exists this
    // step, so the joint ends 0.11 rad beyond the stop; rapier clamps the motor's target so
    // the joint lands on the stop.
    let start = LIMITS[0] + 0.01;
    let (q_ode, _) = Hinge::new(stops(1.0, 1e-5), start, 0.0, -6.0, 1000.0).step();
    let (q_rapier, _) = Hinge::new(None, start, 0.0, -6.0, 1000.0).step();
    assert!(
        (q_ode - (start - 6.0 * DT)).abs() < 1e-3,
        "ODE stops: {q_ode}, expected {}",
        start - 6.0 * DT
    );
    assert!(
        (q_rapier - LIMITS[0]).abs() < 1e-3,
        "rapier's stop: {q_rapier}"
    );
}

#[test]
fn a_motor_at_its_stop_driven_away_applies_only_the_fudged_force() {
    // At the low stop, at rest, the motor asks for +6 rad/s (away) with 10 N m. ODE applies
    // fudge_factor x 10 N m as a constant torque (the stop row does not pull back), so the
    // rate after one step is proportional to the fudge factor; rapier's motor row pushes with
    // all of its force.
    let rate = |fudge: f32| {
        let mut h = Hinge::new(stops(1.0, fudge), LIMITS[0], 0.0, 6.0, 10.0);
        h.step().1
    };
    let simspark = rate(1e-5);
    let tenth = rate(1e-1);
    assert!(simspark > 0.0, "pushed away from the stop: {simspark}");
    let ratio = simspark / tenth;
    assert!(
        (ratio / 1e-4 - 1.0).abs() < 0.02,
        "rate ratio {ratio} ({simspark} / {tenth}), expected 1e-4"
    );
    // The torque is constant, so the rate grows as 10 N m x fudge x dt / inertia: with the
    // fudge 0.1 (1 N m) and the link's 0.01 + 1 x 0.2^2 kg m^2 about the hinge, ~0.4 rad/s.
    assert!((0.3..0.5).contains(&tenth), "fudge 0.1: {tenth} rad/s");
    // rapier's motor row applies its full 10 N m (it cannot reach 6 rad/s in one step): ten
    // times the rate of the fudge 0.1.
    let (_, v_rapier) = Hinge::new(None, LIMITS[0], 0.0, 6.0, 10.0).step();
    assert!(
        (v_rapier / tenth / 10.0 - 1.0).abs() < 0.02,
        "rapier's motor: {v_rapier} rad/s"
    );
    // Driven into the stop, the motor's full force is held by the stop row: the joint stays.
    let (q, v) = Hinge::new(stops(1.0, 1e-5), LIMITS[0], 0.0, -6.0, 10.0).step();
    assert!(
        v.abs() < 1e-3 && (q - LIMITS[0]).abs() < 1e-4,
        "held at the stop: {q} rad, {v} rad/s"
    );
}

#[test]
fn away_from_its_stops_a_joint_moves_bit_for_bit_as_without_the_switch() {
    // Strictly inside the range and never within a step of a stop, every row is the same.
    let run = |s: Option<OdeJointStops>| {
        let mut h = Hinge::new(s, 0.0, 0.0, 2.0, 10.0);
        (0..10).map(|_| h.step()).collect::<Vec<_>>()
    };
    let with = run(stops(1.0, 1e-5));
    let without = run(None);
    assert!(with.iter().all(|(q, _)| *q < LIMITS[1] - 0.05), "{with:?}");
    assert_eq!(
        with.iter()
            .map(|(q, v)| (q.to_bits(), v.to_bits()))
            .collect::<Vec<_>>(),
        without
            .iter()
            .map(|(q, v)| (q.to_bits(), v.to_bits()))
            .collect::<Vec<_>>()
    );
}

/// Weightless Nao, no action delay, the left shoulder pitch driven toward its +120 deg stop
/// at `speed_rad_s` from +90 deg; the angle after each of `cycles` cycles, deg.
fn shoulder_into_stop(physics: PhysicsSettings, speed_rad_s: f64, cycles: usize) -> Vec<f64> {
    let cfg = WorldConfig {
        action_delay: false,
        physics,
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).unwrap();
    w.reset(StartState::StandingZero, 0);
    w.float_weightless(1.0);
    let id = joint_id("laj1").unwrap();
    let mut cmd = vec![0.0; w.num_joints()];
    // Up to 90 deg, then hold.
    while w.perception().joint_deg[id] < 90.0 {
        cmd[id] = ((90.0 - w.perception().joint_deg[id]).to_radians() / 0.02).min(6.0);
        w.step(&cmd).unwrap();
    }
    cmd[id] = speed_rad_s;
    (0..cycles)
        .map(|_| w.step(&cmd).unwrap().joint_deg[id])
        .collect()
}

#[test]
fn the_shoulder_passes_its_stop_and_bounces_back_as_on_simspark() {
    // arm_swing_t1 rows 43-46 (SimSpark): -116.83, -120.72 (0.72 beyond the stop, commanded
    // -3.4 rad/s = 3.9 deg per cycle), -116.83 (bounced back by the 3.9 deg it came in
    // with; the new command is ignored at the stop), then the next command is taken.
    let speed = 3.4;
    let per_cycle = speed * 0.02f64.to_degrees();
    let ode = shoulder_into_stop(PhysicsSettings::rapier().with_ode_stops(), speed, 16);
    let k = ode
        .iter()
        .position(|a| *a >= 120.0)
        .unwrap_or_else(|| panic!("never reached the stop: {ode:?}"));
    let over = ode[k] - 120.0;
    assert!(
        over > 0.0 && over < per_cycle + 0.05,
        "overshoot {over} deg: {ode:?}"
    );
    let back = ode[k] - ode[k + 1];
    assert!(
        (back - per_cycle).abs() < 0.15 * per_cycle,
        "bounced back {back} deg, came in at {per_cycle} per cycle: {ode:?}"
    );
    let rapier = shoulder_into_stop(PhysicsSettings::rapier(), speed, 16);
    assert!(
        rapier.iter().all(|a| *a <= 120.01),
        "rapier's stop is hard: {rapier:?}"
    );
}
