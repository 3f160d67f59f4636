//! Golden traces of the T1 on RCSSServerMJ: what the server did, cycle by cycle, as CSV.
//!
//! A file starts with `# key: value` lines (what was played, the server, its version, the
//! command that recorded it, the beam), then a header row, then one row per 20 ms cycle:
//!
//! * `cycle` (0-based), `time_s` (time of the state, s, from the beam: row k is 0.02 (k+1)),
//!   `phase` (what the script was doing);
//! * per joint in effector order `cmd_<eff>_{q_deg,dq_deg_s,kp,kd,tau_nm}`: the command of
//!   this row, exactly as the server parsed it (4 decimals on the wire);
//! * the state that command produced: `torso_{x,y,z}_m`, `torso_q{w,x,y,z}` (torso frame ->
//!   world, 3 decimals as sent), `<perceptor>_deg` and `<perceptor>_deg_s` per joint (`HJ ax`,
//!   `vx`, 2 decimals), `gyro_{x,y,z}_deg_s`, `acc_{x,y,z}_m_s2` (torso frame).
//!
//! Rows are aligned to the physics: row k's command is the one applied in the physics step
//! that produced row k's state (the first row's includes the beam, applied just before it).
//! On the wire that command was sent two perceptions earlier (the server acts one cycle
//! late, `client.rs`), so replaying a file open loop on another simulator needs no latency
//! model: apply row k's command in step k with no action delay and compare.

use crate::effector::{WireCommand, write_wire_value};
use crate::joints::{T1_EFFECTORS, T1_JOINTS, T1_PERCEPTORS};
use crate::percept::Perception;
use skillopt_simspark::tracecsv::{self, Reader, write_num as num};

/// The file form (meta lines, header, `cycle,time_s,phase` rows, compact numbers) is
/// SimSpark's golden traces': shared, not copied.
pub use skillopt_simspark::tracecsv::TraceError;

/// What a T1 is doing at the end of a trace.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Torso origin at or above 0.5 m, up axis within 45 deg of vertical (docs/t1.md's up
    /// rule for the T1: 3/4 of the prepare stand's 0.664 m, at most a half squat).
    Up,
    /// Lying, the torso's up axis pointing backwards (it fell on its back).
    Back,
    /// Lying, the up axis pointing forwards.
    Front,
    /// Neither (kneeling, sitting, on a side).
    Other,
}

impl Outcome {
    /// From the torso origin height and orientation (w x y z), for a robot beamed facing
    /// `yaw_deg`.
    pub fn of(z_m: f64, q: [f64; 4], yaw_deg: f64) -> Outcome {
        let [w, x, y, zq] = q;
        // The torso's z axis in the world.
        let up = [
            2.0 * (x * zq + w * y),
            2.0 * (y * zq - w * x),
            1.0 - 2.0 * (x * x + y * y),
        ];
        let (s, c) = yaw_deg.to_radians().sin_cos();
        let forward = up[0] * c + up[1] * s;
        if z_m >= 0.5 && up[2] >= std::f64::consts::FRAC_1_SQRT_2 {
            Outcome::Up
        } else if up[2] < 0.5 && forward < -0.7 {
            Outcome::Back
        } else if up[2] < 0.5 && forward > 0.7 {
            Outcome::Front
        } else {
            Outcome::Other
        }
    }

    /// Lower-case name (`up`, `back`, `front`, `other`).
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Up => "up",
            Outcome::Back => "back",
            Outcome::Front => "front",
            Outcome::Other => "other",
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct TraceRow {
    pub cycle: u32,
    pub time_s: f64,
    pub phase: String,
    /// 23 commands, effector order.
    pub cmd: Vec<WireCommand>,
    pub torso_pos_m: [f64; 3],
    pub torso_quat_wxyz: [f64; 4],
    pub joint_deg: Vec<f64>,
    pub joint_vel_deg_s: Vec<f64>,
    pub gyro_deg_s: [f64; 3],
    pub acc_m_s2: [f64; 3],
}

impl TraceRow {
    /// The row of `cmd` and the state it produced (`p`); missing fields become NaN.
    pub fn new(
        cycle: u32,
        time_s: f64,
        phase: &str,
        cmd: &[WireCommand],
        p: &Perception,
    ) -> TraceRow {
        let nan = f64::NAN;
        TraceRow {
            cycle,
            time_s,
            phase: phase.to_string(),
            cmd: cmd.to_vec(),
            torso_pos_m: p.torso_pos_m.unwrap_or([nan; 3]),
            torso_quat_wxyz: p.torso_quat_wxyz.unwrap_or([nan; 4]),
            joint_deg: p.joint_deg.iter().map(|a| a.unwrap_or(nan)).collect(),
            joint_vel_deg_s: p.joint_vel_deg_s.iter().map(|a| a.unwrap_or(nan)).collect(),
            gyro_deg_s: p.gyro_deg_s.unwrap_or([nan; 3]),
            acc_m_s2: p.accel_m_s2.unwrap_or([nan; 3]),
        }
    }

