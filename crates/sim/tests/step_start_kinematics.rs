//! The vendored rapier's change 14 (vendor/rapier3d/VENDORED.md): the forward-kinematics pass
//! that `PhysicsPipeline::step` runs at the start of every step is skipped when none of its
//! inputs changed since the last pass. Checked against rapier's own pass
//! (`Multibody::forward_kinematics(bodies, true)`, which the step ran unconditionally) on the
//! same states: the links must already hold, bit for bit, what the pass would compute, and
//! every kind of user change between steps must make it run.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rapier3d::prelude::*;
use skillopt_sim::bench::{Driver, Scenario};
use skillopt_sim::t1::{T1Config, T1World, prepare_stand_commands};
use skillopt_sim::{World, WorldConfig};

/// Every link pose and body Jacobian of `a` and `b`, bit for bit.
fn assert_same_kinematics(a: &Multibody, b: &Multibody, what: &str) {
    assert_eq!(a.num_links(), b.num_links());
    let bits = |p: &Pose| {
        let (t, r) = (p.translation, p.rotation);
        [t.x, t.y, t.z, r.x, r.y, r.z, r.w].map(f32::to_bits)
    };
    for i in 0..a.num_links() {
        let (la, lb) = (a.link(i).unwrap(), b.link(i).unwrap());
        assert_eq!(
            bits(la.local_to_world()),
            bits(lb.local_to_world()),
            "{what}: link {i} world pose"
        );
        assert_eq!(
            bits(la.local_to_parent()),
            bits(lb.local_to_parent()),
            "{what}: link {i} pose in its parent"
        );
        let (ja, jb) = (a.body_jacobian(i), b.body_jacobian(i));
        assert_eq!(ja.shape(), jb.shape());
        for (x, y) in ja.iter().zip(jb.iter()) {
            assert_eq!(x.to_bits(), y.to_bits(), "{what}: link {i} body Jacobian");
        }
    }
}

/// The step-start pass on a copy of `mb` (the patched one) against rapier's unconditional
/// pass on another copy; returns whether the patched one ran.
fn check_step_start(mb: &Multibody, bodies: &RigidBodySet, what: &str) -> bool {
    let mut patched = mb.clone();
    let ran = patched.forward_kinematics_on_user_change(bodies);
    let mut rapier = mb.clone();
    rapier.forward_kinematics(bodies, true);
    assert_same_kinematics(&patched, &rapier, what);
    ran
}

#[test]
fn between_steps_the_links_hold_what_the_step_start_pass_computes_so_it_is_skipped() {
    // The T1 standing (4 rapier steps per cycle) and the Nao in a get-up (contacts changing).
    let mut t1 = T1World::new(&T1Config::default()).unwrap();
    t1.reset();
    let cmds = prepare_stand_commands();
    for cycle in 0..50 {
        t1.step(&cmds).unwrap();
        let (mb, bodies) = t1.multibody_and_bodies();
        assert!(
            !check_step_start(mb, bodies, &format!("T1 cycle {cycle}")),
            "T1 cycle {cycle}: the pass ran although nothing changed"
        );
    }

    let mut w = World::new(&WorldConfig::default()).unwrap();
    w.reset(Scenario::GetupBack.start(), 3);
    let mut d = Driver::new(Scenario::GetupBack, &w);
    let mut angles = w.perception().joint_deg.clone();
    for cycle in 0..100 {
        let cmd = d.next(&angles);
        angles.copy_from_slice(&w.step(cmd).unwrap().joint_deg);
        let (mb, bodies) = w.multibody_and_bodies();
        assert!(
            !check_step_start(mb, bodies, &format!("Nao cycle {cycle}")),
            "Nao cycle {cycle}: the pass ran although nothing changed"
        );
    }
}

fn random_vector(rng: &mut ChaCha8Rng, r: f32) -> Vector {
    Vector::new(
        rng.random_range(-r..r),
        rng.random_range(-r..r),
        rng.random_range(-r..r),
    )
}

