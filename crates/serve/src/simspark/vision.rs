//! SimSpark's `See` for the Nao (rcssserver3d 0.7.3's `RestrictedVisionPerceptor` as the Nao's
//! `naoneckhead.rsg` sets it up: view cones 120 x 120 deg, dynamic sense axis, every 3rd cycle;
//! read for its rules, no code taken): the goal posts `G1L G2L G2R G1R`, the corner flags `F1L
//! F2L F1R F2R`, the ball `B` and every robot's `head`, `rlowerarm`, `llowerarm`, `rfoot`,
//! `lfoot` (`(P (team T) (id N) ..)`, the robot's own included, as SimSpark sends them), each as
//! `(name (pol distance h-angle v-angle))` relative to the head's frame: the h-angle is the
//! azimuth from the head's forward axis (SimSpark's body y), positive to the left, the v-angle
//! the elevation; objects within 0.1 m of the head, or with an angle over 60 deg, are not seen.
//! Then `(mypos ..)` and `(myorien ..)` when switched on. Two decimals, as the real one prints.
//!
//! Noise (`--see-noise`, SimSpark's `addNoise true`): a calibration error drawn once per robot,
//! uniform in +-0.005 m per axis of the head frame and added to every relative position; then
//! per object and percept Gaussian noise of sigma 0.0965 % of the distance, 0.1480 deg on the
//! h-angle and 0.1225 deg on the v-angle (`SetNoiseParams(0.0965, 0.1225, 0.1480, 0.005)`).
//!
//! The field lines (`L`, [`push_lines`]): the 21 segments of the Nao field's `soccer.rsg` in its
//! order (halfway line, goal lines, touch lines, the six penalty-area lines, the centre circle as
//! ten chords), each clipped to the view as `SenseLine` clips it, sent after `mypos`/`myorien`.
//! Not implemented: the real server's object order (it lists objects in the order of their
//! nodes' addresses in memory; here: the scene's order).

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::fmt::Write;

/// SimSpark's field (naosoccersim.rb: 30 x 20 m, goals 2.1 m wide and 0.8 m high): the goal
/// posts' flags (top of the goal, at the goal line) and the corner flags, in scene order.
pub const LANDMARKS: [(&str, [f64; 3]); 8] = [
    ("G1L", [-15.0, 1.05, 0.8]),
    ("G2L", [-15.0, -1.05, 0.8]),
    ("G2R", [15.0, -1.05, 0.8]),
    ("G1R", [15.0, 1.05, 0.8]),
    ("F1L", [-15.0, 10.0, 0.0]),
    ("F2L", [-15.0, -10.0, 0.0]),
    ("F1R", [15.0, 10.0, 0.0]),
    ("F2R", [15.0, -10.0, 0.0]),
];

/// The Nao's visible parts, in its scene's order (head, arms right-left, legs right-left).
pub const BODY_PARTS: [&str; 5] = ["head", "rlowerarm", "llowerarm", "rfoot", "lfoot"];

/// The field's half length and width, the penalty area's inner line (x) and half width, and
/// the centre circle's radius (naosoccersim.rb: field 30 x 20, PenaltyLength 1.8, PenaltyWidth
/// 3.9 + GoalWidth 2.1, FreeKickDistance 2).
const FIELD_HALF_LENGTH_M: f64 = 15.0;
const FIELD_HALF_WIDTH_M: f64 = 10.0;
const PENALTY_X_M: f64 = 15.0 - 1.8;
const PENALTY_HALF_WIDTH_M: f64 = (3.9 + 2.1) / 2.0;
const CIRCLE_RADIUS_M: f64 = 2.0;

/// How many field lines the Nao field has: 11 straight lines and the centre circle's 10 chords.
pub const FIELD_LINE_COUNT: usize = 21;