    /// World z of the torso's up axis.
    pub fn torso_up_z(&self) -> f64 {
        let [_, x, y, _] = self.torso_quat_wxyz;
        1.0 - 2.0 * (x * x + y * y)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// `# key: value` lines, in order.
    pub meta: Vec<(String, String)>,
    pub rows: Vec<TraceRow>,
}

/// The 5 command fields per joint.
pub const CMD_FIELDS: [&str; 5] = ["q_deg", "dq_deg_s", "kp", "kd", "tau_nm"];

pub fn header() -> Vec<String> {
    let mut h: Vec<String> = ["cycle", "time_s", "phase"].map(String::from).to_vec();
    for e in T1_EFFECTORS {
        for f in CMD_FIELDS {
            h.push(format!("cmd_{e}_{f}"));
        }
    }
    for c in [
        "torso_x_m",
        "torso_y_m",
        "torso_z_m",
        "torso_qw",
        "torso_qx",
        "torso_qy",
        "torso_qz",
    ] {
        h.push(c.into());
    }
    h.extend(T1_PERCEPTORS.iter().map(|p| format!("{p}_deg")));
    h.extend(T1_PERCEPTORS.iter().map(|p| format!("{p}_deg_s")));
    for c in [
        "gyro_x_deg_s",
        "gyro_y_deg_s",
        "gyro_z_deg_s",
        "acc_x_m_s2",
        "acc_y_m_s2",
        "acc_z_m_s2",
    ] {
        h.push(c.into());
    }
    h
}

impl Trace {
    pub fn meta(&self, key: &str) -> Option<&str> {
        tracecsv::meta_value(&self.meta, key)
    }

    /// `# beam: x y yaw_deg` (where the server put the robot before row 0).
    pub fn beam(&self) -> Option<(f64, f64, f64)> {
        let v: Vec<f64> = self
            .meta("beam")?
            .split_whitespace()
            .map(|s| s.parse().ok())
            .collect::<Option<_>>()?;
        match v[..] {
            [x, y, yaw] => Some((x, y, yaw)),
            _ => None,
        }
    }

    pub fn to_csv(&self) -> String {
        let mut out = String::with_capacity(self.rows.len() * 1600);
        tracecsv::write_head(&mut out, &self.meta, &header());
        for r in &self.rows {
            tracecsv::write_row_start(&mut out, r.cycle, r.time_s, &r.phase);
            for c in &r.cmd {
                for v in c.fields() {
                    out.push(',');
                    write_wire_value(&mut out, v);
                }
            }
            for &v in r.torso_pos_m.iter().chain(&r.torso_quat_wxyz) {
                out.push(',');
                num(&mut out, v, 3);
            }
            for &v in r
                .joint_deg
                .iter()
                .chain(&r.joint_vel_deg_s)
                .chain(&r.gyro_deg_s)
                .chain(&r.acc_m_s2)
            {
                out.push(',');
                num(&mut out, v, 2);
            }
            out.push('\n');
        }
        out
    }

