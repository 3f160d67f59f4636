//! The robot model: bodies and hinges of SimSpark's Nao, read from the URDF files in
//! `robots/nao/` (embedded at compile time).
//!
//! All positions, anchors and axes are in SimSpark's **torso frame at the zero pose**
//! (x = robot's right, y = forward, z = up), relative to the torso centre.

use std::collections::HashMap;

/// The URDF of each heterogeneous type, embedded so the binary needs no data files.
const NAO_URDF: [&str; 5] = [
    include_str!("../../../robots/nao/nao_type0.urdf"),
    include_str!("../../../robots/nao/nao_type1.urdf"),
    include_str!("../../../robots/nao/nao_type2.urdf"),
    include_str!("../../../robots/nao/nao_type3.urdf"),
    include_str!("../../../robots/nao/nao_type4.urdf"),
];

/// SimSpark joint (perceptor) name for each skill id 0..23 (skill-formats.md / ARCHITECTURE.md).
pub const JOINT_NAMES_BY_ID: [&str; 24] = [
    "hj1", "hj2", "llj1", "rlj1", "llj2", "rlj2", "llj3", "rlj3", "llj4", "rlj4", "llj5", "rlj5",
    "llj6", "rlj6", "laj1", "raj1", "laj2", "raj2", "laj3", "raj3", "laj4", "raj4", "llj7", "rlj7",
];

/// Skill id of a SimSpark joint name (`hj1` -> 0, `rlj7` -> 23).
pub fn joint_id(name: &str) -> Option<usize> {
    JOINT_NAMES_BY_ID.iter().position(|n| *n == name)
}

#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    #[error("unknown robot type {0}: SimSpark's Nao has types 0-4")]
    UnknownRobotType(u8),
    #[error("{source_name}: URDF could not be read: {message}")]
    Parse {
        source_name: String,
        message: String,
    },
    #[error("{source_name}: {message}")]
    Invalid {
        source_name: String,
        message: String,
    },
}

/// Collision/visual primitive of a body (full sizes in metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Geometry {
    Box {
        size_m: [f64; 3],
    },
    Sphere {
        radius_m: f64,
    },
    /// Along the body's z axis; `length_m` is the cylinder part (ODE's convention).
    Capsule {
        radius_m: f64,
        length_m: f64,
    },
}

/// One rigid body (link).
#[derive(Debug, Clone, PartialEq)]
pub struct BodySpec {
    pub name: String,
    pub mass_kg: f64,
    /// Principal moments about the centre, torso-frame axes (kg m^2).
    pub inertia_kg_m2: [f64; 3],
    pub geometry: Geometry,
    /// Whether the body takes part in contacts (SimSpark's shoulders, elbows, hips and ankles
    /// carry mass only).
    pub collider: bool,
    /// Centre (= centre of mass) at the zero pose, torso frame, metres.
    pub pos_m: [f64; 3],
    /// Index of the parent body in `bodies()`, `None` for the torso.
    pub parent: Option<usize>,
}

/// One hinge.
#[derive(Debug, Clone, PartialEq)]
pub struct JointSpec {
    /// SimSpark perceptor name: hj1, llj3, raj2, ...
    pub name: String,
    /// Skill id 0-21 (22/23 = toes).
    pub id: usize,
    pub parent_body: usize,
    pub child_body: usize,
    /// Anchor at the zero pose, torso frame (m).
    pub anchor_m: [f64; 3],
    /// Unit axis, torso frame at the zero pose. Positive angle = child turns counter-clockwise
    /// about it relative to the parent (ODE's convention).
    pub axis: [f64; 3],
    pub min_deg: f64,
    pub max_deg: f64,
    pub max_speed_rad_s: f64,
    pub max_torque_nm: f64,
}

/// The Nao of one heterogeneous type.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotModel {
    robot_type: u8,
    bodies: Vec<BodySpec>,
    /// Sorted by skill id; ids are contiguous from 0.
    joints: Vec<JointSpec>,
}

