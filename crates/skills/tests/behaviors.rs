//! Every file in behaviors/ loads, round-trips, and holds the thesis's numbers.
// The thesis writes pi/2 as 1.570796327; the tests check that literal.
#![allow(clippy::approx_constant)]

use skillopt_skills::*;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../behaviors")
}

fn xml_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            xml_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "xml") {
            out.push(p);
        }
    }
}

fn load(rel: &str) -> Behavior {
    Behavior::load(root().join(rel)).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn every_behaviour_file_loads_and_round_trips() {
    let mut files = Vec::new();
    xml_files(&root(), &mut files);
    assert!(files.len() >= 15, "{files:?}");
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        assert!(
            text.contains("<!--"),
            "{}: every file says where its numbers come from",
            f.display()
        );
        let b = Behavior::load(f).unwrap_or_else(|e| panic!("{e}"));
        let back = Behavior::from_str(&b.to_xml(), &f.display().to_string()).unwrap();
        assert_eq!(back, b, "{}", f.display());
        // Type 0 robots have every joint these files use.
        let opts = LoadOptions {
            robot_type: Some(0),
            ..Default::default()
        };
        Behavior::load_with(f, &opts).unwrap_or_else(|e| panic!("{e}"));
    }
}

#[test]
fn mirrored_files_are_mirror_of_the_left_ones() {
    for d in ["original", "optimized"] {
        for (l, r) in [
            ("SideLeft", "SideRight"),
            ("RotAroundLeft40", "RotAroundRight40"),
        ] {
            let left = load(&format!("thesis/{d}/{l}.xml"));
            let right = load(&format!("thesis/{d}/{r}.xml"));
            assert_eq!(
                left.mirror(),
                right,
                "{d}/{r}.xml is stale: regenerate it (docs/skills.md)"
            );
            assert_eq!(right.mirror(), left);
        }
    }
    // Ours: the right side step and rotate-around are generated from the left ones.
    for (l, r) in [
        ("optimized/SideStepLeft.xml", "optimized/SideStepRight.xml"),
        ("walk/RotStepLeft40.xml", "walk/RotStepRight40.xml"),
    ] {
        assert_eq!(
            load(l).mirror(),
            load(r),
            "{r} is stale: regenerate it (docs/skills.md)"
        );
    }
}

#[test]
fn mirror_of_the_symmetric_originals_is_the_thesis_sign_switch() {
    // Thesis 6.4.1: the right-hand skill is the left one with "the signals of certain
    // amplitudes" switched. For the original CPGs (left/right amplitudes opposite) those are
    // the pitch-type joints: hip pitch, knee, ankle pitch (ids 6-11); nothing else changes.
    for l in ["SideLeft", "RotAroundLeft40"] {
        let left = load(&format!("thesis/original/{l}.xml"));
        let right = left.mirror();
        let (BehaviorKind::Cpg(a), BehaviorKind::Cpg(b)) = (&left.kind, &right.kind) else {
            panic!()
        };
        for (pa, pb) in a.patterns.iter().zip(&b.patterns) {
            assert_eq!(pa.joint, pb.joint);
            let flipped = (6..=11).contains(&pa.joint);
            let sign = if flipped { -1.0 } else { 1.0 };
            assert_eq!(
                pb.amplitude_deg.value,
                sign * pa.amplitude_deg.value,
                "{l} joint {}",
                pa.joint
            );
            assert_eq!(pb.offset_deg.value, pa.offset_deg.value);
            assert_eq!(pb.phase_rad.value, pa.phase_rad.value);
        }
    }
}

fn slot_values(b: &Behavior) -> Vec<(usize, String, f64)> {
    let BehaviorKind::Slot(s) = &b.kind else {
        panic!()
    };
    let mut out = Vec::new();
    for (k, sl) in s.slots.iter().enumerate() {
        out.push((k, "delta".to_string(), sl.delta_s.value));
        for m in &sl.moves {
            out.push((k, m.joint.to_string(), m.angle_deg.value));
        }
    }
    out
}

/// The original and optimized getups differ exactly in the thesis tables' rows.
fn assert_table(name: &str, rows: &[(usize, &str, f64, f64)]) {
    let orig = slot_values(&load(&format!("thesis/original/{name}.xml")));
    let opt = slot_values(&load(&format!("thesis/optimized/{name}.xml")));
    assert_eq!(orig.len(), opt.len());
    let mut diffs = Vec::new();
    for (o, p) in orig.iter().zip(&opt) {
        assert_eq!((o.0, &o.1), (p.0, &p.1), "same structure");
        if o.2 != p.2 {
            diffs.push((o.0, o.1.clone(), o.2, p.2));
        }
    }
    let want: Vec<_> = rows
        .iter()
        .map(|&(s, k, a, b)| (s, k.to_string(), a, b))
        .collect();
    assert_eq!(diffs, want, "{name}");
}

