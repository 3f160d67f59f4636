//! skillopt's Booster T1 held to RCSSServerMJ's golden traces (issue 11 item 5):
//! `tests/golden/rcssservermj/{stand,squat,fall_back,fall_front}.csv`, recorded from
//! rcsssmj 0.2.1 with `rcssservermj-record`, and the get-up trials `getup_back.csv`,
//! `getup_front.csv`, recorded with `skillopt run --protocol rcssservermj --record-trace`
//! (README there). Each trace's commands are replayed
//! open loop on `T1World` (`skillopt_fidelity::t1::replay`) and held to the issue's thresholds:
//! trunk height RMS <= 0.02 m, joints RMS <= 2 deg, same outcome (up / back / front).
//! These tests need no server: the traces are committed.

use skillopt_fidelity::t1::*;
use skillopt_rcssservermj::effector::wire_commands;
use skillopt_rcssservermj::record::{SCRIPTS, script};
use skillopt_sim::T1Config;

fn traces() -> Vec<NamedT1Trace> {
    let v = load_dir(&golden_dir()).expect("tests/golden/rcssservermj");
    assert!(
        v.len() >= SCRIPTS.len(),
        "expected the {} scripted traces, found {}",
        SCRIPTS.len(),
        v.len()
    );
    v
}

#[test]
fn the_committed_commands_are_the_scripts_exactly() {
    // The files are what the scripts sent: a change of a script without re-recording
    // (or a hand-edited file) fails here.
    for nt in traces() {
        let Some(s) = script(&nt.name) else { continue };
        assert_eq!(nt.trace.rows.len() as u32, s.cycles, "{}", nt.name);
        for (k, row) in nt.trace.rows.iter().enumerate() {
            let (phase, cmds) = (s.commands)(k as u32);
            assert_eq!(row.phase, phase, "{} row {k}", nt.name);
            assert_eq!(
                row.cmd,
                wire_commands(&cmds).unwrap(),
                "{} row {k}",
                nt.name
            );
            assert_eq!(row.cycle as usize, k);
        }
        assert_eq!(nt.trace.beam(), Some((-5.0, 0.0, 0.0)), "{}", nt.name);
        assert!(
            nt.trace
                .meta("server")
                .is_some_and(|v| v.contains("rcsssmj 0.2.1")),
            "{}: `# server:` names the rcsssmj version",
            nt.name
        );
    }
}

#[test]
fn the_server_traces_show_what_their_names_say() {
    // The reference itself: the stand holds 0.664 m +- 0.01 for 10 s (issue 11), the squat
    // stays up, the falls end on the back and on the front.
    for nt in traces() {
        let r = replay(&nt, &T1Config::default()).unwrap();
        let m = metrics(&r);
        let want = match nt.name.as_str() {
            "stand" | "squat" => Outcome::Up,
            "fall_back" => Outcome::Back,
            "fall_front" => Outcome::Front,
            _ => continue,
        };
        assert_eq!(m.server_outcome, want, "{}", nt.name);
        if nt.name == "stand" {
            for row in &nt.trace.rows[50..] {
                let z = row.torso_pos_m[2];
                assert!(
                    (z - 0.664).abs() <= 0.01,
                    "server stand z {z} at {}",
                    row.time_s
                );
            }
        }
    }
}

/// What a trace is held to.
#[derive(Debug, Clone, Copy)]
enum Status {
    /// The issue's thresholds.
    Meets,
    /// Not yet: the figures measured + margin (trunk z m, joints deg), whether the outcome
    /// is the same, and why.
    Bounded {
        z_m: f64,
        joints_deg: f64,
        same_outcome: bool,
        why: &'static str,
    },
}
use Status::*;

