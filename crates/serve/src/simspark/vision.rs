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
//! Not implemented: the field lines (`L`), the real server's object order (it lists objects in
//! the order of their nodes' addresses in memory; here: the scene's order).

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
    let mut l = rotate_inverse(head.quat_xyzw, rel);
    let mut noise = noise;
    if let Some(n) = noise.as_deref_mut() {
        for (a, e) in l.iter_mut().zip(n.cal_error_m) {
            *a += e;
        }
    }
    let mut dist = (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]).sqrt();
    // The azimuth from the forward axis (y), normalised to [-180, 180).
    let mut h = l[1].atan2(l[0]).to_degrees() - 90.0;
    if h < -180.0 {
        h += 360.0;
    }
    if h.abs() > HALF_CONE_DEG {
        return None;
    }
    let mut v = l[2].atan2(l[0].hypot(l[1])).to_degrees();
    if v.abs() > HALF_CONE_DEG {
        return None;
    }
    if let Some(n) = noise {
        dist += n.gauss(SIGMA_DIST_PERCENT) * dist / 100.0;
        h += n.gauss(SIGMA_H_DEG);
        v += n.gauss(SIGMA_V_DEG);
    }
    Some([dist, h, v])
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
}
