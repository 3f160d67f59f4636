//! Golden traces: what the real SimSpark did, cycle by cycle, as CSV.
//!
//! A file starts with `# key: value` lines (robot type, what was played, the server and the
//! command that recorded it), then a header row, then one row per 20 ms step:
//!
//! * `cycle`, `time_s` (time of the state, s, counted from row 0: the server's own clock
//!   starts whenever the server did), `phase` (what the agent was doing);
//! * `cmd_<joint>_rad_s`: the speeds sent for this step (skill-id order, SimSpark's sign
//!   convention), quantized to 1e-4 rad/s before they were sent, so the file holds exactly
//!   what the server got;
//! * the state after this step: `<joint>_deg` (HJ), `torso_{x,y,z}_m`, `torso_q{w,x,y,z}`,
//!   `torso_up_z` (monitor ground truth, `torso_exact` 1 when the message carried the
//!   transform), `gyro_{x,y,z}_deg_s`, `acc_{x,y,z}_m_s2` (torso frame: x right, y forward,
//!   z up), `<foot>_f{x,y,z}_n` (FRP force per foot/toe; 0 without contact);
//! * optionally (traces recorded since session 8) the foot boxes' poses from the monitor:
//!   `{lfoot,rfoot}_{x,y,z}_m`, `{lfoot,rfoot}_q{w,x,y,z}` (the box centre and orientation).
//!
//! Row 0 is the start state (its command: the last one of the setup before it). The
//! command of row k was computed by the agent from the percept of row k-2's state: SimSpark
//! applies a command one step after the percept it answers (see `record.rs`).

use crate::monitor::BodyPose;
use crate::percept::{FOOT_NAMES, Percept};
use crate::tracecsv::{self, Reader, write_num as num};
use skillopt_sim::JOINT_NAMES_BY_ID;
use std::fmt::Write;

pub use crate::tracecsv::TraceError;

/// Commands are quantized to this step (rad/s) before they are sent and recorded.
pub const CMD_QUANTUM_RAD_S: f64 = 1e-4;
const CMD_PER_RAD_S: f64 = 1e4;

/// Rounds to 4 decimals: the nearest f64 to the decimal, so the CSV text reads back exactly.
pub fn quantize_cmd(v: f64) -> f64 {
    let q = (v * CMD_PER_RAD_S).round() / CMD_PER_RAD_S;
    if q == 0.0 { 0.0 } else { q }
}

#[derive(Debug, Clone, PartialEq)]
pub struct TraceRow {
    pub cycle: u32,
    pub time_s: f64,
    pub phase: String,
    pub cmd_rad_s: Vec<f64>,
    pub joint_deg: Vec<f64>,
    pub torso_pos_m: [f64; 3],
    pub torso_quat_wxyz: [f64; 4],
    pub torso_up_z: f64,
    pub torso_exact: bool,
    pub gyro_deg_s: [f64; 3],
    pub acc_m_s2: [f64; 3],
    /// Per foot of [`FOOT_NAMES`] the robot has (2, or 4 for type 4).
    pub foot_force_n: Vec<[f64; 3]>,
    /// Left and right foot box pose (centre, orientation), when the trace has them.
    pub foot_pose: Option<[FootPose; 2]>,
}

/// A foot box's pose in the world (monitor ground truth).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FootPose {
    pub pos_m: [f64; 3],
    pub quat_wxyz: [f64; 4],
}

/// The optional foot-pose columns, after the force columns.
pub const FOOT_POSE_BODIES: [&str; 2] = ["lfoot", "rfoot"];

fn foot_pose_header() -> impl Iterator<Item = String> {
    FOOT_POSE_BODIES.iter().flat_map(|b| {
        ["x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"].map(move |c| format!("{b}_{c}"))
    })
}

impl TraceRow {
    /// The row of a state: `percept` and `torso` describe the same state.
    pub fn from_state(
        cycle: u32,
        phase: &str,
        cmd_rad_s: &[f64],
        percept: &Percept,
        torso: Option<BodyPose>,
        foot_poses: Option<[Option<BodyPose>; 2]>,
        num_joints: usize,
    ) -> TraceRow {
        let nan3 = [f64::NAN; 3];
        let feet = if num_joints > 22 { 4 } else { 2 };
        TraceRow {
            cycle,
            time_s: percept.time_s,
            phase: phase.to_string(),
            cmd_rad_s: cmd_rad_s.to_vec(),
            joint_deg: percept.joints_deg(num_joints).collect(),
            torso_pos_m: torso.map_or(nan3, |t| t.pos_m),
            torso_quat_wxyz: torso.map_or([f64::NAN; 4], |t| t.quat_wxyz),
            torso_up_z: torso.map_or(f64::NAN, |t| t.up_z),
            torso_exact: torso.is_some_and(|t| t.exact),
            gyro_deg_s: percept.gyro_deg_s.unwrap_or(nan3),
            acc_m_s2: percept.accel_m_s2.unwrap_or(nan3),
            foot_force_n: percept.foot[..feet]
                .iter()
                .map(|f| f.map_or([0.0; 3], |f| f.force_n))
                .collect(),
            foot_pose: foot_poses.map(|f| {
                f.map(|p| FootPose {
                    pos_m: p.map_or(nan3, |p| p.pos_m),
                    quat_wxyz: p.map_or([f64::NAN; 4], |p| p.quat_wxyz),
                })
            }),
        }
    }

