//! The monitor's scene graph, as SimSpark's sparkmonitor writes it: a full state
//! `(<game state>)(RSG 0 1)(<nodes>)` lists every node with its contents, a delta
//! `((time t))(RDS 0 1)(<nodes>)` lists the same nodes in the same pre-order with a
//! transform's `(SLT m0 .. m15)` (column-major, world = local for bodies) only where an
//! element changed by more than 0.005 since it was last sent to that monitor.
//!
//! A robot is a container Transform holding one Transform per body; the torso's and the
//! head's meshes sit under a rotation Transform (mesh -> rotation -> body), so the readers
//! that find "the Transform three `nd` levels above `models/naobody<T>.obj`" (skillopt's
//! client, ../shared/simspark/agent.py) find the torso here as on the real server.

use crate::gfmt::push_g;

/// SimSpark's play modes, by the number the monitor sends (`(play_mode N)`).
pub const PLAY_MODES: [&str; 21] = [
    "BeforeKickOff",
    "KickOff_Left",
    "KickOff_Right",
    "PlayOn",
    "KickIn_Left",
    "KickIn_Right",
    "corner_kick_left",
    "corner_kick_right",
    "goal_kick_left",
    "goal_kick_right",
    "offside_left",
    "offside_right",
    "GameOver",
    "Goal_Left",
    "Goal_Right",
    "free_kick_left",
    "free_kick_right",
    "direct_free_kick_left",
    "direct_free_kick_right",
    "pass_left",
    "pass_right",
];

/// A delta resends a transform once an element moved this much (sparkmonitor.cpp).
pub const DELTA_EPS: f64 = 0.005;

const IDENTITY: [f64; 16] = [
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
];

/// The mesh rotation SimSpark puts between a Nao body and its mesh (printed by the real
/// server as `-1 3.82137e-15 8.74228e-08 -0 8.74228e-08 4.37114e-08 1 0 0 1 -4.37114e-08 0 0 0 0 1`).
const MESH_ROT: [f64; 16] = [
    -1.0,
    3.82137e-15,
    8.74228e-08,
    -0.0,
    8.74228e-08,
    4.37114e-08,
    1.0,
    0.0,
    0.0,
    1.0,
    -4.37114e-08,
    0.0,
    0.0,
    0.0,
    0.0,
    1.0,
];

fn translation(x: f64, y: f64, z: f64) -> [f64; 16] {
    let mut m = IDENTITY;
    m[12] = x;
    m[13] = y;
    m[14] = z;
    m
}

enum Kind {
    /// A Transform that never moves.
    Fixed([f64; 16]),
    /// A Transform whose matrix is `values[slot]`.
    Moving(usize),
    /// A leaf node: its type (`Light`, `StaticMesh`, `SMN`) and, in full states, its contents.
    Leaf(&'static str, String),
}

struct Node {
    kind: Kind,
    children: Vec<Node>,
}

fn trf(m: [f64; 16], children: Vec<Node>) -> Node {
    Node {
        kind: Kind::Fixed(m),
        children,
    }
}

fn moving(slot: usize, children: Vec<Node>) -> Node {
    Node {
        kind: Kind::Moving(slot),
        children,
    }
}

fn leaf(kind: &'static str, contents: String) -> Node {
    Node {
        kind: Kind::Leaf(kind, contents),
        children: Vec::new(),
    }
}

/// One robot in the scene.
pub struct SceneRobot<'a> {
    pub robot_type: u8,
    pub unum: u8,
    pub left: bool,
    /// Body names in the order their transforms are given.
    pub bodies: &'a [&'a str],
}

/// The node tree of one scene (rebuilt when robots come or go) and the number of moving
/// transforms: slot 0 is the ball, then each robot's bodies in order.
pub struct Scene {
    nodes: Vec<Node>,
    pub slots: usize,
}

