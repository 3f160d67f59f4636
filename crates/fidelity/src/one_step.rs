//! One-step comparisons: skillopt's world put into SimSpark's state of row k, stepped once with
//! row k+1's command, and compared with row k+1.
//!
//! An open-loop replay accumulates every difference, so after the first contact event it
//! compares two different motions. A one-step error does not accumulate: it is the difference
//! of the two simulators' dynamics at one state, so it says which joint (or the torso) is
//! pushed differently, and in which rows. SimSpark steps ODE once per 20 ms cycle with its
//! exact LCP solver (`dWorldStep`) and keeps no solver state between steps, so the state of a
//! row is its positions and velocities, and both are in the trace: positions directly (torso to
//! 1e-5 m and 1e-5 per quaternion component, joints to 0.01 deg), velocities as the difference
//! of two rows over 20 ms, which is exactly what ODE's semi-implicit Euler step integrated
//! (x_k = x_{k-1} + h v_k), up to those roundings (joint speeds to about 0.5 deg/s).

use crate::{FidelityError, NamedTrace};
use serde::Serialize;
use skillopt_sim::quat::qmul;
use skillopt_sim::{KinematicState, PhysicsSettings, World};
use skillopt_simspark::trace::TraceRow;

/// SimSpark's cycle, s.
const H_S: f64 = 0.02;

/// One row's errors: skillopt's state after the step minus SimSpark's row.
#[derive(Debug, Clone, Serialize)]
pub struct StepError {
    /// The row compared (the step's command and result).
    pub row: usize,
    pub phase: String,
    /// Per joint, deg (skill id order).
    pub joint_err_deg: Vec<f64>,
    /// Torso centre, m.
    pub torso_err_m: [f64; 3],
    /// Angle between the two torso orientations, deg.
    pub torso_rot_err_deg: f64,
    /// What SimSpark's joint moved in this step, deg (for scale).
    pub joint_moved_deg: Vec<f64>,
    /// Gyro (torso frame, deg/s) after the step: skillopt, SimSpark.
    pub gyro_deg_s: [[f64; 3]; 2],
    /// Vertical force on the left and right foot after the step, N: skillopt, SimSpark.
    pub foot_fz_n: [[f64; 2]; 2],
}

/// A trace's one-step errors.
#[derive(Debug, Clone, Serialize)]
pub struct OneStep {
    pub name: String,
    pub joint_names: Vec<String>,
    pub steps: Vec<StepError>,
}

/// Summary over a range of rows.
#[derive(Debug, Clone, Serialize)]
pub struct OneStepSummary {
    pub name: String,
    pub rows: usize,
    /// RMS over rows and joints, deg.
    pub joint_rms_deg: f64,
    /// Per joint RMS over rows, deg.
    pub per_joint_rms_deg: Vec<f64>,
    /// RMS of the torso centre's error, mm.
    pub torso_rms_mm: f64,
    /// RMS of the torso orientation error, deg.
    pub torso_rot_rms_deg: f64,
    /// RMS of the gyro's error (torso angular velocity after the step, all axes), deg/s.
    pub gyro_rms_deg_s: f64,
}

fn quat_conj(q: [f64; 4]) -> [f64; 4] {
    [q[0], -q[1], -q[2], -q[3]]
}

