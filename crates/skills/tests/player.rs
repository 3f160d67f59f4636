//! The player against the thesis's formulas and the 2023 semantics, cycle by cycle.

use skillopt_skills::*;
use std::f64::consts::{FRAC_PI_2, PI};

const CYCLE_S: f64 = 0.02;
const MAX_SPEED_RAD_S: f64 = 6.13954;

/// The SimSpark Nao's ranges (nao-model.md 2.1) by skill id, type 0.
fn nao_limits() -> Vec<JointLimits> {
    let r = [
        (-120.0, 120.0),
        (-45.0, 45.0), // head
        (-90.0, 1.0),
        (-90.0, 1.0), // hip yaw-pitch
        (-25.0, 45.0),
        (-45.0, 25.0), // hip roll L/R
        (-25.0, 100.0),
        (-25.0, 100.0), // hip pitch
        (-130.0, 1.0),
        (-130.0, 1.0), // knee
        (-45.0, 75.0),
        (-45.0, 75.0), // ankle pitch
        (-45.0, 25.0),
        (-25.0, 45.0), // ankle roll L/R
        (-120.0, 120.0),
        (-120.0, 120.0), // shoulder pitch
        (-1.0, 95.0),
        (-95.0, 1.0), // shoulder yaw L/R
        (-120.0, 120.0),
        (-120.0, 120.0), // arm roll
        (-90.0, 1.0),
        (-1.0, 90.0), // arm yaw L/R
    ];
    r.iter()
        .map(|&(min_deg, max_deg)| JointLimits {
            min_deg,
            max_deg,
            max_speed_rad_s: MAX_SPEED_RAD_S,
        })
        .collect()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

fn slot_file(body: &str, ty: &str) -> Behavior {
    Behavior::from_str(
        &format!("<behavior name=\"T\" type=\"{ty}\">{body}</behavior>"),
        "T.xml",
    )
    .unwrap()
}

#[test]
fn sine_slot_follows_eq_3_3_to_3_5() {
    // theta_i = 10 (sensed at the slot's start), theta_f = 70, delta = 0.1 s = 5 cycles, default
    // phases -pi/2..pi/2: f(t) = 40 - 30 cos(pi t / delta) (eq. 3.3 with A = 30, alpha = 40).
    let b = slot_file(
        "<slot delta=\"0.1\"><move id=\"6\" angle=\"70\"/></slot>",
        "SlotBehavior",
    );
    let mut p = Player::new(&b, &nao_limits(), CYCLE_S);
    let mut sensed = vec![0.0; 22];
    sensed[6] = 10.0;
    for n in 0..5 {
        let t = (n + 1) as f64 * CYCLE_S;
        let expected = 40.0 - 30.0 * (PI * t / 0.1).cos();
        let cmd = p.step(&sensed);
        assert!(
            close(cmd.targets_deg[6], expected),
            "cycle {n}: {} vs {expected}",
            cmd.targets_deg[6]
        );
        assert_eq!(p.finished(), n == 4);
        // Later cycles' sensed angles do not move the slot's start.
        sensed[6] += 3.0;
    }
    assert!(close(p.command().targets_deg[6], 70.0));
}

#[test]
fn sine_slot_with_given_phases() {
    // phase_i = 0, phase_f = pi/2 (start fast, arrive at rest): A = (f - i) / 1, alpha = i.
    let b = slot_file(
        "<slot delta=\"0.08\"><move id=\"8\" angle=\"-80\" phase_i=\"0\" phase_f=\"1.5707963267948966\"/></slot>",
        "SlotBehavior",
    );
    let mut p = Player::new(&b, &nao_limits(), CYCLE_S);
    let mut sensed = vec![0.0; 22];
    sensed[8] = -20.0;
    for n in 0..4 {
        let t = (n + 1) as f64 * CYCLE_S;
        let expected = -60.0 * (FRAC_PI_2 * t / 0.08).sin() - 20.0;
        let got = p.step(&sensed).targets_deg[8];
        assert!(close(got, expected), "cycle {n}: {got} vs {expected}");
    }
    assert!(p.finished());
    assert_eq!(
        skillopt_skills::player::sine_interpolation(-20.0, -80.0, 0.0, FRAC_PI_2, 0.08, 0.04),
        -60.0 * (FRAC_PI_2 * 0.5).sin() - 20.0
    );
}

#[test]
fn velocity_is_p_control_capped_at_the_joint_speed_and_targets_are_clamped() {
    let b = slot_file(
        "<slot delta=\"0.02\"><move id=\"6\" angle=\"2\"/><move id=\"8\" angle=\"-90\"/><move id=\"4\" angle=\"80\"/></slot>",
        "SlotBehavior",
    );
    let mut p = Player::new(&b, &nao_limits(), CYCLE_S);
    let sensed = vec![0.0; 22];
    let cmd = p.step(&sensed).clone();
    let gain = player::DEFAULT_GAIN_PER_CYCLE / CYCLE_S;
    // Small error: exactly kp * error.
    assert!(close(cmd.velocities_rad_s[6], gain * 2f64.to_radians()));
    // Large error: capped.
    assert_eq!(cmd.velocities_rad_s[8], -MAX_SPEED_RAD_S);
    // Hip roll L range is -25..45: the 80 target is clamped.
    assert_eq!(cmd.targets_deg[4], 45.0);
    // Joints the behaviour never names hold what was sensed, and are not active.
    assert_eq!(cmd.targets_deg[10], 0.0);
    assert_eq!(cmd.velocities_rad_s[10], 0.0);
    assert!(!cmd.active[10] && cmd.active[6]);
    assert!(p.finished());
}

#[test]
fn per_move_pid_gains_are_used() {
    let b = slot_file(
        "<slot delta=\"0.04\"><move id=\"6\" angle=\"10\" kp=\"5\" ki=\"100\" kd=\"0.5\"/></slot>",
        "SlotBehavior",
    );
    let mut p = Player::new(&b, &nao_limits(), CYCLE_S);
    let s = vec![0.0; 22];
    let c0 = p.step(&s).clone();
    // Cycle 0: target f(0.02) = 5 - 5 cos(pi/2) = 5; e = 5 deg; integral e*dt; no derivative yet.
    let e0 = 5f64.to_radians();
    assert!(close(c0.targets_deg[6], 5.0));
    assert!(close(
        c0.velocities_rad_s[6],
        5.0 * e0 + 100.0 * e0 * CYCLE_S
    ));
    let c1 = p.step(&s).clone();
    let e1 = 10f64.to_radians();
    let expected = 5.0 * e1 + 100.0 * (e0 + e1) * CYCLE_S + 0.5 * (e1 - e0) / CYCLE_S;
    assert!(
        close(c1.velocities_rad_s[6], expected),
        "{} vs {expected}",
        c1.velocities_rad_s[6]
    );
}

#[test]
fn negative_delta_skips_the_slot_entirely() {
    let b = slot_file(
        "<slot delta=\"0.04\"><move id=\"6\" angle=\"20\"/></slot>\
         <slot delta=\"-0.3\"><move id=\"6\" angle=\"90\"/><move id=\"14\" angle=\"50\"/></slot>\
         <slot delta=\"0.04\"><move id=\"8\" angle=\"-40\"/></slot>",
        "SlotBehavior",
    );
    let mut p = Player::new(&b, &nao_limits(), CYCLE_S);
    let s = vec![0.0; 22];
    let mut cycles = 0;
    while !p.finished() {
        let c = p.step(&s);
        // The skipped slot's targets never appear.
        assert!(c.targets_deg[6] <= 20.0 + 1e-9 && !c.active[14]);
        cycles += 1;
    }
    assert_eq!(cycles, 4, "2 + 0 + 2 cycles");
    assert!(close(p.command().targets_deg[8], -40.0));
    // Unlisted joints keep their last target: 6 stays at 20 during the third slot.
    assert!(close(p.command().targets_deg[6], 20.0));
}

#[test]
fn slot_start_angles_are_sensed_at_each_slots_start() {
    let b = slot_file(
        "<slot delta=\"0.02\"><move id=\"6\" angle=\"20\"/></slot><slot delta=\"0.04\"><move id=\"6\" angle=\"40\"/></slot>",
        "SlotBehavior",
    );
    let mut p = Player::new(&b, &nao_limits(), CYCLE_S);
    let mut s = vec![0.0; 22];
    p.step(&s);
    s[6] = 16.0; // the joint lags its target
    let t = p.step(&s).targets_deg[6];
    // Slot 2, cycle 0: theta_i = 16 (sensed now), f(0.02) = 28 - 12 cos(pi/2) = 28.
    assert!(close(t, 28.0), "{t}");
}

#[test]
fn expedite_slot_delta_is_recomputed_from_the_current_angles() {
    // Eq. 5.1-5.2: max distance 60 deg at 6 deg per cycle -> 10 cycles (file says 2 s).
    let b = slot_file(
        "<slot delta=\"2\"><move id=\"6\" angle=\"60\"/><move id=\"8\" angle=\"-30\"/></slot>\
         <slot delta=\"0.04\"><move id=\"14\" angle=\"10\"/></slot>",
        "ExpediteSlotBehavior",
    );
    let mut p = Player::new(&b, &nao_limits(), CYCLE_S);
    let s = vec![0.0; 22];
    let mut n = 0;
    while !p.finished() {
        let c = p.step(&s).clone();
        n += 1;
        if n == 10 {
            assert!(close(c.targets_deg[6], 60.0) && close(c.targets_deg[8], -30.0));
            assert!(!c.active[14]);
        }
        if n == 5 {
            // Half-way through delta = 0.2 s: f = 30 - 30 cos(pi/2) = 30.
            assert!(close(c.targets_deg[6], 30.0), "{}", c.targets_deg[6]);
        }
    }
    assert_eq!(n, 12);
    // Already there: the reset slot takes no time, the next slot starts at once.
    let mut s2 = vec![0.0; 22];
    s2[6] = 60.0;
    s2[8] = -30.0;
    let mut p = Player::new(&b, &nao_limits(), CYCLE_S);
    let c = p.step(&s2).clone();
    assert!(c.active[14] && c.targets_deg[14] > 0.0);
    assert!(close(c.targets_deg[6], 60.0));
    p.step(&s2);
    assert!(p.finished());
}

#[test]
fn cpg_follows_offset_plus_amplitude_sine_for_its_periods() {
    let b = Behavior::from_str(
        "<behavior name=\"C\" type=\"CPGBehavior\"><patterns>6: 12 0.25 0.5 28.44; 8: -34 0.2 0 -46.33;</patterns><delta>0.25</delta></behavior>",
        "C.xml",
    )
    .unwrap();
    let opts = PlayerOptions {
        cpg_periods: 2.0,
        ..Default::default()
    };
    let mut p = Player::try_new(&b, &nao_limits(), CYCLE_S, opts).unwrap();
    let s = vec![0.0; 22];
    let mut n = 0;
    while !p.finished() {
        let c = p.step(&s).clone();
        let t = (n + 1) as f64 * CYCLE_S;
        assert!(close(
            c.targets_deg[6],
            28.44 + 12.0 * (2.0 * PI * t / 0.25 + 0.5).sin()
        ));
        assert!(close(
            c.targets_deg[8],
            -46.33 - 34.0 * (2.0 * PI * t / 0.2).sin()
        ));
        n += 1;
    }
    assert_eq!(n, 25, "2 periods of 0.25 s");
}

#[test]
fn a_cpg_ramp_fades_the_amplitudes_in_and_out_around_the_offsets() {
    let b = Behavior::from_str(
        "<behavior name=\"C\" type=\"CPGBehavior\"><patterns>6: 12 0.25 0.5 28.44;</patterns><delta>0.25</delta></behavior>",
        "C.xml",
    )
    .unwrap();
    // 4 periods = 1 s = 50 cycles, ramps of 0.2 s (10 cycles) at both ends.
    let opts = PlayerOptions {
        cpg_periods: 4.0,
        cpg_ramp_s: 0.2,
        ..Default::default()
    };
    let mut p = Player::try_new(&b, &nao_limits(), CYCLE_S, opts).unwrap();
    let s = vec![0.0; 22];
    let mut n = 0;
    let mut last = 0.0;
    while !p.finished() {
        let c = p.step(&s).clone();
        let t = (n + 1) as f64 * CYCLE_S;
        let full = 12.0 * (2.0 * PI * t / 0.25 + 0.5).sin();
        let e = if t < 0.2 {
            t / 0.2
        } else if t > 0.8 {
            (1.0 - t) / 0.2
        } else {
            1.0
        };
        assert!(close(c.targets_deg[6], 28.44 + e * full), "cycle {n}");
        last = c.targets_deg[6];
        n += 1;
    }
    assert_eq!(n, 50);
    assert!(close(last, 28.44), "it ends on the offset: {last}");
    // Without the option, the thesis's CPG: full amplitude from the first cycle.
    assert_eq!(PlayerOptions::default().cpg_ramp_s, 0.0);
    assert_eq!(cpg_envelope(0.01, 1.0, 0.0), 1.0);
    assert_eq!(
        cpg_envelope(0.5, 1.0, 0.8),
        0.625,
        "ramps that meet peak below 1"
    );
}

#[test]
fn steps_hold_constant_targets_with_their_controller() {
    let b = Behavior::from_str(
        "<behavior name=\"S\" type=\"StepBehavior\">\
         <step wait=\"0.04\" controller=\"fast\"><move id=\"6\" angle=\"3\"/><move id=\"8\" angle=\"-60\" speed=\"100\"/></step>\
         <step wait=\"0\"><move id=\"6\" angle=\"90\"/></step>\
         <step wait=\"0.02\" power=\"0.5\"><move id=\"6\" angle=\"10\"/></step>\
         </behavior>",
        "S.xml",
    )
    .unwrap();
    let mut p = Player::new(&b, &nao_limits(), CYCLE_S);
    let s = vec![0.0; 22];
    for _ in 0..2 {
        let c = p.step(&s).clone();
        assert_eq!(c.targets_deg[6], 3.0);
        // Fast: the whole error in one cycle (3 deg / 0.02 s), under the joint's cap.
        assert!(close(c.velocities_rad_s[6], 3f64.to_radians() / CYCLE_S));
        // The move's speed (100 deg/s) caps it below the joint's own.
        assert!(close(c.velocities_rad_s[8], -100f64.to_radians()));
    }
    let c = p.step(&s).clone();
    // wait 0: skipped; then power 0.5 halves the default gain.
    assert_eq!(c.targets_deg[6], 10.0);
    assert!(close(
        c.velocities_rad_s[6],
        0.5 * player::DEFAULT_GAIN_PER_CYCLE / CYCLE_S * 10f64.to_radians()
    ));
    assert!(p.finished());
}

/// The 2023 semantics worked by hand (skill-formats.md 2): linear, progress =
/// (elapsed + 0.02) / delta, slot start angles <- the slot's targets when elapsed >= delta,
/// unlisted joints keep their target, finished when elapsed + 0.02 >= the last delta.
#[test]
fn linear_2023_player_matches_the_hand_computed_example() {
    let xml = "<behavior description=\"hand example\" auto_head=\"1\">\n\
        <slot delta=\"0.06\"><move id=\"6\" angle=\"30\"/><move id=\"5\" angle=\"10\"/><move id=\"0\" angle=\"50\"/></slot>\n\
        <slot delta=\"0.05\"><move id=\"6\" angle=\"0\"/><move id=\"18\" angle=\"-300\"/></slot>\n\
        </behavior>";
    let b = Behavior::from_str(xml, "Hand.xml").unwrap();
    let mut p = Player::new(&b, &nao_limits(), CYCLE_S);
    let mut sensed = vec![0.0; 22];
    sensed[6] = 6.0; // start angle of joint 6, read in the first cycle only
    // (cycle, id 6, id 5 (sim sign: file 10 -> -10), id 18 (file -300 -> sim 300, clamped 120), finished)
    let expected: [(f64, f64, f64, bool); 6] = [
        // now 0.00: slot 0, progress 1/3: 6 + 24/3 = 14, 0 - 10/3
        (14.0, -10.0 / 3.0, 0.0, false),
        // now 0.02: progress 2/3
        (22.0, -20.0 / 3.0, 0.0, false),
        // now 0.04: progress 1
        (30.0, -10.0, 0.0, false),
        // now 0.06 >= 0.06: slot 1 starts at 0.06 from 30 (6) and 0 (18); progress 0.4
        (18.0, -10.0, 120.0, false),
        // now 0.08: progress 0.8; 18: 0 + 300 * 0.8 = 240 -> clamped 120
        (6.0, -10.0, 120.0, false),
        // now 0.10: progress 1.2 capped at 1; 0.10 + 0.02 >= 0.11: finished
        (0.0, -10.0, 120.0, true),
    ];
    for (n, &(t6, t5, t18, fin)) in expected.iter().enumerate() {
        let c = p.step(&sensed).clone();
        assert!(
            close(c.targets_deg[6], t6),
            "cycle {n}: id 6 {} vs {t6}",
            c.targets_deg[6]
        );
        assert!(
            close(c.targets_deg[5], t5),
            "cycle {n}: id 5 {} vs {t5}",
            c.targets_deg[5]
        );
        assert!(
            close(c.targets_deg[18], t18),
            "cycle {n}: id 18 {} vs {t18}",
            c.targets_deg[18]
        );
        // auto_head: the head is left alone.
        assert!(!c.active[0] && c.targets_deg[0] == 0.0);
        assert_eq!(p.finished(), fin, "cycle {n}");
        sensed[6] += 1.0;
    }
    // Fourth cycle's linear slot in cycle 3: progress (0.06 - 0.06 + 0.02) / 0.05 = 0.4 checked
    // above; after finishing the player holds its last targets.
    let c = p.step(&sensed).clone();
    assert!(close(c.targets_deg[6], 0.0) && p.finished());
}

#[test]
fn linear_2023_carries_over_time_between_slots() {
    // delta 0.03: cycles at 0 (progress 2/3), 0.02 (1, capped); at 0.04 the next slot
    // starts at 0.03, so its first progress is (0.01 + 0.02) / 0.03 = 1.
    let xml = "<behavior><slot delta=\"0.03\"><move id=\"6\" angle=\"30\"/></slot><slot delta=\"0.03\"><move id=\"6\" angle=\"60\"/></slot></behavior>";
    let b = Behavior::from_str(xml, "C.xml").unwrap();
    let mut p = Player::new(&b, &nao_limits(), CYCLE_S);
    let s = vec![0.0; 22];
    let got: Vec<f64> = (0..3).map(|_| p.step(&s).targets_deg[6]).collect();
    assert!(
        close(got[0], 20.0) && close(got[1], 30.0) && close(got[2], 60.0),
        "{got:?}"
    );
    assert!(p.finished());
}

#[test]
fn player_refuses_what_it_cannot_play() {
    let b = slot_file(
        "<slot delta=\"0.1\"><move id=\"22\" angle=\"1\"/></slot>",
        "SlotBehavior",
    );
    let e = Player::try_new(&b, &nao_limits(), CYCLE_S, PlayerOptions::default()).unwrap_err();
    assert!(e.to_string().contains("joint 22"), "{e}");
    let param = Behavior::from_str(
        "<behavior name=\"P\" type=\"ParamBehavior\"><behavior name=\"a\" type=\"SlotBehavior\" index_a=\"0\" index_b=\"0\"><slot delta=\"0.1\"/></behavior></behavior>",
        "P.xml",
    )
    .unwrap();
    assert!(matches!(
        Player::try_new(&param, &nao_limits(), CYCLE_S, PlayerOptions::default()),
        Err(PlayerError::Param(_))
    ));
    let sub = param.get(0.0, 0.0).unwrap();
    assert!(Player::try_new(sub, &nao_limits(), CYCLE_S, PlayerOptions::default()).is_ok());
}

#[test]
fn thesis_getups_take_the_time_of_their_deltas() {
    // The optimized GetUpBack: slot 4 (negative) skipped, the reset slot expedited.
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../behaviors/thesis");
    for (file, reset_s) in [
        ("optimized/GetUpBack.xml", 0.0),
        ("original/GetUpFront.xml", 0.3),
    ] {
        let b = Behavior::load(format!("{dir}/{file}")).unwrap();
        let BehaviorKind::Slot(s) = &b.kind else {
            panic!()
        };
        // Sensed = the reset slot's targets, so an expedited reset slot takes no time.
        let mut sensed = vec![0.0; 22];
        for m in &s.slots[0].moves {
            sensed[m.joint] = m.angle_deg.value;
        }
        let expected: usize = player::cycles_for(reset_s, CYCLE_S)
            + s.slots[1..]
                .iter()
                .map(|sl| player::cycles_for(sl.delta_s.value, CYCLE_S))
                .sum::<usize>();
        let mut p = Player::new(&b, &nao_limits(), CYCLE_S);
        while !p.finished() {
            p.step(&sensed);
            assert!(p.cycles() < 1000);
        }
        assert_eq!(p.cycles(), expected, "{file}");
    }
}
