//! skillopt's T1 started from MuJoCo's states, for a step-by-step comparison
//! (`scripts/t1_fidelity.py` drives it):
//!
//!     cargo run --release -p skillopt-sim --example t1_state_step -- STATES.json H START...
//!
//! STATES.json is written by `scripts/t1_mj_states.py` (rcsssmj's MuJoCo replaying a golden
//! trace, the full state after every row). For each START row k the world is reset, put in
//! MuJoCo's state before row k (`T1World::set_mech_state`) and stepped H cycles with rows
//! k..k+H's commands, no action delay (the rows are aligned to the physics). Prints one JSON
//! object per START: `{"start": k, "steps": [{"sensed": S, "end": S, "contacts": [...]}]}`
//! with S = `{"pos", "quat", "linvel", "angvel", "q", "dq"}` (as the script's states).
//!
//! Physics knobs for experiments (environment): `T1_HZ`, `T1_ZETA` (contact softness),
//! `T1_PGS`, `T1_SUBSTEPS`, `T1_FRICTION` (ground), `T1_FLGAIN` (friction-loss gain),
//! `T1_SLIP` (contact slip, m/s per N), `T1_ROOT_COM` (0: the torso's rapier frame at its
//! MuJoCo origin, not its centre of mass), `T1_SOFT` (1: MuJoCo's soft normal contact,
//! `T1Physics::soft_normal`; 0: rapier's rigid rows), `T1_FRIC` (1: MuJoCo's soft pyramidal
//! friction on those rows, `T1Physics::soft_friction`; 0: rapier's friction with the slip),
//! `T1_LIMIT` (1: MuJoCo's soft joint limits, `T1Physics::soft_limits`; 0: rapier's hard ones),
//! `T1_DIAG` (1: MuJoCo's `diagApprox` from `body_invweight0` in the pyramid's regularisation,
//! `T1Physics::contact_diag_approx`; 0: the points' exact `A_n`).

use serde_json::{Value, json};
use skillopt_sim::{MotorCommand, T1Config, T1MechState, T1World};

fn arr<const N: usize>(v: &Value) -> [f64; N] {
    let mut out = [0.0; N];
    for (o, x) in out.iter_mut().zip(v.as_array().expect("array")) {
        *o = x.as_f64().expect("number");
    }
    out
}

fn vecf(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

fn state_of(v: &Value) -> T1MechState {
    T1MechState {
        torso_pos_m: arr(&v["pos"]),
        torso_quat_wxyz: arr(&v["quat"]),
        torso_linvel_m_s: arr(&v["linvel"]),
        torso_angvel_rad_s: arr(&v["angvel"]),
        joint_rad: vecf(&v["q"]),
        joint_vel_rad_s: vecf(&v["dq"]),
    }
}

fn json_of(s: &T1MechState) -> Value {
    json!({
        "pos": s.torso_pos_m, "quat": s.torso_quat_wxyz, "linvel": s.torso_linvel_m_s,
        "angvel": s.torso_angvel_rad_s, "q": s.joint_rad, "dq": s.joint_vel_rad_s,
    })
}

fn config() -> T1Config {
    let mut cfg = T1Config {
        action_delay: false,
        ..T1Config::default()
    };
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<f64>().ok());
    let p = &mut cfg.physics;
    if let Some(x) = env("T1_HZ") {
        p.contact_hz = x as f32;
    }
    if let Some(x) = env("T1_ZETA") {
        p.contact_damping_ratio = x as f32;
    }
    if let Some(x) = env("T1_PGS") {
        p.pgs_iterations = x as usize;
    }
    if let Some(x) = env("T1_SUBSTEPS") {
        p.substeps = x as usize;
    }
    if let Some(x) = env("T1_FRICTION") {
        p.ground_friction = x as f32;
    }
    if let Some(x) = env("T1_SLIP") {
        p.contact_slip_m_s_per_n = x as f32;
    }
    if let Some(x) = env("T1_ROOT_COM") {
        p.root_frame_at_com = x != 0.0;
    }
    if let Some(x) = env("T1_SOFT") {
        p.soft_normal = x != 0.0;
    }
    if let Some(x) = env("T1_FRIC") {
        p.soft_friction = x != 0.0;
    }
    if let Some(x) = env("T1_LIMIT") {
        p.soft_limits = x != 0.0;
    }
    if let Some(x) = env("T1_DIAG") {
        p.contact_diag_approx = x != 0.0;
    }
    if let Some(x) = env("T1_FLGAIN") {
        p.frictionloss_gain = x as f32;
    }
    cfg
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 3 {
        eprintln!("usage: t1_state_step STATES.json H START...");
        std::process::exit(2);
    }
    let text = std::fs::read_to_string(&args[0]).expect("read the states file");
    let doc: Value = serde_json::from_str(&text).expect("states JSON");
    let h: usize = args[1].parse().expect("H");
    let rows = doc["rows"].as_array().expect("rows");
    let mut w = T1World::new(&config()).expect("T1 world");
    for a in &args[2..] {
        let k: usize = a.parse().expect("START");
        let before = if k == 0 {
            &doc["start"]
        } else {
            &rows[k - 1]["end"]
        };
        w.reset();
        w.set_mech_state(&state_of(before)).expect("set state");
        let mut steps = Vec::new();
        for row in rows.iter().skip(k).take(h) {
            let cmds: Vec<MotorCommand> = row["cmd"]
                .as_array()
                .expect("cmd")
                .iter()
                .map(|c| {
                    let c = vecf(c);
                    MotorCommand {
                        q_rad: c[0],
                        dq_rad_s: c[1],
                        kp: c[2],
                        kd: c[3],
                        tau_nm: c[4],
                    }
                })
                .collect();
            let p = match w.step(&cmds) {
                Ok(p) => p.clone(),
                Err(e) => {
                    eprintln!("start {k}: {e}");
                    break;
                }
            };
            let sensed = json!({
                "pos": p.torso_pos_m, "quat": p.torso_quat_wxyz,
                "q": p.joint_rad, "dq": p.joint_vel_rad_s,
            });
            let contacts: Vec<Value> = w
                .contact_normal_forces()
                .into_iter()
                .map(|(a, b, f)| json!([a, b, f]))
                .collect();
            steps.push(
                json!({"sensed": sensed, "end": json_of(&w.mech_state()), "contacts": contacts}),
            );
        }
        println!("{}", json!({"start": k, "steps": steps}));
    }
}