/// The rotation vector (axis times angle, rad) of `q`, taking the short way round.
fn quat_log(q: [f64; 4]) -> [f64; 3] {
    let q = if q[0] < 0.0 {
        [-q[0], -q[1], -q[2], -q[3]]
    } else {
        q
    };
    let s = (q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    if s < 1e-12 {
        return [2.0 * q[1], 2.0 * q[2], 2.0 * q[3]];
    }
    let angle = 2.0 * s.atan2(q[0]);
    [q[1] / s * angle, q[2] / s * angle, q[3] / s * angle]
}

/// Angle between two orientations, deg.
pub fn rotation_between_deg(a: [f64; 4], b: [f64; 4]) -> f64 {
    let d = quat_log(qmul(a, quat_conj(b)));
    (d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
        .sqrt()
        .to_degrees()
}

/// SimSpark's state at `row` (velocities from `prev` to `row`); the motors hold `row`'s
/// command, as SimSpark's do until the next one.
pub fn state_of_rows(prev: &TraceRow, row: &TraceRow) -> KinematicState {
    let p = row.torso_pos_m;
    let p0 = prev.torso_pos_m;
    // ODE integrates q_k = q_{k-1} + h/2 w_k q_{k-1} (then normalizes): the world-axes
    // angular velocity is the rotation from q_{k-1} to q_k over h.
    let w = quat_log(qmul(row.torso_quat_wxyz, quat_conj(prev.torso_quat_wxyz)));
    KinematicState {
        torso_pos_m: p,
        torso_quat_wxyz: row.torso_quat_wxyz,
        torso_linvel_m_s: [
            (p[0] - p0[0]) / H_S,
            (p[1] - p0[1]) / H_S,
            (p[2] - p0[2]) / H_S,
        ],
        torso_angvel_rad_s: [w[0] / H_S, w[1] / H_S, w[2] / H_S],
        joint_rad: row.joint_deg.iter().map(|d| d.to_radians()).collect(),
        joint_rad_s: row
            .joint_deg
            .iter()
            .zip(&prev.joint_deg)
            .map(|(a, b)| (a - b).to_radians() / H_S)
            .collect(),
        motor_rad_s: row.cmd_rad_s.clone(),
    }
}

/// One step from every row in `rows` (row k's state, row k+1's command) on a world with
/// `physics`, robot type and no action delay (the traces are aligned to the physics).
pub fn one_step(
    nt: &NamedTrace,
    physics: PhysicsSettings,
    rows: std::ops::Range<usize>,
) -> Result<OneStep, FidelityError> {
    let t = &nt.trace;
    let fresh = || -> Result<World, FidelityError> {
        let mut w = crate::trace_world(nt, physics)?;
        if crate::starts_from_beam(t) {
            w.set_max_torque(crate::LIMP_TORQUE_NM);
        }
        Ok(w)
    };
    let mut w = fresh()?;
    let joint_names = w.model().joints().iter().map(|j| j.name.clone()).collect();
    let lo = rows.start.max(1);
    let hi = rows.end.min(t.rows.len().saturating_sub(1));
    let mut steps = Vec::with_capacity(hi.saturating_sub(lo));
    for k in lo..hi {
        let (prev, row, next) = (&t.rows[k - 1], &t.rows[k], &t.rows[k + 1]);
        w.set_state(&state_of_rows(prev, row));
        if let Err(err) = w.step(&next.cmd_rad_s) {
            // A state the solver cannot take is a finding, not a reason to stop: start the
            // next row from a fresh world.
            w = fresh()?;
            eprintln!("{}: row {k}: {err}", nt.name);
            continue;
        }
        let p = w.perception();
        let q = w.true_joint_deg();
        let quat = p.torso_quat; // x, y, z, w
        steps.push(StepError {
            row: k + 1,
            phase: next.phase.clone(),
            joint_err_deg: q.iter().zip(&next.joint_deg).map(|(a, b)| a - b).collect(),
            torso_err_m: [
                p.torso_pos_m[0] - next.torso_pos_m[0],
                p.torso_pos_m[1] - next.torso_pos_m[1],
                p.torso_pos_m[2] - next.torso_pos_m[2],
            ],
            torso_rot_err_deg: rotation_between_deg(
                [quat[3], quat[0], quat[1], quat[2]],
                next.torso_quat_wxyz,
            ),
            joint_moved_deg: next
                .joint_deg
                .iter()
                .zip(&row.joint_deg)
                .map(|(a, b)| a - b)
                .collect(),
            gyro_deg_s: [p.gyro_deg_s, next.gyro_deg_s],
            foot_fz_n: [
                [0, 1].map(|s| p.foot_force[s].map_or(0.0, |f| f.force_n[2])),
                [0, 1].map(|s| next.foot_force_n.get(s).map_or(0.0, |f| f[2])),
            ],
        });
    }
    Ok(OneStep {
        name: nt.name.clone(),
        joint_names,
        steps,
    })
}

impl OneStep {
    /// RMS figures over the steps whose row is in `rows`.
    pub fn summary(&self, rows: std::ops::Range<usize>) -> OneStepSummary {
        let sel: Vec<&StepError> = self
            .steps
            .iter()
            .filter(|s| rows.contains(&s.row))
            .collect();
        let n = sel.len().max(1) as f64;
        let nj = self.joint_names.len();
        let mut per_joint = vec![0.0; nj];
        let (mut all, mut torso, mut rot, mut gyro) = (0.0, 0.0, 0.0, 0.0);
        for s in &sel {
            for (j, e) in s.joint_err_deg.iter().enumerate() {
                per_joint[j] += e * e;
                all += e * e;
            }
            torso += s.torso_err_m.iter().map(|e| e * e).sum::<f64>();
            rot += s.torso_rot_err_deg * s.torso_rot_err_deg;
            gyro += (0..3)
                .map(|i| (s.gyro_deg_s[0][i] - s.gyro_deg_s[1][i]).powi(2))
                .sum::<f64>();
        }
        OneStepSummary {
            name: self.name.clone(),
            rows: sel.len(),
            joint_rms_deg: (all / (n * nj.max(1) as f64)).sqrt(),
            per_joint_rms_deg: per_joint.iter().map(|v| (v / n).sqrt()).collect(),
            torso_rms_mm: (torso / n).sqrt() * 1e3,
            torso_rot_rms_deg: (rot / n).sqrt(),
            gyro_rms_deg_s: (gyro / n).sqrt(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_vector_of_a_known_turn() {
        // 90 deg about z.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let v = quat_log([h, 0.0, 0.0, h]);
        assert!((v[2] - std::f64::consts::FRAC_PI_2).abs() < 1e-12, "{v:?}");
        assert!(v[0].abs() < 1e-12 && v[1].abs() < 1e-12);
        assert!((rotation_between_deg([h, 0.0, 0.0, h], [1.0, 0.0, 0.0, 0.0]) - 90.0).abs() < 1e-9);
        // The same rotation written with the opposite sign is 0 deg away.
        assert!(rotation_between_deg([h, 0.0, 0.0, h], [-h, 0.0, 0.0, -h]) < 1e-9);
    }
}
