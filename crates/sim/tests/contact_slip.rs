//! ODE's force-dependent slip (vendored rapier's `contact_slip`, VENDORED.md change 10) as
//! `PhysicsSettings::with_simspark_slip` sets it: a leg lying on the ground cannot be swept
//! sideways at the commanded speed (SimSpark's golden trace fcp_getup_back_t1 row 115: the hip
//! roll moves 0.81 of a commanded 7.0 deg), an infinite friction coefficient never produces
//! NaN (the ball keeps a finite one), and the same seed still gives the same bits.

use skillopt_sim::{PhysicsSettings, StartState, World, WorldConfig};

/// Left/right hip roll by skill id (llj2, rlj2).
const HIP_ROLL: [usize; 2] = [4, 5];

/// One cycle from lying on the back, both legs swept outward at full speed: the hip roll
/// angles moved, deg.
fn sweep_legs_deg(physics: PhysicsSettings) -> [f64; 2] {
    let cfg = WorldConfig {
        action_delay: false,
        physics,
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).unwrap();
    w.reset(StartState::LyingBack, 0);
    let before = w.true_joint_deg();
    let mut cmd = vec![0.0; w.num_joints()];
    cmd[HIP_ROLL[0]] = 6.1395;
    cmd[HIP_ROLL[1]] = -6.1395;
    w.step(&cmd).unwrap();
    let after = w.true_joint_deg();
    HIP_ROLL.map(|j| (after[j] - before[j]).abs())
}

#[test]
fn slip_holds_a_leg_lying_on_the_ground_where_coulomb_friction_lets_it_slide() {
    let coulomb = sweep_legs_deg(PhysicsSettings::rapier());
    let slip = sweep_legs_deg(PhysicsSettings::rapier().with_simspark_slip());
    eprintln!("hip roll moved in one cycle (of 7.0 deg): mu 1 {coulomb:?}, slip {slip:?}");
    for side in 0..2 {
        assert!(
            coulomb[side] > 3.5,
            "mu 1 lets the leg slide: {coulomb:?} deg of 7.0"
        );
        assert!(
            slip[side] < 0.5 * coulomb[side],
            "with slip the leg should be held: {slip:?} deg vs {coulomb:?} with mu 1"
        );
    }
}

fn run(seed: u64) -> Vec<u64> {
    let cfg = WorldConfig {
        ball: true,
        physics: PhysicsSettings::rapier().with_simspark_slip(),
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).unwrap();
    w.reset(StartState::LyingFront, seed);
    w.place_ball(0.2, 0.0);
    let mut cmd = vec![0.0; w.num_joints()];
    let mut hashes = Vec::with_capacity(300);
    for k in 0..300 {
        for (j, c) in cmd.iter_mut().enumerate() {
            *c = 4.0 * ((k as f64) * 0.07 + j as f64).sin();
        }
        let p = w.step(&cmd).unwrap();
        assert!(
            p.torso_pos_m.iter().all(|x| x.is_finite()),
            "cycle {k}: {:?}",
            p.torso_pos_m
        );
        hashes.push(w.state_hash());
    }
    hashes
}

#[test]
fn infinite_friction_with_slip_stays_finite_and_deterministic() {
    assert_eq!(run(3), run(3));
}
