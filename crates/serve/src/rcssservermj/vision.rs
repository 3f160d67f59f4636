//! RCSSServerMJ's `See` (rcsssmj 0.2.1's ideal camera, every 2nd perception): the field's
//! markers, the ball and every player's head and feet markers, each as `(name (pol distance
//! azimuth elevation))` relative to the robot's `camera` site, the angles in degrees, all three
//! truncated to 2 decimals (distance from the untruncated point), visible when both angles are
//! within +-60 deg. No noise (the real server applies none: "TODO: Apply sensor noise").
//!
//! Positions are the compiled model's (printed by `mujoco` from rcsssmj's soccer world on its
//! default 'ssim' rules: the FIFA 7 vs 7 field, 55 x 36 m, goals 3.66 m wide and 1.83 m high)
//! and the T1's `robot.xml` sites (`camera` at (0.05, 0, 0.12) and `head-vismarker` at (0.01,
//! 0, 0.11) in `H2`; `lfoot`/`rfoot` at the foot links' origins).

use super::wire::{push_py_float, trunc};
use std::fmt::Write;

/// The field's markers in the order the server lists them (its `-vismarker` sites).
pub const WORLD_MARKERS: [(&str, [f64; 3]); 30] = [
    ("l_luf", [-27.5, 18.0, 0.0]),
    ("l_llf", [-27.5, -18.0, 0.0]),
    ("l_ruf", [27.5, 18.0, 0.0]),
    ("l_rlf", [27.5, -18.0, 0.0]),
    ("t_cuf", [0.0, 18.0, 0.0]),
    ("t_clf", [0.0, -18.0, 0.0]),
    ("x_cuc", [0.0, 5.5, 0.0]),
    ("x_clc", [0.0, -5.5, 0.0]),
    ("p_lpm", [-20.18, 0.0, 0.0]),
    ("p_rpm", [20.18, 0.0, 0.0]),
    ("g_lup", [-27.5, 1.83, 1.83]),
    ("g_llp", [-27.5, -1.83, 1.83]),
    ("g_rup", [27.5, 1.83, 1.83]),
    ("g_rlp", [27.5, -1.83, 1.83]),
    ("l_luga", [-23.5, 7.3, 0.0]),
    ("l_llga", [-23.5, -7.3, 0.0]),
    ("l_ruga", [23.5, 7.3, 0.0]),
    ("l_rlga", [23.5, -7.3, 0.0]),
    ("t_luga", [-27.5, 7.3, 0.0]),
    ("t_llga", [-27.5, -7.3, 0.0]),
    ("t_ruga", [27.5, 7.3, 0.0]),
    ("t_rlga", [27.5, -7.3, 0.0]),
    ("l_lupa", [-18.5, 16.5, 0.0]),
    ("l_llpa", [-18.5, -16.5, 0.0]),
    ("l_rupa", [18.5, 16.5, 0.0]),
    ("l_rlpa", [18.5, -16.5, 0.0]),
    ("t_lupa", [-27.5, 16.5, 0.0]),
    ("t_llpa", [-27.5, -16.5, 0.0]),
    ("t_rupa", [27.5, 16.5, 0.0]),
    ("t_rlpa", [27.5, -16.5, 0.0]),
];

/// The camera site in the head's `H2` frame, m.
pub const CAMERA_IN_H2: [f64; 3] = [0.05, 0.0, 0.12];
/// The head marker in `H2`, m.
pub const HEAD_MARKER_IN_H2: [f64; 3] = [0.01, 0.0, 0.11];
/// Half the field of view, horizontal and vertical, deg.
pub const HALF_FOV_DEG: f64 = 60.0;

/// A camera: its world position and orientation (camera frame -> world, w x y z; x is the
/// viewing direction, y left, z up).
#[derive(Debug, Clone, Copy)]
pub struct Camera {
    pub pos_m: [f64; 3],
    pub quat_wxyz: [f64; 4],
}

/// One player's markers for others to see: team, number, head, left foot, right foot (world).
#[derive(Debug, Clone)]
pub struct PlayerMarkers<'a> {
    pub team: &'a str,
    pub unum: u32,
    pub head_m: [f64; 3],
    pub lfoot_m: [f64; 3],
    pub rfoot_m: [f64; 3],
}

/// Rotates `v` by the unit quaternion `q` (w x y z).
pub fn qrot(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let [w, x, y, z] = q;
    let t = [
        2.0 * (y * v[2] - z * v[1]),
        2.0 * (z * v[0] - x * v[2]),
        2.0 * (x * v[1] - y * v[0]),
    ];
    [
        v[0] + w * t[0] + (y * t[2] - z * t[1]),
        v[1] + w * t[1] + (z * t[0] - x * t[2]),
        v[2] + w * t[2] + (x * t[1] - y * t[0]),
    ]
}

