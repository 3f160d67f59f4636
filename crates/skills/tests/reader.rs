//! Parser tests: good files of both dialects, and every kind of bad file of
//! skill-formats.md section 3, each of which must name file, line, column and expectation.
// The thesis writes pi/2 as 1.570796327; the tests check that literal.
#![allow(clippy::approx_constant)]

use skillopt_skills::*;

/// 1-based (line, column) of the first occurrence of `needle` in `text` (after `after`).
fn pos_of(text: &str, needle: &str, after: &str) -> (usize, usize) {
    let start = text.find(after).expect("fixture has the anchor");
    let off = start + text[start..].find(needle).expect("fixture has the needle");
    let line = text[..off].matches('\n').count() + 1;
    // Columns count characters, not bytes.
    let col = text[text[..off].rfind('\n').map_or(0, |i| i + 1)..off]
        .chars()
        .count()
        + 1;
    (line, col)
}

fn err_at(text: &str, opts: &LoadOptions) -> SkillError {
    Behavior::from_str_with(text, "bad.xml", opts).expect_err("the file must be rejected")
}

fn assert_err(e: &SkillError, kind: SkillErrorKind, at: (usize, usize), expect_words: &[&str]) {
    assert_eq!(e.kind(), kind, "{e}");
    let loc = e.location().unwrap_or_else(|| panic!("no location in {e}"));
    assert_eq!(loc.file, "bad.xml");
    assert_eq!((loc.line, loc.column), at, "{e}");
    let msg = e.to_string();
    assert!(
        msg.starts_with(&format!("bad.xml:{}:{}: ", at.0, at.1)),
        "{msg}"
    );
    for w in expect_words {
        assert!(msg.contains(w), "`{w}` missing from: {msg}");
    }
}

const SLOTS_2010: &str = r#"<?xml version="1.0" encoding="ISO-8859-1"?>
<!DOCTYPE behavior [
  <!ENTITY knee "-100">
  <!ENTITY t0 ".200">
]>
<behavior name="GetupFront" type="SlotBehavior">
  <slot delta="&t0;">
    <move id="&lleg1;" angle="-40" />
    <move id="&rleg1;" angle="-40" kp="30" ki="0.5" kd="0.01" />
    <move id="&lleg4;" angle="&knee;" />
    <move id="&rleg4;" angle="-&knee;" phase_i="0" phase_f="1.5707963267948966" />
    <move id="14" angle="-90" />
  </slot>
  <slot name="end" delta=".100" />
</behavior>
"#;

#[test]
fn slot_file_with_entities_reads_values_and_remembers_entities() {
    let b = Behavior::from_str(SLOTS_2010, "GetupFront.xml").unwrap();
    assert_eq!(b.name, "GetupFront");
    assert_eq!(b.dialect, Dialect::Fcp2010);
    assert_eq!(b.type_name(), "SlotBehavior");
    assert_eq!(
        b.entities,
        vec![
            EntityDecl {
                name: "knee".into(),
                text: "-100".into()
            },
            EntityDecl {
                name: "t0".into(),
                text: ".200".into()
            }
        ]
    );
    let BehaviorKind::Slot(s) = &b.kind else {
        panic!("{:?}", b.kind)
    };
    assert!(!s.expedite);
    assert_eq!(s.interpolation, Interpolation::Sine);
    assert_eq!(s.slots.len(), 2);
    assert_eq!(s.slots[0].delta_s, Value::from_entity(0.2, "t0", false));
    let m = &s.slots[0].moves;
    assert_eq!(
        (m[0].joint, m[0].joint_entity.as_deref()),
        (2, Some("lleg1"))
    );
    assert_eq!(
        (m[1].joint, m[2].joint, m[3].joint, m[4].joint),
        (3, 8, 9, 14)
    );
    assert_eq!(m[4].joint_entity, None);
    assert_eq!(m[1].kp, Some(Value::lit(30.0)));
    assert_eq!(m[1].ki, Some(Value::lit(0.5)));
    assert_eq!(m[1].kd, Some(Value::lit(0.01)));
    assert_eq!(m[2].angle_deg, Value::from_entity(-100.0, "knee", false));
    // `-&knee;` is -(-100).
    assert_eq!(m[3].angle_deg, Value::from_entity(100.0, "knee", true));
    assert_eq!(
        m[3].phase_f_rad.as_ref().unwrap().value,
        std::f64::consts::FRAC_PI_2
    );
    assert_eq!(s.slots[1].name.as_deref(), Some("end"));
    assert!(s.slots[1].moves.is_empty());
}

