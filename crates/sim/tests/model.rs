//! The robot data against the numbers of shared/reference/nao-model.md (typed here from the
//! sheet, independently of the generator).

use skillopt_sim::{Geometry, JOINT_NAMES_BY_ID, RobotModel, joint_id};

/// Sheet section 1 (type 0), kg.
const BODY_MASS_KG: [(&str, f64); 13] = [
    ("torso", 1.2171),
    ("neck", 0.05),
    ("head", 0.35),
    ("shoulder", 0.07),
    ("upperarm", 0.15),
    ("elbow", 0.035),
    ("lowerarm", 0.2),
    ("hip1", 0.09),
    ("hip2", 0.125),
    ("thigh", 0.275),
    ("shank", 0.225),
    ("ankle", 0.125),
    ("foot", 0.2),
];

/// Sheet section 2.1: (joint, left min, left max, right min, right max) in degrees.
const LIMITS_DEG: [(&str, f64, f64, f64, f64); 12] = [
    ("aj1", -120.0, 120.0, -120.0, 120.0),
    ("aj2", -1.0, 95.0, -95.0, 1.0),
    ("aj3", -120.0, 120.0, -120.0, 120.0),
    ("aj4", -90.0, 1.0, -1.0, 90.0),
    ("lj1", -90.0, 1.0, -90.0, 1.0),
    ("lj2", -25.0, 45.0, -45.0, 25.0),
    ("lj3", -25.0, 100.0, -25.0, 100.0),
    ("lj4", -130.0, 1.0, -130.0, 1.0),
    ("lj5", -45.0, 75.0, -45.0, 75.0),
    ("lj6", -45.0, 25.0, -25.0, 45.0),
    ("lj7", -1.0, 70.0, -1.0, 70.0),
    ("hj", 0.0, 0.0, 0.0, 0.0), // placeholder row, checked separately
];

fn model(t: u8) -> RobotModel {
    RobotModel::nao(t).unwrap()
}

fn mass_of(m: &RobotModel, name: &str) -> f64 {
    m.bodies()[m
        .body_index(name)
        .unwrap_or_else(|| panic!("no body {name}"))]
    .mass_kg
}

fn joint<'a>(m: &'a RobotModel, name: &str) -> &'a skillopt_sim::JointSpec {
    &m.joints()[joint_id(name).unwrap()]
}

#[test]
fn total_mass_is_4_6071_kg_for_every_type() {
    for t in 0..5 {
        let mass = model(t).total_mass_kg();
        assert!(
            (mass - 4.6071).abs() / 4.6071 < 0.005,
            "type {t}: {mass} kg"
        );
    }
}

#[test]
fn body_masses_match_the_sheet() {
    for t in 0..4 {
        let m = model(t);
        assert_eq!(m.bodies().len(), 23, "type {t}");
        for (name, kg) in BODY_MASS_KG {
            let names: Vec<String> = if ["torso", "neck", "head"].contains(&name) {
                vec![name.to_string()]
            } else {
                vec![format!("l{name}"), format!("r{name}")]
            };
            for n in names {
                assert!(
                    (mass_of(&m, &n) - kg).abs() < 1e-9,
                    "type {t} {n}: {}",
                    mass_of(&m, &n)
                );
            }
        }
    }
    // Type 4: the toe takes (ToeLength / 0.16) / 2 of the foot's 0.2 kg (sheet 6.3).
    let m = model(4);
    assert_eq!(m.bodies().len(), 25);
    for s in ["l", "r"] {
        assert!((mass_of(&m, &format!("{s}foot")) - 0.177801).abs() < 1e-6);
        assert!((mass_of(&m, &format!("{s}toe")) - 0.022199).abs() < 1e-6);
    }
}

#[test]
fn inertia_follows_the_uniform_solids_of_the_sheet() {
    let m = model(0);
    let i = |n: &str| m.bodies()[m.body_index(n).unwrap()].inertia_kg_m2;
    let close = |a: [f64; 3], b: [f64; 3]| {
        a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= 0.01 * y.abs() + 1e-9)
    };
    assert!(close(i("torso"), [4.300e-3, 4.300e-3, 2.029e-3]));
    assert!(close(i("neck"), [4.50e-5, 4.50e-5, 5.4e-6]));
    assert!(close(i("head"), [5.915e-4; 3]));
    assert!(close(i("rthigh"), [5.615e-4, 5.615e-4, 2.246e-4]));
    assert!(close(i("lfoot"), [4.333e-4, 1.133e-4, 5.333e-4]));
    assert!(close(i("rupperarm"), [1.250e-4, 1.063e-4, 1.413e-4]));
}

#[test]
fn joint_counts_names_and_ids() {
    for t in 0..4 {
        let m = model(t);
        assert_eq!(m.joints().len(), 22, "type {t}");
    }
    assert_eq!(model(4).joints().len(), 24);
    for (id, j) in model(4).joints().iter().enumerate() {
        assert_eq!(j.id, id);
        assert_eq!(j.name, JOINT_NAMES_BY_ID[id]);
    }
    // skill-formats.md: 2 llj1, 7 rlj3, 14 laj1, 21 raj4, 23 rlj7.
    assert_eq!(joint_id("llj1"), Some(2));
    assert_eq!(joint_id("rlj3"), Some(7));
    assert_eq!(joint_id("laj1"), Some(14));
    assert_eq!(joint_id("raj4"), Some(21));
    assert_eq!(joint_id("rlj7"), Some(23));
}

