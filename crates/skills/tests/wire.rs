//! The wire string of thesis 5.5.2: layouts, bit-exact floats, and errors.

use skillopt_skills::*;

const CPG: &str = "<behavior name=\"C\" type=\"CPGBehavior\"><patterns>2: -24 0.575333 1.5708 0; 6: 8 0.575333 0.182294 28.44;</patterns><delta>0.575333</delta></behavior>";

#[test]
fn cpg_layout_is_period_then_amplitude_period_phase_angle_per_joint() {
    let b = Behavior::from_str(CPG, "C.xml").unwrap();
    assert_eq!(
        wire::encode(&b),
        "0.575333\n-24 0.575333 1.5708 0\n8 0.575333 0.182294 28.44"
    );
}

#[test]
fn slot_and_step_layouts() {
    let s = Behavior::from_str(
        "<behavior name=\"S\" type=\"SlotBehavior\"><slot delta=\"0.5\"><move id=\"2\" angle=\"-60\"/><move id=\"6\" angle=\"100\" kp=\"3\" kd=\"0.1\"/></slot><slot delta=\"-0.01867\"/></behavior>",
        "S.xml",
    )
    .unwrap();
    assert_eq!(wire::encode(&s), "0.5 -60 100 3 0.1\n-0.01867");
    let st = Behavior::from_str(
        "<behavior name=\"T\" type=\"StepBehavior\"><step wait=\"0.3\" addPower=\"2\"><move id=\"6\" angle=\"1\" speed=\"90\"/><move id=\"7\" angle=\"2\"/></step></behavior>",
        "T.xml",
    )
    .unwrap();
    assert_eq!(wire::encode(&st), "0.3 2 1 90 2");
}

#[test]
fn decode_fills_the_base_and_floats_are_bit_exact() {
    let base = Behavior::from_str(CPG, "C.xml").unwrap();
    let tricky: [f64; 9] = [
        0.1 + 0.2,
        1e-300,
        -0.0,
        5e-324,
        123456789.12345679,
        -1.7976931348623157e308,
        0.488572,
        2.0 / 3.0,
        1.0,
    ];
    let wire_text = format!(
        "{}\n{} {} {} {}\n{} {} {} {}",
        tricky[0],
        tricky[1],
        tricky[2],
        tricky[3],
        tricky[4],
        tricky[5],
        tricky[6],
        tricky[7],
        tricky[8]
    );
    let b = wire::decode(&base, &wire_text).unwrap();
    let BehaviorKind::Cpg(c) = &b.kind else {
        panic!()
    };
    let got = [
        c.period_s.value,
        c.patterns[0].amplitude_deg.value,
        c.patterns[0].period_s.value,
        c.patterns[0].phase_rad.value,
        c.patterns[0].offset_deg.value,
        c.patterns[1].amplitude_deg.value,
        c.patterns[1].period_s.value,
        c.patterns[1].phase_rad.value,
        c.patterns[1].offset_deg.value,
    ];
    for (g, t) in got.iter().zip(tricky) {
        assert_eq!(g.to_bits(), t.to_bits(), "{g} vs {t}");
    }
    assert_eq!(wire::encode(&b), wire_text);
    // The structure is the base's.
    assert_eq!(c.patterns[1].joint, 6);
}

#[test]
fn decode_errors_say_where_and_what() {
    let base = Behavior::from_str(CPG, "C.xml").unwrap();
    let e = wire::decode(&base, "0.5\n1 2 3 4").unwrap_err();
    assert_eq!(
        e,
        WireError::LineCount {
            behavior: "C".into(),
            expected: 3,
            found: 2
        }
    );
    let e = wire::decode(&base, "0.5\n1 2 3\n1 2 3 4").unwrap_err();
    assert!(
        matches!(
            e,
            WireError::FieldCount {
                line: 2,
                expected: 4,
                found: 3,
                ..
            }
        ),
        "{e}"
    );
    let e = wire::decode(&base, "0.5\n1 2 3 4\n1 2 x 4").unwrap_err();
    assert_eq!(
        e,
        WireError::NotANumber {
            line: 3,
            field: 3,
            text: "x".into()
        }
    );
    assert!(e.to_string().contains("line 3, field 3"), "{e}");
}

#[test]
fn thesis_behaviours_survive_the_wire() {
    let dir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../behaviors/thesis/optimized"
    );
    for f in ["GetUpBack", "GetUpFront", "SideLeft", "RotAroundLeft40"] {
        let b = Behavior::load(format!("{dir}/{f}.xml")).unwrap();
        let w = wire::encode(&b);
        assert_eq!(wire::decode(&b, &w).unwrap(), b);
    }
}

#[test]
fn experiment_data_line_is_the_thesis_order() {
    let d = ExperimentData::from_line("1.95 0 0.01 -0.4 90.5 0 0").unwrap();
    assert_eq!(
        (d.time_s, d.fall, d.ydist_m, d.direction_deg),
        (1.95, false, -0.4, 90.5)
    );
    assert_eq!(d.to_line(), "1.95 0 0.01 -0.4 90.5 0 0");
}
