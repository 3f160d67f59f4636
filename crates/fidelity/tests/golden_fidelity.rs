//! skillopt's physics held to the real SimSpark's golden traces (issue 10 item 4).
//!
//! Open loop: every trace's commands replayed on skillopt (`skillopt_fidelity::replay`).
//! A trace either meets the issue's thresholds (torso z RMS <= 0.02 m, joints RMS <= 2 deg,
//! same outcome) and is asserted to, or is in [`STATUS`] with the figures measured on the
//! current physics plus a margin, so that it cannot get worse unnoticed, and the reason it does
//! not meet them yet. Closed loop: FC Portugal's front get-ups (its procedure, skillopt's sim
//! with the action delay) up with up_time within 0.06 s of SimSpark's in at least the share of
//! noisy seeds measured (the issue asks 95 %; 17-19 of 20 each on the default of session 12).
//! The FCP files are GPL-3.0 and not in the repository: those tests skip with a
//! message without them.

use skillopt_fidelity::*;
use skillopt_sim::{NoiseConfig, PhysicsSettings};
use skillopt_skills::Behavior;

/// What a trace is held to.
#[derive(Debug, Clone, Copy)]
enum Status {
    /// The issue's thresholds.
    Meets,
    /// Not yet: the current figures + margin (z m, joints deg, up-z), whether the outcome is
    /// the same, and why.
    Bounded {
        z_m: f64,
        joints_deg: f64,
        up_z: f64,
        same_outcome: bool,
        why: &'static str,
    },
}
use Status::*;

const GETUP_OPEN_LOOP: &str = "a get-up replayed open loop diverges chaotically (a few degrees \
     after the first skill cycles, then a different contact sequence), on SimSpark itself too: \
     its own commands replayed on it with 1e-4 .. 1e-3 rad/s of noise fall \
     (tests/golden/simspark/oracle/replay_spread.csv); judged closed loop below";

/// Every committed trace. Figures measured 2026-12-24 on the default physics of session 12
/// (`PhysicsSettings::with_simspark`), margins about 15 %.
const STATUS: &[(&str, Status)] = &[
    ("arm_swing_t1", Meets),
    ("fall_back_t0", Meets),
    ("fall_back_t4", Meets),
    ("squat_t0", Meets),
    ("squat_t3", Meets),
    ("stand_t0", Meets),
    ("stand_t4", Meets),
    (
        "fall_front_t0",
        Bounded {
            z_m: 0.021,
            joints_deg: 5.8,
            up_z: 0.179,
            same_outcome: true,
            why: "lands on the front 1.6 cm lower with the joints 5 deg off (RMS; the arms and \
                  knees contact the ground differently)",
        },
    ),
    (
        "limp_t0",
        Bounded {
            z_m: 0.092,
            joints_deg: 44.0,
            up_z: 0.948,
            same_outcome: true,
            why: "0.1 N m motors do not hold the stops on SimSpark (knee to +88 deg); rapier's \
                  stops are hard, so the robot folds differently and ends 3.5 cm higher",
        },
    ),
    (
        "thesis_side_left_t0",
        Bounded {
            z_m: 0.075,
            joints_deg: 13.5,
            up_z: 0.197,
            same_outcome: true,
            why: "a CPG that falls on both: the fall's timing differs",
        },
    ),
    (
        "thesis_side_right_t0",
        Bounded {
            z_m: 0.072,
            joints_deg: 13.3,
            up_z: 0.233,
            same_outcome: true,
            why: "a CPG that falls on both: the fall's timing differs",
        },
    ),
    (
        "thesis_rot_left_t0",
        Bounded {
            z_m: 0.04,
            joints_deg: 14.2,
            up_z: 0.187,
            same_outcome: true,
            why: "a CPG that falls on both: the fall's timing differs",
        },
    ),
    (
        "thesis_rot_right_t0",
        Bounded {
            z_m: 0.046,
            joints_deg: 14.0,
            up_z: 0.206,
            same_outcome: true,
            why: "a CPG that falls on both: the fall's timing differs",
        },
    ),
    ("thesis_getup_back_t0", getup(0.195, 12.6, 0.723)),
    ("thesis_getup_front_t0", getup(0.148, 15.3, 0.86)),
    ("fcp_getup_back_t1", getup(0.008, 4.0, 0.043)),
    ("fcp_getup_back_t2", getup(0.011, 4.3, 0.045)),
    ("fcp_getup_back_t3", getup(0.177, 7.8, 0.489)),
    ("fcp_getup_front_t1", getup(0.217, 12.2, 0.807)),
    ("fcp_getup_front_t2", getup(0.192, 8.2, 0.718)),
    ("fcp_getup_front_t3", getup(0.232, 12.2, 0.83)),
];

