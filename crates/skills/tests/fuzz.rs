//! Proptest-driven fuzz targets, one per parser of this crate: the behaviour XML reader
//! (both dialects), its entity expansion, the wire string and the experiment-data line.
//!
//! Properties: no input panics; every error is well-formed (a file error names the file,
//! a line and a column inside the input; a wire error names a line); and what is accepted
//! round-trips: write -> read gives the same behaviour (bit for bit) and write -> read ->
//! write the same text.
//!
//! `cargo test -p skillopt-skills --test fuzz` runs each target for a bounded number of cases
//! (512, in seconds); `-- --ignored` runs the long variants (20,000 cases each). Run time and
//! findings: docs/hardening.md.

use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use skillopt_skills::*;

const SHORT: u32 = 512;
const LONG: u32 = 20_000;

/// Valid documents of every type and both dialects, the seeds the mutations start from.
const SEEDS: [&str; 7] = [
    r#"<?xml version="1.0" encoding="UTF-8"?>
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
  </slot>
  <slot name="end" delta=".100" />
</behavior>
"#,
    r#"<behavior name="E" type="ExpediteSlotBehavior"><slot delta="0.5"><move id="2" angle="0.1"/></slot></behavior>"#,
    r#"<behavior name="St" type="StepBehavior"><step wait="0.3" controller="fast" power="2" addPower="-0.5"><move id="6" angle="1" speed="90"/></step><step wait="1"/></behavior>"#,
    r#"<!DOCTYPE behavior [<!ENTITY amp4 "24"><!ENTITY period "0.25">]>
<behavior name="C" type="CPGBehavior"><patterns>&lleg1;: -&amp4; &period; 1.570796327 0; <!-- c --> 14: 0 &period; 0 -90;</patterns><delta>&period;</delta></behavior>"#,
    r#"<behavior name="P" type="ParamBehavior">
  <behavior name="a" type="SlotBehavior" index_a="0.1" index_b="-0.05"><slot delta="0.1"><move id="6" angle="3"/></slot></behavior>
  <behavior name="b" type="CPGBehavior" index_a="0" index_b="0"><patterns>2: 1 2 3 4;</patterns><delta>2</delta></behavior>
</behavior>"#,
    "<behavior description=\"Kick 'fast' &amp; far\" auto_head=\"0\">\n<slot delta=\"0.12\"><move id=\"5\" angle=\"-12.5\"/><move id=\"18\" angle=\"7\"/></slot></behavior>",
    r#"<behavior auto_head="1"><slot delta="0.08"><move id="2" angle="1e-3"/><move id="3" angle="-0"/></slot><slot delta="1"><move id="21" angle="45"/></slot></behavior>"#,
];

/// Characters that matter to XML and numbers, and a few that do not belong.
const ALPHABET: &[&str] = &[
    "<",
    ">",
    "/",
    "&",
    ";",
    "\"",
    "'",
    "=",
    "!",
    "?",
    "[",
    "]",
    "-",
    ".",
    "e",
    "E",
    "0",
    "1",
    "9",
    " ",
    "\n",
    "\t",
    "\0",
    "\u{1}",
    "é",
    "\u{ffff}",
    "&lleg1;",
    "&amp;",
    "&#x41;",
    "&#0;",
    "&t0;",
    "&knee;",
    "&undeclared;",
    "<!--",
    "-->",
    "<![CDATA[",
    "]]>",
    "<slot delta=\"1\">",
    "</slot>",
    "<move id=\"2\" angle=\"3\"/>",
    "<!ENTITY x \"&x;\">",
    "NaN",
    "inf",
    "1e400",
    "99999999999999999999",
    "type=\"",
    "directory=\"",
    ":",
    "behavior",
];

use skillopt_testkit::fuzz::Edit;

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    skillopt_testkit::fuzz::edits(ALPHABET.len(), 20)
}

fn mutate(seed: &str, edits: &[Edit]) -> String {
    skillopt_testkit::fuzz::mutate(seed, ALPHABET, edits)
}

/// A refusal names the file, and a line and column inside `text`.
fn well_formed(e: &SkillError, text: &str, file: &str) -> Result<(), TestCaseError> {
    let msg = e.to_string();
    prop_assert!(msg.starts_with(file), "{msg}");
    if let Some(loc) = e.location() {
        let lines = text.split('\n').count();
        prop_assert!(
            loc.line >= 1 && loc.line <= lines,
            "{msg} (of {lines} lines)"
        );
        prop_assert!(loc.column >= 1, "{msg}");
        prop_assert!(
            msg.starts_with(&format!("{file}:{}:{}: ", loc.line, loc.column)),
            "{msg}"
        );
        prop_assert!(msg.len() > file.len() + 8, "an empty message: {msg}");
    }
    Ok(())
}

/// Write -> read gives the same behaviour bit for bit, and write -> read -> write the same text.
fn round_trips(b: &Behavior, file: &str) -> Result<(), TestCaseError> {
    let xml = b.to_xml();
    let back = Behavior::from_str(&xml, file)
        .map_err(|e| TestCaseError::fail(format!("written XML refused: {e}\n{xml}")))?;
    prop_assert_eq!(format!("{back:?}"), format!("{b:?}"), "{}", xml);
    prop_assert_eq!(back.to_xml(), xml);
    Ok(())
}

