//! The walk engine (ours, type `WalkEngineBehavior`): a forward gait from a few physical
//! parameters (period, stride, step height, hip height, lean, sway, ...) turned into leg joint
//! targets by inverse kinematics, the way RoboCup 3D teams' walk engines work (the thesis's
//! section 3.3 describes FC Portugal's; UT Austin Villa's optimized one is ~0.7 m/s). Where a
//! CPG gives each joint its own sine and leaves it to the search to make the feet land flat and
//! the legs agree, here every pose keeps both soles parallel to the ground and the feet where
//! the gait puts them, so the search moves in a space of gaits, not of joint waves.
//!
//! Still no physics: pure kinematics of the Nao's leg (thigh and shank lengths as plain data,
//! [`LegGeometry`]). One feedback, as the walk engines of RoboCup teams have: the torso's
//! angular velocity (the gyro, deg/s in the torso frame, which both SimSpark and skillopt's sim
//! report) adds `gyro_pitch_gain x gyro_x` to the ankles' pitch and `gyro_roll_gain x gyro_y`
//! to the ankles' and hips' roll (the gains signed: the search finds the damping sign; 0, the
//! default, is open loop).
//!
//! The gait, in the torso's heading frame (x forward, y left, z up), per leg, the ankle's
//! position relative to its hip joint: each leg swings in its half of the period (the left
//! first), less the double-support share; in stance its foot moves back at a constant speed
//! from `+stride/2` to `-stride/2` (the body moves forward over it), in swing it comes forward
//! on a cosine and lifts `step_height` on a half sine. Both feet shift sideways together by
//! `sway sin(2 pi phase + sway_phase)` (the body over the stance foot). The speed this aims at
//! is `stride / (period - swing time)`: with no double support, `2 stride / period`.
//! The stride, lift, sway and arm swing scale with the player's ramp envelope, so a walk starts
//! and stops standing on its base pose (`hip_height`, `lean`, `foot_x`, `foot_y`).
//!
//! Joint sign conventions are SimSpark's raw ones (../shared/reference/nao-model.md section
//! 2.3): lj2 (hip roll) positive moves the foot to the robot's left for both legs, lj3 (hip
//! pitch) positive swings the leg forward, lj4 (knee) negative bends it, lj5 (ankle pitch)
//! positive lifts the toes, lj6 (ankle roll) about the same axis as lj2.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::model::Value;
use crate::numbering::ValueKind;

/// The engine's parameters, in file and wire order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum WalkParam {
    PeriodS,
    StrideM,
    StepHeightM,
    HipHeightRatio,
    LeanDeg,
    FootXM,
    FootYM,
    SwayM,
    SwayPhaseRad,
    DoubleSupportRatio,
    ArmSwingDeg,
    GyroPitchGain,
    GyroRollGain,
    SwingLinearRatio,
}

/// What the search needs to know of a parameter: its unit (for snapping), its range and the
/// width of a typical change (CMA-ES's step scale; hill climbing's change range).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WalkParamInfo {
    pub name: &'static str,
    pub default: f64,
    pub lower: f64,
    pub upper: f64,
    pub change: f64,
    /// Decimal places a search writes it with.
    pub decimals: i32,
    pub doc: &'static str,
}

/// Parameters of the engine's first release (session 17, up to `gyro_roll_gain`). New
/// parameters are only ever appended to [`WalkParam::ALL`] with a default that plays the
/// engine as before, so a wire string of these alone (an older run's journal) still decodes.
pub const FIRST_RELEASE_PARAMS: usize = 13;

impl WalkParam {
    pub const ALL: [WalkParam; 14] = [
        WalkParam::PeriodS,
        WalkParam::StrideM,
        WalkParam::StepHeightM,
        WalkParam::HipHeightRatio,
        WalkParam::LeanDeg,
        WalkParam::FootXM,
        WalkParam::FootYM,
        WalkParam::SwayM,
        WalkParam::SwayPhaseRad,
        WalkParam::DoubleSupportRatio,
        WalkParam::ArmSwingDeg,
        WalkParam::GyroPitchGain,
        WalkParam::GyroRollGain,
        WalkParam::SwingLinearRatio,
    ];