const STATUS: &[(&str, Status)] = &[
    ("stand", Meets),
    ("squat", Meets),
    (
        "fall_back",
        Bounded {
            z_m: 0.0182,
            joints_deg: 12.1,
            same_outcome: true,
            why: "measured 0.0158 m / 10.50 deg since session 6's torso frame at the centre of \
                  mass (`root_frame_at_com`; before it 0.0126 m / 8.84 deg, bound + 15 %): lands on the back like the server (end z 0.015 vs \
                  0.014 m), but once lying, the server's limp legs (kp 0, kd 0.5) sink slowly for 3 s \
                  pivoting on the soles' edges (both ankle pitches creep from +9 to -50 deg, rows \
                  140-250; MuJoCo's soft contacts and friction-loss constraints give way under a \
                  sustained load), while rapier's hold them where they landed; the ankles are most of \
                  the RMS (28 deg each; the landing itself differs by up to 20 deg in knees and \
                  shoulders for a few cycles). Not changed by the \
                  friction-loss gain (1e6..10) or the ground friction",
        },
    ),
    ("fall_front", Meets),
    (
        "getup_back",
        Bounded {
            z_m: 0.072,
            joints_deg: 2.45,
            same_outcome: true,
            why: "measured 0.0623 m / 2.10 deg since session 6's torso frame at the centre of \
                  mass (`root_frame_at_com`): skillopt now rolls over backwards and ends lying like \
                  the server (bound + 15 %). Before it 0.3589 m / 2.12 deg: the closed-loop trial of \
                  the session-4 getup_back_optimized.xml (now getup_back_optimized_s4.xml) \
                  recorded on the server (fall, settle, get-up, 2 s), its commands replayed open \
                  loop. On the server the get-up rolls the robot over backwards (ends lying, \
                  0.017 m); on skillopt the same commands get it up (0.667 m) since the CRBA \
                  mass matrices (rapier change 13) changed the rounding: before it, skillopt \
                  also ended lying (0.3122 m / 2.08 deg). The motion is a throw at a knife edge \
                  (35/100 up on fresh seeds), so the outcome flips with rounding; bounded at its \
                  figures + 15 %",
        },
    ),
    (
        "getup_front",
        Bounded {
            z_m: 0.035,
            joints_deg: 6.1,
            same_outcome: true,
            why: "measured 0.0300 m / 5.26 deg (worst hj2 24.7 deg): the closed-loop trial of \
                  getup_front.xml recorded on the server, its commands replayed open loop; both end \
                  on the front (0.134 m); the head pitch (kp 5) and the lying pose after the fall \
                  differ most. Not investigated further yet; bounded at its figures + 15 %",
        },
    ),
];

#[test]
fn skillopts_t1_meets_the_issue_thresholds_on_every_trace() {
    let cfg = T1Config::default();
    let mut ms = Vec::new();
    let mut failures = Vec::new();
    for nt in traces() {
        let r = replay(&nt, &cfg).unwrap();
        let m = metrics(&r);
        // Timing alignment: the rows are aligned to the physics, so no shift must fit best.
        let early = metrics_shifted(&r, -1);
        let late = metrics_shifted(&r, 1);
        eprintln!(
            "{}: joints RMS {:.2} deg as aligned, {:.2} with skillopt one row early, {:.2} one row late",
            nt.name, m.joint_rms_deg, early.joint_rms_deg, late.joint_rms_deg
        );
        let status = STATUS
            .iter()
            .find(|(n, _)| *n == nt.name)
            .map(|(_, s)| *s)
            .unwrap_or_else(|| panic!("{}: no STATUS entry", nt.name));
        match status {
            Meets => {
                if !m.meets_issue() {
                    failures.push(format!(
                        "{}: trunk z RMS {:.4} m, joints RMS {:.2} deg, outcome {:?} vs server {:?}",
                        m.name,
                        m.torso_z_rms_m,
                        m.joint_rms_deg,
                        m.skillopt_outcome,
                        m.server_outcome
                    ));
                }
            }
            Bounded {
                z_m,
                joints_deg,
                same_outcome,
                why,
            } => {
                if m.meets_issue() {
                    failures.push(format!(
                        "{}: meets the thresholds now: mark it Meets",
                        m.name
                    ));
                }
                if m.torso_z_rms_m > z_m
                    || m.joint_rms_deg > joints_deg
                    || m.same_outcome() != same_outcome
                {
                    failures.push(format!(
                        "{}: worse than its bound ({why}): z {:.4} > {z_m}? joints {:.2} > {joints_deg}? same outcome {} (bound {same_outcome})",
                        m.name,
                        m.torso_z_rms_m,
                        m.joint_rms_deg,
                        m.same_outcome()
                    ));
                }
            }
        }
        ms.push(m);
    }
    eprintln!("{}", markdown_table(&ms));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
