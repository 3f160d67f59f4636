//! Messages the agent sends. Joint speed effectors are named like the perceptors with
//! `j` -> `e` (`hj1` -> `he1`, `llj3` -> `lle3`, `raj2` -> `rae2`); values are rad/s, and
//! the server clamps them to the joint's max speed (351.77 deg/s) and holds the joint still
//! with its 10 N m motor when the speed is 0.

use skillopt_sim::JOINT_NAMES_BY_ID;
use std::fmt::Write;

/// Effector name by skill id.
pub const EFFECTOR_NAMES_BY_ID: [&str; 24] = [
    "he1", "he2", "lle1", "rle1", "lle2", "rle2", "lle3", "rle3", "lle4", "rle4", "lle5", "rle5",
    "lle6", "rle6", "lae1", "rae1", "lae2", "rae2", "lae3", "rae3", "lae4", "rae4", "lle7", "rle7",
];

/// The robot description SimSpark builds for `(scene ...)`: the heterogeneous Nao.
pub const NAO_HETERO_RSG: &str = "rsg/agent/nao/nao_hetero.rsg";

/// `(scene rsg/agent/nao/nao_hetero.rsg T)`: creates a Nao of type 0-4.
pub fn scene(robot_type: u8) -> String {
    format!("(scene {NAO_HETERO_RSG} {robot_type})")
}

/// `(init (unum N)(teamname NAME))`: joins a team (unum 0 lets the server choose).
pub fn init(unum: u8, team: &str) -> String {
    format!("(init (unum {unum})(teamname {team}))")
}

/// `(beam x y yaw_deg)`: only honoured before kick-off (and after goals); x, y in the
/// team's own frame (the left team's x points to the opponent goal).
pub fn beam(x_m: f64, y_m: f64, yaw_deg: f64) -> String {
    format!("(beam {x_m} {y_m} {yaw_deg})")
}

/// The sync effector: in sync mode the server steps once every agent sent it.
pub const SYN: &str = "(syn)";

/// Appends `(he1 v)(he2 v)...` for the first `speeds.len()` skill ids. Non-finite speeds
/// are sent as 0 (the server would read `nan` as 0 after an error message anyway) and
/// reported to the caller as the index of the first one.
pub fn joint_speeds(out: &mut String, speeds_rad_s: &[f64]) -> Option<usize> {
    let mut bad = None;
    for (id, &v) in speeds_rad_s
        .iter()
        .enumerate()
        .take(EFFECTOR_NAMES_BY_ID.len())
    {
        let v = if v.is_finite() {
            v
        } else {
            bad.get_or_insert(id);
            0.0
        };
        // 6 decimals: SimSpark reads a float; 1e-6 rad/s is below anything a motor does.
        let _ = write!(out, "({} {:.6})", EFFECTOR_NAMES_BY_ID[id], v);
    }
    bad
}

/// Perceptor name of the effector (`lle3` -> `llj3`), for messages naming both.
pub fn perceptor_of(effector: &str) -> Option<&'static str> {
    EFFECTOR_NAMES_BY_ID
        .iter()
        .position(|e| *e == effector)
        .map(|i| JOINT_NAMES_BY_ID[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn effector_names_follow_the_perceptor_table() {
        for (i, p) in JOINT_NAMES_BY_ID.iter().enumerate() {
            let e = p
                .replace("hj", "he")
                .replace("lj", "le")
                .replace("aj", "ae");
            assert_eq!(EFFECTOR_NAMES_BY_ID[i], e);
            assert_eq!(perceptor_of(&e), Some(*p));
        }
    }

    #[test]
    fn speeds_message_and_non_finite_values() {
        let mut s = String::new();
        assert_eq!(joint_speeds(&mut s, &[0.5, -1.25, f64::NAN]), Some(2));
        assert_eq!(s, "(he1 0.500000)(he2 -1.250000)(lle1 0.000000)");
        assert_eq!(scene(4), "(scene rsg/agent/nao/nao_hetero.rsg 4)");
        assert_eq!(beam(-5.0, 0.0, 0.0), "(beam -5 0 0)");
    }
}
