//! What agents and trainers send, read with the SimSpark client's bounded S-expression
//! reader into typed commands. Every refusal names what was expected.

use skillopt_simspark::effector::EFFECTOR_NAMES_BY_ID;
use skillopt_simspark::sexp::{self, Limits, Sexp};

/// The robot description SimSpark builds for a heterogeneous Nao (`(scene PATH TYPE)`).
pub const NAO_HETERO_RSG: &str = "rsg/agent/nao/nao_hetero.rsg";
/// The plain Nao (type 0), as older agents ask for it.
pub const NAO_RSG: &str = "rsg/agent/nao/nao.rsg";

#[derive(Debug, Clone, PartialEq)]
pub enum AgentCommand {
    Scene {
        robot_type: u8,
    },
    Init {
        unum: u8,
        team: String,
    },
    Beam {
        x_m: f64,
        y_m: f64,
        yaw_deg: f64,
    },
    /// Hinge speed by skill id, rad/s.
    Joint {
        id: usize,
        speed_rad_s: f64,
    },
    Syn,
    /// Effectors the server accepts and ignores (`say`: no hearing perceptor here).
    Ignored(&'static str),
}

#[derive(Debug, Clone, PartialEq)]
pub enum TrainerCommand {
    /// `(agent (unum N)(team Left|Right) (move x y z rot)? (pos x y z)?)`.
    Agent {
        unum: u8,
        team: String,
        pos_m: Option<[f64; 3]>,
        move_to: Option<([f64; 3], f64)>,
    },
    /// `(ball (pos x y z)? (vel x y z)?)`.
    Ball {
        pos_m: Option<[f64; 3]>,
        vel_m_s: Option<[f64; 3]>,
    },
    PlayMode(String),
    Kill {
        unum: u8,
        team: String,
    },
    KillSim,
    ReqFullState,
    /// `(time t)`: sets the game time.
    Time(f64),
    /// Known to SimSpark, not implemented here (dropBall, kickOff, select, repos, score, getAck).
    Unsupported(String),
}

fn show(s: &Sexp) -> String {
    fn go(s: &Sexp, out: &mut String) {
        match s {
            Sexp::Atom(a) => out.push_str(a),
            Sexp::List(l) => {
                out.push('(');
                for (i, x) in l.iter().enumerate() {
                    if i > 0 {
                        out.push(' ');
                    }
                    go(x, out);
                }
                out.push(')');
            }
        }
    }
    let mut out = String::new();
    go(s, &mut out);
    if out.len() > 80 {
        let mut k = 77;
        while !out.is_char_boundary(k) {
            k -= 1;
        }
        out.truncate(k);
        out.push_str("...");
    }
    out
}

fn finite(s: &Sexp, what: &str) -> Result<f64, String> {
    let a = s
        .atom()
        .ok_or_else(|| format!("{what}: expected a number, got `{}`", show(s)))?;
    match sexp::parse_f64(a) {
        Some(v) if v.is_finite() => Ok(v),
        _ => Err(format!("{what}: expected a finite number, got `{a}`")),
    }
}

fn numbers<const N: usize>(item: &Sexp, what: &str) -> Result<[f64; N], String> {
    let l = item.list().unwrap_or(&[]);
    if l.len() != N + 1 {
        return Err(format!(
            "`{what}` expected {N} numbers, got `{}`",
            show(item)
        ));
    }
    let mut out = [0.0; N];
    for (o, s) in out.iter_mut().zip(&l[1..]) {
        *o = finite(s, what)?;
    }
    Ok(out)
}

fn sub_atom<'a>(item: &Sexp<'a>, name: &str) -> Option<&'a str> {
    item.find(name)?.list()?.get(1)?.atom()
}

fn unum_of(item: &Sexp, ctx: &str) -> Result<u8, String> {
    let a = sub_atom(item, "unum")
        .ok_or_else(|| format!("`{ctx}` expected `(unum N)`, got `{}`", show(item)))?;
    a.parse::<u8>()
        .map_err(|_| format!("`{ctx}`: unum expected 0-255, got `{a}`"))
}

