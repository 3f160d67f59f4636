//! The monitor port: the scene-graph stream (ground truth: a body's exact pose) and the
//! trainer commands (move an agent, set the play mode, kill an agent, ask for a full state).
//!
//! Each monitor message is `(<game state predicates>)(RSG 0 1)(<scene>)` for a full state
//! or `(...)(RDS 0 1)(<scene>)` for a delta. The scene lists the same Transform / mesh /
//! light nodes `(nd ...)` in the same pre-order in both (base nodes are left out of both),
//! so a body found in a full state by its mesh is found in a delta by its pre-order index.
//! A delta carries a transform's `(SLT m0 .. m15)` only when an element changed by more
//! than 0.005 since it was last sent; `(reqfullstate)` makes the next message a full one.
//! SimSpark's source: spark/plugin/sparkmonitor/sparkmonitor.cpp.

use crate::sexp::{self, Limits, Sexp, SexpError};

/// A body's world pose from its Transform node (column-major 4x4, local = world for an
/// agent's bodies: their parent is a space, not a transform).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyPose {
    pub pos_m: [f64; 3],
    /// Rotation as a unit quaternion (w, x, y, z), world from body.
    pub quat_wxyz: [f64; 4],
    /// World z of the body's z axis (1 upright, 0 lying, -1 upside down).
    pub up_z: f64,
    /// The message carried this transform (a full state, or a delta that resent it): exact
    /// to the 6 digits the server prints. False: the last one sent, up to 0.005 stale per
    /// matrix element.
    pub exact: bool,
}

impl BodyPose {
    pub fn from_column_major(m: &[f64; 16], exact: bool) -> BodyPose {
        let r = |row: usize, col: usize| m[col * 4 + row];
        let (m00, m11, m22) = (r(0, 0), r(1, 1), r(2, 2));
        let tr = m00 + m11 + m22;
        // Shepperd's method: divide by the largest of the four candidates (stable).
        let q = if tr > 0.0 {
            let s = (tr + 1.0).sqrt() * 2.0;
            [
                0.25 * s,
                (r(2, 1) - r(1, 2)) / s,
                (r(0, 2) - r(2, 0)) / s,
                (r(1, 0) - r(0, 1)) / s,
            ]
        } else if m00 > m11 && m00 > m22 {
            let s = (1.0 + m00 - m11 - m22).sqrt() * 2.0;
            [
                (r(2, 1) - r(1, 2)) / s,
                0.25 * s,
                (r(0, 1) + r(1, 0)) / s,
                (r(0, 2) + r(2, 0)) / s,
            ]
        } else if m11 > m22 {
            let s = (1.0 + m11 - m00 - m22).sqrt() * 2.0;
            [
                (r(0, 2) - r(2, 0)) / s,
                (r(0, 1) + r(1, 0)) / s,
                0.25 * s,
                (r(1, 2) + r(2, 1)) / s,
            ]
        } else {
            let s = (1.0 + m22 - m00 - m11).sqrt() * 2.0;
            [
                (r(1, 0) - r(0, 1)) / s,
                (r(0, 2) + r(2, 0)) / s,
                (r(1, 2) + r(2, 1)) / s,
                0.25 * s,
            ]
        };
        let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
        let sign = if q[0] < 0.0 { -1.0 } else { 1.0 };
        BodyPose {
            pos_m: [m[12], m[13], m[14]],
            quat_wxyz: q.map(|v| sign * v / n),
            up_z: m[10],
            exact,
        }
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MonitorError {
    #[error("monitor message: {0}")]
    Syntax(#[from] SexpError),
    #[error("monitor message has neither `(RSG ..)` nor `(RDS ..)` followed by a scene list")]
    NoScene,
    #[error("monitor: transform of node {index} has {got} values, expected 16")]
    BadTransform { index: usize, got: usize },
}

/// Which bodies to follow, by the mesh their Transform carries, and how many nodes above
/// the mesh that Transform is (a Nao body: mesh -> its rotation Transform -> the body's;
/// the ball: mesh -> the ball's Transform).
pub const TORSO_MESH: &str = "models/naobody";
pub const HEAD_MESH: &str = "models/naohead";
pub const BALL_MESH: &str = "models/soccerball";
/// The feet (`naoleg.rsg`, `naolegtoe.rsg`: the mesh is a direct child of the foot's
/// Transform, whose origin is the foot box's centre).
pub const LEFT_FOOT_MESH: &str = "models/lfoot";
pub const RIGHT_FOOT_MESH: &str = "models/rfoot";
const TRACKED: usize = 5;
const BODIES: [(&str, usize); TRACKED] = [
    (TORSO_MESH, 3),
    (HEAD_MESH, 3),
    (BALL_MESH, 2),
    (LEFT_FOOT_MESH, 2),
    (RIGHT_FOOT_MESH, 2),
];

/// Follows the torso, head and feet of the first Nao in the scene, and the ball.
#[derive(Debug, Clone, Default)]
pub struct SceneTracker {
    /// Pre-order `nd` index of each body's Transform (found in the last full state).
    nodes: [Option<usize>; TRACKED],
    poses: [Option<BodyPose>; TRACKED],
    /// Messages handled, full ones among them.
    pub messages: u64,
    pub full_messages: u64,
}

/// What one monitor message said.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneUpdate {
    pub full: bool,
    pub torso: Option<BodyPose>,
    pub head: Option<BodyPose>,
    pub ball: Option<BodyPose>,
    /// Left and right foot box (centre and orientation; the monitor prints 6 significant
    /// digits, so about 0.01 mm near the field's centre, 1 mm at |x| > 10 m).
    pub feet: [Option<BodyPose>; 2],
}

struct Walk<'s, 'a> {
    index: usize,
    /// `nd` indices of the open nodes.
    path: Vec<usize>,
    want: [Option<usize>; TRACKED],
    slt: [Option<&'s [Sexp<'a>]>; TRACKED],
}

fn walk<'s, 'a>(node: &'s Sexp<'a>, w: &mut Walk<'s, 'a>, found: &mut [Option<usize>]) {
    let Some(items) = node.list() else { return };
    let is_nd = items.first().and_then(Sexp::atom) == Some("nd");
    if is_nd {
        let k = w.index;
        w.index += 1;
        w.path.push(k);
        for (slot, want) in w.want.iter().enumerate() {
            if *want == Some(k) {
                w.slt[slot] = items
                    .iter()
                    .find(|s| s.head() == Some("SLT"))
                    .and_then(Sexp::list);
            }
        }
    }
    for it in items {
        if it.head() == Some("load")
            && let Some(mesh) = it.list().and_then(|l| l.get(1)?.atom())
        {
            for (at, (prefix, up)) in found.iter_mut().zip(BODIES) {
                if at.is_none() && mesh.starts_with(prefix) && w.path.len() >= up {
                    *at = Some(w.path[w.path.len() - up]);
                }
            }
        } else if it.list().is_some() {
            walk(it, w, found);
        }
    }
    if is_nd {
        w.path.pop();
    }
}

impl SceneTracker {
    pub fn new() -> SceneTracker {
        SceneTracker::default()
    }