    pub fn index(self) -> usize {
        self as usize
    }

    /// What kind of decision value it is (`numbering::value_info`; the kind decides the
    /// change range of a search over all of a skill's values).
    pub fn value_kind(self) -> ValueKind {
        use WalkParam::*;
        match self {
            PeriodS => ValueKind::Time,
            StrideM | StepHeightM | FootXM | FootYM | SwayM => ValueKind::Length,
            HipHeightRatio | DoubleSupportRatio | SwingLinearRatio => ValueKind::Ratio,
            LeanDeg | ArmSwingDeg => ValueKind::Angle,
            SwayPhaseRad => ValueKind::Phase,
            GyroPitchGain | GyroRollGain => ValueKind::Gain,
        }
    }

    pub fn from_name(name: &str) -> Option<WalkParam> {
        Self::ALL.into_iter().find(|p| p.info().name == name)
    }

    /// The parameter names, comma-separated (error messages).
    pub fn list() -> String {
        Self::ALL
            .iter()
            .map(|p| p.info().name)
            .collect::<Vec<_>>()
            .join(", ")
    }

    pub fn info(self) -> WalkParamInfo {
        let i = |name, default, lower, upper, change, decimals, doc| WalkParamInfo {
            name,
            default,
            lower,
            upper,
            change,
            decimals,
            doc,
        };
        match self {
            WalkParam::PeriodS => i(
                "period_s",
                0.36,
                0.2,
                0.8,
                0.04,
                4,
                "one gait cycle, two steps",
            ),
            WalkParam::StrideM => i(
                "stride_m",
                0.1,
                0.0,
                0.2,
                0.02,
                4,
                "how far a foot moves relative to its hip in one stance",
            ),
            WalkParam::StepHeightM => i(
                "step_height_m",
                0.04,
                0.0,
                0.08,
                0.01,
                4,
                "the swing foot's lift at mid-swing",
            ),
            WalkParam::HipHeightRatio => i(
                "hip_height_ratio",
                0.9,
                0.7,
                0.98,
                0.04,
                4,
                "the hip joint's height above the ankle joint over thigh + shank",
            ),
            WalkParam::LeanDeg => i(
                "lean_deg",
                13.0,
                -10.0,
                30.0,
                3.0,
                2,
                "the torso's forward pitch",
            ),
            WalkParam::FootXM => i(
                "foot_x_m",
                -0.02,
                -0.06,
                0.06,
                0.01,
                4,
                "the ankles' mean position ahead of the hips",
            ),
            WalkParam::FootYM => i(
                "foot_y_m",
                0.0,
                -0.03,
                0.05,
                0.01,
                4,
                "each ankle's offset outward from under its hip",
            ),
            WalkParam::SwayM => i(
                "sway_m",
                0.005,
                0.0,
                0.04,
                0.005,
                4,
                "the feet's common sideways shift (the body over the stance foot)",
            ),
            WalkParam::SwayPhaseRad => i(
                "sway_phase_rad",
                0.0,
                -PI,
                PI,
                0.5,
                4,
                "the sway's phase against the left foot's swing",
            ),
            WalkParam::DoubleSupportRatio => i(
                "double_support_ratio",
                0.0,
                0.0,
                0.6,
                0.1,
                4,
                "the share of each step with both feet down",
            ),
            WalkParam::ArmSwingDeg => i(
                "arm_swing_deg",
                10.0,
                0.0,
                45.0,
                5.0,
                2,
                "the shoulders' pitch swing, against the legs",
            ),
            WalkParam::GyroPitchGain => i(
                "gyro_pitch_gain",
                0.0,
                -0.2,
                0.2,
                0.02,
                4,
                "deg of ankle pitch per deg/s of the torso's pitch rate (gyro x)",
            ),
            WalkParam::GyroRollGain => i(
                "gyro_roll_gain",
                0.0,
                -0.2,
                0.2,
                0.02,
                4,
                "deg of ankle and hip roll per deg/s of the torso's roll rate (gyro y)",
            ),
            WalkParam::SwingLinearRatio => i(
                "swing_linear_ratio",
                0.0,
                0.0,
                1.0,
                0.2,
                4,
                "the swing foot's forward path, 0 a cosine (at rest at lift-off and touch-down), 1 constant speed (the lowest peak joint speed)",
            ),
        }
    }
}

