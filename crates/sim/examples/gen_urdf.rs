//! Writes `robots/nao/nao_type{0..4}.urdf` from the numbers of
//! `shared/reference/nao-model.md` (SimSpark 0.3.2 / rcssserver3d 0.7.3 Nao, `naorobottypes.rb`).
//!
//! Run: `cargo run -p skillopt-sim --example gen_urdf` (from the workspace root).
//!
//! Frames: every link frame has the orientation of SimSpark's torso frame (x right, y forward,
//! z up) at the zero pose and sits at its joint's anchor (the torso's at its centre), so each
//! joint origin is a pure translation and each `<axis>` is the hinge axis of the sheet. The
//! `<inertial>` origin is the body centre (every SimSpark body is one uniform primitive).

use std::fmt::Write as _;

#[derive(Clone, Copy)]
struct TypeParams {
    hip_x: f64,
    thigh_rel_hip2_z: f64,
    ankle_rel_shank_z: f64,
    elbow_rel_upperarm_y: f64,
    lj5_speed: f64,
    lj6_speed: f64,
    toe_length: Option<f64>,
}

/// nao-model.md 6.1.
const TYPES: [TypeParams; 5] = [
    TypeParams {
        hip_x: 0.055,
        thigh_rel_hip2_z: -0.04,
        ankle_rel_shank_z: -0.055,
        elbow_rel_upperarm_y: 0.07,
        lj5_speed: 6.1395,
        lj6_speed: 6.1395,
        toe_length: None,
    },
    TypeParams {
        hip_x: 0.055,
        thigh_rel_hip2_z: -0.05832,
        ankle_rel_shank_z: -0.07332,
        elbow_rel_upperarm_y: 0.10664,
        lj5_speed: 6.1395,
        lj6_speed: 6.1395,
        toe_length: None,
    },
    TypeParams {
        hip_x: 0.055,
        thigh_rel_hip2_z: -0.04,
        ankle_rel_shank_z: -0.055,
        elbow_rel_upperarm_y: 0.07,
        lj5_speed: 8.80667,
        lj6_speed: 3.47234,
        toe_length: None,
    },
    TypeParams {
        hip_x: 0.072954143,
        thigh_rel_hip2_z: -0.067868424,
        ankle_rel_shank_z: -0.082868424,
        elbow_rel_upperarm_y: 0.125736848,
        lj5_speed: 6.1395,
        lj6_speed: 6.1395,
        toe_length: None,
    },
    TypeParams {
        hip_x: 0.055,
        thigh_rel_hip2_z: -0.04,
        ankle_rel_shank_z: -0.055,
        elbow_rel_upperarm_y: 0.07,
        lj5_speed: 6.1395,
        lj6_speed: 6.1395,
        toe_length: Some(0.035517656),
    },
];

/// `$MaxAbsJointSpeed` = pi * 351.77 / 180.
const MAX_SPEED: f64 = std::f64::consts::PI * 351.77 / 180.0;
const MAX_TORQUE: f64 = 10.0;

#[derive(Clone, Copy)]
enum Shape {
    Box([f64; 3]),
    Sphere(f64),
    Capsule { radius: f64, length: f64 },
}

struct Body {
    name: String,
    centre: [f64; 3],
    mass: f64,
    shape: Shape,
    collider: bool,
}