#[test]
fn expedite_and_step_types_are_read() {
    let e = SLOTS_2010.replace("type=\"SlotBehavior\"", "type=\"ExpediteSlotBehavior\"");
    let b = Behavior::from_str(&e, "x").unwrap();
    assert!(matches!(&b.kind, BehaviorKind::Slot(s) if s.expedite));
    let step = r#"<behavior name="Kick" type="StepBehavior">
  <step wait="0.3" controller="fast" power="2" addPower="0.1">
    <move id="6" angle="20" speed="200" />
  </step>
  <step wait="0.5"><move id="&rleg3;" angle="-10"/></step>
</behavior>"#;
    let b = Behavior::from_str(step, "Kick.xml").unwrap();
    let BehaviorKind::Step(s) = &b.kind else {
        panic!()
    };
    assert_eq!(s.steps.len(), 2);
    assert_eq!(s.steps[0].controller, StepController::Fast);
    assert_eq!(s.steps[0].power, Some(Value::lit(2.0)));
    assert_eq!(s.steps[0].add_power, Some(Value::lit(0.1)));
    assert_eq!(s.steps[0].moves[0].speed_deg_s, Some(Value::lit(200.0)));
    assert_eq!(s.steps[1].controller, StepController::Normal);
    assert_eq!(s.steps[1].moves[0].joint, 7);
}

const CPG_2010: &str = r#"<?xml version="1.0" encoding="ISO-8859-1"?>
<!DOCTYPE behavior [
<!ENTITY amp4 "24">
<!ENTITY period "0.25">
]>
<behavior name="RotAroundLeft" type="CPGBehavior">
<patterns>
&lleg1;: -&amp4; &period; 1.570796327 0;
&rleg1;: -&amp4; &period; 1.570796327 0;
6: 8 &period; 0 28.44;   7: -8 &period; 0 28.44;
</patterns>
<delta>&period;</delta>
</behavior>"#;

#[test]
fn cpg_patterns_expand_entities_in_text() {
    let b = Behavior::from_str(CPG_2010, "RotAroundLeft.xml").unwrap();
    let BehaviorKind::Cpg(c) = &b.kind else {
        panic!()
    };
    assert_eq!(c.period_s, Value::from_entity(0.25, "period", false));
    assert_eq!(c.patterns.len(), 4);
    let p = &c.patterns[0];
    assert_eq!((p.joint, p.joint_entity.as_deref()), (2, Some("lleg1")));
    assert_eq!(p.amplitude_deg, Value::from_entity(-24.0, "amp4", true));
    assert_eq!(p.period_s.value, 0.25);
    assert_eq!(p.phase_rad, Value::lit(1.570796327));
    assert_eq!(p.offset_deg, Value::lit(0.0));
    assert_eq!(c.patterns[3].joint, 7);
    assert_eq!(c.patterns[3].amplitude_deg, Value::lit(-8.0));
}

#[test]
fn comments_in_pattern_text_are_ignored_and_positions_stay_right() {
    let t = CPG_2010.replace(
        "6: 8 &period; 0 28.44;",
        "<!-- hip pitch: 1: 2 3; --> 6: 8 &period; 0 28.44; <!-- é -->",
    );
    let b = Behavior::from_str(&t, "c.xml").unwrap();
    let BehaviorKind::Cpg(c) = &b.kind else {
        panic!()
    };
    assert_eq!(c.patterns.len(), 4);
    let t = t.replace("7: -8 &period; 0 28.44;", "7: -8 &period; 0 x;");
    let e = err_at(&t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::NotANumber,
        pos_of(&t, "x;", "7: -8"),
        &["offset", "`x`"],
    );
    let t = CPG_2010.replace("<delta>&period;</delta>", "<delta><!-- s -->0.3</delta>");
    let BehaviorKind::Cpg(c) = Behavior::from_str(&t, "c.xml").unwrap().kind else {
        panic!()
    };
    assert_eq!(c.period_s.value, 0.3);
}