const fn getup(z_m: f64, joints_deg: f64, up_z: f64) -> Status {
    Bounded {
        z_m,
        joints_deg,
        up_z,
        same_outcome: false,
        why: GETUP_OPEN_LOOP,
    }
}

fn traces() -> Vec<NamedTrace> {
    load_dir(&golden_dir()).expect("golden traces read")
}

#[test]
fn every_trace_has_a_status_and_every_status_a_trace() {
    let ts = traces();
    let names: Vec<&str> = ts.iter().map(|t| t.name.as_str()).collect();
    for n in &names {
        assert!(
            STATUS.iter().any(|(s, _)| s == n),
            "{n}: a new trace; measure it and give it a status"
        );
    }
    for (s, _) in STATUS {
        assert!(names.contains(s), "{s}: listed but no such trace");
    }
}

/// The oracle against itself (docs/fidelity.md): every trace's commands replayed open loop on
/// the real SimSpark with a seeded command noise (`simspark-record --replay`), and the
/// replay's metrics against the golden trace. Rows: (trace, noise rad/s, meets the issue's
/// thresholds).
fn oracle_spread() -> Vec<(String, f64, bool)> {
    let p = golden_dir().join("oracle/replay_spread.csv");
    let text = std::fs::read_to_string(&p).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("trace,cmd_noise_rad_s,seed,torso_z_rms_m,joints_rms_deg,up_z_rms,same_outcome,meets")
    );
    lines
        .enumerate()
        .map(|(i, l)| {
            let f: Vec<&str> = l.split(',').collect();
            assert_eq!(f.len(), 8, "{}:{}: 8 fields", p.display(), i + 2);
            (f[0].to_string(), f[1].parse().unwrap(), f[7] == "true")
        })
        .collect()
}

/// A trace excused from the open-loop thresholds as chaotic must be chaotic on the oracle
/// itself: SimSpark replaying its own commands with at most 1e-3 rad/s of noise (0.001 deg per
/// step) misses them. And a trace skillopt is held to must be one the oracle meets under that
/// noise (else the thresholds ask for more than SimSpark's own reproducibility).
#[test]
fn only_traces_the_oracle_cannot_replay_itself_are_excused_as_chaotic() {
    let spread = oracle_spread();
    for (name, status) in STATUS {
        let rows: Vec<_> = spread
            .iter()
            .filter(|(n, noise, _)| n == name && *noise <= 1e-3)
            .collect();
        match status {
            Bounded { why, .. } if *why == GETUP_OPEN_LOOP => assert!(
                rows.iter().any(|(_, _, meets)| !meets),
                "{name}: excused as chaotic, but SimSpark replays itself within the thresholds \
                 under every measured noise: hold skillopt to it"
            ),
            Meets => {
                assert!(!rows.is_empty(), "{name}: no oracle replay measured");
                assert!(
                    rows.iter().all(|(_, _, meets)| *meets),
                    "{name}: held to the thresholds, which SimSpark itself misses under noise"
                );
            }
            Bounded { .. } => {}
        }
    }
}

