//! The agent's percept message, one per cycle: time, game state, gyro, accelerometer, hinge
//! angles, foot force resistance and (when the robot file switches it on) the vision
//! perceptor's `mypos`/`myorien` ground truth.

use crate::sexp::{self, Limits, Sexp, SexpError};
use skillopt_sim::joint_id;

/// Joints of the largest Nao (type 4 has toes: skill ids 22/23).
pub const MAX_JOINTS: usize = 24;

/// Force resistance perceptors: left/right foot, left/right toe (type 4 only).
pub const FOOT_NAMES: [&str; 4] = ["lf", "rf", "lf1", "rf1"];

/// One foot's contact: centre of pressure (foot frame, m) and force (N).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FootForce {
    pub centre_m: [f64; 3],
    pub force_n: [f64; 3],
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct Percept {
    /// Server time (`(time (now t))`), s: advances 0.02 per cycle in every play mode.
    pub time_s: f64,
    /// Game time (`(GS (t ..))`), s: frozen before kick-off.
    pub game_time_s: Option<f64>,
    pub play_mode: Option<String>,
    /// `GYR`, torso frame (x right, y forward, z up), deg/s.
    pub gyro_deg_s: Option<[f64; 3]>,
    /// `ACC`, torso frame, m/s^2 (9.81 up when standing still).
    pub accel_m_s2: Option<[f64; 3]>,
    /// `HJ` angle by skill id (0-23), degrees; `None` for joints the robot lacks.
    pub joint_deg: [Option<f64>; MAX_JOINTS],
    /// `FRP` by [`FOOT_NAMES`] index; absent when the foot touches nothing.
    pub foot: [Option<FootForce>; 4],
    /// `See (mypos x y z)`: the HEAD centre, world frame, m (every 3rd cycle, 2 decimals).
    pub mypos_m: Option<[f64; 3]>,
    /// `See (myorien a)`, degrees.
    pub myorien_deg: Option<f64>,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PerceptError {
    #[error("percept: {0}")]
    Syntax(#[from] SexpError),
    #[error("percept: `{name}` expected {expected}, got `{got}`")]
    Field {
        name: String,
        expected: &'static str,
        got: String,
    },
    #[error("percept has no `(time (now t))`: not a SimSpark agent message? starts with `{0}`")]
    NoTime(String),
}

fn field<const N: usize>(
    parent: &Sexp,
    name: &str,
    what: &'static str,
) -> Result<[f64; N], PerceptError> {
    parent
        .numbers_of::<N>(name)
        .map_err(|m| PerceptError::Field {
            name: m.name,
            expected: what,
            got: m.got,
        })
}

fn name_of<'a>(s: &Sexp<'a>) -> Option<&'a str> {
    s.find("n")?.list()?.get(1)?.atom()
}

impl Percept {
    pub fn parse(text: &str) -> Result<Percept, PerceptError> {
        let items = sexp::parse(text, Limits::AGENT)?;
        let mut p = Percept::default();
        let mut have_time = false;
        for it in &items {
            match it.head() {
                Some("time") => {
                    p.time_s = field::<1>(it, "now", "(now seconds)")?[0];
                    have_time = true;
                }
                Some("GS") => {
                    if it.find("t").is_some() {
                        p.game_time_s = Some(field::<1>(it, "t", "(t seconds)")?[0]);
                    }
                    if let Some(pm) = it.find("pm") {
                        p.play_mode = pm.list().and_then(|l| l.get(1)?.atom()).map(String::from);
                    }
                }
                Some("GYR") => p.gyro_deg_s = Some(field::<3>(it, "rt", "(rt x y z)")?),
                Some("ACC") => p.accel_m_s2 = Some(field::<3>(it, "a", "(a x y z)")?),
                Some("HJ") => {
                    let ax = field::<1>(it, "ax", "(ax degrees)")?[0];
                    // Joints skillopt does not know (another robot model) are ignored.
                    if let Some(id) = name_of(it).and_then(joint_id) {
                        p.joint_deg[id] = Some(ax);
                    }
                }
                Some("FRP") => {
                    let c = field::<3>(it, "c", "(c x y z)")?;
                    let f = field::<3>(it, "f", "(f x y z)")?;
                    if let Some(k) =
                        name_of(it).and_then(|n| FOOT_NAMES.iter().position(|f| *f == n))
                    {
                        p.foot[k] = Some(FootForce {
                            centre_m: c,
                            force_n: f,
                        });
                    }
                }
                Some("See") => {
                    if it.find("mypos").is_some() {
                        p.mypos_m = Some(field::<3>(it, "mypos", "(mypos x y z)")?);
                    }
                    if it.find("myorien").is_some() {
                        p.myorien_deg = Some(field::<1>(it, "myorien", "(myorien degrees)")?[0]);
                    }
                }
                _ => {}
            }
        }
        if !have_time {
            let mut start: String = text.chars().take(60).collect();
            if text.len() > start.len() {
                start.push_str("...");
            }
            return Err(PerceptError::NoTime(start));
        }
        Ok(p)
    }

    /// Angles of the first `n` skill ids, NaN where the percept had none.
    pub fn joints_deg(&self, n: usize) -> impl Iterator<Item = f64> + '_ {
        self.joint_deg[..n.min(MAX_JOINTS)]
            .iter()
            .map(|a| a.unwrap_or(f64::NAN))
    }
}