#[test]
fn entity_overrides_reparametrize_the_skill() {
    // Thesis 5.1.1: invoking the skill with a new value for an entity.
    let opts = LoadOptions::with_entities(&[("amp4", "30"), ("period", "0.4")]);
    let b = Behavior::from_str_with(CPG_2010, "r.xml", &opts).unwrap();
    let BehaviorKind::Cpg(c) = &b.kind else {
        panic!()
    };
    assert_eq!(c.patterns[0].amplitude_deg.value, -30.0);
    assert_eq!(c.patterns[1].amplitude_deg.value, -30.0);
    assert!(c.patterns.iter().all(|p| p.period_s.value == 0.4));
    assert_eq!(c.period_s.value, 0.4);
    assert_eq!(b.entities[0].text, "30");
    // The same through an already loaded behaviour.
    let base = Behavior::from_str(CPG_2010, "r.xml").unwrap();
    let again = base
        .with_entities(&[("amp4", "30"), ("period", "0.4")])
        .unwrap();
    assert_eq!(again, b);
    // Overriding an entity the file does not declare is an error naming it.
    let e = Behavior::from_str_with(
        CPG_2010,
        "r.xml",
        &LoadOptions::with_entities(&[("radius", "1")]),
    )
    .unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("radius") && msg.contains("amp4, period"),
        "{msg}"
    );
}

