//! Scenarios: how an experiment is prepared and measured (thesis 5.7).
//!
//! Frames: the robot is beamed facing world +x (robot forward = +x, robot left = +y), up to
//! the beam noise; `xdist`/`ydist` of the experiment data are forward/left displacements of
//! the torso from where it stood when the skill started, in the robot's frame at that
//! moment (its heading then, not world x), and `direction` is the heading change in
//! degrees, counter-clockwise positive, wrapped to (-180, 180] (see the crate docs).

use skillopt_sim::StartState;
use std::fmt;
use std::str::FromStr;

/// The experiment set-ups the thesis uses (chapter 6), plus stand/kick/walk.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Scenario {
    /// Stand in the ZeroWalk crouch and run the skill (e.g. a pose): did it stay up?
    Stand,
    /// Fall on the back (FallBack), wait until still, get up.
    GetUpBack,
    /// Fall on the front (FallFront), wait until still, get up.
    GetUpFront,
    /// Side walk to the robot's left from the ZeroWalk crouch.
    SideLeft,
    /// Side walk to the robot's right.
    SideRight,
    /// Rotate left (counter-clockwise) around a point 0.4 m in front of the robot, which
    /// faces it: a quarter circle ends 0.4 m forward and 0.4 m to the right of the start,
    /// heading +90 deg, facing the point again.
    RotateLeft40,
    /// Rotate right around a point 0.4 m in front of the robot.
    RotateRight40,
    /// Kick a ball placed in front of the right foot.
    Kick,
    /// Walk forward from the ZeroWalk crouch.
    Walk,
}

/// Radius of the RotateAround40 experiments, m (thesis 6.5.1).
pub const ROTATE_RADIUS_M: f64 = 0.4;

/// The walk scenario's CPG ramp at start and stop, s ([`ScenarioSpec::cpg_ramp_s`]).
pub const WALK_RAMP_S: f64 = 0.5;

/// Which preparation skill a scenario runs before the experiment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Preparation {
    None,
    FallBack,
    FallFront,
}

/// When the skill under test ends (thesis 5.7 step 5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StopRule {
    /// When the player says the behaviour has finished (slots/steps: their last cycle; CPGs:
    /// after `cpg_duration_s` or the player's default number of periods).
    Finished,
    /// When the heading has changed by at least `deg` (negative: to the right) since the
    /// skill started, or the behaviour finished, whichever comes first. The RotateAround
    /// experiment (6.5): the skill turns until the robot faces the target direction, and
    /// its time is how long that took; a skill that never gets there times out.
    HeadingReached { deg: f64 },
}

/// The numbers of one scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScenarioSpec {
    pub start: StartState,
    pub preparation: Preparation,
    /// Ball position relative to the robot when the skill starts (forward, left), m.
    pub ball_rel_m: Option<[f64; 2]>,
    /// After the preparation: wait until the gyro magnitude is below this, deg/s ...
    pub still_gyro_deg_s: f64,
    /// ... for this many consecutive cycles (a robot starting to topple is briefly slow) ...
    pub still_cycles: usize,
    /// ... for at most this long, s (then go on anyway).
    pub settle_timeout_s: f64,
    /// Longest the skill itself (and the preparation skill) may run, s; a skill still
    /// running then has timed out (time = 1000 s, thesis 5.7).
    pub run_timeout_s: f64,
    /// How long the robot keeps the skill's last targets before it is measured, s.
    pub wait_after_s: f64,
    /// A CPG skill runs for this long, s (None: the player's default number of periods).
    pub cpg_duration_s: Option<f64>,
    /// A CPG's amplitudes ramp up over its first and down over its last this many seconds
    /// (`PlayerOptions::cpg_ramp_s`; 0: the thesis's CPG, full amplitude throughout).
    pub cpg_ramp_s: f64,
    pub stop: StopRule,
}

