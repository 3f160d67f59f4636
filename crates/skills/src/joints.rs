//! Joint facts the player needs, passed in as plain data by the caller (the sim owns the
//! model; this crate may not depend on it).

use serde::{Deserialize, Serialize};

/// Range and speed of one joint, indexed by skill id (0-21, 22/23 toes).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct JointLimits {
    pub min_deg: f64,
    pub max_deg: f64,
    pub max_speed_rad_s: f64,
}