/// Well-formedness check first, because urdf-rs's errors carry no position: a malformed file
/// is reported with its line and column.
fn check_xml(text: &str, source_name: &str) -> Result<(), ModelError> {
    let mut reader = quick_xml::Reader::from_str(text);
    reader.config_mut().check_end_names = true;
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Eof) => return Ok(()),
            Ok(_) => {}
            Err(e) => {
                let pos = (reader.error_position() as usize).min(text.len());
                let before = &text[..pos];
                let line = before.matches('\n').count() + 1;
                let column = pos - before.rfind('\n').map(|i| i + 1).unwrap_or(0) + 1;
                return Err(ModelError::Parse {
                    source_name: format!("{source_name}:{line}:{column}"),
                    message: format!("expected well-formed XML: {e}"),
                });
            }
        }
    }
}

impl RobotModel {
    /// The embedded SimSpark Nao of `robot_type` (0-4).
    pub fn nao(robot_type: u8) -> Result<RobotModel, ModelError> {
        let text = NAO_URDF
            .get(robot_type as usize)
            .ok_or(ModelError::UnknownRobotType(robot_type))?;
        let mut m = Self::from_urdf_str(text, &format!("robots/nao/nao_type{robot_type}.urdf"))?;
        m.robot_type = robot_type;
        Ok(m)
    }

    /// Reads a URDF whose joint names are SimSpark's (`hj1`, `llj1`, ...), all link frames
    /// aligned with the torso frame (rpy 0) and all joints revolute. `source_name` names the
    /// file in error messages.
    pub fn from_urdf_str(text: &str, source_name: &str) -> Result<RobotModel, ModelError> {
        check_xml(text, source_name)?;
        let robot = urdf_rs::read_from_string(text).map_err(|e| ModelError::Parse {
            source_name: source_name.to_string(),
            message: e.to_string(),
        })?;
        let invalid = |message: String| ModelError::Invalid {
            source_name: source_name.to_string(),
            message,
        };
        let link_index: HashMap<&str, usize> = robot
            .links
            .iter()
            .enumerate()
            .map(|(i, l)| (l.name.as_str(), i))
            .collect();
        let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
        for (ji, j) in robot.joints.iter().enumerate() {
            if !matches!(j.joint_type, urdf_rs::JointType::Revolute) {
                return Err(invalid(format!(
                    "joint `{}`: expected type revolute",
                    j.name
                )));
            }
            if j.origin.rpy.0 != [0.0; 3] {
                return Err(invalid(format!(
                    "joint `{}`: expected rpy=\"0 0 0\" (link frames aligned with the torso frame)",
                    j.name
                )));
            }
            let c = *link_index.get(j.child.link.as_str()).ok_or_else(|| {
                invalid(format!(
                    "joint `{}`: unknown child link `{}`",
                    j.name, j.child.link
                ))
            })?;
            if !link_index.contains_key(j.parent.link.as_str()) {
                return Err(invalid(format!(
                    "joint `{}`: unknown parent link `{}`",
                    j.name, j.parent.link
                )));
            }
            if parent_joint[c].replace(ji).is_some() {
                return Err(invalid(format!(
                    "link `{}` has two parent joints",
                    j.child.link
                )));
            }
        }
        let roots: Vec<usize> = (0..robot.links.len())
            .filter(|&i| parent_joint[i].is_none())
            .collect();
        if roots.len() != 1 {
            return Err(invalid(format!(
                "expected exactly one root link, found {}",
                roots.len()
            )));
        }
        // Link frame positions in the torso frame: walk up to the root (the tree is small).
        let frame_pos = |mut li: usize| -> Result<[f64; 3], ModelError> {
            let mut p = [0.0; 3];
            let mut guard = 0;
            while let Some(ji) = parent_joint[li] {
                let o = robot.joints[ji].origin.xyz.0;
                p = [p[0] + o[0], p[1] + o[1], p[2] + o[2]];
                li = link_index[robot.joints[ji].parent.link.as_str()];
                guard += 1;
                if guard > robot.links.len() {
                    return Err(invalid("the joints form a loop".to_string()));
                }
            }
            Ok(p)
        };
        let mut bodies = Vec::with_capacity(robot.links.len());
        for (li, l) in robot.links.iter().enumerate() {
            let f = frame_pos(li)?;
            let o = l.inertial.origin.xyz.0;
            if l.inertial.origin.rpy.0 != [0.0; 3] {
                return Err(invalid(format!(
                    "link `{}`: expected inertial rpy=\"0 0 0\"",
                    l.name
                )));
            }
            let i = &l.inertial.inertia;
            if i.ixy != 0.0 || i.ixz != 0.0 || i.iyz != 0.0 {
                return Err(invalid(format!(
                    "link `{}`: expected a diagonal inertia",
                    l.name
                )));
            }
            let (geom_src, collider) = match (l.collision.first(), l.visual.first()) {
                (Some(c), _) => (&c.geometry, true),
                (None, Some(v)) => (&v.geometry, false),
                (None, None) => {
                    return Err(invalid(format!("link `{}`: no geometry", l.name)));
                }
            };
            let geometry = match geom_src {
                urdf_rs::Geometry::Box { size } => Geometry::Box { size_m: size.0 },
                urdf_rs::Geometry::Sphere { radius } => Geometry::Sphere { radius_m: *radius },
                urdf_rs::Geometry::Capsule { radius, length } => Geometry::Capsule {
                    radius_m: *radius,
                    length_m: *length,
                },
                other => {
                    return Err(invalid(format!(
                        "link `{}`: expected box, sphere or capsule geometry, found {other:?}",
                        l.name
                    )));
                }
            };
            let parent =
                parent_joint[li].map(|ji| link_index[robot.joints[ji].parent.link.as_str()]);
            bodies.push(BodySpec {
                name: l.name.clone(),
                mass_kg: l.inertial.mass.value,
                inertia_kg_m2: [i.ixx, i.iyy, i.izz],
                geometry,
                collider,
                pos_m: [f[0] + o[0], f[1] + o[1], f[2] + o[2]],
                parent,
            });
        }
        let mut joints = Vec::with_capacity(robot.joints.len());
        for j in &robot.joints {
            let id = joint_id(&j.name).ok_or_else(|| {
                invalid(format!(
                    "joint `{}`: expected a SimSpark joint name (hj1, llj1 .. rlj7)",
                    j.name
                ))
            })?;
            let child_body = link_index[j.child.link.as_str()];
            let a = j.axis.xyz.0;
            let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
            if n.is_nan() || n <= 0.0 {
                return Err(invalid(format!("joint `{}`: zero axis", j.name)));
            }
            joints.push(JointSpec {
                name: j.name.clone(),
                id,
                parent_body: link_index[j.parent.link.as_str()],
                child_body,
                anchor_m: frame_pos(child_body)?,
                axis: [a[0] / n, a[1] / n, a[2] / n],
                min_deg: j.limit.lower.to_degrees(),
                max_deg: j.limit.upper.to_degrees(),
                max_speed_rad_s: j.limit.velocity,
                max_torque_nm: j.limit.effort,
            });
        }
        joints.sort_by_key(|j| j.id);
        for (k, j) in joints.iter().enumerate() {
            if j.id != k {
                return Err(invalid(format!(
                    "joint ids must run 0..{} without gaps; `{}` is missing",
                    joints.len(),
                    JOINT_NAMES_BY_ID[k]
                )));
            }
        }
        Ok(RobotModel {
            robot_type: 0,
            bodies,
            joints,
        })
    }