    pub fn torso(&self) -> Option<BodyPose> {
        self.poses[0]
    }

    pub fn head(&self) -> Option<BodyPose> {
        self.poses[1]
    }

    pub fn ball(&self) -> Option<BodyPose> {
        self.poses[2]
    }

    /// Reads one monitor message; returns the tracked poses after it.
    pub fn handle(&mut self, text: &str) -> Result<SceneUpdate, MonitorError> {
        let items = sexp::parse(text, Limits::MONITOR)?;
        let at = items
            .iter()
            .position(|s| matches!(s.head(), Some("RSG") | Some("RDS")))
            .ok_or(MonitorError::NoScene)?;
        let full = items[at].head() == Some("RSG");
        let scene = items
            .get(at + 1)
            .filter(|s| s.list().is_some())
            .ok_or(MonitorError::NoScene)?;
        if full {
            // First pass: where the bodies are (a new robot changes the indices).
            let mut found = [None; TRACKED];
            let mut w = Walk {
                index: 0,
                path: Vec::with_capacity(32),
                want: [None; TRACKED],
                slt: [None; TRACKED],
            };
            walk(scene, &mut w, &mut found);
            self.nodes = found;
            for (p, n) in self.poses.iter_mut().zip(found) {
                if n.is_none() {
                    *p = None;
                }
            }
        }
        let mut w = Walk {
            index: 0,
            path: Vec::with_capacity(32),
            want: self.nodes,
            slt: [None; TRACKED],
        };
        walk(scene, &mut w, &mut []);
        for (slot, target) in self.poses.iter_mut().enumerate() {
            match (w.want[slot], w.slt[slot]) {
                (Some(idx), Some(slt)) => {
                    let vals: Vec<f64> = slt[1..]
                        .iter()
                        .filter_map(|s| s.atom().and_then(sexp::parse_f64))
                        .collect();
                    let m: [f64; 16] =
                        vals.as_slice()
                            .try_into()
                            .map_err(|_| MonitorError::BadTransform {
                                index: idx,
                                got: vals.len(),
                            })?;
                    // Full or delta, a transform that is sent is the current one.
                    *target = Some(BodyPose::from_column_major(&m, true));
                }
                // Not resent: changed by at most 0.005 per element since it was.
                _ => {
                    if let Some(p) = target.as_mut() {
                        p.exact = false;
                    }
                }
            }
        }
        self.messages += 1;
        self.full_messages += full as u64;
        Ok(SceneUpdate {
            full,
            torso: self.poses[0],
            head: self.poses[1],
            ball: self.poses[2],
            feet: [self.poses[3], self.poses[4]],
        })
    }
}

/// Trainer commands (sent on the monitor connection). Team names are `Left` / `Right`.
pub mod trainer {
    /// The next monitor message is a full state (exact transforms).
    pub const REQ_FULL_STATE: &str = "(reqfullstate)";