/// The field lines on the ground, (begin x, begin y, end x, end y), in `soccer.rsg`'s order.
pub fn field_lines() -> [[f64; 4]; FIELD_LINE_COUNT] {
    let (hl, hw, px, pw) = (
        FIELD_HALF_LENGTH_M,
        FIELD_HALF_WIDTH_M,
        PENALTY_X_M,
        PENALTY_HALF_WIDTH_M,
    );
    let straight = [
        [0.0, -hw, 0.0, hw],
        [hl, -hw, hl, hw],
        [-hl, -hw, -hl, hw],
        [hl, hw, -hl, hw],
        [hl, -hw, -hl, -hw],
        [px, pw, px, -pw],
        [px, pw, hl, pw],
        [px, -pw, hl, -pw],
        [-px, pw, -px, -pw],
        [-px, pw, -hl, pw],
        [-px, -pw, -hl, -pw],
    ];
    // fieldring.rsg: chords between the points at 0, 36, ..., 324 deg.
    let point = |k: usize| {
        let a = (36.0 * k as f64).to_radians();
        [CIRCLE_RADIUS_M * a.cos(), CIRCLE_RADIUS_M * a.sin()]
    };
    std::array::from_fn(|i| {
        if i < straight.len() {
            straight[i]
        } else {
            let k = i - straight.len();
            let (b, e) = (point(k), point(k + 1));
            [b[0], b[1], e[0], e[1]]
        }
    })
}

const HALF_CONE_DEG: f64 = 60.0;
const MIN_DIST_M: f64 = 0.1;
const SIGMA_DIST_PERCENT: f64 = 0.0965;
const SIGMA_H_DEG: f64 = 0.1480;
const SIGMA_V_DEG: f64 = 0.1225;
const CAL_ERROR_M: f64 = 0.005;

/// The head: its world position and rotation (head frame -> world, quaternion x y z w, as
/// `World::link_poses_of` gives it).
#[derive(Debug, Clone, Copy)]
pub struct Head {
    pub pos_m: [f64; 3],
    pub quat_xyzw: [f64; 4],
}

/// One robot's parts for the others to see.
pub struct Robot<'a> {
    pub team: &'a str,
    pub unum: u8,
    /// World centres of [`BODY_PARTS`] (same order).
    pub parts_m: [[f64; 3]; 5],
}

/// One robot's vision noise: the fixed calibration error and the noise stream.
#[derive(Debug, Clone)]
pub struct Noise {
    pub cal_error_m: [f64; 3],
    rng: ChaCha8Rng,
}

impl Noise {
    pub fn new(seed: u64) -> Noise {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let cal_error_m = [0, 1, 2].map(|_| rng.random_range(-CAL_ERROR_M..=CAL_ERROR_M));
        Noise { cal_error_m, rng }
    }