fn body_node(slot: usize, name: &str, r: &SceneRobot) -> Node {
    let t = r.robot_type;
    let side = if r.left { "matLeft" } else { "matRight" };
    let mesh = |file: String, scale: f64| {
        leaf(
            "StaticMesh",
            format!(
                "(setVisible 1) (load models/{file}) (sSc {scale} {scale} {scale})(resetMaterials {side} naowhite)"
            ),
        )
    };
    let sphere = || {
        leaf(
            "SMN",
            "(setVisible 1) (load StdUnitSphere) (sSc 0.01 0.01 0.01) (sMat matYellow)".into(),
        )
    };
    let child = match name {
        "torso" => trf(
            MESH_ROT,
            vec![leaf(
                "StaticMesh",
                format!(
                    "(setVisible 1) (load models/naobody{t}.obj) (sSc 0.1 0.1 0.1)(resetMaterials matNum{} {side} naowhite)",
                    r.unum
                ),
            )],
        ),
        "head" => trf(
            MESH_ROT,
            vec![leaf(
                "StaticMesh",
                format!(
                    "(setVisible 1) (load models/naohead.obj) (sSc 0.1 0.1 0.1)(resetMaterials {side} naoblack naogrey naowhite)"
                ),
            )],
        ),
        "neck" => leaf(
            "SMN",
            "(setVisible 1) (load StdCapsule 0.015 0.08) (sSc 1 1 1) (sMat matDarkGrey)".into(),
        ),
        "lupperarm" | "rupperarm" => mesh(format!("{name}{t}.obj"), 0.07),
        "lshank" | "rshank" => mesh(format!("{name}{t}.obj"), 0.08),
        "llowerarm" | "rlowerarm" => mesh(format!("{name}.obj"), 0.05),
        "lthigh" | "rthigh" => mesh(format!("{name}.obj"), 0.07),
        "lfoot" | "rfoot" => mesh(format!("{name}.obj"), 0.08),
        _ => sphere(),
    };
    moving(slot, vec![child])
}

impl Scene {
    pub fn new(robots: &[SceneRobot]) -> Scene {
        let light = |x: f64, y: f64, ambient: &str| {
            trf(
                translation(x, y, 10.0),
                vec![leaf(
                    "Light",
                    format!(
                        "(setDiffuse 1 1 1 1) (setAmbient {ambient}) (setSpecular 0.1 0.1 0.1 1)"
                    ),
                )],
            )
        };
        // The field's transform as the real server prints it (a rotation into SimSpark's
        // y-up mesh frame).
        let field_rot = [
            -1.0,
            -8.74228e-08,
            -3.82137e-15,
            0.0,
            0.0,
            -4.37114e-08,
            1.0,
            0.0,
            -8.74228e-08,
            1.0,
            4.37114e-08,
            -0.0,
            0.0,
            0.0,
            0.0,
            1.0,
        ];
        let goal = |x: f64, file: &str| {
            trf(
                translation(x, 0.0, 0.4),
                vec![leaf(
                    "StaticMesh",
                    format!(
                        "(setVisible 1) (setTransparent) (load models/{file}) (sSc 2.18 0.88 0.68)(resetMaterials naogoalnet yellow)"
                    ),
                )],
            )
        };
        let mut nodes = vec![
            light(-10.0, 10.0, "0.8 0.8 0.8 1"),
            light(10.0, -10.0, "0 0 0 1"),
            trf(
                field_rot,
                vec![leaf(
                    "StaticMesh",
                    "(setVisible 1) (load models/naosoccerfield.obj) (sSc 2.5 1 2.5)(resetMaterials None_rcs-naofield.png)".into(),
                )],
            ),
            goal(-15.3, "leftsoccergoal.obj"),
            goal(15.3, "rightsoccergoal.obj"),
            moving(
                0,
                vec![leaf(
                    "StaticMesh",
                    "(setVisible 1) (load models/soccerball.obj) (sSc 0.042 0.042 0.042)(resetMaterials soccerball_rcs-soccerball.png)".into(),
                )],
            ),
        ];
        let mut slot = 1;
        for r in robots {
            let bodies = r
                .bodies
                .iter()
                .map(|name| {
                    slot += 1;
                    body_node(slot - 1, name, r)
                })
                .collect();
            nodes.push(trf(IDENTITY, bodies));
        }
        Scene { nodes, slots: slot }
    }

    /// Appends the scene list `(...)` of a full state; `sent` becomes `values`.
    pub fn write_full(&self, out: &mut String, values: &[[f64; 16]], sent: &mut Vec<[f64; 16]>) {
        sent.clear();
        sent.extend_from_slice(values);
        out.push('(');
        for n in &self.nodes {
            write_full_node(out, n, values);
        }
        out.push(')');
    }

    /// Appends the scene list of a delta against what this monitor was sent last.
    pub fn write_delta(&self, out: &mut String, values: &[[f64; 16]], sent: &mut [[f64; 16]]) {
        out.push('(');
        for n in &self.nodes {
            write_delta_node(out, n, values, sent);
        }
        out.push(')');
    }
}

fn push_slt(out: &mut String, m: &[f64; 16]) {
    out.push_str("(SLT");
    for v in m {
        out.push(' ');
        push_g(out, *v);
    }
    out.push(')');
}

