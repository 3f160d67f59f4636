//! The Booster T1's keyframe behaviours (the `T1` dialect) and their player.
//!
//! A T1 behaviour is a [`Behavior`] with `dialect: Dialect::T1` and a linear
//! [`SlotBehavior`]: slots in order, each moving some joints to target angles in `delta`
//! seconds with PD gains `kp` (N m/rad) and `kd` (N m s/rad), as RCSSServerMJ's position
//! joints take them. Joint ids in [`SlotMove::joint`] are the T1's effector order (index into
//! [`T1_JOINTS`]: he1 he2, lae1-4, rae1-4, te1, lle1-6, rle1-6); angles are degrees in the
//! server's (MuJoCo's) sign convention. The file format is in docs/skills.md ("The T1
//! dialect").
//!
//! [`T1Player`] turns a behaviour + the sensed joint angles into one PD command per joint
//! per 20 ms cycle, `(q_rad, dq_rad_s, kp, kd, tau_nm)`: what a caller sends to skillopt's
//! `T1World` or to rcssservermj (`(<effector> q dq kp kd tau)`, there in degrees). No physics
//! here.

use crate::model::*;
use crate::player::PlayerError;
use serde::{Deserialize, Serialize};

/// The T1's server cycle, s.
pub const T1_CYCLE_S: f64 = 0.02;
/// Number of T1 hinges.
pub const T1_JOINT_COUNT: usize = 23;
/// Tolerance of time comparisons, s.
const TIME_EPS_S: f64 = 1e-9;

/// One T1 joint as a skill file and the player see it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct T1JointInfo {
    /// The MuJoCo joint name a skill file uses (`Left_Knee_Pitch`).
    pub name: &'static str,
    /// The server's effector name (`lle4`).
    pub effector: &'static str,
    pub min_rad: f64,
    pub max_rad: f64,
    /// Booster's "prepare" stand: angle and gains (the player's defaults for joints and
    /// moves that name no gains).
    pub prepare_rad: f64,
    pub prepare_kp: f64,
    pub prepare_kd: f64,
}

const fn j(
    name: &'static str,
    effector: &'static str,
    min_rad: f64,
    max_rad: f64,
    prepare_rad: f64,
    prepare_kp: f64,
    prepare_kd: f64,
) -> T1JointInfo {
    T1JointInfo {
        name,
        effector,
        min_rad,
        max_rad,
        prepare_rad,
        prepare_kp,
        prepare_kd,
    }
}

/// The T1's joints in effector order: names and ranges of rcsssmj 0.2.1's robot.xml (as in
/// skillopt-sim's `robots/t1/t1.json`; this crate may not depend on the sim, and a test in
/// skillopt-trial holds the two equal), with the prepare stand of skillopt-sim's
/// `PREPARE_STAND`.
pub const T1_JOINTS: [T1JointInfo; T1_JOINT_COUNT] = [
    j("AAHead_yaw", "he1", -1.57, 1.57, 0.0, 5.0, 0.1),
    j("Head_pitch", "he2", -0.35, 1.22, 0.0, 5.0, 0.1),
    j("Left_Shoulder_Pitch", "lae1", -3.31, 1.22, 0.25, 40.0, 0.5),
    j("Left_Shoulder_Roll", "lae2", -1.74, 1.57, -1.4, 50.0, 1.5),
    j("Left_Elbow_Pitch", "lae3", -2.27, 2.27, 0.0, 20.0, 0.2),
    j("Left_Elbow_Yaw", "lae4", -2.44, 0.0, -0.5, 10.0, 0.2),
    j("Right_Shoulder_Pitch", "rae1", -3.31, 1.22, 0.25, 40.0, 0.5),
    j("Right_Shoulder_Roll", "rae2", -1.57, 1.74, 1.4, 50.0, 1.5),
    j("Right_Elbow_Pitch", "rae3", -2.27, 2.27, 0.0, 20.0, 0.2),
    j("Right_Elbow_Yaw", "rae4", 0.0, 2.44, 0.5, 10.0, 0.2),
    j("Waist", "te1", -1.57, 1.57, 0.0, 100.0, 5.0),
    j("Left_Hip_Pitch", "lle1", -1.8, 1.57, -0.1, 350.0, 7.5),
    j("Left_Hip_Roll", "lle2", -0.2, 1.57, 0.0, 350.0, 7.5),
    j("Left_Hip_Yaw", "lle3", -1.0, 1.0, 0.0, 180.0, 3.0),
    j("Left_Knee_Pitch", "lle4", 0.0, 2.34, 0.2, 350.0, 5.5),
    j("Left_Ankle_Pitch", "lle5", -0.87, 0.35, -0.1, 450.0, 0.5),
    j("Left_Ankle_Roll", "lle6", -0.44, 0.44, 0.0, 450.0, 0.5),
    j("Right_Hip_Pitch", "rle1", -1.8, 1.57, -0.1, 350.0, 7.5),
    j("Right_Hip_Roll", "rle2", -1.57, 0.2, 0.0, 350.0, 7.5),
    j("Right_Hip_Yaw", "rle3", -1.0, 1.0, 0.0, 180.0, 3.0),
    j("Right_Knee_Pitch", "rle4", 0.0, 2.34, 0.2, 350.0, 5.5),
    j("Right_Ankle_Pitch", "rle5", -0.87, 0.35, -0.1, 450.0, 0.5),
    j("Right_Ankle_Roll", "rle6", -0.44, 0.44, 0.0, 450.0, 0.5),
];

