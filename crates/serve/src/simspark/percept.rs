//! The agent's percept, laid out as rcssserver3d 0.7.3 sends it (recorded in
//! `tests/data/real_session_t0.txt`): `time`, `GS`, `GYR`, `ACC`, then the hinge
//! perceptors in the order of the robot's scene graph (head, right arm, left arm, right
//! leg, left leg), the vision perceptor after `hj2`, each foot's `FRP` after its ankle pitch
//! (`rlj5`/`llj5`) and each toe's after `rlj6`/`llj6`; every number with 2 decimals.

use skillopt_sim::{JOINT_NAMES_BY_ID, Perception};
use std::fmt::Write;

/// One entry of the layout after `ACC`.
#[derive(Clone, Copy)]
enum Item {
    Hinge(usize),
    See,
    /// Perception foot (0 left, 1 right) or toe (2 left, 3 right).
    Frp(usize),
}

/// SimSpark's order (naohetero.rsg: head, arms right-left, legs right-left).
const LAYOUT: [Item; 29] = [
    Item::Hinge(0),
    Item::Hinge(1),
    Item::See,
    Item::Hinge(15),
    Item::Hinge(17),
    Item::Hinge(19),
    Item::Hinge(21),
    Item::Hinge(14),
    Item::Hinge(16),
    Item::Hinge(18),
    Item::Hinge(20),
    Item::Hinge(3),
    Item::Hinge(5),
    Item::Hinge(7),
    Item::Hinge(9),
    Item::Hinge(11),
    Item::Frp(1),
    Item::Hinge(13),
    Item::Frp(3),
    Item::Hinge(23),
    Item::Hinge(2),
    Item::Hinge(4),
    Item::Hinge(6),
    Item::Hinge(8),
    Item::Hinge(10),
    Item::Frp(0),
    Item::Hinge(12),
    Item::Frp(2),
    Item::Hinge(22),
];

const FRP_NAMES: [&str; 4] = ["lf", "rf", "lf1", "rf1"];

/// What the percept says beyond the robot's own sensors.
pub struct PerceptContext<'a> {
    pub time_s: f64,
    pub game_time_s: f64,
    pub play_mode: &'a str,
    pub score: (u32, u32),
    /// `(unum, "left"|"right")`: once, in the first percept after the agent's `init` took
    /// effect.
    pub announce: Option<(u8, &'a str)>,
    /// `(See (mypos x y z) (myorien deg))`: head centre and heading, when switched on and
    /// on this cycle (every 3rd).
    pub see: Option<([f64; 3], f64)>,
    /// The objects of `See` on this cycle ([`super::vision::push_objects`]: each followed by a
    /// space), when vision is on: `See` is sent then even with nothing in view.
    pub see_objects: Option<&'a str>,
    /// The field lines of `See` on this cycle ([`super::vision::push_lines`]), after
    /// `mypos`/`myorien` as the real server sends them.
    pub see_lines: Option<&'a str>,
}

/// Writes the percept of one robot into `out` (cleared first).
pub fn write_percept(out: &mut String, p: &Perception, ctx: &PerceptContext) {
    out.clear();
    let _ = write!(out, "(time (now {:.2}))(GS ", ctx.time_s);
    if let Some((unum, side)) = ctx.announce {
        let _ = write!(out, "(unum {unum}) (team {side}) ");
    }
    let _ = write!(
        out,
        "(sl {}) (sr {}) (t {:.2}) (pm {}))",
        ctx.score.0, ctx.score.1, ctx.game_time_s, ctx.play_mode
    );
    let g = p.gyro_deg_s;
    let _ = write!(
        out,
        "(GYR (n torso) (rt {:.2} {:.2} {:.2}))",
        g[0], g[1], g[2]
    );
    let a = p.accel_m_s2;
    let _ = write!(
        out,
        "(ACC (n torso) (a {:.2} {:.2} {:.2}))",
        a[0], a[1], a[2]
    );
    let n = p.joint_deg.len();
    for item in LAYOUT {
        match item {
            Item::Hinge(id) if id < n => {
                let _ = write!(
                    out,
                    "(HJ (n {}) (ax {:.2}))",
                    JOINT_NAMES_BY_ID[id], p.joint_deg[id]
                );
            }
            Item::Hinge(_) => {}
            Item::See => {
                if ctx.see.is_some() || ctx.see_objects.is_some() {
                    out.push_str("(See ");
                    if let Some(o) = ctx.see_objects {
                        out.push_str(o);
                    }
                    if let Some((pos, orien)) = ctx.see {
                        let _ = write!(
                            out,
                            "(mypos {:.2} {:.2} {:.2}) (myorien {:.2})",
                            pos[0], pos[1], pos[2], orien
                        );
                        out.push(' ');
                    }
                    if let Some(l) = ctx.see_lines {
                        out.push_str(l);
                    }
                    if out.ends_with(' ') {
                        out.pop();
                    }
                    out.push(')');
                }
            }
            Item::Frp(k) => {
                let f = if k < 2 {
                    p.foot_force[k]
                } else {
                    p.toe_force[k - 2]
                };
                if let Some(f) = f {
                    let (c, v) = (f.centre_m, f.force_n);
                    let _ = write!(
                        out,
                        "(FRP (n {}) (c {:.2} {:.2} {:.2}) (f {:.2} {:.2} {:.2}))",
                        FRP_NAMES[k], c[0], c[1], c[2], v[0], v[1], v[2]
                    );
                }
            }
        }
    }
}