impl Scenario {
    pub const ALL: [Scenario; 9] = [
        Scenario::Stand,
        Scenario::GetUpBack,
        Scenario::GetUpFront,
        Scenario::SideLeft,
        Scenario::SideRight,
        Scenario::RotateLeft40,
        Scenario::RotateRight40,
        Scenario::Kick,
        Scenario::Walk,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Scenario::Stand => "stand",
            Scenario::GetUpBack => "getup-back",
            Scenario::GetUpFront => "getup-front",
            Scenario::SideLeft => "side-left",
            Scenario::SideRight => "side-right",
            Scenario::RotateLeft40 => "rotate-left-40",
            Scenario::RotateRight40 => "rotate-right-40",
            Scenario::Kick => "kick",
            Scenario::Walk => "walk",
        }
    }

    pub fn spec(self) -> ScenarioSpec {
        let base = ScenarioSpec {
            start: StartState::StandingZeroWalk,
            preparation: Preparation::None,
            ball_rel_m: None,
            // Issue 3 / thesis 5.7 step 4: "gyro under 10 deg/s".
            still_gyro_deg_s: 10.0,
            still_cycles: 10,
            settle_timeout_s: 3.0,
            run_timeout_s: 20.0,
            wait_after_s: 1.0,
            cpg_duration_s: None,
            cpg_ramp_s: 0.0,
            stop: StopRule::Finished,
        };
        match self {
            Scenario::Stand => ScenarioSpec {
                wait_after_s: 2.0,
                ..base
            },
            Scenario::GetUpBack => ScenarioSpec {
                preparation: Preparation::FallBack,
                wait_after_s: 2.0,
                ..base
            },
            Scenario::GetUpFront => ScenarioSpec {
                preparation: Preparation::FallFront,
                wait_after_s: 2.0,
                ..base
            },
            // The thesis gives no duration for the side walk; speed = distance / time over
            // a fixed 4 s (16 periods of the original 0.25 s) measures the skill, not a
            // chosen number of steps.
            Scenario::SideLeft | Scenario::SideRight => ScenarioSpec {
                cpg_duration_s: Some(4.0),
                ..base
            },
            // The forward walk (ours): 4 s like the side walk, started and stopped by a 0.5 s
            // amplitude ramp. Without it a fast walk cut off mid-stride topples in the wait
            // after (measured: an optimized 0.61 m/s walk fell in 35 of 100 fresh seeds, every
            // fall in the wait), and a walk that cannot stop is no walk; speed is still
            // xdist / 4 s, ramps included.
            Scenario::Walk => ScenarioSpec {
                cpg_duration_s: Some(4.0),
                cpg_ramp_s: WALK_RAMP_S,
                ..base
            },
            // The centre is a point 0.4 m in front (the robot faces it), not a ball: with
            // a ball there the original RotAroundLeft40 walked into it and kicked it about
            // 0.9 m, which then decided the robot's path. The skill turns until the robot
            // has turned a quarter circle (6.5.2: direction 90 deg).
            Scenario::RotateLeft40 | Scenario::RotateRight40 => ScenarioSpec {
                cpg_duration_s: Some(15.0),
                stop: StopRule::HeadingReached {
                    deg: if self == Scenario::RotateLeft40 {
                        90.0
                    } else {
                        -90.0
                    },
                },
                ..base
            },
            Scenario::Kick => ScenarioSpec {
                ball_rel_m: Some([0.18, -0.055]),
                wait_after_s: 3.0,
                ..base
            },
        }
    }

    /// The scenario names, comma-separated (help texts, error messages).
    pub fn list() -> String {
        Scenario::ALL
            .iter()
            .map(|s| s.name())
            .collect::<Vec<_>>()
            .join(", ")
    }
}

impl fmt::Display for Scenario {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[derive(Debug, thiserror::Error, PartialEq)]
#[error("unknown scenario `{given}`; expected one of: {expected}")]
pub struct UnknownScenario {
    pub given: String,
    pub expected: String,
}

impl FromStr for Scenario {
    type Err = UnknownScenario;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Scenario::ALL
            .into_iter()
            .find(|sc| sc.name() == s)
            .ok_or_else(|| UnknownScenario {
                given: s.to_string(),
                expected: Scenario::list(),
            })
    }
}

impl ScenarioSpec {
    /// The longest simulated time a trial of this set-up can take, s: the preparation
    /// skill (up to `run_timeout_s`, if there is one), the wait until still, the skill (up
    /// to `run_timeout_s`) and the wait after it. What a default trial timeout is derived
    /// from.
    pub fn longest_sim_s(&self) -> f64 {
        let prepare_s = match self.preparation {
            Preparation::None => 0.0,
            Preparation::FallBack | Preparation::FallFront => self.run_timeout_s,
        };
        prepare_s + self.settle_timeout_s + self.run_timeout_s + self.wait_after_s
    }
}

/// As its name (`"getup-back"`), so checkpoints and plans store what the command line takes.
impl serde::Serialize for Scenario {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> serde::Deserialize<'de> for Scenario {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
    }
}