    pub fn is_up(&self) -> bool {
        self.torso_pos_m[2] > 0.30 && self.torso_up_z > 0.866
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// `# key: value` lines, in order.
    pub meta: Vec<(String, String)>,
    pub robot_type: u8,
    pub num_joints: usize,
    pub rows: Vec<TraceRow>,
}

pub fn header(num_joints: usize) -> Vec<String> {
    let mut h: Vec<String> = ["cycle", "time_s", "phase"].map(String::from).to_vec();
    let names = &JOINT_NAMES_BY_ID[..num_joints];
    h.extend(names.iter().map(|n| format!("cmd_{n}_rad_s")));
    h.extend(names.iter().map(|n| format!("{n}_deg")));
    for c in [
        "torso_x_m",
        "torso_y_m",
        "torso_z_m",
        "torso_qw",
        "torso_qx",
        "torso_qy",
        "torso_qz",
        "torso_up_z",
        "torso_exact",
        "gyro_x_deg_s",
        "gyro_y_deg_s",
        "gyro_z_deg_s",
        "acc_x_m_s2",
        "acc_y_m_s2",
        "acc_z_m_s2",
    ] {
        h.push(c.into());
    }
    let feet = if num_joints > 22 { 4 } else { 2 };
    for f in &FOOT_NAMES[..feet] {
        for a in ["x", "y", "z"] {
            h.push(format!("{f}_f{a}_n"));
        }
    }
    h
}

impl Trace {
    pub fn meta(&self, key: &str) -> Option<&str> {
        tracecsv::meta_value(&self.meta, key)
    }

    /// Whether the rows carry the foot poses (all of them or none: [`Trace::to_csv`] writes
    /// NaN for a row without).
    pub fn has_foot_poses(&self) -> bool {
        self.rows.iter().any(|r| r.foot_pose.is_some())
    }

    pub fn to_csv(&self) -> String {
        let mut out = String::with_capacity(self.rows.len() * 640);
        let poses = self.has_foot_poses();
        let mut h = header(self.num_joints);
        if poses {
            h.extend(foot_pose_header());
        }
        tracecsv::write_head(&mut out, &self.meta, &h);
        for r in &self.rows {
            tracecsv::write_row_start(&mut out, r.cycle, r.time_s, &r.phase);
            for &v in &r.cmd_rad_s {
                out.push(',');
                num(&mut out, v, 4);
            }
            for &v in &r.joint_deg {
                out.push(',');
                num(&mut out, v, 2);
            }
            for &v in r
                .torso_pos_m
                .iter()
                .chain(&r.torso_quat_wxyz)
                .chain([&r.torso_up_z])
            {
                out.push(',');
                num(&mut out, v, 5);
            }
            let _ = write!(out, ",{}", r.torso_exact as u8);
            for &v in r.gyro_deg_s.iter().chain(&r.acc_m_s2) {
                out.push(',');
                num(&mut out, v, 2);
            }
            for f in &r.foot_force_n {
                for &v in f {
                    out.push(',');
                    num(&mut out, v, 2);
                }
            }
            if poses {
                let nan = FootPose {
                    pos_m: [f64::NAN; 3],
                    quat_wxyz: [f64::NAN; 4],
                };
                for p in r.foot_pose.unwrap_or([nan; 2]) {
                    for &v in p.pos_m.iter().chain(&p.quat_wxyz) {
                        out.push(',');
                        num(&mut out, v, 6);
                    }
                }
            }
            out.push('\n');
        }
        out
    }

