//! ODE's contact surface layer (`PhysicsSettings::contact_surface_layer_m`, vendored rapier
//! patch 34): SimSpark's spark.rb sets `world.setContactSurfaceLayer(0.001)`, so its resting
//! Nao sinks 1 mm into the ground, and skillopt's, whose contacts correct every penetration to
//! zero, stood 1 mm higher (docs/fidelity.md, "The contact surface layer (session 14)").
use skillopt_fidelity::report::SIMSPARK_STAND_TORSO_Z_M;
use skillopt_fidelity::{golden_dir, load_trace, metrics, replay};
use skillopt_sim::{PhysicsSettings, SIMSPARK_CONTACT_SURFACE_LAYER_M};

fn layered(p: PhysicsSettings) -> PhysicsSettings {
    PhysicsSettings {
        contact_surface_layer_m: SIMSPARK_CONTACT_SURFACE_LAYER_M,
        ..p
    }
}

/// Torso height RMS error (m) of the open-loop replay of golden trace `name`.
fn torso_rms(name: &str, physics: PhysicsSettings) -> f64 {
    let nt = load_trace(&golden_dir().join(format!("{name}.csv"))).expect("golden trace");
    metrics(&replay(&nt, physics).expect("replay")).torso_z_rms_m
}

#[test]
fn the_surface_layer_sinks_a_standing_nao_to_simsparks_height() {
    // Measured (session 14): stand_t0 0.0008 -> 0.0002 m, squat_t0 0.0008 -> 0.0002,
    // arm_swing_t1 0.0009 -> 0.0001: the millimetre was the layer.
    for name in ["stand_t0", "squat_t0", "arm_swing_t1"] {
        let without = torso_rms(name, PhysicsSettings::default());
        let with = torso_rms(name, layered(PhysicsSettings::default()));
        assert!(
            with < 0.0004 && without > 2.0 * with,
            "{name}: torso z RMS {without:.5} m without the layer, {with:.5} with it"
        );
    }
}

#[test]
fn on_the_converged_solve_the_fcp_stand_sits_where_simsparks_does() {
    // FC Portugal's controller holding 0 deg for 5 s on the condensed solve with ODE's contact
    // law (patches 32, 33; still, not rocking): SimSpark's torso 0.38387 m; without the layer
    // 0.38471 m, with it 0.38396 (measured).
    let p = PhysicsSettings {
        condensed_motor_contacts: true,
        pgs_iterations: 8,
        ode_contacts: Some(skillopt_sim::SIMSPARK_CONTACT_ERP_CFM),
        ..PhysicsSettings::default()
    };
    let z = |p| {
        skillopt_fidelity::fcp_stand(p, 0, 5.0, |_, _| {})
            .expect("stand")
            .torso_z_m
    };
    let (without, with) = (z(p), z(layered(p)));
    assert!(
        (with - SIMSPARK_STAND_TORSO_Z_M).abs() < 0.0003
            && (without - SIMSPARK_STAND_TORSO_Z_M).abs() > 0.0006,
        "torso z {without:.5} m without the layer, {with:.5} with it (SimSpark {SIMSPARK_STAND_TORSO_Z_M})"
    );
}