fn write_full_node(out: &mut String, n: &Node, values: &[[f64; 16]]) {
    match &n.kind {
        Kind::Fixed(m) => {
            out.push_str("(nd TRF ");
            push_slt(out, m);
        }
        Kind::Moving(slot) => {
            out.push_str("(nd TRF ");
            push_slt(out, &values[*slot]);
        }
        Kind::Leaf(kind, contents) => {
            out.push_str("(nd ");
            out.push_str(kind);
            out.push(' ');
            out.push_str(contents);
        }
    }
    for c in &n.children {
        write_full_node(out, c, values);
    }
    out.push(')');
}

fn write_delta_node(out: &mut String, n: &Node, values: &[[f64; 16]], sent: &mut [[f64; 16]]) {
    match &n.kind {
        Kind::Fixed(_) => out.push_str("(nd"),
        Kind::Moving(slot) => {
            out.push_str("(nd");
            let (now, last) = (&values[*slot], &mut sent[*slot]);
            if now
                .iter()
                .zip(last.iter())
                .any(|(a, b)| (a - b).abs() > DELTA_EPS)
            {
                out.push(' ');
                push_slt(out, now);
                *last = *now;
            }
        }
        Kind::Leaf(kind, _) => {
            out.push_str("(nd ");
            out.push_str(kind);
        }
    }
    for c in &n.children {
        write_delta_node(out, c, values, sent);
    }
    out.push(')');
}

/// Column-major 4x4 of a pose (quaternion x, y, z, w).
pub fn matrix(pos: [f64; 3], q: [f64; 4]) -> [f64; 16] {
    let [x, y, z, w] = q;
    [
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y + w * z),
        2.0 * (x * z - w * y),
        0.0,
        2.0 * (x * y - w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z + w * x),
        0.0,
        2.0 * (x * z + w * y),
        2.0 * (y * z - w * x),
        1.0 - 2.0 * (x * x + y * y),
        0.0,
        pos[0],
        pos[1],
        pos[2],
        1.0,
    ]
}

/// The game-state list that opens a full state.
pub fn write_full_header(
    out: &mut String,
    game_time_s: f64,
    teams: [&str; 2],
    score: (u32, u32),
    play_mode: usize,
) {
    out.push_str(
        "((FieldLength 30)(FieldWidth 20)(FieldHeight 40)(GoalWidth 2.1)(GoalDepth 0.6)(GoalHeight 0.8)\
         (BorderSize 0)(FreeKickDistance 2)(WaitBeforeKickOff 30)(AgentRadius 0.4)(BallRadius 0.042)\
         (BallMass 0.026)(RuleGoalPauseTime 3)(RuleKickInPauseTime 1)(RuleHalfTime 1e+06)\
         (PassModeMinOppBallDist 1)(PassModeDuration 4)(play_modes",
    );
    for m in PLAY_MODES {
        out.push(' ');
        out.push_str(m);
    }
    out.push_str(")(time ");
    push_g(out, game_time_s);
    out.push(')');
    for (name, t) in ["team_left", "team_right"].iter().zip(teams) {
        if !t.is_empty() {
            out.push_str(&format!("({name} {t})"));
        }
    }
    out.push_str(&format!(
        "(half 1)(score_left {})(score_right {})(play_mode {play_mode}))(RSG 0 1)",
        score.0, score.1
    ));
}

/// The game-state list that opens a delta (the play mode only when it changed).
pub fn write_delta_header(out: &mut String, game_time_s: f64, play_mode: Option<usize>) {
    out.push_str("((time ");
    push_g(out, game_time_s);
    out.push(')');
    if let Some(pm) = play_mode {
        out.push_str(&format!("(play_mode {pm})"));
    }
    out.push_str(")(RDS 0 1)");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_matrix_columns_are_the_body_axes() {
        // Rz(-90 deg): SimSpark's torso facing world +x (body x = right = world -y).
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let m = matrix([-5.0, 0.0, 0.38], [0.0, 0.0, -h, h]);
        let near = |a: f64, b: f64| (a - b).abs() < 1e-12;
        assert!(
            near(m[0], 0.0) && near(m[1], -1.0),
            "body x -> world -y: {m:?}"
        );
        assert!(
            near(m[4], 1.0) && near(m[5], 0.0),
            "body y -> world +x: {m:?}"
        );
        assert!(near(m[10], 1.0));
        assert_eq!(&m[12..15], &[-5.0, 0.0, 0.38]);
    }
}