/// A walk engine behaviour: one value per [`WalkParam`], in [`WalkParam::ALL`] order (the
/// reader fills a parameter the file leaves out with its default).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WalkBehavior {
    pub params: Vec<Value>,
}

impl WalkBehavior {
    /// Every parameter at its default.
    pub fn defaults() -> WalkBehavior {
        WalkBehavior {
            params: WalkParam::ALL
                .iter()
                .map(|p| Value::lit(p.info().default))
                .collect(),
        }
    }

    pub fn get(&self, p: WalkParam) -> f64 {
        self.params[p.index()].value
    }

    pub fn period_s(&self) -> f64 {
        self.get(WalkParam::PeriodS)
    }
}

/// The leg's lengths the inverse kinematics needs, m (../shared/reference/nao-model.md
/// section 1.3: thigh = hip to knee, shank = knee to ankle).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LegGeometry {
    pub thigh_m: f64,
    pub shank_m: f64,
}

impl LegGeometry {
    /// SimSpark's Nao of `robot_type` 0-4 (types 1 and 3 have longer legs); None beyond.
    pub fn nao(robot_type: u8) -> Option<LegGeometry> {
        Some(match robot_type {
            0 | 2 | 4 => LegGeometry {
                thigh_m: 0.12,
                shank_m: 0.10,
            },
            1 => LegGeometry {
                thigh_m: 0.13832,
                shank_m: 0.11832,
            },
            3 => LegGeometry {
                thigh_m: 0.147868424,
                shank_m: 0.127868424,
            },
            _ => return None,
        })
    }
}

impl Default for LegGeometry {
    fn default() -> Self {
        LegGeometry::nao(0).expect("type 0")
    }
}

/// One leg's joint angles, degrees: hip roll, hip pitch, knee, ankle pitch, ankle roll.
pub type LegAngles = [f64; 5];