    pub fn robot_type(&self) -> u8 {
        self.robot_type
    }
    /// Hinges, indexed by skill id.
    pub fn joints(&self) -> &[JointSpec] {
        &self.joints
    }
    pub fn bodies(&self) -> &[BodySpec] {
        &self.bodies
    }
    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }
    pub fn total_mass_kg(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass_kg).sum()
    }
    /// Height of the torso centre above the ground when standing in the zero pose: the depth of
    /// the lowest collider point below the torso centre.
    pub fn standing_torso_height_m(&self) -> f64 {
        self.bodies
            .iter()
            .filter(|b| b.collider)
            .map(|b| {
                let half = match b.geometry {
                    Geometry::Box { size_m } => size_m[2] / 2.0,
                    Geometry::Sphere { radius_m } => radius_m,
                    Geometry::Capsule { radius_m, length_m } => radius_m + length_m / 2.0,
                };
                half - b.pos_m[2]
            })
            .fold(f64::MIN, f64::max)
    }
    /// `(min_deg, max_deg, max_speed_rad_s)` per skill id, for the caller to turn into the
    /// player's joint limits.
    pub fn joint_limits(&self) -> Vec<(f64, f64, f64)> {
        self.joints
            .iter()
            .map(|j| (j.min_deg, j.max_deg, j.max_speed_rad_s))
            .collect()
    }
}
