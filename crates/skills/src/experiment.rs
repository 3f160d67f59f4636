//! The experiment-data line an agent sends back after one experiment (thesis 5.7):
//! `time fall xdist ydist direction bdistx bdisty`, space-delimited, and ours, two optional
//! fields: an eighth `standing` ([`ExperimentData::standing`]) and a ninth `up_time`
//! ([`ExperimentData::up_time_s`]), each written only when measured (`-` in the eighth place
//! when only the ninth is). Every seven-field line stays valid, and an experiment that
//! measures neither (every Nao experiment but a get-up that got up) writes the thesis's line
//! exactly.

use serde::{Deserialize, Serialize};

/// A field longer than this is refused without parsing. Above what the writers write:
/// Rust's shortest round-trip form of an f64 has no exponent, so 1e308 takes 309 digits and
/// 5e-324 takes 326 characters.
pub const MAX_NUMBER_CHARS: usize = 400;

/// The measurements of one experiment, as in thesis 5.7.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ExperimentData {
    /// Time taken to execute the skill, s; the thesis's timeout value (1000 s) when it got stuck.
    pub time_s: f64,
    /// The robot was on the floor after the skill (and its wait) finished.
    pub fall: bool,
    /// Torso displacement since the skill started, forward, m: in the robot's frame at
    /// that moment (x its heading then, y to its left), not the world's (skillopt-trial).
    pub xdist_m: f64,
    /// Torso displacement since the skill started, to the robot's left, m (same frame).
    pub ydist_m: f64,
    /// Heading change since the skill started, degrees, counter-clockwise (left)
    /// positive, wrapped to (-180, 180].
    pub direction_deg: f64,
    /// Ball displacement, forward in the robot's start frame, m.
    pub bdistx_m: f64,
    /// Ball displacement, to the left in the robot's start frame, m.
    pub bdisty_m: f64,
    /// Ours, not the thesis's: how near to standing the robot came, in [0, 1] (1 = at the
    /// stand's torso height and upright from the skill's peak through the whole hold after
    /// it). Measured by the T1 trials (`skillopt_trial::t1::t1_standing_quality` per cycle,
    /// `q = clamp((h - 0.30) / (0.664 - 0.30), 0, 1) * clamp(up_z, 0, 1)`; this field is
    /// half the best `q` from the skill's start to the end of the hold plus half the mean
    /// `q` over the hold); `None` when not measured (the Nao, a failed trial, a seven-field
    /// line). The shaped get-up objective (`get_up_shaped`) gives partial credit for falls
    /// with it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub standing: Option<f64>,
    /// Ours, not the thesis's: a get-up's up time, s from the first skill cycle to the first
    /// cycle from which the robot stayed up to the trial's end (FCP's rule for the Nao,
    /// `skillopt_skills::fcp::UpStreak`; `t1_is_up` for the T1). The thesis's `time` is the
    /// skill's length, and a get-up straightens after it at its own pace: this is the measure
    /// FC Portugal's get-ups are compared on (and the `get_up` objective's `w_u` scores).
    /// `None` when the trial did not end up, for other scenarios, and on a shorter line.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub up_time_s: Option<f64>,
}

impl ExperimentData {
    /// The thesis's value for a timed-out (or otherwise failed) experiment.
    pub const TIMEOUT_S: f64 = 1000.0;

    /// A failed experiment (timeout, diverged physics): scores like the thesis's timeout.
    pub fn failed() -> Self {
        Self {
            time_s: Self::TIMEOUT_S,
            fall: true,
            xdist_m: 0.0,
            ydist_m: 0.0,
            direction_deg: 0.0,
            bdistx_m: 0.0,
            bdisty_m: 0.0,
            standing: None,
            up_time_s: None,
        }
    }

    /// Forward speed, m/s: `xdist / time` (the walk's measure; 0 for a zero or failed time,
    /// which is never a speed). Derived, not a field: the data line stays the thesis's seven.
    pub fn forward_speed_m_s(&self) -> f64 {
        if self.time_s > 0.0 && self.time_s < Self::TIMEOUT_S {
            self.xdist_m / self.time_s
        } else {
            0.0
        }
    }

    /// How far the ball went, m: the length of (bdistx, bdisty).
    pub fn ball_travel_m(&self) -> f64 {
        self.bdistx_m.hypot(self.bdisty_m)
    }

    /// Where the ball went, degrees from the robot's start heading, counter-clockwise (left)
    /// positive, in (-180, 180]; 0 when it did not move.
    pub fn ball_direction_deg(&self) -> f64 {
        if self.bdistx_m == 0.0 && self.bdisty_m == 0.0 {
            0.0
        } else {
            self.bdisty_m.atan2(self.bdistx_m).to_degrees()
        }
    }