/// The effector-order index of a T1 joint by its MuJoCo name (what a skill file writes).
pub fn t1_joint_index(name: &str) -> Option<usize> {
    T1_JOINTS.iter().position(|j| j.name == name)
}

/// The joint names, comma-separated (error messages).
pub fn t1_joint_list() -> String {
    T1_JOINTS
        .iter()
        .map(|j| j.name)
        .collect::<Vec<_>>()
        .join(", ")
}

/// The joint ranges as the optimizer's decision space takes them (degrees; the speed cap is
/// not used by the T1 player).
pub fn t1_joint_limits() -> Vec<crate::JointLimits> {
    T1_JOINTS
        .iter()
        .map(|j| crate::JointLimits {
            min_deg: j.min_rad.to_degrees(),
            max_deg: j.max_rad.to_degrees(),
            max_speed_rad_s: f64::INFINITY,
        })
        .collect()
}

/// One joint's command for one cycle: the server's `(<effector> q dq kp kd tau)` in SI units;
/// torque = kp (q - q_now) + kd (dq - dq_now) + tau, clamped by the simulator.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct T1Command {
    pub q_rad: f64,
    pub dq_rad_s: f64,
    /// N m / rad.
    pub kp: f64,
    /// N m s / rad.
    pub kd: f64,
    pub tau_nm: f64,
}

/// Plays one T1 behaviour, one 20 ms cycle per [`T1Player::step`].
///
/// Timing (the 2023 dialect's, see `player`): slot k starts when slot k-1's `delta` is up
/// (times accumulate exactly, so deltas need not be multiples of the cycle); the command of
/// cycle n aims at where the joint should be at the end of that cycle, so a slot's last
/// cycle commands its target. Within a slot a joint goes linearly from where the behaviour
/// last put it (at the first slot that names it: the angle sensed in the first cycle) to the
/// move's angle, with `dq` the slope of that line (rad/s; 0 once there) and the move's gains.
/// A joint keeps its last target and gains until a later slot names it (the server's
/// commands are sticky too). Joints the behaviour never names hold the angle sensed in the
/// first cycle with the prepare stand's gains. A slot with `delta <= 0` sets its targets at
/// once. Targets are clamped to the joint's range. After the last slot the player is
/// [`finished`](T1Player::finished) and keeps sending the final targets with `dq = 0`.
#[derive(Debug, Clone)]
pub struct T1Player {
    behavior: Behavior,
    cycle: usize,
    /// Index of the current slot and its start time, s since the first cycle.
    index: usize,
    start_s: f64,
    started: bool,
    finished: bool,
    /// Where each joint's current segment starts, rad.
    from_rad: [f64; T1_JOINT_COUNT],
    cmd: [T1Command; T1_JOINT_COUNT],
}

/// The gains of a move: its own, else the joint's prepare-stand gains.
fn gains(m: &SlotMove) -> (f64, f64) {
    let info = &T1_JOINTS[m.joint];
    (
        m.kp.as_ref().map_or(info.prepare_kp, |v| v.value),
        m.kd.as_ref().map_or(info.prepare_kd, |v| v.value),
    )
}

fn clamp_joint(j: usize, q_rad: f64) -> f64 {
    q_rad.clamp(T1_JOINTS[j].min_rad, T1_JOINTS[j].max_rad)
}