#[test]
fn joint_limits_torques_and_axes_match_the_sheet() {
    for t in 0..5 {
        let m = model(t);
        for (base, lmin, lmax, rmin, rmax) in LIMITS_DEG {
            if base == "hj" || (base == "lj7" && t != 4) {
                continue;
            }
            for (side, min, max) in [("l", lmin, lmax), ("r", rmin, rmax)] {
                let j = joint(&m, &format!("{side}{base}"));
                assert!(
                    (j.min_deg - min).abs() < 1e-6 && (j.max_deg - max).abs() < 1e-6,
                    "type {t} {}: {} .. {}",
                    j.name,
                    j.min_deg,
                    j.max_deg
                );
            }
        }
        let hj1 = joint(&m, "hj1");
        assert!((hj1.min_deg + 120.0).abs() < 1e-6 && (hj1.max_deg - 120.0).abs() < 1e-6);
        let hj2 = joint(&m, "hj2");
        assert!((hj2.min_deg + 45.0).abs() < 1e-6 && (hj2.max_deg - 45.0).abs() < 1e-6);
        for j in m.joints() {
            assert_eq!(j.max_torque_nm, 10.0, "{}", j.name);
        }
        let ax = |n: &str| joint(&m, n).axis;
        let near = |a: [f64; 3], b: [f64; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-3);
        let r = std::f64::consts::FRAC_1_SQRT_2;
        assert!(near(ax("rlj1"), [-r, 0.0, r]));
        assert!(near(ax("llj1"), [-r, 0.0, -r]));
        assert!(near(ax("hj1"), [0.0, 0.0, 1.0]));
        assert!(near(ax("laj3"), [0.0, 1.0, 0.0]));
        assert!(near(ax("rlj6"), [0.0, 1.0, 0.0]));
    }
}

#[test]
fn max_speeds_include_type_2_ankles() {
    let simspark = std::f64::consts::PI * 351.77 / 180.0; // 6.13954 rad/s
    for t in 0..5 {
        let m = model(t);
        for j in m.joints() {
            let expected = match (t, &j.name[1..]) {
                (2, "lj5") => 8.80667,
                (2, "lj6") => 3.47234,
                _ => simspark,
            };
            // lj5/lj6 are written as 6.1395 in naorobottypes.rb.
            assert!(
                (j.max_speed_rad_s - expected).abs() < 1e-4,
                "type {t} {}: {}",
                j.name,
                j.max_speed_rad_s
            );
        }
    }
}

#[test]
fn geometry_and_derived_heights_match_the_sheet() {
    let m = model(0);
    let b = |n: &str| &m.bodies()[m.body_index(n).unwrap()];
    assert_eq!(
        b("torso").geometry,
        Geometry::Box {
            size_m: [0.1, 0.1, 0.18]
        }
    );
    assert_eq!(b("head").geometry, Geometry::Sphere { radius_m: 0.065 });
    assert!(!b("lshoulder").collider && !b("rankle").collider && b("rfoot").collider);
    let p = b("rfoot").pos_m;
    assert!(
        (p[0] - 0.055).abs() < 1e-9 && (p[1] - 0.025).abs() < 1e-9 && (p[2] + 0.375).abs() < 1e-9
    );
    let lfoot = b("lfoot").pos_m;
    assert!(
        (lfoot[0] + 0.055).abs() < 1e-9,
        "left side is mirrored in x"
    );
    // lj6 sits 5 mm below lj5 (sheet 8.3); type 4 moves it 17.76 mm back.
    assert!((joint(&m, "rlj6").anchor_m[2] + 0.340).abs() < 1e-9);
    assert!((joint(&model(4), "rlj6").anchor_m[1] + 0.022759).abs() < 1e-6);
    assert!((joint(&model(4), "rlj7").anchor_m[1] - 0.069482).abs() < 1e-6);
    for (t, h) in [(0, 0.385), (1, 0.4216), (2, 0.385), (3, 0.4407), (4, 0.385)] {
        let got = model(t).standing_torso_height_m();
        assert!((got - h).abs() < 1e-3, "type {t}: {got}");
    }
    let hip = joint(&model(3), "rlj1").anchor_m;
    assert!(
        (hip[0] - 0.072954143).abs() < 1e-9,
        "type 3 has the wider hip"
    );
}

#[test]
fn bad_urdf_errors_name_the_file_line_and_expectation() {
    let e = RobotModel::from_urdf_str(
        "<robot name=\"x\">\n<link name=\"a\">\n</robot>",
        "bad.urdf",
    )
    .unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("bad.urdf:3:"), "{msg}");
    let text = include_str!("../../../robots/nao/nao_type0.urdf")
        .replace("name=\"hj1\"", "name=\"neck_yaw\"");
    let msg = RobotModel::from_urdf_str(&text, "renamed.urdf")
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("renamed.urdf")
            && msg.contains("neck_yaw")
            && msg.contains("expected a SimSpark joint name"),
        "{msg}"
    );
    assert!(
        RobotModel::nao(5)
            .unwrap_err()
            .to_string()
            .contains("types 0-4")
    );
}