#[test]
fn getups_differ_as_tables_6_3_and_6_5_say() {
    // (slot, joint id or "delta", original, optimized); left and right joints both.
    assert_table(
        "GetUpBack",
        &[
            (1, "delta", 0.9, 0.53274),
            (2, "delta", 0.2, 0.00624),
            (2, "14", 90.0, 91.8835),
            (2, "15", 90.0, 91.8835),
            (3, "10", 45.0, 48.5158),
            (3, "11", 45.0, 48.5158),
            (3, "14", 80.0, 79.3633),
            (3, "15", 80.0, 79.3633),
            (4, "delta", 0.1, -0.01867),
            (4, "2", -60.0, -56.9144),
            (4, "3", -60.0, -56.9144),
            (4, "8", -120.0, -123.681),
            (4, "9", -120.0, -123.681),
            (5, "8", -100.0, -96.5803),
            (5, "9", -100.0, -96.5803),
            (5, "10", -45.0, -46.1314),
            (5, "11", -45.0, -46.1314),
            (7, "delta", 0.15, 0.08525),
            (8, "6", 100.0, 100.15),
            (8, "7", 100.0, 100.15),
            (8, "12", -45.0, -43.9971),
            (8, "13", 45.0, -43.9971), // inferred original, see the file's comment
            (9, "delta", 0.2, 0.14617),
            (9, "2", -60.0, -58.0933),
            (9, "3", -60.0, -58.0933),
            (9, "8", -120.0, -123.925),
            (9, "9", -120.0, -123.925),
            (9, "14", 0.0, -4.75392),
            (9, "15", 0.0, -4.75392),
            (10, "delta", 0.3, 0.05553),
        ],
    );
    assert_table(
        "GetUpFront",
        &[
            (1, "6", 100.0, 100.719),
            (1, "7", 100.0, 100.719),
            (1, "8", -130.0, -132.533),
            (1, "9", -130.0, -132.533),
            (2, "delta", 0.1, 0.07451),
            (2, "8", -130.0, -126.393),
            (2, "9", -130.0, -126.393),
            (2, "14", 50.0, 51.605),
            (2, "15", 50.0, 51.605),
            (3, "delta", 0.2, 0.12546),
            (4, "delta", 0.2, -0.09199),
            (5, "delta", 0.2, 0.19476),
            (6, "delta", 0.2, -0.35815),
            (6, "2", -60.0, -61.5235),
            (6, "3", -60.0, -61.5235),
            (6, "8", -120.0, -119.439),
            (6, "9", -120.0, -119.439),
            (6, "10", 45.0, 46.9777),
            (6, "11", 45.0, 46.9777),
            (7, "delta", 0.3, -0.25731),
            (7, "2", -60.0, -57.2913),
            (7, "3", -60.0, -57.2913),
            (7, "10", 45.0, 49.29),
            (7, "11", 45.0, 49.29),
            (8, "delta", 0.5, 0.15518),
        ],
    );
}

fn cpg(rel: &str) -> CpgBehavior {
    match load(rel).kind {
        BehaviorKind::Cpg(c) => c,
        k => panic!("{k:?}"),
    }
}

#[test]
fn cpg_originals_hold_tables_6_8_and_6_10() {
    let side = cpg("thesis/original/SideLeft.xml");
    assert_eq!(side.period_s.value, 0.25);
    let amp = |c: &CpgBehavior, id: usize| {
        c.patterns
            .iter()
            .find(|p| p.joint == id)
            .unwrap()
            .amplitude_deg
            .value
    };
    // Table 6.8 originals: leg 2..6 = 10, 12, 34, 12, 10 (left/right opposite).
    for (leg, a) in [(2, 10.0), (3, 12.0), (4, 34.0), (5, 12.0), (6, 10.0)] {
        let l = 2 + 2 * (leg - 1);
        assert_eq!(amp(&side, l).abs(), a);
        assert_eq!(amp(&side, l + 1), -amp(&side, l));
    }
    let rot = cpg("thesis/original/RotAroundLeft40.xml");
    // Table 6.10 originals, left then right per leg joint, and the amp4 entity of listing 5.1.
    let t610 = [
        (4, -20.0, 1.570796327),
        (5, 20.0, 1.570796327),
        (6, 8.0, 0.0),
        (7, -8.0, 0.0),
        (8, -16.0, 0.0),
        (9, 16.0, 0.0),
        (10, 8.0, 0.0),
        (11, -8.0, 0.0),
        (12, 20.0, 1.570796327),
        (13, -20.0, 1.570796327),
    ];
    for (id, a, ph) in t610 {
        let p = rot.patterns.iter().find(|p| p.joint == id).unwrap();
        assert_eq!(
            (p.amplitude_deg.value, p.phase_rad.value, p.period_s.value),
            (a, ph, 0.25),
            "joint {id}"
        );
    }
    assert_eq!(
        rot.patterns[0].amplitude_deg,
        Value::from_entity(-24.0, "amp4", true)
    );
    // Optimized: table 6.10's optimized columns equal appendix B.4.
    let opt = cpg("thesis/optimized/RotAroundLeft40.xml");
    assert_eq!(opt.period_s.value, 0.575333);
    let t610o = [
        (4, -22.2925, 2.15309),
        (5, 18.3508, 2.00391),
        (6, 8.0, 0.182294),
        (7, -11.95, 0.0),
        (8, -16.9968, 0.0),
        (9, 16.0, 0.567934),
        (10, 14.3576, 0.0),
        (11, -8.0, 0.0),
        (12, 26.3867, 1.5708),
        (13, -20.0, 1.5708),
    ];
    for (id, a, ph) in t610o {
        let p = opt.patterns.iter().find(|p| p.joint == id).unwrap();
        assert_eq!(
            (p.amplitude_deg.value, p.phase_rad.value),
            (a, ph),
            "joint {id}"
        );
    }
}

#[test]
fn rotate_around_radius_entity_can_be_overridden() {
    // Thesis 5.1.1: one value changes the skill (here amp4, the hip yaw-pitch amplitude).
    let b = Behavior::load_with_entities(
        root().join("thesis/original/RotAroundLeft40.xml"),
        &[("amp4", "30")],
    )
    .unwrap();
    let BehaviorKind::Cpg(c) = &b.kind else {
        panic!()
    };
    assert_eq!(c.patterns[0].amplitude_deg.value, -30.0);
    assert_eq!(c.patterns[1].amplitude_deg.value, -30.0);
}