/// A point of a body frame (origin, orientation) in the world.
pub fn point_in(frame: ([f64; 3], [f64; 4]), local: [f64; 3]) -> [f64; 3] {
    let r = qrot(frame.1, local);
    [frame.0[0] + r[0], frame.0[1] + r[1], frame.0[2] + r[2]]
}

/// The truncated polar coordinates of `p` from `cam`, if in view: (distance, azimuth,
/// elevation).
pub fn polar(cam: &Camera, p: [f64; 3]) -> Option<[f64; 3]> {
    let [w, x, y, z] = cam.quat_wxyz;
    let d = [
        p[0] - cam.pos_m[0],
        p[1] - cam.pos_m[1],
        p[2] - cam.pos_m[2],
    ];
    let l = qrot([w, -x, -y, -z], d);
    let dist = (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]).sqrt();
    let az = trunc(l[1].atan2(l[0]).to_degrees(), 2);
    let el = trunc((l[2] / dist).asin().to_degrees(), 2);
    // NaN (a point at the camera) fails both comparisons: not seen.
    let seen = (-HALF_FOV_DEG..=HALF_FOV_DEG).contains(&az)
        && (-HALF_FOV_DEG..=HALF_FOV_DEG).contains(&el);
    seen.then_some([trunc(dist, 2), az, el])
}

fn push_pol(out: &mut String, name: &str, pol: [f64; 3]) {
    let _ = write!(out, "({name} (pol ");
    push_py_float(out, pol[0]);
    out.push(' ');
    push_py_float(out, pol[1]);
    out.push(' ');
    push_py_float(out, pol[2]);
    out.push_str("))");
}

/// Appends `(See ...)`: the world markers, the ball (`B`), then per player with a marker in
/// view `(P (team T)(id N)(head ..)(lfoot ..)(rfoot ..))` (only the markers in view), in the
/// server's order.
pub fn push_see(
    out: &mut String,
    cam: &Camera,
    ball_m: Option<[f64; 3]>,
    players: &[PlayerMarkers],
) {
    out.push_str("(See ");
    for (name, p) in WORLD_MARKERS {
        if let Some(pol) = polar(cam, p) {
            push_pol(out, name, pol);
        }
    }
    if let Some(pol) = ball_m.and_then(|b| polar(cam, b)) {
        push_pol(out, "B", pol);
    }
    for pl in players {
        let seen: Vec<(&str, [f64; 3])> = [
            ("head", pl.head_m),
            ("lfoot", pl.lfoot_m),
            ("rfoot", pl.rfoot_m),
        ]
        .into_iter()
        .filter_map(|(n, p)| polar(cam, p).map(|pol| (n, pol)))
        .collect();
        if seen.is_empty() {
            continue;
        }
        let _ = write!(out, "(P (team {})(id {})", pl.team, pl.unum);
        for (n, pol) in seen {
            push_pol(out, n, pol);
        }
        out.push(')');
    }
    out.push(')');
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polar_is_relative_to_the_camera_and_bounded_by_the_field_of_view() {
        // A camera at 1 m looking along +x.
        let cam = Camera {
            pos_m: [0.0, 0.0, 1.0],
            quat_wxyz: [1.0, 0.0, 0.0, 0.0],
        };
        let p = polar(&cam, [3.0, 3.0, 1.0]).unwrap();
        assert_eq!(p, [4.24, 45.0, 0.0]);
        let p = polar(&cam, [1.0, 0.0, 0.0]).unwrap();
        // asin(-1/sqrt 2) in degrees is -44.99999..: truncated, as the server does.
        assert_eq!(p, [1.41, 0.0, -44.99]);
        // Behind, and too far left.
        assert!(polar(&cam, [-1.0, 0.0, 1.0]).is_none());
        assert!(polar(&cam, [1.0, 2.0, 1.0]).is_none());
        // Turned 90 deg left (yaw): +y is straight ahead.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let cam = Camera {
            pos_m: [0.0, 0.0, 0.0],
            quat_wxyz: [h, 0.0, 0.0, h],
        };
        let p = polar(&cam, [0.0, 2.0, 0.0]).unwrap();
        assert_eq!(p[0], 2.0);
        assert!(p[1].abs() < 0.011 && p[2].abs() < 0.011, "{p:?}");
        let mut s = String::new();
        push_see(&mut s, &cam, Some([0.5, 2.0, 0.0]), &[]);
        assert!(s.starts_with("(See (l_luf (pol "), "{s}");
        assert!(s.ends_with("(B (pol 2.06 -14.03 0.0)))"), "{s}");
    }
}