    fn gauss(&mut self, sigma: f64) -> f64 {
        // Box-Muller.
        let u1: f64 = self.rng.random_range(f64::MIN_POSITIVE..1.0);
        let u2: f64 = self.rng.random();
        sigma * (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

fn rotate_inverse(q_xyzw: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    // Conjugate rotation: q^-1 v q.
    let [x, y, z, w] = q_xyzw;
    let (x, y, z) = (-x, -y, -z);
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

/// `p` in the head's frame (SimSpark's: x right, y forward, z up), with the calibration
/// error when noise is on.
fn head_relative(head: &Head, p: [f64; 3], noise: Option<&Noise>) -> [f64; 3] {
    let rel = [
        p[0] - head.pos_m[0],
        p[1] - head.pos_m[1],
        p[2] - head.pos_m[2],
    ];
    let mut l = rotate_inverse(head.quat_xyzw, rel);
    if let Some(n) = noise {
        for (a, e) in l.iter_mut().zip(n.cal_error_m) {
            *a += e;
        }
    }
    l
}

/// (distance, h-angle, v-angle) of a head-frame point, and whether it is in view
/// (`CheckVisuable`: farther than 0.1 m, both angles within the half cones).
fn polar_of(l: [f64; 3]) -> ([f64; 3], bool) {
    let dist = (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]).sqrt();
    // The azimuth from the forward axis (y), normalised to [-180, 180).
    let mut h = l[1].atan2(l[0]).to_degrees() - 90.0;
    if h < -180.0 {
        h += 360.0;
    }
    let v = l[2].atan2(l[0].hypot(l[1])).to_degrees();
    let seen = dist > MIN_DIST_M && h.abs() <= HALF_CONE_DEG && v.abs() <= HALF_CONE_DEG;
    ([dist, h, v], seen)
}

fn add_noise(p: &mut [f64; 3], n: &mut Noise) {
    p[0] += n.gauss(SIGMA_DIST_PERCENT) * p[0] / 100.0;
    p[1] += n.gauss(SIGMA_H_DEG);
    p[2] += n.gauss(SIGMA_V_DEG);
}

/// (distance, h-angle, v-angle) of `p` as the head sees it, if seen (noise off when `noise`
/// is `None`).
pub fn polar(head: &Head, p: [f64; 3], noise: Option<&mut Noise>) -> Option<[f64; 3]> {
    let rel = [
        p[0] - head.pos_m[0],
        p[1] - head.pos_m[1],
        p[2] - head.pos_m[2],
    ];
    if (rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2]).sqrt() <= MIN_DIST_M {
        return None;
    }
    // The distance rule on the true position, the cones on the calibrated one.
    let (mut pol, _) = polar_of(head_relative(head, p, noise.as_deref()));
    if pol[1].abs() > HALF_CONE_DEG || pol[2].abs() > HALF_CONE_DEG {
        return None;
    }
    if let Some(n) = noise {
        add_noise(&mut pol, n);
    }
    Some(pol)
}

/// A line's two head-frame end points clipped to the view, as rcssserver3d's `SenseLine` does
/// it: an end point behind the image plane (focal length 0.1 m) is first moved onto it along
/// the line; then the line's image is intersected with the four edges of the view rectangle
/// in the order top, bottom, left, right, and the intersections, back on the 3-d line,
/// replace the end points that are out of view (both: the first intersection becomes the
/// begin point, the second the end point, whichever end they lie at). None when not both end
/// points end up in view.
fn clip_line(b: [f64; 3], e: [f64; 3]) -> Option<([f64; 3], [f64; 3])> {
    const FOCAL_M: f64 = 0.1;
    let (bp, b_seen) = polar_of(b);
    let (ep, e_seen) = polar_of(e);
    if b_seen && e_seen {
        return Some((bp, ep));
    }
    let sub = |a: [f64; 3], c: [f64; 3]| [a[0] - c[0], a[1] - c[1], a[2] - c[2]];
    let along = |from: [f64; 3], to: [f64; 3], t: f64| {
        [
            from[0] + (to[0] - from[0]) * t,
            from[1] + (to[1] - from[1]) * t,
            from[2] + (to[2] - from[2]) * t,
        ]
    };
    let len = |a: [f64; 3]| (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    let (mut b3, mut e3) = (b, e);
    if b3[1] < FOCAL_M && e3[1] >= FOCAL_M {
        let t = (FOCAL_M - e3[1]) / (b3[1] - e3[1]);
        b3 = along(e3, b3, t);
    } else if e3[1] < FOCAL_M && b3[1] >= FOCAL_M {
        let t = (FOCAL_M - b3[1]) / (e3[1] - b3[1]);
        e3 = along(b3, e3, t);
    }
    if !(b3[1] > 0.0 && e3[1] > 0.0) {
        return None;
    }
    let image = |p: [f64; 3]| [p[0] * FOCAL_M / p[1], p[2] * FOCAL_M / p[1]];
    let (bi, ei) = (image(b3), image(e3));
    let half = HALF_CONE_DEG.to_radians().tan() * FOCAL_M;
    let edges = [
        ([-half, half], [half, half]),
        ([-half, -half], [half, -half]),
        ([-half, half], [-half, -half]),
        ([half, half], [half, -half]),
    ];
    // Triangle C (eye), B, E and the ray through the image point Xf: the 3-d point X on B-E.
    let (cb, ce, be) = (len(b3), len(e3), len(sub(b3, e3)));
    let ceb = ((be * be + ce * ce - cb * cb) / (2.0 * be * ce)).acos();
    let ef = [ei[0], FOCAL_M, ei[1]];
    let cef = len(ef);
    // At most two intersections (SimSpark stops at the second).
    let (mut x, mut found) = ([[0.0; 3]; 2], 0);
    for (p, q) in edges {
        if found == 2 {
            break;
        }
        if let Some(ip) = segment_intersection(bi, ei, p, q) {
            let xf = [ip[0], FOCAL_M, ip[1]];
            let cxf = len(xf);
            let xfef = len(sub(xf, ef));
            let cos = ((cxf * cxf + cef * cef - xfef * xfef) / (2.0 * cxf * cef)).clamp(-1.0, 1.0);
            let xfcef = cos.acos();
            let cxe = std::f64::consts::PI - ceb - xfcef;
            let ex = ce / cxe.sin() * xfcef.sin();
            x[found] = along(e3, b3, ex / be);
            found += 1;
        }
    }
    let (mut bp, mut b_seen, mut ep, mut e_seen) = (bp, b_seen, ep, e_seen);
    match &x[..found] {
        [x0, x1] => {
            (bp, b_seen) = (polar_of(*x0).0, true);
            (ep, e_seen) = (polar_of(*x1).0, true);
        }
        [x0] if !b_seen => (bp, b_seen) = (polar_of(*x0).0, true),
        [x0] => (ep, e_seen) = (polar_of(*x0).0, true),
        _ => {}
    }
    (b_seen && e_seen).then_some((bp, ep))
}

/// The intersection of segments a-b and c-d in the plane, if they cross (end points included).
fn segment_intersection(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Option<[f64; 2]> {
    let r = [b[0] - a[0], b[1] - a[1]];
    let s = [d[0] - c[0], d[1] - c[1]];
    let den = r[0] * s[1] - r[1] * s[0];
    if den.abs() < 1e-12 {
        return None;
    }
    let ca = [c[0] - a[0], c[1] - a[1]];
    let t = (ca[0] * s[1] - ca[1] * s[0]) / den;
    let u = (ca[0] * r[1] - ca[1] * r[0]) / den;
    ((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u))
        .then(|| [a[0] + t * r[0], a[1] + t * r[1]])
}

/// Appends the field lines in view as `(L (pol ..) (pol ..))`, each followed by a space.
pub fn push_lines(out: &mut String, head: &Head, mut noise: Option<&mut Noise>) {
    for [bx, by, ex, ey] in field_lines() {
        let b = head_relative(head, [bx, by, 0.0], noise.as_deref());
        let e = head_relative(head, [ex, ey, 0.0], noise.as_deref());
        if let Some((mut bp, mut ep)) = clip_line(b, e) {
            if let Some(n) = noise.as_deref_mut() {
                add_noise(&mut bp, n);
                add_noise(&mut ep, n);
            }
            let _ = write!(
                out,
                "(L (pol {:.2} {:.2} {:.2}) (pol {:.2} {:.2} {:.2})) ",
                bp[0], bp[1], bp[2], ep[0], ep[1], ep[2]
            );
        }
    }
}

fn push_pol(out: &mut String, name: &str, p: [f64; 3]) {
    let _ = write!(out, "({name} (pol {:.2} {:.2} {:.2}))", p[0], p[1], p[2]);
}

/// Appends the objects of `See` (each followed by a space): landmarks, ball, robots.
pub fn push_objects(
    out: &mut String,
    head: &Head,
    ball_m: Option<[f64; 3]>,
    robots: &[Robot],
    mut noise: Option<&mut Noise>,
) {
    for (name, p) in LANDMARKS {
        if let Some(pol) = polar(head, p, noise.as_deref_mut()) {
            push_pol(out, name, pol);
            out.push(' ');
        }
    }
    if let Some(pol) = ball_m.and_then(|b| polar(head, b, noise.as_deref_mut())) {
        push_pol(out, "B", pol);
        out.push(' ');
    }
    for r in robots {
        let mut seen = String::new();
        for (name, p) in BODY_PARTS.iter().zip(r.parts_m) {
            if let Some(pol) = polar(head, p, noise.as_deref_mut()) {
                seen.push(' ');
                push_pol(&mut seen, name, pol);
            }
        }
        if !seen.is_empty() {
            let _ = write!(out, "(P (team {}) (id {}){seen}) ", r.team, r.unum);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_are_from_the_heads_forward_axis_and_bounded() {
        // Head at 0.5 m, unrotated: forward is +y.
        let head = Head {
            pos_m: [0.0, 0.0, 0.5],
            quat_xyzw: [0.0, 0.0, 0.0, 1.0],
        };
        let p = polar(&head, [0.0, 2.0, 0.5], None).unwrap();
        assert!((p[0] - 2.0).abs() < 1e-12 && p[1].abs() < 1e-9 && p[2].abs() < 1e-9);
        // To the left (-x when facing +y) is a positive h-angle.
        let p = polar(&head, [-1.0, 1.0, 0.5], None).unwrap();
        assert!((p[1] - 45.0).abs() < 1e-9, "{p:?}");
        // Below: negative v-angle.
        let p = polar(&head, [0.0, 1.0, -0.5], None).unwrap();
        assert!((p[2] + 45.0).abs() < 1e-9, "{p:?}");
        assert!(polar(&head, [0.0, -1.0, 0.5], None).is_none(), "behind");
        assert!(
            polar(&head, [-2.0, 1.0, 0.5], None).is_none(),
            "63 deg left"
        );
        assert!(
            polar(&head, [0.0, 0.05, 0.5], None).is_none(),
            "within 0.1 m"
        );
        // Noise: close to the noise-free value, not equal, reproducible by seed.
        let clean = polar(&head, [3.0, 8.0, 0.0], None).unwrap();
        let a = polar(&head, [3.0, 8.0, 0.0], Some(&mut Noise::new(7))).unwrap();
        let b = polar(&head, [3.0, 8.0, 0.0], Some(&mut Noise::new(7))).unwrap();
        assert_eq!(a, b);
        assert_ne!(a, clean);
        assert!((a[0] - clean[0]).abs() < 0.05 && (a[1] - clean[1]).abs() < 1.0);
    }

    #[test]
    fn field_lines_are_clipped_to_the_view_as_simspark_clips_them() {
        assert_eq!(
            field_lines().len(),
            21,
            "11 straight lines and 10 circle chords"
        );
        // Head 0.5 m up at (-5, 0), facing +x (SimSpark's Rz(-90 deg) of the body frame).
        let s = std::f64::consts::FRAC_1_SQRT_2;
        let head = Head {
            pos_m: [-5.0, 0.0, 0.5],
            quat_xyzw: [0.0, 0.0, -s, s],
        };
        let mut out = String::new();
        push_lines(&mut out, &head, None);
        let lines: Vec<&str> = out.split(") (L").collect();
        // In view: the halfway line (clipped at both side edges), the far goal line, both
        // touch lines (clipped at the side edges), the far penalty lines, the whole circle;
        // not the near goal line and penalty area behind.
        // The halfway line, 5 m ahead, meets the view's side edges 5 / cos(60 deg) = 10 m away.
        assert!(out.starts_with("(L (pol 10.01 60.00 "), "{out}");
        assert!(out.contains("(pol 10.01 -60.00 "), "{out}");
        assert_eq!(lines.len(), 4 + 3 + 10, "{out}");
        // Behind the eye: nothing (the image-plane clip needs one end in front).
        assert!(clip_line([1.0, -2.0, -0.5], [-1.0, -2.0, -0.5]).is_none());
        // Both ends in view: unchanged.
        let (b, e) = clip_line([0.5, 3.0, -0.5], [-0.5, 3.0, -0.5]).unwrap();
        assert!(
            (b[1] + 9.46).abs() < 0.01 && (e[1] - 9.46).abs() < 0.01,
            "{b:?} {e:?}"
        );
    }
}