    /// Reads a trace written by [`Trace::to_csv`]; errors name the file and line.
    pub fn parse_csv(text: &str, file: &str) -> Result<Trace, TraceError> {
        let mut r = Reader::new(text, file)?;
        let hline = r.header_line;
        let robot_type: u8 = tracecsv::meta_value(&r.meta, "robot_type")
            .and_then(|v| v.parse().ok())
            .filter(|t| *t <= 4)
            .ok_or_else(|| {
                r.err(
                    hline,
                    "no `# robot_type: 0-4` line before the header".into(),
                )
            })?;
        let num_joints = if robot_type == 4 { 24 } else { 22 };
        let mut want = header(num_joints);
        let got: Vec<&str> = r.header.split(',').collect();
        let base = want.len();
        let poses = got.len() > base;
        if poses {
            want.extend(foot_pose_header());
        }
        if got != want {
            return Err(r.err(
                hline,
                format!(
                    "header does not match robot type {robot_type}'s columns (expected {} columns starting `{}`, got {})",
                    want.len(),
                    want[..4].join(","),
                    got.len()
                ),
            ));
        }
        let feet = (base - 3 - 2 * num_joints - 15) / 3;
        let meta = std::mem::take(&mut r.meta);
        let mut rows = Vec::new();
        for row in r.rows(&want) {
            let mut row = row?;
            let cycle = row.cycle()?;
            let cmd = row.take(num_joints)?;
            let joints = row.take(num_joints)?;
            let t = row.take(8)?;
            let exact = row.take(1)?[0] != 0.0;
            let ga = row.take(6)?;
            let ff = row.take(3 * feet)?;
            let foot_pose = if poses {
                let v = row.take(14)?;
                let p = |k: usize| FootPose {
                    pos_m: [v[k], v[k + 1], v[k + 2]],
                    quat_wxyz: [v[k + 3], v[k + 4], v[k + 5], v[k + 6]],
                };
                Some([p(0), p(7)])
            } else {
                None
            };
            rows.push(TraceRow {
                cycle,
                time_s: row.time_s()?,
                phase: row.phase().to_string(),
                cmd_rad_s: cmd,
                joint_deg: joints,
                torso_pos_m: [t[0], t[1], t[2]],
                torso_quat_wxyz: [t[3], t[4], t[5], t[6]],
                torso_up_z: t[7],
                torso_exact: exact,
                gyro_deg_s: [ga[0], ga[1], ga[2]],
                acc_m_s2: [ga[3], ga[4], ga[5]],
                foot_force_n: ff.chunks(3).map(|c| [c[0], c[1], c[2]]).collect(),
                foot_pose,
            });
        }
        Ok(Trace {
            meta,
            robot_type,
            num_joints,
            rows,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(nj: usize) -> TraceRow {
        TraceRow {
            cycle: 3,
            time_s: 1.24,
            phase: "skill".into(),
            cmd_rad_s: (0..nj)
                .map(|i| quantize_cmd(i as f64 * 0.123456 - 1.0))
                .collect(),
            joint_deg: (0..nj).map(|i| i as f64 * 1.25 - 3.0).collect(),
            torso_pos_m: [-5.0, 0.01234, 0.38387],
            torso_quat_wxyz: [1.0, 0.0, -0.00123, 0.0],
            torso_up_z: 0.99999,
            torso_exact: true,
            gyro_deg_s: [0.5, -0.25, 0.0],
            acc_m_s2: [0.0, 0.01, 9.81],
            foot_force_n: vec![[0.0, 0.5, 22.59]; if nj > 22 { 4 } else { 2 }],
            foot_pose: None,
        }
    }

    #[test]
    fn csv_round_trip_is_exact_at_the_recorded_precision() {
        for nj in [22, 24] {
            let t = Trace {
                meta: vec![
                    ("trace".into(), "test".into()),
                    ("robot_type".into(), if nj == 24 { "4" } else { "1" }.into()),
                ],
                robot_type: if nj == 24 { 4 } else { 1 },
                num_joints: nj,
                rows: vec![row(nj), row(nj)],
            };
            let csv = t.to_csv();
            let back = Trace::parse_csv(&csv, "t.csv").unwrap();
            assert_eq!(back, t);
            assert!(csv.contains(",-1,"), "compact numbers: {csv}");
            // With the feet's poses (6 decimals: the monitor's precision near the centre).
            let mut t = t;
            for r in &mut t.rows {
                r.foot_pose = Some([
                    FootPose {
                        pos_m: [-4.975123, 0.055, 0.009876],
                        quat_wxyz: [0.999962, 0.0, -0.008727, 0.0],
                    },
                    FootPose {
                        pos_m: [-4.975, -0.055, 0.01],
                        quat_wxyz: [1.0, 0.0, 0.0, 0.0],
                    },
                ]);
            }
            let csv = t.to_csv();
            assert!(csv.contains(",rfoot_qz\n"), "{csv}");
            assert_eq!(Trace::parse_csv(&csv, "t.csv").unwrap(), t);
            let cut = csv.replace(",rfoot_qz\n", "\n");
            let e = Trace::parse_csv(&cut, "u.csv").unwrap_err();
            assert!(e.what.contains("header"), "{e}");
        }
    }

    #[test]
    fn bad_files_name_the_line_and_what_was_expected() {
        let e = Trace::parse_csv("# robot_type: 7\ncycle\n", "a.csv").unwrap_err();
        assert_eq!((e.file.as_str(), e.line), ("a.csv", 2));
        assert!(e.what.contains("robot_type"), "{e}");
        let t = Trace {
            meta: vec![("robot_type".into(), "0".into())],
            robot_type: 0,
            num_joints: 22,
            rows: vec![row(22)],
        };
        let csv = t.to_csv().replace(",skill,-1,", ",skill,x1,");
        let e = Trace::parse_csv(&csv, "b.csv").unwrap_err();
        assert_eq!(e.line, 3);
        assert!(
            e.what.contains("cmd_hj1_rad_s") && e.what.contains("`x1`"),
            "{e}"
        );
        let csv = t.to_csv() + "1,2,3\n";
        assert!(
            Trace::parse_csv(&csv, "c.csv")
                .unwrap_err()
                .what
                .contains("fields")
        );
    }
}
