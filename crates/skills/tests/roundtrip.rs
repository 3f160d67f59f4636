//! Read -> write -> read gives the same behaviour, number for number (bit for bit: the
//! Debug forms, which tell -0 from 0, are compared too), for every type and both dialects;
//! and random valid behaviours survive write -> read.

use proptest::prelude::*;
use skillopt_skills::entities::joint_entity_name;
use skillopt_skills::*;

fn same(a: &Behavior, b: &Behavior) {
    assert_eq!(a, b);
    assert_eq!(format!("{a:?}"), format!("{b:?}"));
}

fn rt(text: &str, name: &str) -> Behavior {
    let a = Behavior::from_str(text, name).unwrap();
    let xml = a.to_xml();
    let b = Behavior::from_str(&xml, name).unwrap_or_else(|e| panic!("{e}\n{xml}"));
    same(&a, &b);
    // Writing again gives the same text.
    assert_eq!(b.to_xml(), xml);
    a
}

#[test]
fn every_type_round_trips() {
    rt(
        r#"<!DOCTYPE behavior [<!ENTITY d ".2"> <!ENTITY a "-45">]>
<behavior name="S &amp; T" type="SlotBehavior">
  <slot name="0" delta="&d;"><move id="&lleg2;" angle="-&a;" kp="3.25" ki="0" kd="1e-3"/><move id="13" angle="&a;" phase_i="-1.0" phase_f="2"/></slot>
  <slot delta="-0.01867"/>
</behavior>"#,
        "S.xml",
    );
    rt(
        r#"<behavior name="E" type="ExpediteSlotBehavior"><slot delta="0.5"><move id="2" angle="0.1"/></slot></behavior>"#,
        "E.xml",
    );
    rt(
        r#"<behavior name="St" type="StepBehavior"><step wait="0.3" controller="fast" power="2" addPower="-0.5"><move id="6" angle="1" speed="90"/></step><step wait="1"/></behavior>"#,
        "St.xml",
    );
    rt(
        r#"<!DOCTYPE behavior [<!ENTITY amp4 "24"><!ENTITY period "0.25">]>
<behavior name="C" type="CPGBehavior"><patterns>&lleg1;: -&amp4; &period; 1.570796327 0; 14: 0 &period; 0 -90;</patterns><delta>&period;</delta></behavior>"#,
        "C.xml",
    );
    rt(
        r#"<behavior name="P" type="ParamBehavior">
  <behavior name="a" type="SlotBehavior" index_a="0.1" index_b="-0.05"><slot delta="0.1"><move id="6" angle="3"/></slot></behavior>
  <behavior name="b" type="CPGBehavior" index_a="0" index_b="0"><patterns>2: 1 2 3 4;</patterns><delta>2</delta></behavior>
</behavior>"#,
        "P.xml",
    );
    // 2023 dialect, with the sign-flipped ids and an apostrophe in the description.
    let b = rt(
        "<behavior description=\"Kick 'fast' &amp; far\" auto_head=\"0\">\n<slot delta=\"0.12000000000000001\"><move id=\"5\" angle=\"-12.5\"/><move id=\"18\" angle=\"7\"/><move id=\"4\" angle=\"3\"/></slot></behavior>",
        "r0/Kick.xml",
    );
    let xml = b.to_xml();
    assert!(
        xml.contains("description=\"Kick 'fast' &amp; far\""),
        "{xml}"
    );
    // The file's signs are written back (the behaviour holds the simulator's).
    assert!(xml.contains("<move id=\"5\" angle=\"-12.5\"/>"), "{xml}");
    assert!(!xml.contains("type="), "2023 files have no type: {xml}");
}