#[test]
fn open_loop_replay_holds_each_trace_to_its_status() {
    let mut failures = Vec::new();
    let mut ms = Vec::new();
    for t in traces() {
        let m = metrics(&replay(&t, PhysicsSettings::default()).expect("replay"));
        let status = STATUS
            .iter()
            .find(|(n, _)| *n == t.name)
            .map(|(_, s)| *s)
            .expect("listed (checked by the other test)");
        match status {
            Meets => {
                if !m.meets_issue() {
                    failures.push(format!(
                        "{}: should meet z <= 0.02 m, joints <= 2 deg, same outcome; got {m:?}",
                        t.name
                    ));
                }
            }
            Bounded {
                z_m,
                joints_deg,
                up_z,
                same_outcome,
                why,
            } => {
                if m.meets_issue() {
                    failures.push(format!(
                        "{}: now meets the issue's thresholds ({m:?}): make it `Meets`",
                        t.name
                    ));
                }
                let worse = m.torso_z_rms_m > z_m
                    || m.joint_rms_deg > joints_deg
                    || m.up_z_rms > up_z
                    || (same_outcome && !m.same_outcome());
                if worse {
                    failures.push(format!(
                        "{}: worse than its bound (z {z_m} m, joints {joints_deg} deg, up-z {up_z}, same outcome {same_outcome}; {why}): got {m:?}",
                        t.name
                    ));
                }
            }
        }
        ms.push(m);
    }
    assert!(
        failures.is_empty(),
        "{}\n\n{}",
        failures.join("\n"),
        markdown_table(&ms)
    );
}

/// An FCP get-up's file, or None (with a message) when FCPCodebase's files are absent.
fn fcp_file(name: &str) -> Option<(NamedTrace, u8, bool, Behavior)> {
    let (ty, back, path) = fcp_getup_of(name).expect("an fcp trace name");
    let Ok(b) = Behavior::load(&path) else {
        eprintln!(
            "skipping {name}: {} absent (FCPCodebase's GPL-3.0 slot files are not in this \
             repository; tests/golden/simspark/README.md says how to extract them, or set \
             FCP_SLOT_DIR)",
            path.display()
        );
        return None;
    };
    let t = skillopt_fidelity::golden_trace(name).expect("trace");
    Some((t, ty, back, b))
}

/// FC Portugal's get-ups closed loop on the default physics (FCP's procedure, skillopt's sim
/// with the action delay): how many of [`SEEDS`] noisy seeds get up within 0.06 s of
/// SimSpark's up_time, at least (measured on the default of session 12, 2026-12-24: the
/// floors are the measured counts, so a change that loses a seed is seen). The issue asks 95 %
/// (19 of 20) of each; the real SimSpark itself, under the same noise on the agent's side,
/// gets them up 20/17/20 (back t1-t3), 19/20/20 (front) of 20 (docs/fidelity.md, session 10).
const FCP_CLOSED_LOOP: &[(&str, u32)] = &[
    ("fcp_getup_back_t1", FLOOR_BACK_T1),
    ("fcp_getup_back_t2", FLOOR_BACK_T2),
    ("fcp_getup_back_t3", FLOOR_BACK_T3),
    ("fcp_getup_front_t1", FLOOR_FRONT_T1),
    ("fcp_getup_front_t2", FLOOR_FRONT_T2),
    ("fcp_getup_front_t3", FLOOR_FRONT_T3),
];
const FLOOR_BACK_T1: u32 = 17;
const FLOOR_BACK_T2: u32 = 19;
const FLOOR_BACK_T3: u32 = 19;
const FLOOR_FRONT_T1: u32 = 18;
const FLOOR_FRONT_T2: u32 = 18;
const FLOOR_FRONT_T3: u32 = 19;
const SEEDS: u64 = 20;