impl T1Player {
    /// A player for a T1-dialect slot behaviour; any other behaviour is refused.
    pub fn new(behavior: &Behavior) -> Result<T1Player, PlayerError> {
        let BehaviorKind::Slot(s) = &behavior.kind else {
            return Err(PlayerError::NotT1(behavior.name.clone()));
        };
        if behavior.dialect != Dialect::T1 {
            return Err(PlayerError::NotT1(behavior.name.clone()));
        }
        if let Some(m) = s
            .slots
            .iter()
            .flat_map(|s| &s.moves)
            .find(|m| m.joint >= T1_JOINT_COUNT)
        {
            return Err(PlayerError::MissingJoint {
                behavior: behavior.name.clone(),
                joint: m.joint,
                count: T1_JOINT_COUNT,
            });
        }
        Ok(T1Player {
            behavior: behavior.clone(),
            cycle: 0,
            index: 0,
            start_s: 0.0,
            started: false,
            finished: false,
            from_rad: [0.0; T1_JOINT_COUNT],
            cmd: [T1Command::default(); T1_JOINT_COUNT],
        })
    }

    /// The behaviour has issued its last slot's final command.
    pub fn finished(&self) -> bool {
        self.finished
    }

    /// Cycles played so far.
    pub fn cycles(&self) -> usize {
        self.cycle
    }

    /// The last commands, effector order.
    pub fn commands(&self) -> &[T1Command] {
        &self.cmd
    }

    /// Total duration of the behaviour, s (the sum of its positive deltas).
    pub fn duration_s(&self) -> f64 {
        match &self.behavior.kind {
            BehaviorKind::Slot(s) => s.slots.iter().map(|s| s.delta_s.value.max(0.0)).sum(),
            _ => 0.0,
        }
    }

    /// One cycle: `sensed_rad` holds the sensed angle per joint in effector order (rad; a
    /// short slice leaves the missing joints at their last targets). Returns the 23
    /// commands.
    pub fn step(&mut self, sensed_rad: &[f64]) -> &[T1Command] {
        let BehaviorKind::Slot(s) = &self.behavior.kind else {
            unreachable!("checked in new")
        };
        if !self.started {
            self.started = true;
            for (j, info) in T1_JOINTS.iter().enumerate() {
                let q = sensed_rad
                    .get(j)
                    .copied()
                    .filter(|q| q.is_finite())
                    .unwrap_or(info.prepare_rad);
                let q = clamp_joint(j, q);
                self.from_rad[j] = q;
                self.cmd[j] = T1Command {
                    q_rad: q,
                    dq_rad_s: 0.0,
                    kp: info.prepare_kp,
                    kd: info.prepare_kd,
                    tau_nm: 0.0,
                };
            }
        }
        if self.finished {
            self.cycle += 1;
            return &self.cmd;
        }
        let now = self.cycle as f64 * T1_CYCLE_S;
        // Slots whose time is up: their joints' segments end on their targets.
        while self.index < s.slots.len()
            && now + TIME_EPS_S >= self.start_s + s.slots[self.index].delta_s.value
        {
            for m in &s.slots[self.index].moves {
                let q = clamp_joint(m.joint, m.angle_deg.value.to_radians());
                let (kp, kd) = gains(m);
                self.from_rad[m.joint] = q;
                self.cmd[m.joint] = T1Command {
                    q_rad: q,
                    dq_rad_s: 0.0,
                    kp,
                    kd,
                    tau_nm: 0.0,
                };
            }
            self.start_s += s.slots[self.index].delta_s.value.max(0.0);
            self.index += 1;
        }
        if self.index >= s.slots.len() {
            for c in &mut self.cmd {
                c.dq_rad_s = 0.0;
            }
            self.finished = true;
            self.cycle += 1;
            return &self.cmd;
        }
        let slot = &s.slots[self.index];
        let delta = slot.delta_s.value;
        // One-cycle look-ahead, capped at the slot's end.
        let progress = ((now - self.start_s + T1_CYCLE_S) / delta).min(1.0);
        for m in &slot.moves {
            let a = self.from_rad[m.joint];
            let b = clamp_joint(m.joint, m.angle_deg.value.to_radians());
            let (kp, kd) = gains(m);
            self.cmd[m.joint] = T1Command {
                q_rad: a + (b - a) * progress,
                dq_rad_s: if progress < 1.0 { (b - a) / delta } else { 0.0 },
                kp,
                kd,
                tau_nm: 0.0,
            };
        }
        let last = self.index + 1 == s.slots.len();
        if last && now + T1_CYCLE_S + TIME_EPS_S >= self.start_s + delta {
            // This cycle commanded the last targets.
            for m in &slot.moves {
                self.from_rad[m.joint] = self.cmd[m.joint].q_rad;
            }
            self.index += 1;
            self.finished = true;
        }
        self.cycle += 1;
        &self.cmd
    }
}

