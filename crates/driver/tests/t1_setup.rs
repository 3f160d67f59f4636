//! A T1 run's set-up: the robot comes from the behaviour's dialect, reaches the workers in the
//! job, bounds the decision space by the T1's joint ranges, and leaves a Nao run's stored
//! set-up as it was.

use skillopt_driver::{BehaviorSource, RunSetup, default_codec};
use skillopt_trial::Robot;

const T1_XML: &str = r#"<behavior robot="T1" name="GetUpBack">
  <slot delta="0.3" kp="300" kd="5">
    <move joint="Left_Knee_Pitch" angle="130"/>
    <move joint="Right_Knee_Pitch" angle="130"/>
  </slot>
</behavior>"#;

const NAO_XML: &str = r#"<behavior name="GetUpBack" type="SlotBehavior">
  <slot delta="0.3"><move id="6" angle="30"/><move id="7" angle="30"/></slot>
</behavior>"#;

const CONFIG: &str = r#"
behavior = "x.xml"
type = "SlotBehavior"
objective = "get_up"
algorithm = "cmaes"
num_exp = 2
num_thread = 1
n_max = 2
min_change = -5.0
max_change = 5.0
min_change_delta = -0.05
max_change_delta = 0.05
seed = 3
slots = [0]
[slot.0]
joints = []
sym = [15, 21]
"#;

fn setup(xml: &str) -> RunSetup {
    RunSetup::new(
        CONFIG,
        "t1.toml",
        BehaviorSource::Text {
            name: "GetUpBack.xml".into(),
            xml: xml.into(),
        },
        None,
        None,
        None,
    )
    .expect("valid setup")
}

#[test]
fn a_t1_behaviour_makes_a_t1_run() {
    let s = setup(T1_XML);
    assert_eq!(s.robot, Robot::T1);
    let job = s.job();
    assert_eq!(job.extension["robot"], "t1");
    let config = s.config().unwrap();
    let base = skillopt_skills::Behavior::from_str(&s.behavior_xml, "b").unwrap();
    let codec = default_codec(&s, &config, &base).unwrap();
    let space = codec.search_space();
    // delta + one tied knee pair; the knee's range is [0, 2.34 rad].
    assert_eq!(codec.x0(), vec![0.3, 130.0]);
    assert!(
        (space.upper[1] - 2.34f64.to_degrees()).abs() < 1e-9,
        "{:?}",
        space.upper
    );
    assert_eq!(space.lower[1], 0.0);
    // Stored and read back, the robot stays.
    let json = serde_json::to_string(&s).unwrap();
    let back: RunSetup = serde_json::from_str(&json).unwrap();
    assert_eq!(back.robot, Robot::T1);
}

#[test]
fn a_nao_run_is_stored_as_before() {
    let s = setup(NAO_XML);
    assert_eq!(s.robot, Robot::Nao);
    assert!(s.job().extension.get("robot").is_none());
    let json = serde_json::to_string(&s).unwrap();
    assert!(!json.contains("\"robot\""), "{json}");
    let back: RunSetup = serde_json::from_str(&json).unwrap();
    assert_eq!(back, s);
}

#[test]
fn the_t1_configs_load_with_both_algorithms() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    for name in [
        "getupback",
        "getupfront",
        "getupback_shaped",
        "getupback_shaped_slip",
        "getupfront_shaped",
        "getupfront_shaped_r2",
    ] {
        let path = root.join(format!("configs/t1/{name}.toml"));
        let text = std::fs::read_to_string(&path).unwrap();
        for algorithm in [None, Some("hc")] {
            let s = RunSetup::new(
                &text,
                &path.display().to_string(),
                BehaviorSource::FromConfig,
                None,
                algorithm,
                None,
            )
            .unwrap_or_else(|e| panic!("{name} {algorithm:?}: {e}"));
            assert_eq!(s.robot, Robot::T1, "{name}");
            let config = s.config().unwrap();
            let base = skillopt_skills::Behavior::from_str(&s.behavior_xml, "b").unwrap();
            let codec = default_codec(&s, &config, &base).unwrap();
            assert!(
                codec.search_space().lower.len() > 10,
                "{name}: {}",
                codec.describe()
            );
        }
    }
}