fn check_xml(text: &str) -> Result<(), TestCaseError> {
    let file = "fuzz.xml";
    match Behavior::from_str(text, file) {
        Ok(b) => round_trips(&b, file),
        Err(e) => well_formed(&e, text, file),
    }
}

/// Documents built from declarations and references only: nested, recursive, unused,
/// undeclared and predefined entities in attributes and pattern text.
fn entity_document() -> impl Strategy<Value = String> {
    let piece = prop_oneof![
        Just("&e0;".to_string()),
        Just("&e1;".to_string()),
        Just("&e2;".to_string()),
        Just("-".to_string()),
        Just("1".to_string()),
        Just(".5".to_string()),
        Just("&amp;".to_string()),
        Just("&#50;".to_string()),
        Just("&lleg3;".to_string()),
        Just(" ".to_string()),
        Just("&nope;".to_string()),
    ];
    let text = prop::collection::vec(piece, 0..5).prop_map(|p| p.concat());
    (
        prop::collection::vec(text.clone(), 3),
        text.clone(),
        text.clone(),
        text,
        any::<bool>(),
    )
        .prop_map(|(decls, id, angle, name, cpg)| {
            let mut s = String::from("<!DOCTYPE behavior [\n");
            for (i, d) in decls.iter().enumerate() {
                s.push_str(&format!("  <!ENTITY e{i} \"{d}\">\n"));
            }
            s.push_str("]>\n");
            if cpg {
                s.push_str(&format!(
                    "<behavior name=\"{name}\" type=\"CPGBehavior\"><patterns>{id}: {angle} 1 &e0; 0;</patterns><delta>{angle}</delta></behavior>"
                ));
            } else {
                s.push_str(&format!(
                    "<behavior name=\"{name}\" type=\"SlotBehavior\"><slot delta=\"{angle}\"><move id=\"{id}\" angle=\"{angle}\" kp=\"&e1;\"/></slot></behavior>"
                ));
            }
            s
        })
}

/// Base behaviours for the wire string, one per layout.
fn wire_bases() -> Vec<Behavior> {
    SEEDS
        .iter()
        .map(|s| Behavior::from_str(s, "base.xml").expect("the seeds are valid"))
        .collect()
}

const WIRE_ALPHABET: &[&str] = &[
    "0", "1", "-", ".", "e", "5", " ", "\n", "\n\n", "NaN", "inf", "1e400", "x", "\t", "+",
];

fn check_wire(base: &Behavior, wire_text: &str) -> Result<(), TestCaseError> {
    match wire::decode(base, wire_text) {
        Ok(b) => {
            // Accepted: the numbers are finite and encode -> decode gives them back.
            let again = wire::encode(&b);
            let b2 = wire::decode(base, &again)
                .map_err(|e| TestCaseError::fail(format!("re-encoded refused: {e}")))?;
            prop_assert_eq!(format!("{b2:?}"), format!("{b:?}"));
        }
        Err(e) => {
            let msg = e.to_string();
            prop_assert!(msg.starts_with("wire string"), "{msg}");
            prop_assert!(msg.contains("line"), "{msg}");
        }
    }
    Ok(())
}

fn finite() -> impl Strategy<Value = f64> {
    any::<f64>().prop_filter("finite", |v| v.is_finite())
}

fn experiment_data() -> impl Strategy<Value = ExperimentData> {
    (
        finite(),
        any::<bool>(),
        finite(),
        finite(),
        finite(),
        finite(),
        finite(),
        prop::option::of(0.0f64..=1.0),
        prop::option::of(0.0f64..1e6),
    )
        .prop_map(|(t, fall, x, y, d, bx, by, hold, up)| ExperimentData {
            time_s: t,
            fall,
            xdist_m: x,
            ydist_m: y,
            direction_deg: d,
            bdistx_m: bx,
            bdisty_m: by,
            standing: hold,
            up_time_s: up,
        })
}

skillopt_testkit::fuzz_targets! {
    short = SHORT, long = LONG;

    fn xml_reader_mutations(seed in 0..SEEDS.len(), e in edits()) {
        check_xml(&mutate(SEEDS[seed], &e))?;
    }

    fn entity_expansion(doc in entity_document()) {
        check_xml(&doc)?;
    }

    fn wire_strings(
        base in 0..SEEDS.len(),
        pieces in prop::collection::vec(0..WIRE_ALPHABET.len(), 0..40),
        from_valid in any::<bool>(),
        e in edits(),
    ) {
        let b = &wire_bases()[base];
        let text = if from_valid {
            mutate(&wire::encode(b), &e)
        } else {
            pieces.iter().map(|k| WIRE_ALPHABET[*k]).collect()
        };
        check_wire(b, &text)?;
    }

    fn wire_round_trip(base in 0..SEEDS.len(), values in prop::collection::vec(finite(), 64)) {
        // Any finite numbers in any layout: decode(encode(b)) == b bit for bit.
        let mut b = wire_bases()[base].clone();
        for (v, x) in wire::lines_mut(&mut b).into_iter().flatten().zip(values.iter().cycle()) {
            v.value = *x;
        }
        let text = wire::encode(&b);
        let back = wire::decode(&b, &text).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(format!("{back:?}"), format!("{b:?}"));
        prop_assert_eq!(wire::encode(&back), text);
    }

    fn experiment_lines(d in experiment_data(), line in "[-0-9. eEnaNif\t]{0,60}") {
        // Valid: to_line -> from_line gives the data bit for bit.
        let text = d.to_line();
        let back = ExperimentData::from_line(&text).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(format!("{back:?}"), format!("{d:?}"));
        prop_assert_eq!(back.to_line(), text);
        // Anything: no panic, a message that says what was expected.
        if let Err(e) = ExperimentData::from_line(&line) {
            let msg = e.to_string();
            prop_assert!(msg.starts_with("experiment data: "), "{msg}");
        }
    }
}