struct Joint {
    name: String,
    parent: String,
    child: String,
    anchor: [f64; 3],
    axis: [f64; 3],
    min_deg: f64,
    max_deg: f64,
    speed: f64,
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Principal inertia of a uniform solid about its centre (ODE's dMassSet*Total).
fn inertia(shape: Shape, m: f64) -> [f64; 3] {
    match shape {
        Shape::Box([x, y, z]) => [
            m / 12.0 * (y * y + z * z),
            m / 12.0 * (x * x + z * z),
            m / 12.0 * (x * x + y * y),
        ],
        Shape::Sphere(r) => [0.4 * m * r * r; 3],
        Shape::Capsule {
            radius: r,
            length: l,
        } => {
            // ODE dMassSetCapsule (axis z): cylinder + two hemispheres, scaled to the mass.
            let v_cyl = std::f64::consts::PI * r * r * l;
            let v_sph = 4.0 / 3.0 * std::f64::consts::PI * r * r * r;
            let m1 = m * v_cyl / (v_cyl + v_sph);
            let m2 = m * v_sph / (v_cyl + v_sph);
            let ixx = m1 * (0.25 * r * r + l * l / 12.0)
                + m2 * (0.4 * r * r + 0.375 * r * l + 0.25 * l * l);
            let izz = (0.5 * m1 + 0.4 * m2) * r * r;
            [ixx, ixx, izz]
        }
    }
}

fn build(t: TypeParams) -> (Vec<Body>, Vec<Joint>) {
    let mut bodies = Vec::new();
    let mut joints = Vec::new();
    let mut body = |name: &str, centre, mass, shape, collider| {
        bodies.push(Body {
            name: name.to_string(),
            centre,
            mass,
            shape,
            collider,
        });
    };
    body(
        "torso",
        [0.0, 0.0, 0.0],
        1.2171,
        Shape::Box([0.10, 0.10, 0.18]),
        true,
    );
    body(
        "neck",
        [0.0, 0.0, 0.09],
        0.05,
        Shape::Capsule {
            radius: 0.015,
            length: 0.08,
        },
        true,
    );
    body("head", [0.0, 0.0, 0.155], 0.35, Shape::Sphere(0.065), true);
    let mut joint =
        |name: &str, parent: &str, child: &str, anchor, axis, min_deg, max_deg, speed| {
            joints.push(Joint {
                name: name.to_string(),
                parent: parent.to_string(),
                child: child.to_string(),
                anchor,
                axis,
                min_deg,
                max_deg,
                speed,
            });
        };
    joint(
        "hj1",
        "torso",
        "neck",
        [0.0, 0.0, 0.09],
        [0.0, 0.0, 1.0],
        -120.0,
        120.0,
        MAX_SPEED,
    );
    joint(
        "hj2",
        "neck",
        "head",
        [0.0, 0.0, 0.15],
        [1.0, 0.0, 0.0],
        -45.0,
        45.0,
        MAX_SPEED,
    );

    // Per side: s = "l"/"r", lr = -1 left, +1 right (SimSpark's LRFactor).
    for (s, lr) in [("l", -1.0f64), ("r", 1.0f64)] {
        let left = lr < 0.0;
        let pick = |l: (f64, f64), r: (f64, f64)| if left { l } else { r };
        let n = |base: &str| format!("{s}{base}");
        // Arm (naoarm.rsg).
        let shoulder = [0.098 * lr, 0.0, 0.075];
        let upperarm = add(shoulder, [0.01 * lr, 0.02, 0.0]);
        let elbow = add(upperarm, [-0.01 * lr, t.elbow_rel_upperarm_y, 0.009]);
        let lowerarm = add(elbow, [0.0, 0.05, 0.0]);
        bodies.push(Body {
            name: n("shoulder"),
            centre: shoulder,
            mass: 0.07,
            shape: Shape::Sphere(0.01),
            collider: false,
        });
        bodies.push(Body {
            name: n("upperarm"),
            centre: upperarm,
            mass: 0.15,
            shape: Shape::Box([0.07, 0.08, 0.06]),
            collider: true,
        });
        bodies.push(Body {
            name: n("elbow"),
            centre: elbow,
            mass: 0.035,
            shape: Shape::Sphere(0.01),
            collider: false,
        });
        bodies.push(Body {
            name: n("lowerarm"),
            centre: lowerarm,
            mass: 0.2,
            shape: Shape::Box([0.05, 0.11, 0.05]),
            collider: true,
        });
        let (a2min, a2max) = pick((-1.0, 95.0), (-95.0, 1.0));
        let (a4min, a4max) = pick((-90.0, 1.0), (-1.0, 90.0));
        joints.push(Joint {
            name: n("aj1"),
            parent: "torso".into(),
            child: n("shoulder"),
            anchor: shoulder,
            axis: [1.0, 0.0, 0.0],
            min_deg: -120.0,
            max_deg: 120.0,
            speed: MAX_SPEED,
        });
        joints.push(Joint {
            name: n("aj2"),
            parent: n("shoulder"),
            child: n("upperarm"),
            anchor: shoulder,
            axis: [0.0, 0.0, 1.0],
            min_deg: a2min,
            max_deg: a2max,
            speed: MAX_SPEED,
        });
        joints.push(Joint {
            name: n("aj3"),
            parent: n("upperarm"),
            child: n("elbow"),
            anchor: elbow,
            axis: [0.0, 1.0, 0.0],
            min_deg: -120.0,
            max_deg: 120.0,
            speed: MAX_SPEED,
        });
        joints.push(Joint {
            name: n("aj4"),
            parent: n("elbow"),
            child: n("lowerarm"),
            anchor: elbow,
            axis: [0.0, 0.0, 1.0],
            min_deg: a4min,
            max_deg: a4max,
            speed: MAX_SPEED,
        });

        // Leg (naoleg.rsg / naolegtoe.rsg).
        let hip1 = [t.hip_x * lr, -0.01, -0.115];
        let hip2 = hip1;
        let thigh = add(hip2, [0.0, 0.01, t.thigh_rel_hip2_z]);
        let shank = add(thigh, [0.0, 0.005, -0.125]);
        let ankle = add(shank, [0.0, -0.01, t.ankle_rel_shank_z]);
        let knee = add(shank, [0.0, -0.01, 0.045]);
        bodies.push(Body {
            name: n("hip1"),
            centre: hip1,
            mass: 0.09,
            shape: Shape::Sphere(0.01),
            collider: false,
        });
        bodies.push(Body {
            name: n("hip2"),
            centre: hip2,
            mass: 0.125,
            shape: Shape::Sphere(0.01),
            collider: false,
        });
        bodies.push(Body {
            name: n("thigh"),
            centre: thigh,
            mass: 0.275,
            shape: Shape::Box([0.07, 0.07, 0.14]),
            collider: true,
        });
        bodies.push(Body {
            name: n("shank"),
            centre: shank,
            mass: 0.225,
            shape: Shape::Box([0.08, 0.07, 0.11]),
            collider: true,
        });
        bodies.push(Body {
            name: n("ankle"),
            centre: ankle,
            mass: 0.125,
            shape: Shape::Sphere(0.01),
            collider: false,
        });
        // The sheet writes the hip axes with four digits; the committed URDFs carry them so.
        #[allow(clippy::approx_constant)]
        let lj1_axis = if left {
            [-0.7071, 0.0, -0.7071]
        } else {
            [-0.7071, 0.0, 0.7071]
        };
        let (l2min, l2max) = pick((-25.0, 45.0), (-45.0, 25.0));
        let (l6min, l6max) = pick((-45.0, 25.0), (-25.0, 45.0));
        joints.push(Joint {
            name: n("lj1"),
            parent: "torso".into(),
            child: n("hip1"),
            anchor: hip1,
            axis: lj1_axis,
            min_deg: -90.0,
            max_deg: 1.0,
            speed: MAX_SPEED,
        });
        joints.push(Joint {
            name: n("lj2"),
            parent: n("hip1"),
            child: n("hip2"),
            anchor: hip2,
            axis: [0.0, 1.0, 0.0],
            min_deg: l2min,
            max_deg: l2max,
            speed: MAX_SPEED,
        });
        joints.push(Joint {
            name: n("lj3"),
            parent: n("hip2"),
            child: n("thigh"),
            anchor: hip2,
            axis: [1.0, 0.0, 0.0],
            min_deg: -25.0,
            max_deg: 100.0,
            speed: MAX_SPEED,
        });
        joints.push(Joint {
            name: n("lj4"),
            parent: n("thigh"),
            child: n("shank"),
            anchor: knee,
            axis: [1.0, 0.0, 0.0],
            min_deg: -130.0,
            max_deg: 1.0,
            speed: MAX_SPEED,
        });
        joints.push(Joint {
            name: n("lj5"),
            parent: n("shank"),
            child: n("ankle"),
            anchor: ankle,
            axis: [1.0, 0.0, 0.0],
            min_deg: -45.0,
            max_deg: 75.0,
            speed: t.lj5_speed,
        });
        match t.toe_length {
            None => {
                let foot = add(ankle, [0.0, 0.03, -0.04]);
                bodies.push(Body {
                    name: n("foot"),
                    centre: foot,
                    mass: 0.2,
                    shape: Shape::Box([0.08, 0.16, 0.02]),
                    collider: true,
                });
                let lj6 = add(foot, [0.0, -0.03, 0.035]);
                joints.push(Joint {
                    name: n("lj6"),
                    parent: n("ankle"),
                    child: n("foot"),
                    anchor: lj6,
                    axis: [0.0, 1.0, 0.0],
                    min_deg: l6min,
                    max_deg: l6max,
                    speed: t.lj6_speed,
                });
            }
            Some(toe_len) => {
                // naolegtoe.rsg: the foot box shortens by the toe's length, its centre moves
                // back by half of it; the toe takes (ToeLength/0.16)/2 of the foot's mass.
                let foot_len = 0.16 - toe_len;
                let toe_mass = 0.2 * (toe_len / 0.16) * 0.5;
                let foot = add(ankle, [0.0, 0.03 - toe_len / 2.0, -0.04]);
                let toe = add(foot, [0.0, foot_len / 2.0 + toe_len / 2.0, -0.005]);
                bodies.push(Body {
                    name: n("foot"),
                    centre: foot,
                    mass: 0.2 - toe_mass,
                    shape: Shape::Box([0.08, foot_len, 0.02]),
                    collider: true,
                });
                bodies.push(Body {
                    name: n("toe"),
                    centre: toe,
                    mass: toe_mass,
                    shape: Shape::Box([0.08, toe_len, 0.01]),
                    collider: true,
                });
                let lj6 = add(foot, [0.0, -0.03, 0.035]);
                let lj7 = add(toe, [0.0, -toe_len / 2.0, -0.005]);
                joints.push(Joint {
                    name: n("lj6"),
                    parent: n("ankle"),
                    child: n("foot"),
                    anchor: lj6,
                    axis: [0.0, 1.0, 0.0],
                    min_deg: l6min,
                    max_deg: l6max,
                    speed: t.lj6_speed,
                });
                joints.push(Joint {
                    name: n("lj7"),
                    parent: n("foot"),
                    child: n("toe"),
                    anchor: lj7,
                    axis: [1.0, 0.0, 0.0],
                    min_deg: -1.0,
                    max_deg: 70.0,
                    speed: MAX_SPEED,
                });
            }
        }
    }
    (bodies, joints)
}

fn v3(v: [f64; 3]) -> String {
    // Rounded to 1e-9 m so that the files do not carry float noise; the sheet's numbers have
    // at most 9 decimals.
    let f = |x: f64| {
        let r = (x * 1e9).round() / 1e9;
        let r = if r == 0.0 { 0.0 } else { r };
        format!("{r}")
    };
    format!("{} {} {}", f(v[0]), f(v[1]), f(v[2]))
}

fn geometry_xml(shape: Shape, visual: bool) -> String {
    match shape {
        Shape::Box(s) => format!("<box size=\"{}\"/>", v3(s)),
        Shape::Sphere(r) => format!("<sphere radius=\"{r}\"/>"),
        // URDF has no capsule; urdf-rs reads `<capsule>` (length = cylinder part). Viewers get a
        // cylinder of the full length.
        Shape::Capsule { radius, length } if visual => {
            format!(
                "<cylinder radius=\"{radius}\" length=\"{}\"/>",
                length + 2.0 * radius
            )
        }
        Shape::Capsule { radius, length } => {
            format!("<capsule radius=\"{radius}\" length=\"{length}\"/>")
        }
    }
}

fn urdf(robot_type: usize) -> String {
    let (bodies, joints) = build(TYPES[robot_type]);
    // Link frame = the anchor of the joint that moves the link (torso: its centre).
    let frame_of = |name: &str| -> [f64; 3] {
        joints
            .iter()
            .find(|j| j.child == name)
            .map(|j| j.anchor)
            .unwrap_or([0.0; 3])
    };
    let mut out = String::new();
    writeln!(out, "<?xml version=\"1.0\"?>").unwrap();
    writeln!(
        out,
        "<!-- SimSpark (rcssserver3d 0.7.3) Nao, heterogeneous type {robot_type}. Generated by \
         the gen_urdf example of crates/sim from shared/reference/nao-model.md; do not edit.\n     \
         Frames: SimSpark torso frame (x right, y forward, z up); every link frame is aligned with it at the\n     \
         zero pose and sits at its joint's anchor. Joint names are SimSpark's perceptor names (hj1, llj3, ...).\n     \
         limit effort = max motor torque (N m, ODE FMax), velocity = SimSpark's clamp of the commanded speed (rad/s). -->"
    )
    .unwrap();
    writeln!(out, "<robot name=\"nao_type{robot_type}\">").unwrap();
    for b in &bodies {
        let off = sub(b.centre, frame_of(&b.name));
        let i = inertia(b.shape, b.mass);
        writeln!(out, "  <link name=\"{}\">", b.name).unwrap();
        writeln!(out, "    <inertial>").unwrap();
        writeln!(out, "      <origin xyz=\"{}\" rpy=\"0 0 0\"/>", v3(off)).unwrap();
        writeln!(
            out,
            "      <mass value=\"{}\"/>",
            (b.mass * 1e9).round() / 1e9
        )
        .unwrap();
        writeln!(
            out,
            "      <inertia ixx=\"{:.6e}\" ixy=\"0\" ixz=\"0\" iyy=\"{:.6e}\" iyz=\"0\" izz=\"{:.6e}\"/>",
            i[0], i[1], i[2]
        )
        .unwrap();
        writeln!(out, "    </inertial>").unwrap();
        writeln!(out, "    <visual>").unwrap();
        writeln!(out, "      <origin xyz=\"{}\" rpy=\"0 0 0\"/>", v3(off)).unwrap();
        writeln!(
            out,
            "      <geometry>{}</geometry>",
            geometry_xml(b.shape, true)
        )
        .unwrap();
        writeln!(out, "    </visual>").unwrap();
        if b.collider {
            writeln!(out, "    <collision>").unwrap();
            writeln!(out, "      <origin xyz=\"{}\" rpy=\"0 0 0\"/>", v3(off)).unwrap();
            writeln!(
                out,
                "      <geometry>{}</geometry>",
                geometry_xml(b.shape, false)
            )
            .unwrap();
            writeln!(out, "    </collision>").unwrap();
        }
        writeln!(out, "  </link>").unwrap();
    }
    for j in &joints {
        let origin = sub(j.anchor, frame_of(&j.parent));
        writeln!(out, "  <joint name=\"{}\" type=\"revolute\">", j.name).unwrap();
        writeln!(out, "    <parent link=\"{}\"/>", j.parent).unwrap();
        writeln!(out, "    <child link=\"{}\"/>", j.child).unwrap();
        writeln!(out, "    <origin xyz=\"{}\" rpy=\"0 0 0\"/>", v3(origin)).unwrap();
        writeln!(out, "    <axis xyz=\"{}\"/>", v3(j.axis)).unwrap();
        writeln!(
            out,
            "    <limit lower=\"{:.9}\" upper=\"{:.9}\" effort=\"{MAX_TORQUE}\" velocity=\"{}\"/>",
            j.min_deg.to_radians(),
            j.max_deg.to_radians(),
            (j.speed * 1e9).round() / 1e9
        )
        .unwrap();
        writeln!(out, "  </joint>").unwrap();
    }
    writeln!(out, "</robot>").unwrap();
    out
}

fn main() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../robots/nao");
    std::fs::create_dir_all(&dir).expect("create robots/nao");
    for t in 0..TYPES.len() {
        let path = dir.join(format!("nao_type{t}.urdf"));
        std::fs::write(&path, urdf(t)).expect("write urdf");
        println!("wrote {}", path.display());
    }
}