#[test]
fn load_with_entities_reads_a_file() {
    let dir = std::env::temp_dir().join(format!("skillopt-skills-ent-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("RotAroundLeft.xml");
    std::fs::write(&f, CPG_2010).unwrap();
    let b = Behavior::load_with_entities(&f, &[("amp4", "12.5")]).unwrap();
    let BehaviorKind::Cpg(c) = &b.kind else {
        panic!()
    };
    assert_eq!(c.patterns[0].amplitude_deg.value, -12.5);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A 2023 file as untidy as the real ones: comments after elements, tabs, integer and float
/// spellings, 17 significant digits, out-of-range angles, apostrophes in the description,
/// no final newline.
const UNTIDY_2023: &str = "<behavior description=\"Get up, robot's back on the floor\" auto_head=\"1\">\n\
\t<slot delta=\"0.12000000000000001\"> <!-- first -->\n\
\t\t<move id=\"5\" angle=\"20\"/>   <!-- right hip roll, 2023 sign -->\n\
        <move id=\"4\" angle=\"20.5\" />\n\
\t\t<move id=\"18\"\tangle=\"-300\"/>\n\
\t</slot>\n\
  <slot delta=\"0.001\"></slot>\n\
\t<slot delta=\"1\"><move id=\"13\" angle=\"-7\"/><move id=\"17\" angle=\"3\"/><move id=\"20\" angle=\"4\"/><move id=\"6\" angle=\"1e1\"/></slot>\n\
</behavior>";

#[test]
fn untidy_2023_file_is_read_with_sign_flips() {
    let b = Behavior::from_str(UNTIDY_2023, "r1/Get_Up_Back.xml").unwrap();
    assert_eq!(b.dialect, Dialect::Fcp2023);
    assert_eq!(b.name, "Get_Up_Back");
    assert_eq!(
        b.description.as_deref(),
        Some("Get up, robot's back on the floor")
    );
    assert_eq!(b.auto_head, Some(true));
    let BehaviorKind::Slot(s) = &b.kind else {
        panic!()
    };
    assert_eq!(s.interpolation, Interpolation::Linear);
    assert_eq!(s.slots.len(), 3);
    assert_eq!(s.slots[0].delta_s.value, 0.12000000000000001);
    let a = |k: usize, i: usize| {
        (
            s.slots[k].moves[i].joint,
            s.slots[k].moves[i].angle_deg.value,
        )
    };
    // ids 5, 13, 17, 18, 20 are negated into the simulator's convention; 4 and 6 are not.
    assert_eq!(a(0, 0), (5, -20.0));
    assert_eq!(a(0, 1), (4, 20.5));
    assert_eq!(a(0, 2), (18, 300.0)); // out of range: kept, clamped only when played
    assert!(s.slots[1].moves.is_empty());
    assert_eq!(a(2, 0), (13, 7.0));
    assert_eq!(a(2, 1), (17, -3.0));
    assert_eq!(a(2, 2), (20, -4.0));
    assert_eq!(a(2, 3), (6, 10.0));
}

#[test]
fn latin1_files_are_read() {
    let mut bytes = b"<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<!-- Jo\xe3o -->\n".to_vec();
    bytes.extend_from_slice(
        b"<behavior name=\"S\" type=\"SlotBehavior\"><slot delta=\"0.1\"/></behavior>",
    );
    let dir = std::env::temp_dir().join(format!("skillopt-skills-latin1-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("S.xml");
    std::fs::write(&f, bytes).unwrap();
    assert_eq!(Behavior::load(&f).unwrap().name, "S");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn param_behavior_from_a_directory_and_inline_returns_the_nearest() {
    let dir = std::env::temp_dir().join(format!("skillopt-skills-param-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("kicks")).unwrap();
    for (i, (a, b)) in [(0.0, 0.0), (0.1, 0.0), (0.0, 0.1)].iter().enumerate() {
        std::fs::write(
            dir.join("kicks").join(format!("k{i}.xml")),
            format!(
                "<behavior name=\"Kick{i}\" type=\"SlotBehavior\" index_a=\"{a}\" index_b=\"{b}\">\
                 <slot delta=\"0.1\"><move id=\"6\" angle=\"{i}\"/></slot></behavior>"
            ),
        )
        .unwrap();
    }
    let table = Behavior::load(dir.join("kicks")).unwrap();
    assert_eq!(table.type_name(), "ParamBehavior");
    assert_eq!(table.get(0.09, 0.01).unwrap().name, "Kick1");
    assert_eq!(table.get(-0.02, 0.07).unwrap().name, "Kick2");
    assert_eq!(table.get(0.0, 0.0).unwrap().name, "Kick0");
    // A file naming the directory.
    std::fs::write(
        dir.join("Kick.xml"),
        "<behavior name=\"Kick\" type=\"ParamBehavior\" directory=\"kicks\"/>",
    )
    .unwrap();
    let viafile = Behavior::load(dir.join("Kick.xml")).unwrap();
    assert_eq!(viafile.get(0.1, 0.0).unwrap().name, "Kick1");
    // Inline entries survive write -> read.
    let back = Behavior::from_str(&viafile.to_xml(), "Kick.xml").unwrap();
    assert_eq!(back, viafile);
    // Written back as a directory, it reads back the same.
    let out = dir.join("written");
    let files = viafile.write_dir(&out).unwrap();
    assert_eq!(files.len(), 3);
    let reread = Behavior::load(&out).unwrap();
    let BehaviorKind::Param(a) = &reread.kind else {
        panic!()
    };
    let BehaviorKind::Param(b) = &viafile.kind else {
        panic!()
    };
    assert_eq!(a.entries, b.entries);
    // An entry without index values is rejected.
    std::fs::write(
        dir.join("kicks").join("z.xml"),
        "<behavior name=\"NoIndex\" type=\"SlotBehavior\"><slot delta=\"0.1\"/></behavior>",
    )
    .unwrap();
    let e = Behavior::load(dir.join("kicks")).unwrap_err();
    assert!(
        e.to_string().contains("z.xml") && e.to_string().contains("index_a"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

// ---- bad files --------------------------------------------------------------------------

#[test]
fn not_well_formed_mismatched_tag() {
    let t = "<behavior name=\"x\" type=\"SlotBehavior\">\n  <slot delta=\"0.1\">\n  </slt>\n</behavior>\n";
    let e = err_at(t, &LoadOptions::default());
    assert_eq!(e.kind(), SkillErrorKind::Malformed, "{e}");
    let loc = e.location().unwrap();
    assert_eq!(loc.line, 3, "{e}");
    assert!(e.to_string().contains("well-formed"), "{e}");
}

#[test]
fn not_well_formed_unclosed_root() {
    let t = "<behavior name=\"x\" type=\"SlotBehavior\">\n  <slot delta=\"0.1\"/>\n";
    let e = err_at(t, &LoadOptions::default());
    assert_eq!(e.kind(), SkillErrorKind::Malformed, "{e}");
    assert_eq!(e.location().unwrap().line, 3, "{e}");
    assert!(e.to_string().contains("expected `</behavior>`"), "{e}");
}

#[test]
fn not_well_formed_attribute_without_quotes() {
    let t = "<behavior name=\"x\" type=\"SlotBehavior\">\n<slot delta=0.1/>\n</behavior>";
    let e = err_at(t, &LoadOptions::default());
    assert_eq!(e.kind(), SkillErrorKind::Malformed, "{e}");
    assert_eq!(e.location().unwrap().line, 2, "{e}");
}

#[test]
fn unknown_behavior_type() {
    let t = "<?xml version=\"1.0\"?>\n<behavior name=\"x\" type=\"SplineBehavior\">\n</behavior>";
    let e = err_at(t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::UnknownType,
        pos_of(t, "SplineBehavior", ""),
        &["SplineBehavior", "expected", "CPGBehavior"],
    );
}

#[test]
fn undeclared_entity_in_an_attribute() {
    let t = "<behavior name=\"x\" type=\"SlotBehavior\">\n  <slot delta=\"0.1\">\n    <move id=\"2\" angle=\"&knee;\" />\n  </slot>\n</behavior>";
    let e = err_at(t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::UndeclaredEntity,
        pos_of(t, "&knee;", ""),
        &["&knee;", "expected", "DTD"],
    );
}

#[test]
fn undeclared_entity_in_pattern_text() {
    let t = CPG_2010.replace("6: 8 &period;", "6: 8 &perod;");
    let e = err_at(&t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::UndeclaredEntity,
        pos_of(&t, "&perod;", ""),
        &["&perod;"],
    );
}

#[test]
fn joint_id_the_robot_type_lacks() {
    let t = "<behavior name=\"x\" type=\"SlotBehavior\">\n<slot delta=\"0.1\">\n<move id=\"22\" angle=\"10\"/>\n</slot>\n</behavior>";
    // Type 4 has toes (22/23): accepted.
    let opts4 = LoadOptions {
        robot_type: Some(4),
        ..Default::default()
    };
    assert!(Behavior::from_str_with(t, "bad.xml", &opts4).is_ok());
    let opts0 = LoadOptions {
        robot_type: Some(0),
        ..Default::default()
    };
    let e = err_at(t, &opts0);
    assert_err(
        &e,
        SkillErrorKind::BadJoint,
        pos_of(t, "22", "move"),
        &["joint id 22", "robot type 0", "0-21"],
    );
    // An id no robot has, in a CPG line and through a joint-name entity slot.
    let t2 = CPG_2010.replace("7: -8", "31: -8");
    let e = err_at(&t2, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::BadJoint,
        pos_of(&t2, "31:", ""),
        &["joint id 31", "0-23"],
    );
    let t3 = "<behavior name=\"x\" type=\"SlotBehavior\"><slot delta=\"0.1\"><move id=\"&lleg7;\" angle=\"1\"/></slot></behavior>";
    let e = err_at(t3, &opts0);
    assert_err(
        &e,
        SkillErrorKind::BadJoint,
        pos_of(t3, "&lleg7;", ""),
        &["joint id 22"],
    );
}

#[test]
fn non_numeric_values() {
    let t = "<behavior name=\"x\" type=\"SlotBehavior\">\n  <slot delta=\"0.1\">\n    <move id=\"2\" angle=\"ten\" />\n  </slot>\n</behavior>";
    let e = err_at(t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::NotANumber,
        pos_of(t, "ten", ""),
        &["angle", "expected a number", "`ten`"],
    );
    let t = "<behavior name=\"x\" type=\"SlotBehavior\">\n  <slot delta=\"fast\"/>\n</behavior>";
    let e = err_at(t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::NotANumber,
        pos_of(t, "fast", ""),
        &["delta", "expected a number"],
    );
    let t = CPG_2010.replace("6: 8 &period; 0 28.44", "6: 8 &period; zero 28.44");
    let e = err_at(&t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::NotANumber,
        pos_of(&t, "zero", ""),
        &["phase", "`zero`"],
    );
    let t = "<behavior name=\"x\" type=\"SlotBehavior\"><slot delta=\"0.1\"><move id=\"2.5\" angle=\"1\"/></slot></behavior>";
    let e = err_at(t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::NotANumber,
        pos_of(t, "2.5", ""),
        &["joint id", "integer"],
    );
    // An entity whose text is not a number, used as a number.
    let t = "<!DOCTYPE behavior [<!ENTITY a \"big\">]>\n<behavior name=\"x\" type=\"SlotBehavior\"><slot delta=\"&a;\"/></behavior>";
    let e = err_at(t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::NotANumber,
        pos_of(t, "&a;", "<behavior"),
        &["expands to `big`"],
    );
    // 2023 dialect too.
    let t = "<behavior description=\"d\" auto_head=\"0\">\n\t<slot delta=\"0.1\"><move id=\"3\" angle=\"1,5\"/></slot>\n</behavior>";
    let e = err_at(t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::NotANumber,
        pos_of(t, "1,5", ""),
        &["`1,5`"],
    );
}

#[test]
fn cpg_line_with_the_wrong_field_count() {
    let t = CPG_2010.replace("7: -8 &period; 0 28.44;", "7: -8 &period; 0;");
    let e = err_at(&t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::PatternFields,
        pos_of(&t, "7: -8", ""),
        &["id: amplitude period phase offset", "found 3 fields"],
    );
    let t = CPG_2010.replace("7: -8 &period; 0 28.44;", "7: -8 &period; 0 28.44 5;");
    let e = err_at(&t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::PatternFields,
        pos_of(&t, "7: -8", ""),
        &["found 5 fields"],
    );
    let t = CPG_2010.replace("7: -8 &period; 0 28.44;", "-8 &period; 0 28.44;");
    let e = err_at(&t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::PatternFields,
        pos_of(&t, "-8 &period; 0 28.44;", "28.44;"),
        &["no `id:`"],
    );
    let t = CPG_2010.replace("7: -8 &period; 0 28.44;", "7: -8 &period; 0 28.44");
    let e = err_at(&t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::PatternFields,
        pos_of(&t, "7: -8", ""),
        &["no closing `;`"],
    );
}

#[test]
fn structure_errors_name_what_was_expected() {
    let t = "<behavior name=\"x\" type=\"SlotBehavior\">\n  <slot>\n  </slot>\n</behavior>";
    let e = err_at(t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::Structure,
        pos_of(t, "<slot>", ""),
        &["expected attribute `delta`"],
    );
    let t = "<behavior name=\"x\" type=\"SlotBehavior\">\n  <step wait=\"1\"/>\n</behavior>";
    let e = err_at(t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::Structure,
        pos_of(t, "<step", ""),
        &["<step>", "expected <slot>"],
    );
    let t = "<behavior>\n\t<slot delta=\"0.1\"/>\n\t<pose/>\n</behavior>";
    let e = err_at(t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::Structure,
        pos_of(t, "<pose", ""),
        &["<pose>"],
    );
    let t =
        "<behavior name=\"x\" type=\"CPGBehavior\">\n<patterns>2: 1 1 0 0;</patterns>\n</behavior>";
    let e = err_at(t, &LoadOptions::default());
    assert_err(&e, SkillErrorKind::Structure, (1, 1), &["<delta>"]);
    let t = "<behavior name=\"x\" type=\"SlotBehavior\"><slot delta=\"1\"><move id=\"2\" angle=\"1\"/><move id=\"&lleg1;\" angle=\"2\"/></slot></behavior>";
    let e = err_at(t, &LoadOptions::default());
    assert_err(
        &e,
        SkillErrorKind::Structure,
        pos_of(t, "&lleg1;", ""),
        &["joint 2 appears twice"],
    );
}

#[test]
fn io_errors_name_the_file() {
    let e = Behavior::load("/nonexistent/dir/Nope.xml").unwrap_err();
    assert_eq!(e.kind(), SkillErrorKind::Io);
    assert!(e.to_string().contains("/nonexistent/dir/Nope.xml"), "{e}");
}

/// The walk engine's file: an unknown parameter, a repeated one, a missing value and a
/// stray element are refused at their place, naming what was expected.
#[test]
fn walk_engine_files_are_checked() {
    let opts = LoadOptions::default();
    let head = "<behavior name=\"W\" type=\"WalkEngineBehavior\">\n";
    let text = format!("{head}  <param name=\"stride\" value=\"0.1\" />\n</behavior>");
    assert_err(
        &err_at(&text, &opts),
        SkillErrorKind::Structure,
        pos_of(&text, "stride\"", "<param"),
        &[
            "unknown walk-engine parameter `stride`",
            "stride_m",
            "period_s",
        ],
    );
    let text = format!(
        "{head}  <param name=\"stride_m\" value=\"0.1\" />\n  <param name=\"stride_m\" value=\"0.2\" />\n</behavior>"
    );
    let second = text.rfind("\"stride_m\"").unwrap();
    let line = text[..second].matches('\n').count() + 1;
    let e = err_at(&text, &opts);
    assert_eq!(e.location().unwrap().line, line, "{e}");
    assert!(e.to_string().contains("appears twice"), "{e}");
    let text = format!("{head}  <param name=\"lean_deg\" />\n</behavior>");
    assert_err(
        &err_at(&text, &opts),
        SkillErrorKind::Structure,
        pos_of(&text, "<param", "<param"),
        &["expected attribute `value`"],
    );
    let text = format!("{head}  <param name=\"lean_deg\" value=\"forward\" />\n</behavior>");
    let e = err_at(&text, &opts);
    assert!(e.to_string().contains("lean_deg"), "{e}");
    let text = format!("{head}  <slot delta=\"0.1\" />\n</behavior>");
    assert_err(
        &err_at(&text, &opts),
        SkillErrorKind::Structure,
        pos_of(&text, "<slot", "<slot"),
        &["unexpected element <slot>", "<param>"],
    );
}
