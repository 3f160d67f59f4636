//! rapier's speculative contacts (`PhysicsSettings::speculative_contacts`, vendored patch 29).
//! A box-box manifold holds every clipped point of the incident face, also those beyond the
//! prediction distance; rapier solves such a point when the bodies' relative velocity would
//! bring it within the margin during the step. So a foot rotating flat onto the ground is
//! stopped with its far edge at the surface. ODE (SimSpark) makes contacts only where the
//! bodies overlap: the far edge sinks in during that step, and the contact's softness pushes
//! it out afterwards. Off is ODE's way.

use rapier3d::prelude::*;

/// A Nao-foot-sized box (16 x 8 x 2 cm, 0.2 kg) resting on one long edge on a ground box,
/// tilted 5 deg and turning flat at 10 rad/s; the lowest corner's z after one 20 ms step, m.
fn lowest_corner_after_one_step(speculative: bool) -> f32 {
    let params = IntegrationParameters {
        dt: 0.02,
        normalized_prediction_distance: 0.001,
        speculative_contacts: speculative,
        // A freshly made pair has nothing to recycle; off keeps the test about the keep rule.
        contact_recycling: false,
        ..IntegrationParameters::default()
    };
    let mut bodies = RigidBodySet::new();
    let mut colliders = ColliderSet::new();
    let ground = bodies.insert(RigidBodyBuilder::fixed().translation(Vector::new(0.0, 0.0, -0.5)));
    colliders.insert_with_parent(ColliderBuilder::cuboid(5.0, 5.0, 0.5), ground, &mut bodies);
    let (hx, hy, hz) = (0.08f32, 0.04f32, 0.01f32);
    let tilt = 5f32.to_radians();
    // The edge y = -hy, z = -hz on the ground: centre above it by the rotated offset.
    let rot = Rotation::from_scaled_axis(Vector::new(tilt, 0.0, 0.0));
    let centre = -(rot * Vector::new(0.0, -hy, -hz));
    let b = bodies.insert(
        RigidBodyBuilder::dynamic()
            .pose(Pose::from_parts(centre, rot))
            .angvel(Vector::new(-10.0, 0.0, 0.0)),
    );
    colliders.insert_with_parent(
        ColliderBuilder::cuboid(hx, hy, hz).density(0.2 / (8.0 * hx * hy * hz)),
        b,
        &mut bodies,
    );
    let mut pipeline = PhysicsPipeline::new();
    let (mut islands, mut broad, mut narrow) = (
        IslandManager::new(),
        BroadPhaseBvh::new(),
        NarrowPhase::new(),
    );
    let (mut ij, mut mj, mut soft, mut ccd) = (
        ImpulseJointSet::new(),
        MultibodyJointSet::new(),
        SoftBodySet::new(),
        CCDSolver::new(),
    );
    pipeline.step(
        Vector::new(0.0, 0.0, -9.81),
        &params,
        &mut islands,
        &mut broad,
        &mut narrow,
        &mut bodies,
        &mut colliders,
        &mut ij,
        &mut mj,
        &mut soft,
        &mut ccd,
        &(),
        &(),
    );
    let pose = *bodies[b].position();
    let mut low = f32::INFINITY;
    for sx in [-1.0, 1.0] {
        for sy in [-1.0, 1.0] {
            for sz in [-1.0, 1.0] {
                low = low.min(
                    pose.transform_point(Vector::new(sx * hx, sy * hy, sz * hz))
                        .z,
                );
            }
        }
    }
    low
}

#[test]
fn without_speculative_contacts_a_foot_turning_flat_sinks_its_far_edge_in_as_on_ode() {
    let on = lowest_corner_after_one_step(true);
    let off = lowest_corner_after_one_step(false);
    eprintln!("lowest corner after the step: speculative on {on:+.4} m, off {off:+.4} m");
    // The far edge starts 7 mm up, and 10 rad/s for 20 ms would turn it 9 mm past flat.
    // Measured: on -0.1 mm, off -3.4 mm (the near edge's contact slows the turn).
    assert!(on > -0.001, "on: stopped at the surface, {on} m");
    assert!(off < -0.002, "off: sunk in as on ODE, {off} m");
}