/// A T1 behaviour that holds one pose: one slot of `delta_s` moving every joint to
/// `angles_deg` (effector order) with the given gains per joint. For stands and tests.
pub fn t1_pose_behavior(name: &str, delta_s: f64, joints: &[(usize, f64, f64, f64)]) -> Behavior {
    Behavior {
        name: name.to_string(),
        dialect: Dialect::T1,
        kind: BehaviorKind::Slot(SlotBehavior {
            slots: vec![Slot {
                name: None,
                delta_s: Value::lit(delta_s),
                moves: joints
                    .iter()
                    .map(|&(joint, angle_deg, kp, kd)| SlotMove {
                        joint,
                        joint_entity: None,
                        angle_deg: Value::lit(angle_deg),
                        kp: Some(Value::lit(kp)),
                        ki: None,
                        kd: Some(Value::lit(kd)),
                        phase_i_rad: None,
                        phase_f_rad: None,
                    })
                    .collect(),
            }],
            expedite: false,
            interpolation: Interpolation::Linear,
        }),
        entities: Vec::new(),
        description: None,
        auto_head: None,
        param_index: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GETUP: &str = r#"<?xml version="1.0"?>
<behavior robot="T1" name="Test" description="a test">
  <slot name="tuck" delta="0.1" kp="200" kd="4">
    <move joint="Left_Knee_Pitch" angle="90"/>
    <move joint="Right_Knee_Pitch" angle="90" kp="300"/>
  </slot>
  <slot delta="0.05">
    <move joint="Waist" angle="10"/>
  </slot>
  <slot delta="0">
    <move joint="Head_pitch" angle="20" kp="7" kd="0.2"/>
  </slot>
</behavior>
"#;

    fn load(text: &str) -> Result<Behavior, crate::SkillError> {
        Behavior::from_str(text, "test.xml")
    }

    #[test]
    fn reads_names_gains_and_slot_defaults() {
        let b = load(GETUP).unwrap();
        assert_eq!(b.dialect, Dialect::T1);
        assert_eq!(b.name, "Test");
        assert_eq!(b.description.as_deref(), Some("a test"));
        let BehaviorKind::Slot(s) = &b.kind else {
            panic!()
        };
        assert_eq!(s.slots.len(), 3);
        assert_eq!(s.slots[0].name.as_deref(), Some("tuck"));
        let m = &s.slots[0].moves;
        assert_eq!(m[0].joint, t1_joint_index("Left_Knee_Pitch").unwrap());
        assert_eq!(m[0].kp.as_ref().unwrap().value, 200.0);
        assert_eq!(m[0].kd.as_ref().unwrap().value, 4.0);
        // A move's own gain overrides the slot's; the other is inherited.
        assert_eq!(m[1].kp.as_ref().unwrap().value, 300.0);
        assert_eq!(m[1].kd.as_ref().unwrap().value, 4.0);
        // No gains anywhere: None (the prepare stand's at play time).
        assert!(s.slots[1].moves[0].kp.is_none());
    }

    #[test]
    fn round_trips_through_the_writer() {
        let b = load(GETUP).unwrap();
        let xml = b.to_xml();
        assert!(xml.contains("robot=\"T1\""), "{xml}");
        assert!(xml.contains("joint=\"Left_Knee_Pitch\""), "{xml}");
        let again = load(&xml).unwrap();
        assert_eq!(again, b);
        assert_eq!(again.to_xml(), xml);
        // A slot whose moves share gains writes them once, on the slot.
        let pose = t1_pose_behavior("P", 0.5, &[(14, 30.0, 100.0, 2.0), (20, 30.0, 100.0, 2.0)]);
        let xml = pose.to_xml();
        assert!(xml.contains("delta=\"0.5\" kp=\"100\" kd=\"2\""), "{xml}");
        assert_eq!(load(&xml).unwrap().kind, pose.kind);
    }

    #[test]
    fn unknown_joint_is_named_with_file_and_line() {
        let text = "<behavior robot=\"T1\" name=\"x\">\n  <slot delta=\"0.1\">\n    <move joint=\"Left_Knee\" angle=\"3\"/>\n  </slot>\n</behavior>\n";
        let e = load(text).unwrap_err();
        let s = e.to_string();
        assert_eq!(e.kind(), crate::SkillErrorKind::BadJoint);
        assert!(s.starts_with("test.xml:3:"), "{s}");
        assert!(
            s.contains("Left_Knee") && s.contains("Left_Knee_Pitch"),
            "{s}"
        );
    }

    #[test]
    fn bad_input_is_refused_with_what_was_expected() {
        let cases = [
            (
                r#"<behavior robot="Nao" name="x"><slot delta="1"/></behavior>"#,
                "expected robot=\"T1\"",
            ),
            (
                r#"<behavior robot="T1" name="x"><slot delta="1" kp="-3"/></behavior>"#,
                "kp",
            ),
            (
                r#"<behavior robot="T1" name="x"><slot delta="1"><move joint="Waist" angle="1" ki="2"/></slot></behavior>"#,
                "unexpected attribute `ki`",
            ),
            (
                r#"<behavior robot="T1" name="x"><slot delta="1"><move joint="Waist" angle="1"/><move joint="Waist" angle="2"/></slot></behavior>"#,
                "twice",
            ),
            (
                r#"<behavior robot="T1" name="x"><slot delta="a"/></behavior>"#,
                "expected a number",
            ),
            (
                r#"<behavior robot="T1" name="x"><slot><move joint="Waist" angle="1"/></slot></behavior>"#,
                "expected attribute `delta`",
            ),
            (
                r#"<behavior robot="T1" name="x" type="CPGBehavior"></behavior>"#,
                "SlotBehavior",
            ),
        ];
        for (text, want) in cases {
            let e = load(text).unwrap_err().to_string();
            assert!(e.contains(want), "{text}\n -> {e}");
            assert!(e.starts_with("test.xml:1:"), "{e}");
        }
    }

    #[test]
    fn player_interpolates_per_cycle_with_the_slot_gains() {
        let b = load(GETUP).unwrap();
        let mut p = T1Player::new(&b).unwrap();
        let sensed = [0.0; T1_JOINT_COUNT];
        let lk = t1_joint_index("Left_Knee_Pitch").unwrap();
        let rk = t1_joint_index("Right_Knee_Pitch").unwrap();
        let waist = t1_joint_index("Waist").unwrap();
        let head = t1_joint_index("Head_pitch").unwrap();
        let hip = t1_joint_index("Left_Hip_Pitch").unwrap();
        // Slot 0: 0.1 s = 5 cycles from 0 to 90 deg: 18 deg per cycle, look-ahead one cycle.
        let c = p.step(&sensed).to_vec();
        assert!((c[lk].q_rad - 18f64.to_radians()).abs() < 1e-12);
        assert!((c[lk].dq_rad_s - 90f64.to_radians() / 0.1).abs() < 1e-9);
        assert_eq!((c[lk].kp, c[lk].kd), (200.0, 4.0));
        assert_eq!((c[rk].kp, c[rk].kd), (300.0, 4.0));
        // An unnamed joint holds the sensed angle with the prepare stand's gains.
        assert_eq!(c[hip].q_rad, 0.0);
        assert_eq!((c[hip].kp, c[hip].kd), (350.0, 7.5));
        for _ in 0..4 {
            p.step(&sensed);
        }
        let c = p.commands().to_vec();
        assert!((c[lk].q_rad - 90f64.to_radians()).abs() < 1e-12);
        assert_eq!(c[lk].dq_rad_s, 0.0);
        assert!(!p.finished());
        // Slot 1 (0.05 s: 2.5 cycles), then the zero-delta slot 2 at once.
        p.step(&sensed);
        let c = p.commands().to_vec();
        assert!((c[waist].q_rad - 4f64.to_radians()).abs() < 1e-12);
        assert_eq!(c[waist].kp, 100.0, "no gains named: the prepare stand's");
        assert!((c[lk].q_rad - 90f64.to_radians()).abs() < 1e-12, "sticky");
        p.step(&sensed);
        p.step(&sensed);
        let c = p.commands().to_vec();
        assert!((c[waist].q_rad - 10f64.to_radians()).abs() < 1e-12);
        assert_eq!(c[head].q_rad, 0.0);
        assert!(!p.finished());
        // Slot 1 ends at 0.15 s: the next cycle enters slot 2, which takes no time.
        p.step(&sensed);
        let c = p.commands().to_vec();
        assert!((c[head].q_rad - 20f64.to_radians()).abs() < 1e-12);
        assert!(p.finished());
        assert_eq!(p.cycles(), 9);
        assert!(c.iter().all(|c| c.dq_rad_s == 0.0));
    }

    #[test]
    fn player_clamps_targets_and_refuses_other_dialects() {
        let b = t1_pose_behavior("P", 0.02, &[(14, 500.0, 10.0, 1.0)]);
        let mut p = T1Player::new(&b).unwrap();
        let c = p.step(&[0.0; 23]);
        assert_eq!(c[14].q_rad, 2.34);
        let nao = Behavior::from_str(
            r#"<behavior name="N" type="SlotBehavior"><slot delta="1"><move id="3" angle="2"/></slot></behavior>"#,
            "n.xml",
        )
        .unwrap();
        assert!(T1Player::new(&nao).is_err());
    }
}