#[test]
fn param_entries_keep_their_entities_in_one_file_and_in_a_directory() {
    let dir = std::env::temp_dir().join(format!("skillopt-skills-pent-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("a.xml"),
        "<!DOCTYPE behavior [<!ENTITY k \"-120\">]><behavior name=\"A\" type=\"SlotBehavior\" index_a=\"0\" index_b=\"0\"><slot delta=\"0.1\"><move id=\"8\" angle=\"&k;\"/></slot></behavior>",
    )
    .unwrap();
    std::fs::write(
        dir.join("b.xml"),
        "<!DOCTYPE behavior [<!ENTITY k \"-90\">]><behavior name=\"B\" type=\"SlotBehavior\" index_a=\"1\" index_b=\"0\"><slot delta=\"0.1\"><move id=\"8\" angle=\"&k;\"/></slot></behavior>",
    )
    .unwrap();
    let table = Behavior::load(&dir).unwrap();
    // One file: the first entry's `k` is declared; the clashing second one is written as a number.
    let xml = table.to_xml();
    assert!(
        xml.contains("<!ENTITY k \"-120\">")
            && xml.contains("angle=\"&k;\"")
            && xml.contains("angle=\"-90\""),
        "{xml}"
    );
    let one = Behavior::from_str(&xml, "t.xml").unwrap();
    assert_eq!(wire::encode(&one), wire::encode(&table));
    // A directory: every entry exactly.
    let out = dir.join("out");
    table.write_dir(&out).unwrap();
    let back = Behavior::load(&out).unwrap();
    let (BehaviorKind::Param(a), BehaviorKind::Param(b)) = (&back.kind, &table.kind) else {
        panic!()
    };
    assert_eq!(a.entries, b.entries);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn entities_that_were_used_stay_entities() {
    let text = r#"<!DOCTYPE behavior [<!ENTITY amp4 "24"><!ENTITY period "0.25"><!ENTITY unused "x y">]>
<behavior name="C" type="CPGBehavior"><patterns>&lleg1;: -&amp4; &period; 1.570796327 0;&rleg1;: -&amp4; &period; 1.570796327 0;</patterns><delta>&period;</delta></behavior>"#;
    let b = Behavior::from_str(text, "C.xml").unwrap();
    let xml = b.to_xml();
    for s in [
        "<!ENTITY amp4 \"24\">",
        "<!ENTITY period \"0.25\">",
        "<!ENTITY unused \"x y\">",
        "&lleg1;: -&amp4; &period; 1.570796327 0;",
        "<delta>&period;</delta>",
    ] {
        assert!(xml.contains(s), "{s} missing from\n{xml}");
    }
    // The optimizer changes the common period everywhere: the declaration follows.
    let mut opt = b.clone();
    let BehaviorKind::Cpg(c) = &mut opt.kind else {
        panic!()
    };
    c.period_s.value = 0.488572;
    for p in &mut c.patterns {
        p.period_s.value = 0.488572;
    }
    // ... and one amplitude only: that use becomes a number, the other stays `-&amp4;`.
    c.patterns[1].amplitude_deg.value = -30.5;
    let xml = opt.to_xml();
    assert!(xml.contains("<!ENTITY period \"0.488572\">"), "{xml}");
    assert!(xml.contains("<!ENTITY amp4 \"24\">"), "{xml}");
    assert!(xml.contains("&lleg1;: -&amp4; &period;"), "{xml}");
    assert!(xml.contains("&rleg1;: -30.5 &period;"), "{xml}");
    let back = Behavior::from_str(&xml, "C.xml").unwrap();
    assert_eq!(
        wire::encode(&back),
        wire::encode(&opt),
        "same numbers after write -> read"
    );
}

// ---- property test ------------------------------------------------------------------------

const ENTITIES: usize = 3;

/// A number: a literal, or entity k (possibly negated) whose declared value is `ents[k]`.
fn value(ents: Vec<f64>) -> impl Strategy<Value = Value> {
    prop_oneof![
        3 => any::<f64>().prop_filter("finite", |v| v.is_finite()).prop_map(Value::lit),
        1 => (0..ENTITIES, any::<bool>()).prop_map(move |(k, neg)| {
            let v = ents[k];
            Value::from_entity(if neg { -v } else { v }, &format!("e{k}"), neg)
        }),
    ]
}

fn opt_value(ents: Vec<f64>) -> impl Strategy<Value = Option<Value>> {
    prop::option::of(value(ents))
}

fn joints() -> impl Strategy<Value = Vec<(usize, bool)>> {
    prop::collection::btree_set(0usize..24, 0..6)
        .prop_flat_map(|set| {
            let ids: Vec<usize> = set.into_iter().collect();
            let n = ids.len();
            (Just(ids), prop::collection::vec(any::<bool>(), n))
        })
        .prop_map(|(ids, ent)| ids.into_iter().zip(ent).collect())
        .prop_shuffle()
}

fn jent(id: usize, use_entity: bool) -> Option<String> {
    if use_entity {
        joint_entity_name(id)
    } else {
        None
    }
}

fn text() -> impl Strategy<Value = String> {
    "[A-Za-z0-9 _'&<>\"-]{0,12}"
}

fn slot_move(ents: Vec<f64>, (joint, e): (usize, bool)) -> impl Strategy<Value = SlotMove> {
    let o = || opt_value(ents.clone());
    (value(ents.clone()), o(), o(), o(), o(), o()).prop_map(
        move |(angle_deg, kp, ki, kd, pi, pf)| SlotMove {
            joint,
            joint_entity: jent(joint, e),
            angle_deg,
            kp,
            ki,
            kd,
            phase_i_rad: pi,
            phase_f_rad: pf,
        },
    )
}

fn slot(ents: Vec<f64>) -> impl Strategy<Value = Slot> {
    let e2 = ents.clone();
    (prop::option::of(text()), value(ents), joints()).prop_flat_map(move |(name, delta_s, js)| {
        let moves: Vec<_> = js.into_iter().map(|j| slot_move(e2.clone(), j)).collect();
        (Just(name), Just(delta_s), moves).prop_map(|(name, delta_s, moves)| Slot {
            name,
            delta_s,
            moves,
        })
    })
}

fn step(ents: Vec<f64>) -> impl Strategy<Value = Step> {
    let e2 = ents.clone();
    (
        value(ents.clone()),
        any::<bool>(),
        opt_value(ents.clone()),
        opt_value(ents),
        joints(),
    )
        .prop_flat_map(move |(wait_s, fast, power, add_power, js)| {
            let moves: Vec<_> = js
                .into_iter()
                .map(|(joint, e)| {
                    (value(e2.clone()), opt_value(e2.clone())).prop_map(
                        move |(angle_deg, speed_deg_s)| StepMove {
                            joint,
                            joint_entity: jent(joint, e),
                            angle_deg,
                            speed_deg_s,
                        },
                    )
                })
                .collect();
            let controller = if fast {
                StepController::Fast
            } else {
                StepController::Normal
            };
            (Just(wait_s), Just(power), Just(add_power), moves).prop_map(
                move |(wait_s, power, add_power, moves)| Step {
                    wait_s,
                    controller,
                    power,
                    add_power,
                    moves,
                },
            )
        })
}

fn cpg(ents: Vec<f64>) -> impl Strategy<Value = CpgBehavior> {
    let e2 = ents.clone();
    (value(ents), joints()).prop_flat_map(move |(period_s, js)| {
        let pats: Vec<_> = js
            .into_iter()
            .map(|(joint, e)| {
                let v = || value(e2.clone());
                (v(), v(), v(), v()).prop_map(move |(a, t, ph, off)| Pattern {
                    joint,
                    joint_entity: jent(joint, e),
                    amplitude_deg: a,
                    period_s: t,
                    phase_rad: ph,
                    offset_deg: off,
                })
            })
            .collect();
        (Just(period_s), pats).prop_map(|(period_s, patterns)| CpgBehavior { patterns, period_s })
    })
}

fn kind(ents: Vec<f64>) -> impl Strategy<Value = BehaviorKind> {
    let (a, b, c) = (ents.clone(), ents.clone(), ents);
    prop_oneof![
        (prop::collection::vec(slot(a), 0..4), any::<bool>()).prop_map(|(slots, expedite)| {
            BehaviorKind::Slot(SlotBehavior {
                slots,
                expedite,
                interpolation: Interpolation::Sine,
            })
        }),
        prop::collection::vec(step(b), 0..4)
            .prop_map(|steps| BehaviorKind::Step(StepBehavior { steps })),
        cpg(c).prop_map(BehaviorKind::Cpg),
    ]
}

fn index() -> impl Strategy<Value = Option<[f64; 2]>> {
    prop::option::of(
        (
            -1e3f64..1e3,
            any::<f64>().prop_filter("finite", |v| v.is_finite()),
        )
            .prop_map(|(a, b)| [a, b]),
    )
}

fn behavior_2010() -> impl Strategy<Value = Behavior> {
    prop::collection::vec(any::<f64>().prop_filter("finite", |v| v.is_finite()), ENTITIES).prop_flat_map(|ents| {
        let decls: Vec<EntityDecl> =
            ents.iter().enumerate().map(|(k, v)| EntityDecl { name: format!("e{k}"), text: format!("{v}") }).collect();
        let e2 = ents.clone();
        let entries = prop::collection::vec(
            (text(), kind(ents.clone()), (-1e3f64..1e3, -1e3f64..1e3)).prop_map(|(name, kind, (a, b))| Behavior {
                name,
                dialect: Dialect::Fcp2010,
                kind,
                entities: Vec::new(),
                description: None,
                auto_head: None,
                param_index: Some([a, b]),
            }),
            0..3,
        );
        let k = prop_oneof![4 => kind(e2), 1 => entries.prop_map(|entries| BehaviorKind::Param(ParamBehavior { entries }))];
        (text(), k, index()).prop_map(move |(name, kind, param_index)| Behavior {
            name,
            dialect: Dialect::Fcp2010,
            kind,
            entities: decls.clone(),
            description: None,
            auto_head: None,
            param_index,
        })
    })
}

fn behavior_2023() -> impl Strategy<Value = Behavior> {
    let mv = (
        joints(),
        prop::collection::vec(any::<f64>().prop_filter("finite", |v| v.is_finite()), 6),
    )
        .prop_map(|(js, vs)| {
            js.into_iter()
                .zip(vs)
                .map(|((joint, _), v)| SlotMove {
                    joint,
                    joint_entity: None,
                    angle_deg: Value::lit(v),
                    kp: None,
                    ki: None,
                    kd: None,
                    phase_i_rad: None,
                    phase_f_rad: None,
                })
                .collect::<Vec<_>>()
        });
    let slot =
        (any::<f64>().prop_filter("finite", |v| v.is_finite()), mv).prop_map(|(d, moves)| Slot {
            name: None,
            delta_s: Value::lit(d),
            moves,
        });
    (
        prop::collection::vec(slot, 1..5),
        prop::option::of(text()),
        prop::option::of(any::<bool>()),
    )
        .prop_map(|(slots, description, auto_head)| Behavior {
            name: "Rand".into(),
            dialect: Dialect::Fcp2023,
            kind: BehaviorKind::Slot(SlotBehavior {
                slots,
                expedite: false,
                interpolation: Interpolation::Linear,
            }),
            entities: Vec::new(),
            description,
            auto_head,
            param_index: None,
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn random_2010_behaviours_survive_write_read(b in behavior_2010()) {
        let xml = b.to_xml();
        let back = Behavior::from_str(&xml, "rand.xml").map_err(|e| TestCaseError::fail(format!("{e}\n{xml}")))?;
        prop_assert_eq!(&back, &b, "{}", xml);
        prop_assert_eq!(format!("{back:?}"), format!("{b:?}"));
    }

    #[test]
    fn random_2023_behaviours_survive_write_read(b in behavior_2023()) {
        let xml = b.to_xml();
        let back = Behavior::from_str(&xml, "r4/Rand.xml").map_err(|e| TestCaseError::fail(format!("{e}\n{xml}")))?;
        prop_assert_eq!(&back, &b, "{}", xml);
        prop_assert_eq!(format!("{back:?}"), format!("{b:?}"));
    }

    #[test]
    fn random_behaviours_survive_the_wire(b in behavior_2010()) {
        let w = wire::encode(&b);
        let back = wire::decode(&b, &w).map_err(|e| TestCaseError::fail(format!("{e}\n{w}")))?;
        prop_assert_eq!(format!("{back:?}"), format!("{b:?}"));
    }
}

/// The walk engine's file: every parameter written, in `WalkParam::ALL` order, entities kept;
/// a parameter the file leaves out is read as its default and then written.
#[test]
fn a_walk_engine_round_trips_and_fills_in_defaults() {
    let b = rt(
        r#"<!DOCTYPE behavior [<!ENTITY stride "0.125">]>
<behavior name="W" type="WalkEngineBehavior">
  <param name="lean_deg" value="-2.5" />
  <param name="stride_m" value="&stride;" />
</behavior>"#,
        "W.xml",
    );
    let BehaviorKind::Walk(w) = &b.kind else {
        panic!("{b:?}")
    };
    assert_eq!(w.get(WalkParam::StrideM), 0.125);
    assert_eq!(
        w.params[WalkParam::StrideM.index()]
            .entity
            .as_ref()
            .unwrap()
            .name,
        "stride"
    );
    assert_eq!(w.get(WalkParam::LeanDeg), -2.5);
    assert_eq!(w.get(WalkParam::PeriodS), WalkParam::PeriodS.info().default);
    let xml = b.to_xml();
    let names: Vec<&str> = xml
        .lines()
        .filter_map(|l| l.trim().strip_prefix("<param name=\""))
        .map(|l| &l[..l.find('"').unwrap()])
        .collect();
    let all: Vec<&str> = WalkParam::ALL.iter().map(|p| p.info().name).collect();
    assert_eq!(names, all, "{xml}");
    assert!(xml.contains("value=\"&stride;\""), "{xml}");
    // The wire string carries every parameter on one line and decodes bit for bit.
    let s = wire::encode(&b);
    assert_eq!(s.lines().count(), 1);
    assert_eq!(s.split(' ').count(), WalkParam::ALL.len());
    same(&wire::decode(&b, &s).unwrap(), &b);
    // A wire of the first release's parameters alone (an older run's journal) leaves the
    // later ones at the base's values; fewer than those, or more than all, is refused.
    let fields: Vec<&str> = s.split(' ').collect();
    let mut base = b.clone();
    let BehaviorKind::Walk(bw) = &mut base.kind else {
        unreachable!()
    };
    bw.params[WalkParam::SwingLinearRatio.index()].value = 0.75;
    let old = fields[..walk::FIRST_RELEASE_PARAMS].join(" ");
    let d = wire::decode(&base, &old).unwrap();
    let BehaviorKind::Walk(dw) = &d.kind else {
        unreachable!()
    };
    assert_eq!(dw.get(WalkParam::SwingLinearRatio), 0.75);
    assert_eq!(dw.get(WalkParam::StrideM), 0.125);
    let short = fields[..walk::FIRST_RELEASE_PARAMS - 1].join(" ");
    let e = wire::decode(&base, &short).unwrap_err().to_string();
    assert!(
        e.contains("expected 14 numbers") && e.contains("found 12"),
        "{e}"
    );
    let long = format!("{s} 1");
    assert!(wire::decode(&base, &long).is_err());
    // Its mirror is itself but for the name (both legs share every parameter).
    let m = b.mirror();
    assert_eq!(m.kind, b.kind);
}
