//! The T1's joint table as RCSSServerMJ names it: effectors (what the agent commands) and
//! perceptors (the `HJ` names, the jointpos sensors without their `q_` prefix), in the
//! server's effector order, which is also `skillopt_sim::T1Model::joints()`'s order (a test
//! holds the two together). A constant table, so parsing a perception needs no model.

/// Hinges of the T1.
pub const T1_JOINTS: usize = 23;

/// Effector names in the server's order (robot.xml's `<actuator>` order).
pub const T1_EFFECTORS: [&str; T1_JOINTS] = [
    "he1", "he2", "lae1", "lae2", "lae3", "lae4", "rae1", "rae2", "rae3", "rae4", "te1", "lle1",
    "lle2", "lle3", "lle4", "lle5", "lle6", "rle1", "rle2", "rle3", "rle4", "rle5", "rle6",
];

/// Perceptor names (`(HJ (n q_<name>) ...)`), same order.
pub const T1_PERCEPTORS: [&str; T1_JOINTS] = [
    "hj1", "hj2", "laj1", "laj2", "laj3", "laj4", "raj1", "raj2", "raj3", "raj4", "tj1", "llj1",
    "llj2", "llj3", "llj4", "llj5", "llj6", "rlj1", "rlj2", "rlj3", "rlj4", "rlj5", "rlj6",
];

/// Index of a joint by its `HJ` name as sent (`q_llj4`) or bare (`llj4`).
pub fn perceptor_index(name: &str) -> Option<usize> {
    let bare = name.strip_prefix("q_").unwrap_or(name);
    T1_PERCEPTORS.iter().position(|p| *p == bare)
}

/// Index of a joint by its effector name (`lle4`).
pub fn effector_index(name: &str) -> Option<usize> {
    T1_EFFECTORS.iter().position(|e| *e == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_the_sims_t1_model_in_the_same_order() {
        let m = skillopt_sim::T1Model::builtin().unwrap();
        assert_eq!(m.joints().len(), T1_JOINTS);
        for (i, j) in m.joints().iter().enumerate() {
            assert_eq!(j.effector, T1_EFFECTORS[i], "joint {i} ({})", j.name);
            assert_eq!(j.perceptor, T1_PERCEPTORS[i], "joint {i} ({})", j.name);
        }
        assert_eq!(perceptor_index("q_llj4"), Some(14));
        assert_eq!(perceptor_index("rlj6"), Some(22));
        assert_eq!(perceptor_index("q_bogus"), None);
        assert_eq!(effector_index("te1"), Some(10));
        assert_eq!(effector_index("llj4"), None);
    }
}