/// The leg angles that put the ankle at (`x`, `y`, `z`) m from the hip joint (heading frame:
/// x forward, y left, z up) with the torso pitched forward by `lean_rad` and the sole parallel
/// to the ground. A point beyond reach is pulled in along the hip-ankle line to 0.999 of the
/// leg (the leg straight, not a NaN).
pub fn leg_ik(g: &LegGeometry, x: f64, y: f64, z: f64, lean_rad: f64) -> LegAngles {
    let (l1, l2) = (g.thigh_m, g.shank_m);
    // Hip roll first: the leg's plane turns to the foot's side, the ankle roll undoes it.
    let roll = y.atan2(-z);
    let zp = -(y * y + z * z).sqrt();
    let d = (x * x + zp * zp).sqrt().clamp(1e-6, 0.999 * (l1 + l2));
    let cos_knee = ((l1 * l1 + l2 * l2 - d * d) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
    let knee_bend = PI - cos_knee.acos();
    // The hip-ankle line's angle forward of straight down, and the thigh's ahead of it (the
    // knee bends forward).
    let alpha = x.atan2(-zp);
    let cos_beta = ((l1 * l1 + d * d - l2 * l2) / (2.0 * l1 * d)).clamp(-1.0, 1.0);
    let thigh = alpha + cos_beta.acos();
    let hip_pitch = thigh + lean_rad;
    let ankle_pitch = -(thigh - knee_bend);
    [
        roll.to_degrees(),
        hip_pitch.to_degrees(),
        -knee_bend.to_degrees(),
        ankle_pitch.to_degrees(),
        (-roll).to_degrees(),
    ]
}

/// Skill ids of the left leg's hip roll, hip pitch, knee, ankle pitch, ankle roll; the right
/// leg's are one more each.
pub const LEFT_LEG_IDS: [usize; 5] = [4, 6, 8, 10, 12];
/// Shoulder pitch, left (the right is 15).
pub const LEFT_SHOULDER_PITCH_ID: usize = 14;
/// The shoulders' pitch in the ZeroWalk crouch the walk starts from (arms down).
pub const SHOULDER_PITCH_BASE_DEG: f64 = -90.0;

/// One foot's gait position at `phase` in [0, 1) of its own cycle (its swing starts at 0):
/// (x relative to the mean, lift), m.
/// The swing's forward path blends a cosine with a straight line by `linear` (0-1): the
/// cosine's peak speed is pi/2 times the mean, and the Nao's leg joints top out at 7 deg per
/// cycle, so in a short swing a cosine asks more of the hip than it can give.
fn foot_path(
    phase: f64,
    stride_m: f64,
    lift_m: f64,
    double_support: f64,
    linear: f64,
) -> (f64, f64) {
    let swing = 0.5 * (1.0 - double_support.clamp(0.0, 0.95));
    if phase < swing {
        let u = phase / swing;
        let r = linear.clamp(0.0, 1.0);
        let progress = (1.0 - r) * (1.0 - (PI * u).cos()) / 2.0 + r * u;
        (
            -stride_m / 2.0 + stride_m * progress,
            lift_m * (PI * u).sin(),
        )
    } else {
        let u = (phase - swing) / (1.0 - swing);
        (stride_m / 2.0 - stride_m * u, 0.0)
    }
}

/// Joints the engine sets each cycle: both hip yaw-pitches, 5 per leg, both shoulder pitches.
pub const TARGETS: usize = 14;

/// The engine's joint targets at time `t_s` into the walk with amplitude envelope `envelope`
/// (0 = the base pose, 1 = full gait) and the torso's angular velocity `gyro_deg_s` (torso
/// frame): `(skill id, degrees)` for the hips' yaw-pitch, both legs and the shoulders' pitch.
pub fn targets(
    w: &WalkBehavior,
    g: &LegGeometry,
    t_s: f64,
    envelope: f64,
    gyro_deg_s: [f64; 3],
) -> [(usize, f64); TARGETS] {
    let p = |k| w.get(k);
    let period = p(WalkParam::PeriodS).max(1e-3);
    let e = envelope.clamp(0.0, 1.0);
    let phase = (t_s / period).rem_euclid(1.0);
    let stride = p(WalkParam::StrideM) * e;
    let lift = p(WalkParam::StepHeightM) * e;
    let ds = p(WalkParam::DoubleSupportRatio);
    let height = p(WalkParam::HipHeightRatio) * (g.thigh_m + g.shank_m);
    let lean = p(WalkParam::LeanDeg).to_radians();
    let sway = p(WalkParam::SwayM) * e * (2.0 * PI * phase + p(WalkParam::SwayPhaseRad)).sin();
    // A fixed array: the player calls this every cycle, nothing to allocate.
    let mut out = [(0usize, 0.0f64); TARGETS];
    out[0] = (2, 0.0);
    out[1] = (3, 0.0);
    for (side, leg_phase, outward) in [(0usize, phase, 1.0), (1, (phase + 0.5) % 1.0, -1.0)] {
        let (dx, dz) = foot_path(leg_phase, stride, lift, ds, p(WalkParam::SwingLinearRatio));
        let a = leg_ik(
            g,
            p(WalkParam::FootXM) + dx,
            outward * p(WalkParam::FootYM) + sway,
            -height + dz,
            lean,
        );
        let pitch_fb = p(WalkParam::GyroPitchGain) * gyro_deg_s[0];
        let roll_fb = p(WalkParam::GyroRollGain) * gyro_deg_s[1];
        let feedback = [roll_fb, 0.0, 0.0, pitch_fb, roll_fb];
        for (k, id) in LEFT_LEG_IDS.iter().enumerate() {
            out[2 + 5 * side + k] = (id + side, a[k] + feedback[k]);
        }
    }
    let arm = p(WalkParam::ArmSwingDeg) * e * (2.0 * PI * phase).sin();
    out[12] = (LEFT_SHOULDER_PITCH_ID, SHOULDER_PITCH_BASE_DEG + arm);
    out[13] = (LEFT_SHOULDER_PITCH_ID + 1, SHOULDER_PITCH_BASE_DEG - arm);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FC Portugal's ZeroWalk crouch (hip pitch 28.44, knee -46.33, ankle 31 deg: the
    /// walk scenario's start) is this leg's IK of the ankle 0.0195 m behind and 0.2015 m below
    /// the hip with the torso pitched 13.1 deg: the signs and the triangle agree with the pose
    /// every Nao skill starts from.
    #[test]
    fn the_ik_gives_the_zerowalk_crouch() {
        let a = leg_ik(
            &LegGeometry::default(),
            -0.0195,
            0.0,
            -0.2015,
            13.1f64.to_radians(),
        );
        assert!((a[1] - 28.44).abs() < 0.2, "{a:?}");
        assert!((a[2] + 46.33).abs() < 0.2, "{a:?}");
        assert!((a[3] - 31.0).abs() < 0.2, "{a:?}");
        assert_eq!([a[0], a[4]], [0.0, 0.0]);
    }

    /// Forward kinematics of the IK's answer lands on the asked point, the sole flat.
    #[test]
    fn the_ik_inverts_the_legs_forward_kinematics() {
        let g = LegGeometry::nao(3).unwrap();
        for &(x, y, z, lean_deg) in &[
            (0.05, 0.02, -0.24, 10.0),
            (-0.04, -0.03, -0.2, 0.0),
            (0.0, 0.0, -0.26, 20.0),
        ] {
            let a = leg_ik(&g, x, y, z, f64::to_radians(lean_deg));
            let [roll, hp, kn, ap, ar] = a.map(f64::to_radians);
            let lean = f64::to_radians(lean_deg);
            let thigh = hp - lean;
            let shank = thigh + kn;
            // In the rolled leg plane, then rolled back.
            let px = g.thigh_m * thigh.sin() + g.shank_m * shank.sin();
            let pz = -(g.thigh_m * thigh.cos() + g.shank_m * shank.cos());
            let (fx, fy, fz) = (px, -pz * roll.sin(), pz * roll.cos());
            assert!(
                (fx - x).abs() < 1e-9 && (fy - y).abs() < 1e-9 && (fz - z).abs() < 1e-9,
                "{a:?}"
            );
            // The sole's pitch (thigh + knee + ankle - lean) and roll are zero.
            assert!((thigh + kn + ap).abs() < 1e-9 && (roll + ar).abs() < 1e-12);
        }
    }

    #[test]
    fn out_of_reach_gives_a_straight_leg_not_a_nan() {
        let a = leg_ik(&LegGeometry::default(), 0.0, 0.0, -0.5, 0.0);
        assert!(a.iter().all(|v| v.is_finite()));
        assert!(a[2] > -6.0 && a[2] <= 0.0, "{a:?}");
    }

    /// Over one period each foot swings once, forward by the stride, and is down in stance;
    /// the two feet are half a period apart.
    #[test]
    fn each_foot_swings_forward_once_per_period() {
        let mut w = WalkBehavior::defaults();
        w.params[WalkParam::DoubleSupportRatio.index()] = Value::lit(0.2);
        let (stride, lift) = (0.1, 0.03);
        let at = |ph: f64| foot_path(ph, stride, lift, 0.2, 0.0);
        // The swing is 0.5 (1 - 0.2) = 0.4 of the period: forward by the stride, lifted
        // most at its middle.
        assert_eq!(at(0.0), (-0.05, 0.0));
        let (x, z) = at(0.4);
        assert!((x - 0.05).abs() < 1e-12 && z.abs() < 1e-12);
        assert!((at(0.2).1 - lift).abs() < 1e-12 && (at(0.2).0).abs() < 1e-12);
        // Stance: on the ground, moving back at a constant speed.
        let (a, b, c) = (at(0.5).0, at(0.7).0, at(0.9).0);
        assert!((a - b - (b - c)).abs() < 1e-12 && a > b && at(0.6).1 == 0.0);
        // The legs' targets half a period apart mirror each other.
        let g = LegGeometry::default();
        let t0 = targets(&w, &g, 0.05, 1.0, [0.0; 3]);
        let t1 = targets(&w, &g, 0.05 + 0.5 * w.period_s(), 1.0, [0.0; 3]);
        let of = |t: &[(usize, f64)], id| t.iter().find(|(j, _)| *j == id).unwrap().1;
        for id in [6, 8, 10] {
            assert!((of(&t0, id) - of(&t1, id + 1)).abs() < 1e-9, "id {id}");
        }
    }

    /// A linear swing keeps the swing's ends and lift and moves at one speed, the cosine's
    /// mean: its peak speed is 2/pi of the cosine's (the hip's speed limit, 7 deg/cycle).
    #[test]
    fn a_linear_swing_has_the_lower_peak_speed() {
        let (stride, lift, ds) = (0.16, 0.05, 0.2);
        let peak = |linear: f64| {
            (0..400)
                .map(|k| {
                    let (a, b) = (k as f64 * 0.001, (k + 1) as f64 * 0.001);
                    (foot_path(b, stride, lift, ds, linear).0
                        - foot_path(a, stride, lift, ds, linear).0)
                        / 0.001
                })
                .fold(0.0f64, f64::max)
        };
        for linear in [0.0, 0.5, 1.0] {
            let at = |ph| foot_path(ph, stride, lift, ds, linear);
            assert!((at(0.0).0 + 0.08).abs() < 1e-12 && (at(0.4).0 - 0.08).abs() < 1e-12);
            assert!((at(0.2).1 - lift).abs() < 1e-12);
        }
        let mean = stride / 0.4;
        assert!((peak(1.0) - mean).abs() < 1e-6 * mean, "{}", peak(1.0));
        assert!((peak(0.0) / mean - PI / 2.0).abs() < 1e-3, "{}", peak(0.0));
        assert!(peak(0.5) < peak(0.0) && peak(0.5) > peak(1.0));
    }

    /// Each parameter's value kind agrees with the unit its name carries; the unitless ones
    /// are the gyro gains (gains) and the ratios.
    #[test]
    fn value_kinds_follow_the_units_in_the_names() {
        for k in WalkParam::ALL {
            let name = k.info().name;
            let by_unit = [
                ("_s", ValueKind::Time),
                ("_m", ValueKind::Length),
                ("_deg", ValueKind::Angle),
                ("_rad", ValueKind::Phase),
                ("_gain", ValueKind::Gain),
                ("_ratio", ValueKind::Ratio),
            ]
            .into_iter()
            .find(|(suffix, _)| name.ends_with(suffix));
            assert_eq!(
                by_unit.map(|(_, kind)| kind),
                Some(k.value_kind()),
                "{name}"
            );
        }
    }

    /// At envelope 0 the engine holds its base pose: both legs alike, arms down.
    #[test]
    fn envelope_zero_is_the_base_pose() {
        let w = WalkBehavior::defaults();
        let g = LegGeometry::default();
        let a = targets(&w, &g, 0.0, 0.0, [0.0; 3]);
        let b = targets(&w, &g, 0.123, 0.0, [0.0; 3]);
        assert_eq!(a, b);
        let of = |id| a.iter().find(|(j, _)| *j == id).unwrap().1;
        for id in [4, 6, 8, 10, 12] {
            assert!((of(id) - of(id + 1)).abs() < 1e-12);
        }
        assert_eq!(of(14), SHOULDER_PITCH_BASE_DEG);
    }

    /// The gyro feedback moves the ankles' pitch by gain x gyro x and the rolls by gain x
    /// gyro y, nothing else; with the gains at 0 (the default) the gyro changes nothing.
    #[test]
    fn the_gyro_feedback_adds_gain_times_rate() {
        let mut w = WalkBehavior::defaults();
        let g = LegGeometry::default();
        let still = targets(&w, &g, 0.1, 1.0, [0.0; 3]);
        assert_eq!(targets(&w, &g, 0.1, 1.0, [30.0, -20.0, 5.0]), still);
        w.params[WalkParam::GyroPitchGain.index()] = Value::lit(0.05);
        w.params[WalkParam::GyroRollGain.index()] = Value::lit(-0.1);
        let moved = targets(&w, &g, 0.1, 1.0, [30.0, -20.0, 5.0]);
        for ((j, a), (j2, b)) in still.iter().zip(&moved) {
            assert_eq!(j, j2);
            let want = match j {
                10 | 11 => 1.5,
                4 | 5 | 12 | 13 => 2.0,
                _ => 0.0,
            };
            assert!((b - a - want).abs() < 1e-12, "id {j}: {a} -> {b}");
        }
    }
}