/// Every bug the targets found, as a regression test (docs/hardening.md lists them).
mod findings {
    use super::*;

    fn rt(text: &str) {
        let b = Behavior::from_str(text, "f.xml").unwrap_or_else(|e| panic!("{e}"));
        let xml = b.to_xml();
        let back = Behavior::from_str(&xml, "f.xml").unwrap_or_else(|e| panic!("{e}\n{xml}"));
        assert_eq!(format!("{back:?}"), format!("{b:?}"), "{xml}");
        assert_eq!(back.to_xml(), xml);
    }

    #[test]
    fn f1_numbers_the_writer_writes_are_not_too_long_for_the_reader() {
        // Rust writes 1.9e248 with 249 digits: the number caps must be above that.
        let d = ExperimentData {
            bdisty_m: 1.9312303836855593e248,
            direction_deg: -5e-324,
            ..ExperimentData::failed()
        };
        assert_eq!(ExperimentData::from_line(&d.to_line()).unwrap(), d);
        let mut b = Behavior::from_str(SEEDS[1], "e.xml").unwrap();
        for v in wire::lines_mut(&mut b).into_iter().flatten() {
            v.value = -1e-300;
        }
        assert_eq!(wire::decode(&b, &wire::encode(&b)).unwrap(), b);
        rt(&b.to_xml());
    }

    #[test]
    fn f2_an_entity_whose_text_is_a_reference_keeps_its_uses() {
        // `&#50;` means 2: a joint id or gain written as `&e0;` stays `&e0;`, and the
        // declarations keep their text.
        rt(
            "<!DOCTYPE behavior [<!ENTITY e0 \"&#50;\"><!ENTITY e1 \"&e0;\">]>\n<behavior name=\"\" type=\"SlotBehavior\"><slot delta=\"1\"><move id=\"&e0;\" angle=\"1\" kp=\"&e1;\"/></slot></behavior>",
        );
    }

    #[test]
    fn f3_a_joint_id_written_as_a_character_reference_is_just_the_id() {
        rt(
            "<behavior name=\"\" type=\"SlotBehavior\"><slot delta=\"&#50;\"><move id=\"&#50;\" angle=\"&#50;\"/></slot></behavior>",
        );
    }

    #[test]
    fn f4_the_first_of_two_declarations_binds() {
        let t = "<!DOCTYPE behavior [<!ENTITY p \"0.25\"><!ENTITY p \"9\">]>\n<behavior name=\"C\" type=\"CPGBehavior\"><patterns>2: 1 &p; 0 0;</patterns><delta>&p;</delta></behavior>";
        let b = Behavior::from_str(t, "c.xml").unwrap();
        let BehaviorKind::Cpg(c) = &b.kind else {
            panic!()
        };
        assert_eq!(c.period_s.value, 0.25);
        assert_eq!(b.entities.len(), 1, "{:?}", b.entities);
        rt(t);
    }

    #[test]
    fn f5_a_character_reference_to_nul_is_refused() {
        let t = "<behavior description=\"a&#0;b\"><slot delta=\"1\"><move id=\"2\" angle=\"1\"/></slot></behavior>";
        let e = Behavior::from_str(t, "k.xml").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("k.xml:1:25: character reference `&#0;`"),
            "{e}"
        );
    }

    #[test]
    fn f6_a_non_ascii_character_in_an_entity_name_is_no_panic() {
        // Was: "byte index 47 is not a char boundary" (the DTD scanner cut U+FFFF in two).
        let t = "<!DOCTYPE behavior [<!ENTITY amp4 \"24\"><!ENTITY p\u{ffff}eriod \"0.25\">]><behavior name=\"x\" type=\"SlotBehavior\"><slot delta=\"1\"/></behavior>";
        match Behavior::from_str(t, "u.xml") {
            Ok(b) => rt(&b.to_xml()),
            Err(e) => assert!(e.to_string().starts_with("u.xml:1:"), "{e}"),
        }
        let t = "<!DOCTYPE behavior [<!ENTITY pé \"0.25\">]><behavior name=\"x\" type=\"SlotBehavior\"><slot delta=\"&pé;\"/></behavior>";
        rt(t);
    }
}