    /// `time fall xdist ydist direction bdistx bdisty`, then ` standing` when
    /// [`ExperimentData::standing`] is measured and ` up_time` when
    /// [`ExperimentData::up_time_s`] is (with ` -` for an unmeasured `standing` before it);
    /// floats in Rust's shortest round-trip form so that decode(encode(d)) == d bit for bit.
    pub fn to_line(&self) -> String {
        let mut line = format!(
            "{} {} {} {} {} {} {}",
            self.time_s,
            u8::from(self.fall),
            self.xdist_m,
            self.ydist_m,
            self.direction_deg,
            self.bdistx_m,
            self.bdisty_m
        );
        match (self.standing, self.up_time_s) {
            (None, None) => {}
            (Some(h), None) => line.push_str(&format!(" {h}")),
            (h, Some(u)) => {
                let h = h.map_or("-".to_string(), |h| h.to_string());
                line.push_str(&format!(" {h} {u}"));
            }
        }
        line
    }

    /// Parses a seven-field line (the thesis's), an eight-field one (with `standing`) or a
    /// nine-field one (`standing` or `-`, then `up_time`).
    pub fn from_line(line: &str) -> Result<Self, ExperimentParseError> {
        // At most 10 fields are looked at: a hostile line costs no memory beyond itself.
        let mut fields = [""; 9];
        let mut n = 0;
        for f in line.split_whitespace().take(10) {
            if n < 9 {
                fields[n] = f;
            }
            n += 1;
        }
        if !(7..=9).contains(&n) {
            return Err(ExperimentParseError::FieldCount(if n > 9 {
                line.split_whitespace().count()
            } else {
                n
            }));
        }
        let num = |i: usize, name: &'static str| -> Result<f64, ExperimentParseError> {
            let f = fields[i];
            f.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && f.len() <= MAX_NUMBER_CHARS)
                .ok_or_else(|| ExperimentParseError::NotANumber {
                    field: name,
                    text: f.chars().take(MAX_NUMBER_CHARS).collect(),
                })
        };
        let fall = match fields[1] {
            "0" | "false" => false,
            "1" | "true" => true,
            other => {
                return Err(ExperimentParseError::NotABool(
                    other.chars().take(MAX_NUMBER_CHARS).collect(),
                ));
            }
        };
        Ok(Self {
            time_s: num(0, "time")?,
            fall,
            xdist_m: num(2, "xdist")?,
            ydist_m: num(3, "ydist")?,
            direction_deg: num(4, "direction")?,
            bdistx_m: num(5, "bdistx")?,
            bdisty_m: num(6, "bdisty")?,
            standing: if n >= 8 && !(n == 9 && fields[7] == "-") {
                let h = num(7, "standing")?;
                if !(0.0..=1.0).contains(&h) {
                    return Err(ExperimentParseError::StandingOutOfRange(h));
                }
                Some(h)
            } else {
                None
            },
            up_time_s: if n == 9 {
                let u = num(8, "up_time")?;
                if u < 0.0 {
                    return Err(ExperimentParseError::NegativeUpTime(u));
                }
                Some(u)
            } else {
                None
            },
        })
    }
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ExperimentParseError {
    #[error(
        "experiment data: expected 7 space-separated fields (time fall xdist ydist direction bdistx bdisty), 8 (and standing) or 9 (and standing or -, then up_time), found {0}"
    )]
    FieldCount(usize),
    #[error("experiment data: field `standing` must be in [0, 1], found {0}")]
    StandingOutOfRange(f64),
    #[error("experiment data: field `up_time` must be >= 0 s, found {0}")]
    NegativeUpTime(f64),
    #[error("experiment data: field `{field}` is not a finite number: {text:?}")]
    NotANumber { field: &'static str, text: String },
    #[error("experiment data: field `fall` must be 0 or 1, found {0:?}")]
    NotABool(String),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_round_trips_bit_for_bit() {
        let d = ExperimentData {
            time_s: 1.9500000000000002,
            fall: true,
            xdist_m: -0.1234567890123,
            ydist_m: 0.24,
            direction_deg: -179.99,
            bdistx_m: 3.0e-9,
            bdisty_m: 0.0,
            standing: None,
            up_time_s: None,
        };
        assert_eq!(ExperimentData::from_line(&d.to_line()).unwrap(), d);
        let h = ExperimentData {
            standing: Some(0.123456789012345),
            ..d
        };
        assert_eq!(h.to_line().split_whitespace().count(), 8);
        assert_eq!(ExperimentData::from_line(&h.to_line()).unwrap(), h);
        let u = ExperimentData {
            up_time_s: Some(0.8600000000000001),
            ..d
        };
        assert!(
            u.to_line().ends_with(" - 0.8600000000000001"),
            "{}",
            u.to_line()
        );
        assert_eq!(ExperimentData::from_line(&u.to_line()).unwrap(), u);
        let hu = ExperimentData {
            up_time_s: Some(1.4),
            ..h
        };
        assert_eq!(hu.to_line().split_whitespace().count(), 9);
        assert_eq!(ExperimentData::from_line(&hu.to_line()).unwrap(), hu);
    }

    #[test]
    fn seven_field_lines_stay_the_thesis_and_standing_is_checked() {
        let d = ExperimentData::from_line("1.95 0 0.01 -0.4 90.5 0 0").unwrap();
        assert_eq!(d.standing, None);
        assert_eq!(d.to_line(), "1.95 0 0.01 -0.4 90.5 0 0");
        let h = ExperimentData::from_line("1.95 1 0 0 0 0 0 0.25").unwrap();
        assert_eq!(h.standing, Some(0.25));
        assert_eq!(
            ExperimentData::from_line("1 0 0 0 0 0 0 1.5"),
            Err(ExperimentParseError::StandingOutOfRange(1.5))
        );
        let e = ExperimentData::from_line("1 0 0 0 0 0 0 x").unwrap_err();
        assert!(e.to_string().contains("standing"), "{e}");
        assert_eq!(
            ExperimentData::from_line("1 0 0 0 0 0 0 0 0 0"),
            Err(ExperimentParseError::FieldCount(10))
        );
    }

    #[test]
    fn the_up_time_field_is_checked() {
        let d = ExperimentData::from_line("1.3 0 0 0 0 0 0 - 1.5").unwrap();
        assert_eq!((d.standing, d.up_time_s), (None, Some(1.5)));
        assert_eq!(d.to_line(), "1.3 0 0 0 0 0 0 - 1.5");
        assert_eq!(
            ExperimentData::from_line("1 0 0 0 0 0 0 - -0.5"),
            Err(ExperimentParseError::NegativeUpTime(-0.5))
        );
        let e = ExperimentData::from_line("1 0 0 0 0 0 0 0.5 up").unwrap_err();
        assert!(e.to_string().contains("up_time"), "{e}");
        // `-` stands in for `standing` only when an up time follows it
        let e = ExperimentData::from_line("1 0 0 0 0 0 0 -").unwrap_err();
        assert!(e.to_string().contains("standing"), "{e}");
    }

    #[test]
    fn derived_measures_have_their_units() {
        let d = ExperimentData {
            time_s: 4.0,
            fall: false,
            xdist_m: 2.0,
            ydist_m: -0.1,
            direction_deg: 3.0,
            bdistx_m: 3.0,
            bdisty_m: -3.0,
            standing: None,
            up_time_s: None,
        };
        assert_eq!(d.forward_speed_m_s(), 0.5);
        assert!((d.ball_travel_m() - 18f64.sqrt()).abs() < 1e-12);
        assert!(
            (d.ball_direction_deg() + 45.0).abs() < 1e-12,
            "to the right is negative"
        );
        let back = ExperimentData {
            bdistx_m: -1.0,
            bdisty_m: 0.0,
            ..d
        };
        assert_eq!(back.ball_direction_deg(), 180.0);
        let still = ExperimentData {
            bdistx_m: 0.0,
            bdisty_m: 0.0,
            ..d
        };
        assert_eq!(
            (still.ball_travel_m(), still.ball_direction_deg()),
            (0.0, 0.0)
        );
        assert_eq!(ExperimentData::failed().forward_speed_m_s(), 0.0);
        assert_eq!(ExperimentData { time_s: 0.0, ..d }.forward_speed_m_s(), 0.0);
    }

    #[test]
    fn bad_lines_name_the_problem() {
        assert_eq!(
            ExperimentData::from_line("1 0 2"),
            Err(ExperimentParseError::FieldCount(3))
        );
        let e = ExperimentData::from_line("1 0 x 0 0 0 0").unwrap_err();
        assert!(e.to_string().contains("xdist"), "{e}");
        let e = ExperimentData::from_line("1 maybe 0 0 0 0 0").unwrap_err();
        assert!(e.to_string().contains("fall"), "{e}");
    }
}