    /// Reads a trace written by [`Trace::to_csv`]; errors name the file and line.
    pub fn parse_csv(text: &str, file: &str) -> Result<Trace, TraceError> {
        let mut r = Reader::new(text, file)?;
        let hline = r.header_line;
        let want = header();
        let got: Vec<&str> = r.header.split(',').collect();
        if got != want {
            let first_bad = want
                .iter()
                .zip(&got)
                .position(|(a, b)| a != b)
                .unwrap_or(want.len().min(got.len()));
            return Err(r.err(
                hline,
                format!(
                    "header: expected the T1 trace's {} columns, got {}; first difference at column {} (expected `{}`)",
                    want.len(),
                    got.len(),
                    first_bad + 1,
                    want.get(first_bad).map_or("", |s| s.as_str())
                ),
            ));
        }
        let meta = std::mem::take(&mut r.meta);
        let mut rows = Vec::new();
        for row in r.rows(&want) {
            let mut row = row?;
            let cycle = row.cycle()?;
            let c = row.take(5 * T1_JOINTS)?;
            let cmd = c
                .chunks(5)
                .map(|c| WireCommand {
                    q_deg: c[0],
                    dq_deg_s: c[1],
                    kp: c[2],
                    kd: c[3],
                    tau_nm: c[4],
                })
                .collect();
            let t = row.take(7)?;
            let joint_deg = row.take(T1_JOINTS)?;
            let joint_vel_deg_s = row.take(T1_JOINTS)?;
            let ga = row.take(6)?;
            rows.push(TraceRow {
                cycle,
                time_s: row.time_s()?,
                phase: row.phase().to_string(),
                cmd,
                torso_pos_m: [t[0], t[1], t[2]],
                torso_quat_wxyz: [t[3], t[4], t[5], t[6]],
                joint_deg,
                joint_vel_deg_s,
                gyro_deg_s: [ga[0], ga[1], ga[2]],
                acc_m_s2: [ga[3], ga[4], ga[5]],
            });
        }
        if rows.is_empty() {
            return Err(TraceError {
                file: file.to_string(),
                line: hline,
                what: "no rows after the header".into(),
            });
        }
        Ok(Trace { meta, rows })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::effector::wire_commands;

    fn row(k: u32) -> TraceRow {
        let cmd = wire_commands(&skillopt_sim::t1::prepare_stand_commands()).unwrap();
        TraceRow {
            cycle: k,
            time_s: 0.02 * (k + 1) as f64,
            phase: "stand".into(),
            cmd,
            torso_pos_m: [-5.002, 0.0, 0.673],
            torso_quat_wxyz: [0.999, -0.0, 0.006, -0.0],
            // Values as the wire has them (2 decimals; k / 100 is the nearest f64 to the decimal).
            joint_deg: (0..T1_JOINTS)
                .map(|i| (i as f64 * 125.0 - 301.0) / 100.0)
                .collect(),
            joint_vel_deg_s: (0..T1_JOINTS).map(|i| -(i as f64) * 10.5).collect(),
            gyro_deg_s: [0.0, 7.31, -0.16],
            acc_m_s2: [8.0, -0.0, 0.31],
        }
    }

    #[test]
    fn csv_round_trip_is_exact_at_the_recorded_precision() {
        let t = Trace {
            meta: vec![
                ("trace".into(), "test".into()),
                ("beam".into(), "-5 0 0".into()),
            ],
            rows: vec![row(0), row(1)],
        };
        let csv = t.to_csv();
        let back = Trace::parse_csv(&csv, "t.csv").unwrap();
        // -0.0 is written as 0: equal as numbers.
        assert_eq!(back, t);
        assert_eq!(back.beam(), Some((-5.0, 0.0, 0.0)));
        assert!(csv.contains(",14.3239,0,40,0.5,0,"), "compact numbers");
        assert_eq!(header().len(), 3 + 115 + 7 + 46 + 6);
    }

    #[test]
    fn bad_files_name_the_line_and_what_was_expected() {
        let t = Trace {
            meta: vec![("trace".into(), "x".into())],
            rows: vec![row(0)],
        };
        let csv = t.to_csv();
        let e = Trace::parse_csv(&csv.replace(",stand,0,", ",stand,x0,"), "b.csv").unwrap_err();
        assert_eq!((e.file.as_str(), e.line), ("b.csv", 3));
        assert!(
            e.what.contains("cmd_he1_q_deg") && e.what.contains("`x0`"),
            "{e}"
        );
        let e = Trace::parse_csv(&(csv.clone() + "1,2,3\n"), "c.csv").unwrap_err();
        assert!(e.what.contains("fields"), "{e}");
        assert_eq!(e.line, 4);
        let e = Trace::parse_csv(&csv.replace("cmd_he2_kp", "cmd_he2_kP"), "d.csv").unwrap_err();
        assert_eq!(e.line, 2);
        assert!(e.what.contains("`cmd_he2_kp`"), "{e}");
        let e = Trace::parse_csv("# a: b\n", "e.csv").unwrap_err();
        assert!(e.what.contains("no header"), "{e}");
        let e = Trace::parse_csv("# oops\n", "f.csv").unwrap_err();
        assert!(e.what.contains("# key: value"), "{e}");
    }

    #[test]
    fn outcomes_from_poses() {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(Outcome::of(0.66, [1.0, 0.0, 0.0, 0.0], 0.0), Outcome::Up);
        // Pitched back 90 deg about y (-90: the up axis to -x).
        assert_eq!(Outcome::of(0.02, [h, 0.0, -h, 0.0], 0.0), Outcome::Back);
        assert_eq!(Outcome::of(0.13, [h, 0.0, h, 0.0], 0.0), Outcome::Front);
        // Facing -x (yaw 180), the same pitch is a front fall.
        assert_eq!(Outcome::of(0.02, [h, 0.0, -h, 0.0], 180.0), Outcome::Front);
        // On a side.
        assert_eq!(Outcome::of(0.1, [h, h, 0.0, 0.0], 0.0), Outcome::Other);
        // Upright but low (kneeling).
        assert_eq!(Outcome::of(0.3, [1.0, 0.0, 0.0, 0.0], 0.0), Outcome::Other);
        assert_eq!(Outcome::Back.name(), "back");
    }
}