/// Parses one agent message (several commands, usually ending in `(syn)`).
pub fn parse_agent(text: &str) -> Result<Vec<AgentCommand>, String> {
    let items = sexp::parse(text, Limits::AGENT).map_err(|e| e.to_string())?;
    let mut out = Vec::with_capacity(items.len());
    for it in &items {
        let Some(head) = it.head() else {
            return Err(format!("expected `(effector ...)`, got `{}`", show(it)));
        };
        let l = it.list().expect("has a head");
        let cmd = match head {
            "syn" => AgentCommand::Syn,
            "scene" => {
                let path = l.get(1).and_then(Sexp::atom).unwrap_or("");
                let robot_type = match (path, l.get(2)) {
                    (NAO_HETERO_RSG, Some(t)) => t
                        .atom()
                        .and_then(|t| t.parse::<u8>().ok())
                        .filter(|t| *t <= 4)
                        .ok_or_else(|| {
                            format!("`scene`: robot type expected 0-4, got `{}`", show(t))
                        })?,
                    (NAO_HETERO_RSG, None) | (NAO_RSG, None) => 0,
                    _ => {
                        return Err(format!(
                            "`scene`: only the Nao is simulated ({NAO_HETERO_RSG} TYPE or {NAO_RSG}), got `{}`",
                            show(it)
                        ));
                    }
                };
                AgentCommand::Scene { robot_type }
            }
            "init" => {
                let unum = match sub_atom(it, "unum") {
                    Some(a) => a
                        .parse::<u8>()
                        .map_err(|_| format!("`init`: unum expected 0-255, got `{a}`"))?,
                    None => 0,
                };
                let team = sub_atom(it, "teamname").unwrap_or("").to_string();
                if team.is_empty() || team.len() > 64 {
                    return Err(format!(
                        "`init` expected `(teamname NAME)` (1-64 characters), got `{}`",
                        show(it)
                    ));
                }
                AgentCommand::Init { unum, team }
            }
            "beam" => {
                let [x_m, y_m, yaw_deg] = numbers::<3>(it, "beam")?;
                AgentCommand::Beam { x_m, y_m, yaw_deg }
            }
            "say" => AgentCommand::Ignored("say"),
            name => {
                let Some(id) = EFFECTOR_NAMES_BY_ID.iter().position(|e| *e == name) else {
                    return Err(format!(
                        "unknown effector `{}` (expected scene, init, beam, syn, say or a hinge he1 .. rle7)",
                        show(it)
                    ));
                };
                let [v] = numbers::<1>(it, name)?;
                AgentCommand::Joint { id, speed_rad_s: v }
            }
        };
        out.push(cmd);
    }
    Ok(out)
}