#[test]
fn fcp_getups_get_up_closed_loop_with_simsparks_up_time_in_their_measured_share_of_noisy_seeds() {
    let mut failures = Vec::new();
    let mut table = Vec::new();
    for (name, floor) in FCP_CLOSED_LOOP {
        let Some((t, ty, back, b)) = fcp_file(name) else {
            continue;
        };
        let ss = simspark_up_time_s(&t.trace).expect("the trace records up_time");
        let c0 = closed_loop_fcp(ty, back, &b, PhysicsSettings::default(), None, 0).unwrap();
        let t0 = c0.up_time_s.unwrap_or(f64::NAN);
        if !(c0.up && (t0 - ss).abs() <= 0.06 + 1e-9) {
            failures.push(format!(
                "{name} without noise: up {} up_time {t0} s, SimSpark {ss} s",
                c0.up
            ));
        }
        let mut good = 0;
        for seed in 1..=SEEDS {
            let c = closed_loop_fcp(
                ty,
                back,
                &b,
                PhysicsSettings::default(),
                Some(NoiseConfig::default()),
                seed,
            )
            .unwrap();
            if c.up && c.up_time_s.is_some_and(|u| (u - ss).abs() <= 0.06 + 1e-9) {
                good += 1;
            }
        }
        table.push(format!("{name}: {good}/{SEEDS} (floor {floor})"));
        if good < *floor {
            failures.push(format!(
                "{name}: {good}/{SEEDS} noisy seeds up within 0.06 s of SimSpark's {ss} s, \
                 fewer than the {floor} measured"
            ));
        }
    }
    eprintln!("{}", table.join("\n"));
    assert!(
        failures.is_empty(),
        "{}\n{}",
        failures.join("\n"),
        table.join("\n")
    );
}

/// The finding behind `PhysicsSettings::with_simspark_slip` (docs/fidelity.md): on SimSpark,
/// lying on the front with the hips at 60 deg, the hip pitch does not move for 5 cycles under
/// a full-speed command (fall_front_t0 rows 47-51) because a body part pressed on the ground
/// cannot slide (ODE's mu = infinity with force-dependent slip). skillopt's Coulomb friction
/// lets it move at once; the slip emulation holds it as SimSpark does.
#[test]
fn simspark_slip_holds_the_hip_pitch_of_the_fall_to_the_front_as_simspark_does() {
    let t = load_trace(&golden_dir().join("fall_front_t0.csv")).unwrap();
    const HIP_PITCH: usize = 6;
    // The mechanism on rapier's own settings (Coulomb friction 1); the default has the slip.
    let coulomb = replay(&t, PhysicsSettings::rapier()).unwrap();
    let slip = replay(&t, PhysicsSettings::rapier().with_simspark_slip()).unwrap();
    for k in 47..=51 {
        let ss = coulomb.simspark[k].joint_deg[HIP_PITCH];
        let s = slip.skillopt[k].joint_deg[HIP_PITCH];
        assert!(
            (s - ss).abs() <= 1.0,
            "row {k}: hip pitch {s:.2} deg with slip, SimSpark {ss:.2}"
        );
    }
    let (c50, ss50) = (
        coulomb.skillopt[50].joint_deg[HIP_PITCH],
        coulomb.simspark[50].joint_deg[HIP_PITCH],
    );
    assert!(
        (c50 - ss50).abs() >= 10.0,
        "row 50: with mu 1 the hip pitch should move at once ({c50:.2} vs SimSpark {ss50:.2}); \
         if it no longer does, the default friction changed: re-measure docs/fidelity.md"
    );
    let m = metrics(&slip);
    assert!(
        m.torso_z_rms_m <= 0.013 && m.same_outcome(),
        "fall_front_t0 with slip: {m:?}"
    );
}

#[test]
fn plots_are_written_as_png_and_svg() {
    let t = load_trace(&golden_dir().join("stand_t0.csv")).unwrap();
    let r = replay(&t, PhysicsSettings::default()).unwrap();
    let dir = std::env::temp_dir().join(format!("skillopt-fidelity-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    skillopt_fidelity::plot::write_plots(&dir, &r).unwrap();
    let png = std::fs::read(dir.join("stand_t0.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "not a PNG");
    let svg = std::fs::read_to_string(dir.join("stand_t0.svg")).unwrap();
    assert!(
        svg.starts_with("<svg") && svg.contains("torso height"),
        "{}",
        &svg[..svg.len().min(200)]
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