    pub fn play_mode(mode: &str) -> String {
        format!("(playMode {mode})")
    }

    /// Moves an agent's bodies rigidly so its torso is at (x, y, z), heading `yaw_deg`.
    pub fn agent_move(team: &str, unum: u8, pos_m: [f64; 3], yaw_deg: f64) -> String {
        format!(
            "(agent (unum {unum})(team {team})(move {} {} {} {yaw_deg}))",
            pos_m[0], pos_m[1], pos_m[2]
        )
    }

    /// Moves an agent's bodies so its torso is at (x, y, z), keeping its orientation.
    pub fn agent_pos(team: &str, unum: u8, pos_m: [f64; 3]) -> String {
        format!(
            "(agent (unum {unum})(team {team})(pos {} {} {}))",
            pos_m[0], pos_m[1], pos_m[2]
        )
    }

    /// Puts the ball at (x, y, z), at rest.
    pub fn ball_pos(pos_m: [f64; 3]) -> String {
        format!(
            "(ball (pos {} {} {})(vel 0 0 0))",
            pos_m[0], pos_m[1], pos_m[2]
        )
    }

    /// Removes an agent from the simulation.
    pub fn kill(team: &str, unum: u8) -> String {
        format!("(kill (unum {unum})(team {team}))")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m_rot_x(deg: f64, t: [f64; 3]) -> [f64; 16] {
        let (s, c) = deg.to_radians().sin_cos();
        // column-major: columns are the images of x, y, z, then the translation
        [
            1.0, 0.0, 0.0, 0.0, 0.0, c, s, 0.0, 0.0, -s, c, 0.0, t[0], t[1], t[2], 1.0,
        ]
    }

    #[test]
    fn quaternion_and_up_axis_from_a_column_major_matrix() {
        let p = BodyPose::from_column_major(&m_rot_x(90.0, [1.0, 2.0, 0.1]), true);
        assert_eq!(p.pos_m, [1.0, 2.0, 0.1]);
        assert!(p.up_z.abs() < 1e-12, "lying: {}", p.up_z);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        for (a, b) in p.quat_wxyz.iter().zip([h, h, 0.0, 0.0]) {
            assert!((a - b).abs() < 1e-12, "{:?}", p.quat_wxyz);
        }
        // upside down: the w-small branch
        let p = BodyPose::from_column_major(&m_rot_x(180.0, [0.0; 3]), true);
        assert!((p.up_z + 1.0).abs() < 1e-12);
        assert!(
            (p.quat_wxyz[1].abs() - 1.0).abs() < 1e-12,
            "{:?}",
            p.quat_wxyz
        );
    }

    fn slt(m: &[f64; 16]) -> String {
        let v: Vec<String> = m.iter().map(|x| format!("{x}")).collect();
        format!("(SLT {})", v.join(" "))
    }

    /// A scene shaped like SimSpark's: a light, the field, then one Nao's torso (its mesh
    /// under a rotation transform) and head.
    fn full_scene(torso: &[f64; 16], head: &[f64; 16]) -> String {
        let id = m_rot_x(0.0, [0.0; 3]);
        format!(
            "((FieldLength 9)(play_modes BeforeKickOff))(RSG 0 1)((nd Light (setDiffuse 1 1 1 1))\
             (nd TRF {} (nd StaticMesh (load models/naosoccerfield.obj)))\
             (nd TRF {} (nd TRF {} (nd SMN (setVisible 1) (load models/naobody0.obj) (sSc 0.1 0.1 0.1))))\
             (nd TRF {} (nd TRF {} (nd SMN (load models/naohead.obj)))))",
            slt(&id),
            slt(torso),
            slt(&id),
            slt(head),
            slt(&id)
        )
    }

    #[test]
    fn full_state_finds_torso_and_head_then_deltas_update_them_by_index() {
        let t0 = m_rot_x(0.0, [-5.0, 0.0, 0.385]);
        let h0 = m_rot_x(0.0, [-5.0, 0.0, 0.5]);
        let mut tr = SceneTracker::new();
        let u = tr.handle(&full_scene(&t0, &h0)).unwrap();
        assert!(u.full);
        assert_eq!(u.torso.unwrap().pos_m, [-5.0, 0.0, 0.385]);
        assert_eq!(u.head.unwrap().pos_m, [-5.0, 0.0, 0.5]);
        // Delta: same node order, SLT only on the torso (node 2: light 0, field 1).
        let t1 = m_rot_x(30.0, [-5.0, 0.0, 0.30]);
        let delta = format!(
            "((time 0))(RDS 0 1)((nd)(nd (nd))(nd {} (nd (nd)))(nd (nd (nd))))",
            slt(&t1)
        );
        let u = tr.handle(&delta).unwrap();
        assert!(!u.full);
        let t = u.torso.unwrap();
        assert_eq!(t.pos_m, [-5.0, 0.0, 0.30]);
        assert!((t.up_z - 30f64.to_radians().cos()).abs() < 1e-12);
        assert_eq!(
            u.head.unwrap().pos_m,
            [-5.0, 0.0, 0.5],
            "unchanged head kept"
        );
        assert_eq!((tr.messages, tr.full_messages), (2, 1));
    }

    /// The feet as SimSpark's scene has them (naoleg.rsg): the ankle's red sphere in its own
    /// Transform, then the foot's Transform holding the foot mesh directly. The sphere's
    /// Transform is not taken for the foot's.
    #[test]
    fn feet_are_the_transforms_holding_the_foot_meshes() {
        let t0 = m_rot_x(0.0, [-5.0, 0.0, 0.385]);
        let ankle = m_rot_x(0.0, [-5.03, 0.055, 0.0415]);
        let lf = m_rot_x(10.0, [-5.0, 0.055, 0.01]);
        let rf = m_rot_x(-10.0, [-5.0, -0.055, 0.012]);
        let scene = format!(
            "(RSG 0 1)((nd TRF {} (nd TRF {} (nd SMN (load models/naobody1.obj))))\
             (nd TRF {} (nd SMN (load StdUnitSphere) (sSc 0.01 0.01 0.01)))\
             (nd TRF {} (nd StaticMesh (setVisible 1) (load models/lfoot.obj) (sSc 0.08 0.08 0.08)))\
             (nd TRF {} (nd StaticMesh (load models/rfoot.obj))))",
            slt(&t0),
            slt(&m_rot_x(0.0, [0.0; 3])),
            slt(&ankle),
            slt(&lf),
            slt(&rf)
        );
        let mut tr = SceneTracker::new();
        let u = tr.handle(&scene).unwrap();
        let [l, r] = u.feet.map(Option::unwrap);
        assert_eq!(l.pos_m, [-5.0, 0.055, 0.01]);
        assert_eq!(r.pos_m, [-5.0, -0.055, 0.012]);
        assert!((l.up_z - 10f64.to_radians().cos()).abs() < 1e-12);
        assert!((l.quat_wxyz[1] - 5f64.to_radians().sin()).abs() < 1e-12);
        assert!((r.quat_wxyz[1] + 5f64.to_radians().sin()).abs() < 1e-12);
        assert_eq!(u.torso.unwrap().pos_m, [-5.0, 0.0, 0.385]);
    }

    #[test]
    fn garbage_is_an_error() {
        let mut tr = SceneTracker::new();
        assert!(matches!(tr.handle("(hello)"), Err(MonitorError::NoScene)));
        assert!(matches!(
            tr.handle("(RSG 0 1)((nd"),
            Err(MonitorError::Syntax(_))
        ));
        let bad = "(RSG 0 1)((nd TRF (SLT 1 2 3) (nd TRF (nd SMN (load models/naobody0.obj)))))";
        assert_eq!(
            tr.handle(bad).unwrap_err(),
            MonitorError::BadTransform { index: 0, got: 3 }
        );
    }

    #[test]
    fn trainer_command_syntax() {
        assert_eq!(
            trainer::agent_move("Left", 1, [-5.0, 0.0, 0.4], 0.0),
            "(agent (unum 1)(team Left)(move -5 0 0.4 0))"
        );
        assert_eq!(trainer::kill("Left", 2), "(kill (unum 2)(team Left))");
        assert_eq!(trainer::play_mode("PlayOn"), "(playMode PlayOn)");
    }
}