/// A random tree of revolute joints under a free root, stepped a few times from random joint
/// velocities: its multibody index, bodies, handles and joints.
fn random_tree(
    rng: &mut ChaCha8Rng,
    links: usize,
) -> (
    MultibodyIndex,
    RigidBodySet,
    Vec<RigidBodyHandle>,
    MultibodyJointSet,
) {
    let mut bodies = RigidBodySet::new();
    let mut colliders = ColliderSet::new();
    let mut joints = MultibodyJointSet::new();
    let mut handles = Vec::new();
    let mut positions: Vec<Vector> = Vec::new();
    for i in 0..links {
        let parent = (i > 0).then(|| rng.random_range(0..i));
        let pos = match parent {
            None => Vector::new(0.0, 0.0, 1.0),
            Some(p) => positions[p] + random_vector(rng, 0.2),
        };
        let mprops = MassProperties::new(
            random_vector(rng, 0.02),
            rng.random_range(0.05..3.0),
            Vector::new(2e-3, 3e-3, 4e-3),
        );
        let h = bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(pos)
                .additional_mass_properties(mprops)
                .can_sleep(false),
        );
        if let Some(p) = parent {
            let anchor = (positions[p] + pos) * 0.5;
            let joint = RevoluteJointBuilder::new(random_vector(rng, 1.0).normalize())
                .local_anchor1(anchor - positions[p])
                .local_anchor2(anchor - pos)
                .contacts_enabled(false);
            joints.insert(handles[p], h, joint, true).expect("a tree");
        }
        handles.push(h);
        positions.push(pos);
    }
    let index = joints.rigid_body_link(handles[0]).unwrap().multibody;
    for v in joints
        .get_multibody_mut(index)
        .unwrap()
        .generalized_velocity_mut()
        .iter_mut()
    {
        *v = rng.random_range(-3.0..3.0);
    }
    let mut pipeline = PhysicsPipeline::new();
    let (mut islands, mut broad_phase, mut narrow_phase) = (
        IslandManager::new(),
        BroadPhaseBvh::new(),
        NarrowPhase::new(),
    );
    let (mut impulse_joints, mut soft_bodies, mut ccd) =
        (ImpulseJointSet::new(), SoftBodySet::new(), CCDSolver::new());
    for _ in 0..5 {
        pipeline.step(
            Vector::new(0.0, 0.0, -9.81),
            &IntegrationParameters::default(),
            &mut islands,
            &mut broad_phase,
            &mut narrow_phase,
            &mut bodies,
            &mut colliders,
            &mut impulse_joints,
            &mut joints,
            &mut soft_bodies,
            &mut ccd,
            &(),
            &(),
        );
    }
    (index, bodies, handles, joints)
}

#[test]
fn a_user_change_between_steps_runs_the_step_start_pass() {
    let mut rng = ChaCha8Rng::seed_from_u64(14);
    for tree in 0..20 {
        let links = rng.random_range(2..12);
        let (index, bodies, handles, joints) = random_tree(&mut rng, links);
        let mb = joints.get_multibody(index).unwrap();
        assert!(
            !check_step_start(mb, &bodies, &format!("tree {tree}, unchanged")),
            "tree {tree}: the pass ran although nothing changed"
        );

        // Generalized coordinates moved (a beam does this).
        let mut moved = mb.clone();
        let disp: Vec<f32> = (0..moved.ndofs())
            .map(|_| rng.random_range(-0.3..0.3))
            .collect();
        moved.apply_displacements(&disp);
        assert!(check_step_start(
            &moved,
            &bodies,
            &format!("tree {tree}, displaced")
        ));

        // The root body placed elsewhere (`set_position` on it).
        let mut placed = bodies.clone();
        let pose = Pose::from_parts(
            Vector::new(0.3, -0.2, 1.1),
            Rotation::from_rotation_z(rng.random_range(-3.0..3.0)),
        );
        placed[handles[0]].set_position(pose, true);
        assert!(check_step_start(
            mb,
            &placed,
            &format!("tree {tree}, root placed")
        ));

        // A joint frame edited.
        let mut edited = mb.clone();
        let l = rng.random_range(1..links);
        edited
            .link_mut(l)
            .unwrap()
            .joint
            .data
            .local_frame2
            .translation += Vector::X * 0.01;
        assert!(check_step_start(
            &edited,
            &bodies,
            &format!("tree {tree}, frame edited")
        ));

        // A link body's centre of mass moved.
        let mut heavier = bodies.clone();
        let h = mb.link(l).unwrap().rigid_body_handle();
        heavier[h].set_additional_mass_properties(
            MassProperties::new(Vector::new(0.0, 0.05, 0.0), 1.0, Vector::splat(1e-3)),
            true,
        );
        heavier[h].recompute_mass_properties_from_colliders(&ColliderSet::new());
        assert!(check_step_start(
            mb,
            &heavier,
            &format!("tree {tree}, mass moved")
        ));
    }
}
