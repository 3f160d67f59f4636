//! The feet's geometry against SimSpark's: skillopt's world put into a row's state (torso pose
//! and joint angles, [`crate::one_step::state_of_rows`]), its foot boxes compared with the foot
//! Transforms SimSpark's monitor reported for that row (traces recorded since session 8 carry
//! them: `tests/golden/simspark/README.md`).
//!
//! Same joint angles and torso pose, same kinematic tree: the feet must be where SimSpark's
//! are, to the recording's precision (joints 0.01 deg, torso 1e-5), unless ODE's joints give
//! under load (its constraints are soft: ERP 0.2 / CFM 1e-5 by default, so a loaded joint's
//! anchor separates a little), or the geometry differs. Where a foot rests on the ground, its
//! lowest corner says how deep SimSpark's foot sank into it (ODE's soft contact) and whether
//! skillopt's, placed the same way, would touch the ground at all.

use crate::{FidelityError, NamedTrace};
use serde::Serialize;
use skillopt_sim::{FootBox, PhysicsSettings};
use skillopt_simspark::trace::FootPose;

/// One row, one foot.
#[derive(Debug, Clone, Serialize)]
pub struct FootRow {
    pub row: usize,
    pub phase: String,
    /// 0 left, 1 right.
    pub foot: usize,
    /// skillopt's box centre minus SimSpark's, m (world axes).
    pub center_err_m: [f64; 3],
    /// Angle between the two boxes' orientations, deg.
    pub rot_err_deg: f64,
    /// World z of the lowest box corner: skillopt, SimSpark (same box size), m.
    pub lowest_z_m: [f64; 2],
    /// SimSpark's FRP force on this foot, z in the foot's frame, N.
    pub simspark_fz_n: f64,
}

/// A trace's foot geometry in short (both feet, every row with poses).
#[derive(Debug, Clone, Serialize)]
pub struct FeetSummary {
    pub name: String,
    pub rows: usize,
    /// RMS of the foot centre's distance from SimSpark's, mm.
    pub centre_rms_mm: f64,
    /// The largest one, mm, and its row.
    pub centre_worst_mm: f64,
    pub centre_worst_row: usize,
    /// The largest orientation difference, deg.
    pub rot_worst_deg: f64,
}

/// Summary of [`foot_geometry`]'s rows; `None` without foot poses.
pub fn summary(name: &str, rows: &[FootRow]) -> Option<FeetSummary> {
    if rows.is_empty() {
        return None;
    }
    let d = |r: &FootRow| r.center_err_m.iter().map(|e| e * e).sum::<f64>().sqrt() * 1e3;
    let worst = rows.iter().max_by(|a, b| d(a).total_cmp(&d(b)))?;
    Some(FeetSummary {
        name: name.to_string(),
        rows: rows.len() / 2,
        centre_rms_mm: (rows.iter().map(|r| d(r).powi(2)).sum::<f64>() / rows.len() as f64).sqrt(),
        centre_worst_mm: d(worst),
        centre_worst_row: worst.row,
        rot_worst_deg: rows.iter().map(|r| r.rot_err_deg).fold(0.0, f64::max),
    })
}

/// The feet table (Markdown).
pub fn feet_table(rows: &[FeetSummary]) -> String {
    let mut s = String::from(
        "
| trace | rows | foot centre RMS (mm) | worst (mm, row) | worst orientation (deg) |
|---|---|---|---|---|
",
    );
    for r in rows {
        s.push_str(&format!(
            "| {} | {} | {:.2} | {:.2} ({}) | {:.2} |
",
            r.name, r.rows, r.centre_rms_mm, r.centre_worst_mm, r.centre_worst_row, r.rot_worst_deg
        ));
    }
    s.push_str(
        "
Feet: skillopt's foot boxes placed by its kinematics in each row's state against SimSpark's (docs/fidelity.md \"The feet\").\n",
    );
    s
}

/// Rotates `v` by the unit quaternion `q` (w, x, y, z).
fn rotate(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let [w, x, y, z] = q;
    // v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
    let c = [
        y * v[2] - z * v[1],
        z * v[0] - x * v[2],
        x * v[1] - y * v[0],
    ];
    let cc = [
        y * c[2] - z * c[1],
        z * c[0] - x * c[2],
        x * c[1] - y * c[0],
    ];
    [
        v[0] + 2.0 * (w * c[0] + cc[0]),
        v[1] + 2.0 * (w * c[1] + cc[1]),
        v[2] + 2.0 * (w * c[2] + cc[2]),
    ]
}

/// World z of the lowest corner of a box with `half` extents at (`center`, `q`).
pub fn lowest_corner_z(center: [f64; 3], q: [f64; 4], half: [f64; 3]) -> f64 {
    let mut lo = f64::INFINITY;
    for sx in [-1.0, 1.0] {
        for sy in [-1.0, 1.0] {
            for sz in [-1.0, 1.0] {
                let c = rotate(q, [sx * half[0], sy * half[1], sz * half[2]]);
                lo = lo.min(center[2] + c[2]);
            }
        }
    }
    lo
}

/// Every row of `nt` that carries foot poses (rows 1.., both feet); empty for a trace
/// recorded without them.
pub fn foot_geometry(nt: &NamedTrace) -> Result<Vec<FootRow>, FidelityError> {
    let t = &nt.trace;
    let mut w = crate::trace_world(nt, PhysicsSettings::default())?;
    let mut out = Vec::new();
    for k in 1..t.rows.len() {
        let (prev, row) = (&t.rows[k - 1], &t.rows[k]);
        let Some(feet) = row.foot_pose else { continue };
        w.set_state(&crate::one_step::state_of_rows(prev, row));
        let ours: [FootBox; 2] = w.foot_boxes_of(0);
        for (s, (o, p)) in ours.iter().zip(feet).enumerate() {
            let FootPose { pos_m, quat_wxyz } = p;
            out.push(FootRow {
                row: k,
                phase: row.phase.clone(),
                foot: s,
                center_err_m: [0, 1, 2].map(|i| o.center_m[i] - pos_m[i]),
                rot_err_deg: crate::one_step::rotation_between_deg(o.quat_wxyz, quat_wxyz),
                lowest_z_m: [
                    lowest_corner_z(o.center_m, o.quat_wxyz, o.half_extents_m),
                    lowest_corner_z(pos_m, quat_wxyz, o.half_extents_m),
                ],
                simspark_fz_n: row.foot_force_n.get(s).map_or(0.0, |f| f[2]),
            });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lowest_corner_of_a_flat_and_a_tilted_box() {
        let id = [1.0, 0.0, 0.0, 0.0];
        let z = lowest_corner_z([0.0, 0.0, 0.01], id, [0.04, 0.08, 0.01]);
        assert!(z.abs() < 1e-15, "{z}");
        // Rolled 30 deg about y (the foot's long axis): a long edge goes down by
        // 0.04 sin 30 + 0.01 cos 30.
        let h = 15f64.to_radians();
        let q = [h.cos(), 0.0, h.sin(), 0.0];
        let z = lowest_corner_z([0.0, 0.0, 0.0], q, [0.04, 0.08, 0.01]);
        let want = -(0.04 * 0.5 + 0.01 * 30f64.to_radians().cos());
        assert!((z - want).abs() < 1e-12, "{z} vs {want}");
    }
}
