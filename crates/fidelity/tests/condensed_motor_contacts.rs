//! The contacts condensed against the exact motor block (`PhysicsSettings::
//! condensed_motor_contacts`, vendored rapier patch 32): the same LCP as the block
//! Gauss-Seidel of patch 12, reached in a few passes.
//!
//! A standing Nao under FC Portugal's controller (every joint held at 0 deg, as
//! `../shared/simspark/agent.py stand` does; SimSpark leaves it exactly still) rocks on the
//! default physics at 32 PGS passes (docs/fidelity.md, session 12: gyro RMS 13.9 deg/s), is still
//! at 256 passes, and is still with the condensation at 8.
use skillopt_sim::bench::{Driver, Scenario};
use skillopt_sim::{PhysicsSettings, World, WorldConfig};

/// The last second of `seconds` of FCP's controller holding 0 deg on a type-0 Nao: (gyro RMS
/// deg/s, largest joint angle deg, torso height m).
fn fcp_stand(physics: PhysicsSettings, seconds: f64) -> (f64, f64, f64) {
    let s = skillopt_fidelity::fcp_stand(physics, 0, seconds, |_, _| {}).expect("stand");
    (s.gyro_rms_deg_s, s.max_joint_deg, s.torso_z_m)
}

fn condensed(pgs: usize) -> PhysicsSettings {
    PhysicsSettings {
        condensed_motor_contacts: true,
        pgs_iterations: pgs,
        ..PhysicsSettings::default()
    }
}

#[test]
fn condensed_contacts_hold_a_standing_nao_still_where_the_block_gauss_seidel_rocks() {
    let (gyro_default, joint_default, _) = fcp_stand(PhysicsSettings::default(), 5.0);
    let (gyro_cond, joint_cond, z_cond) = fcp_stand(condensed(8), 5.0);
    // Measured: default 13.9 deg/s and 1.00 deg; condensed at 8 passes 0.34 deg/s, 0.044 deg.
    assert!(
        gyro_cond < 1.0 && joint_cond < 0.1,
        "condensed, 8 passes: gyro RMS {gyro_cond:.2} deg/s, max joint {joint_cond:.3} deg"
    );
    assert!(
        gyro_default > 10.0 * gyro_cond,
        "the default (32 passes, not condensed) was expected to rock: gyro RMS \
         {gyro_default:.2} deg/s against the condensed {gyro_cond:.2}"
    );
    assert!(joint_default > 5.0 * joint_cond);
    // SimSpark's standing torso: 0.38387 m; the default's creeping one 0.3850.
    assert!((0.383..0.386).contains(&z_cond), "torso z {z_cond}");
}

#[test]
fn condensed_contacts_reach_in_8_passes_the_stand_plain_pgs_reaches_in_512() {
    // The same 5 s of FCP's controller: condensed at 8 passes against plain PGS at 512 passes
    // (converged) and at the default's 32. Measured: torso z 0.38471 / 0.38473 / 0.38495 m.
    let (_, joint_512, z_512) = fcp_stand(
        PhysicsSettings {
            pgs_iterations: 512,
            ..PhysicsSettings::default()
        },
        5.0,
    );
    let (_, joint_cond, z_cond) = fcp_stand(condensed(8), 5.0);
    let (_, _, z_32) = fcp_stand(PhysicsSettings::default(), 5.0);
    assert!(
        (z_cond - z_512).abs() < 1e-4 && joint_cond < 0.1 && joint_512 < 0.1,
        "condensed 8: torso z {z_cond:.5} m, max joint {joint_cond:.3} deg; plain 512: \
         {z_512:.5} m, {joint_512:.3} deg"
    );
    assert!(
        (z_32 - z_512).abs() > (z_cond - z_512).abs(),
        "plain 32 ({z_32:.5} m) should be further from the converged stand ({z_512:.5} m) \
         than condensed 8 ({z_cond:.5} m)"
    );
}

#[test]
fn condensed_contacts_survive_saturating_motors_in_a_get_up() {
    // The bench's get-up loop from lying on the back saturates motors every few cycles: the
    // free set the condensation assumed changes within a step and the rows are condensed
    // again (or restored). Session 13's first version, which kept them, diverged in a get-up.
    let mut w = World::new(&WorldConfig {
        physics: condensed(8),
        ..WorldConfig::default()
    })
    .expect("world");
    w.reset(Scenario::GetupBack.start(), 1);
    let mut d = Driver::new(Scenario::GetupBack, &w);
    let mut angles = w.perception().joint_deg.clone();
    let mut max_z = 0.0f64;
    for _ in 0..500 {
        let cmd = d.next(&angles).to_vec();
        let p = w.step(&cmd).expect("a get-up step with condensed contacts");
        max_z = max_z.max(p.torso_pos_m[2]);
        angles.copy_from_slice(&p.joint_deg);
    }
    assert!(
        max_z < 0.6,
        "the torso rose to {max_z} m: not a get-up any more"
    );
}

#[test]
fn with_odes_contacts_the_condensed_solve_at_8_passes_stands_as_plain_pgs_at_128() {
    // ODE's soft contact (patch 33, SimSpark's ERP 0.4 / CFM 1e-4): an absolute
    // regularisation, so the converged stand does not depend on the linkage's masses; the
    // condensed solve at 8 passes and plain PGS at 128 reach it (measured: torso z 0.38496 m
    // both, gyro RMS 0.07 deg/s), plain PGS at 32 rocks (17.9 deg/s).
    let ode = |condensed: bool, pgs: usize| PhysicsSettings {
        ode_contacts: Some(skillopt_sim::SIMSPARK_CONTACT_ERP_CFM),
        condensed_motor_contacts: condensed,
        pgs_iterations: pgs,
        ..PhysicsSettings::default()
    };
    let (gyro_cond, _, z_cond) = fcp_stand(ode(true, 8), 5.0);
    let (gyro_128, _, z_128) = fcp_stand(ode(false, 128), 5.0);
    let (gyro_32, _, _) = fcp_stand(ode(false, 32), 5.0);
    assert!(
        (z_cond - z_128).abs() < 2e-5 && gyro_cond < 0.3 && gyro_128 < 0.3,
        "condensed 8: z {z_cond:.5} m, gyro {gyro_cond:.2}; plain 128: z {z_128:.5} m, gyro \
         {gyro_128:.2}"
    );
    assert!(
        gyro_32 > 10.0 * gyro_cond,
        "plain 32 with ODE's contacts: gyro {gyro_32:.2}"
    );
}
