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
use skillopt_sim::quat::box_lowest_z;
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
                    box_lowest_z(o.center_m, o.quat_wxyz, o.half_extents_m),
                    box_lowest_z(pos_m, quat_wxyz, o.half_extents_m),
                ],
                simspark_fz_n: row.foot_force_n.get(s).map_or(0.0, |f| f[2]),
            });
        }
    }
    Ok(out)
}
