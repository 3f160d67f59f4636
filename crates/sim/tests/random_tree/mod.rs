//! The random multibody trees the vendored rapier's mass-matrix tests run on
//! (`mass_factorization.rs`, `crba_mass_matrix.rs`): one builder, so both test the same
//! family of trees, drawn from the test's own seeded generator.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use rapier3d::prelude::*;

fn random_vector(rng: &mut ChaCha8Rng, r: f32) -> Vector {
    Vector::new(
        rng.random_range(-r..r),
        rng.random_range(-r..r),
        rng.random_range(-r..r),
    )
}

/// A random tree of `links` bodies on revolute joints under a free root (random parents,
/// anchors, axes, masses, inertias and armature), stepped `steps` times from random joint
/// velocities; returns the bodies and the multibody after the steps.
pub fn random_tree_world(
    rng: &mut ChaCha8Rng,
    links: usize,
    steps: usize,
) -> (RigidBodySet, MultibodyJointSet) {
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
        let inertia = Vector::new(
            rng.random_range(1e-4..1e-2),
            rng.random_range(1e-4..1e-2),
            rng.random_range(1e-4..1e-2),
        );
        let mprops = MassProperties::new(Vector::ZERO, rng.random_range(0.05..3.0), inertia);
        let h = bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(pos)
                .additional_mass_properties(mprops)
                .can_sleep(false),
        );
        if let Some(p) = parent {
            let anchor = (positions[p] + pos) * 0.5;
            let axis = random_vector(rng, 1.0).normalize();
            let joint = RevoluteJointBuilder::new(axis)
                .local_anchor1(anchor - positions[p])
                .local_anchor2(anchor - pos)
                .contacts_enabled(false);
            joints
                .insert(handles[p], h, joint, true)
                .expect("a tree has no loop");
        }
        handles.push(h);
        positions.push(pos);
    }
    let link = *joints
        .rigid_body_link(handles[0])
        .expect("root in multibody");
    {
        let mb = joints.get_multibody_mut(link.multibody).expect("multibody");
        let armature = rng.random_range(0.0..0.02);
        let root_dofs = mb.root().joint().ndofs();
        for (i, a) in mb.armature_mut().iter_mut().enumerate() {
            *a = if i < root_dofs { 0.0 } else { armature };
        }
        for v in mb.generalized_velocity_mut().iter_mut() {
            *v = rng.random_range(-3.0..3.0);
        }
    }

    let mut pipeline = PhysicsPipeline::new();
    let mut islands = IslandManager::new();
    let mut broad_phase = BroadPhaseBvh::new();
    let mut narrow_phase = NarrowPhase::new();
    let mut impulse_joints = ImpulseJointSet::new();
    let mut soft_bodies = SoftBodySet::new();
    let mut ccd = CCDSolver::new();
    let params = IntegrationParameters {
        dt: 0.02,
        ..IntegrationParameters::default()
    };
    for _ in 0..steps {
        pipeline.step(
            Vector::new(0.0, 0.0, -9.81),
            &params,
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
    (bodies, joints)
}