/// Parses one monitor/trainer message.
pub fn parse_trainer(text: &str) -> Result<Vec<TrainerCommand>, String> {
    let items = sexp::parse(text, Limits::AGENT).map_err(|e| e.to_string())?;
    let mut out = Vec::with_capacity(items.len());
    for it in &items {
        let Some(head) = it.head() else {
            return Err(format!("expected `(command ...)`, got `{}`", show(it)));
        };
        let l = it.list().expect("has a head");
        let cmd = match head {
            "reqfullstate" => TrainerCommand::ReqFullState,
            "killsim" => TrainerCommand::KillSim,
            "playMode" => {
                let m = l
                    .get(1)
                    .and_then(Sexp::atom)
                    .ok_or("`playMode` expected a play mode name")?;
                TrainerCommand::PlayMode(m.to_string())
            }
            "time" => {
                TrainerCommand::Time(finite(l.get(1).ok_or("`time` expected a number")?, "time")?)
            }
            "kill" => TrainerCommand::Kill {
                unum: unum_of(it, "kill")?,
                team: sub_atom(it, "team")
                    .ok_or("`kill` expected `(team Left|Right)`")?
                    .to_string(),
            },
            "agent" => {
                let pos_m = match it.find("pos") {
                    Some(p) => Some(numbers::<3>(p, "pos")?),
                    None => None,
                };
                let move_to = match it.find("move") {
                    Some(m) => {
                        let [x, y, z, a] = numbers::<4>(m, "move")?;
                        Some(([x, y, z], a))
                    }
                    None => None,
                };
                TrainerCommand::Agent {
                    unum: unum_of(it, "agent")?,
                    team: sub_atom(it, "team")
                        .ok_or("`agent` expected `(team Left|Right)`")?
                        .to_string(),
                    pos_m,
                    move_to,
                }
            }
            "ball" => TrainerCommand::Ball {
                pos_m: match it.find("pos") {
                    Some(p) => Some(numbers::<3>(p, "pos")?),
                    None => None,
                },
                vel_m_s: match it.find("vel") {
                    Some(p) => Some(numbers::<3>(p, "vel")?),
                    None => None,
                },
            },
            "dropBall" | "kickOff" | "getAck" | "select" | "repos" | "score" => {
                TrainerCommand::Unsupported(head.to_string())
            }
            other => {
                return Err(format!(
                    "unknown trainer command `{other}` (expected agent, ball, playMode, kill, killsim, reqfullstate, time)"
                ));
            }
        };
        out.push(cmd);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agent_messages_as_agents_send_them() {
        let c = parse_agent("(scene rsg/agent/nao/nao_hetero.rsg 4)").unwrap();
        assert_eq!(c, vec![AgentCommand::Scene { robot_type: 4 }]);
        let c = parse_agent("(init (unum 1)(teamname Test))(syn)").unwrap();
        assert_eq!(
            c,
            vec![
                AgentCommand::Init {
                    unum: 1,
                    team: "Test".into()
                },
                AgentCommand::Syn
            ]
        );
        let c = parse_agent("(he1 0.0500)(rle7 -1e-3)(beam -5 0 0)(say hi)(syn)").unwrap();
        assert_eq!(
            c[0],
            AgentCommand::Joint {
                id: 0,
                speed_rad_s: 0.05
            }
        );
        assert_eq!(
            c[1],
            AgentCommand::Joint {
                id: 23,
                speed_rad_s: -0.001
            }
        );
        assert_eq!(
            c[2],
            AgentCommand::Beam {
                x_m: -5.0,
                y_m: 0.0,
                yaw_deg: 0.0
            }
        );
        assert_eq!(c[3], AgentCommand::Ignored("say"));
    }

    #[test]
    fn refusals_name_what_was_expected() {
        let e = parse_agent("(hx1 0.5)(syn)").unwrap_err();
        assert!(e.contains("unknown effector `(hx1 0.5)`"), "{e}");
        let e = parse_agent("(he1 nan)").unwrap_err();
        assert!(e.contains("finite number, got `nan`"), "{e}");
        let e = parse_agent("(he1 1 2)").unwrap_err();
        assert!(e.contains("`he1` expected 1 numbers"), "{e}");
        let e = parse_agent("(scene rsg/agent/soccerbot058.rsg)").unwrap_err();
        assert!(e.contains("only the Nao"), "{e}");
        let e = parse_agent("(scene rsg/agent/nao/nao_hetero.rsg 7)").unwrap_err();
        assert!(e.contains("robot type expected 0-4, got `7`"), "{e}");
        let e = parse_agent("(syn").unwrap_err();
        assert!(e.contains("not closed"), "{e}");
        assert!(
            parse_agent("syn")
                .unwrap_err()
                .contains("expected `(effector")
        );
    }

    #[test]
    fn trainer_commands() {
        let c = parse_trainer("(agent (unum 1)(team Left)(move -5 0 0.4 0))").unwrap();
        assert_eq!(
            c,
            vec![TrainerCommand::Agent {
                unum: 1,
                team: "Left".into(),
                pos_m: None,
                move_to: Some(([-5.0, 0.0, 0.4], 0.0))
            }]
        );
        let c = parse_trainer("(ball (pos 1 2 0.042)(vel 0 0 0))(playMode PlayOn)(reqfullstate)")
            .unwrap();
        assert_eq!(
            c[0],
            TrainerCommand::Ball {
                pos_m: Some([1.0, 2.0, 0.042]),
                vel_m_s: Some([0.0; 3])
            }
        );
        assert_eq!(c[1], TrainerCommand::PlayMode("PlayOn".into()));
        assert_eq!(c[2], TrainerCommand::ReqFullState);
        assert_eq!(
            parse_trainer("(kill (unum 2)(team Right))").unwrap()[0],
            TrainerCommand::Kill {
                unum: 2,
                team: "Right".into()
            }
        );
        assert!(
            parse_trainer("(explode)")
                .unwrap_err()
                .contains("unknown trainer command `explode`")
        );
    }
}
