//! `skillopt run --robot t1` as a user types it: the T1's stand holds, the optimized back
//! get-up's trial is the same on every run of the same seed, and a behaviour for the other
//! robot is refused with what to do.

use std::process::Command;

use skillopt_testkit::behavior_path;

fn run(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_skillopt"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn the_t1_stands_and_its_trials_repeat_bit_for_bit() {
    let stand = behavior_path("t1/stand.xml");
    let stand = stand.to_str().unwrap();
    let (code, out, err) = run(&[
        "run",
        stand,
        "--robot",
        "t1",
        "--scenario",
        "stand",
        "--json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(v["upright"], true, "{out}");
    let h = v["torso_height"].as_f64().unwrap();
    assert!((h - 0.664).abs() < 0.01, "{out}");

    let getup = behavior_path("t1/getup_back_optimized.xml");
    let getup = getup.to_str().unwrap();
    let args = [
        "run",
        getup,
        "--robot",
        "t1",
        "--scenario",
        "getup-back",
        "--seed",
        "7",
        "--json",
    ];
    let (code, a, err) = run(&args);
    assert_eq!(code, Some(0), "{err}");
    let (_, b, _) = run(&args);
    assert_eq!(a, b);
}

/// `--trace` shows the T1's pose (session 15): the head, hands, shanks and feet as x/z and
/// the torso's lean, so a get-up's support can be read: standing, the feet are on the ground
/// below the torso and the head above it; lying face down after the fall to the front, the
/// head is ahead of the torso and the feet behind it, all near the ground, leaning forward.
#[test]
fn the_t1_trace_shows_where_its_head_hands_and_feet_are() {
    let getup = behavior_path("t1/getup_front.xml");
    let (code, _, err) = run(&[
        "run",
        getup.to_str().unwrap(),
        "--robot",
        "t1",
        "--scenario",
        "getup-front",
        "--noise",
        "off",
        "--trace",
    ]);
    assert_eq!(code, Some(0), "{err}");
    // "label=x/z" pairs and lean of a trace line.
    let field = |line: &str, key: &str| -> Vec<f64> {
        let v = line
            .split_whitespace()
            .find_map(|f| f.strip_prefix(&format!("{key}=")))
            .unwrap_or_else(|| panic!("no {key} in {line}"));
        v.split('/').map(|x| x.parse().unwrap()).collect()
    };
    let lines: Vec<&str> = err.lines().filter(|l| l.starts_with("trace ")).collect();
    let start = lines.iter().find(|l| l.contains("phase=start")).unwrap();
    assert!(field(start, "lean")[0].abs() < 0.05, "{start}");
    assert!(field(start, "head")[1] > 0.9, "{start}");
    for foot in ["foot_l", "foot_r"] {
        let f = field(start, foot);
        assert!(f[0].abs() < 0.15 && f[1] < 0.1, "{start}");
    }
    // The last cycle before the get-up starts: lying face down.
    let prone = lines
        .iter()
        .take_while(|l| !l.contains("phase=skill"))
        .last()
        .unwrap();
    assert!(field(prone, "lean")[0] > 0.9, "{prone}");
    let head = field(prone, "head");
    assert!(head[0] > 0.2 && head[1] < 0.15, "{prone}");
    for foot in ["foot_l", "foot_r"] {
        let f = field(prone, foot);
        assert!(f[0] < -0.4 && f[1] < 0.2, "{prone}");
    }
}

#[test]
fn a_behaviour_for_the_other_robot_is_refused() {
    let stand = behavior_path("t1/stand.xml");
    let (code, _, err) = run(&["run", stand.to_str().unwrap(), "--scenario", "stand"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("needs --robot t1"), "{err}");
    let nao = behavior_path("thesis/original/GetUpBack.xml");
    let (code, _, err) = run(&[
        "run",
        nao.to_str().unwrap(),
        "--robot",
        "t1",
        "--scenario",
        "getup-back",
    ]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("a Nao behaviour"), "{err}");
}

#[test]
fn bench_sim_runs_the_t1s_stand_and_get_up_on_one_or_two_worlds() {
    for (scenario, worlds, low_z, high_z) in
        [("standing", "1", 0.65, 0.68), ("getup-back", "2", 0.0, 0.5)]
    {
        let (code, out, err) = run(&[
            "bench",
            "sim",
            "--robot",
            "t1",
            "--scenario",
            scenario,
            "--seconds",
            "0.4",
            "--worlds",
            worlds,
            "--json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        let v: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
        assert_eq!(v["scenario"], scenario, "{out}");
        let n: u64 = worlds.parse().unwrap();
        // 0.4 s of 20 ms cycles on each world.
        assert_eq!(v["cycles"].as_u64(), Some(20 * n), "{out}");
        let z = v["torso_z_m"].as_f64().unwrap();
        assert!(z > low_z && z < high_z, "{scenario}: trunk at {z} m");
    }
    let (code, _, err) = run(&["bench", "sim", "--robot", "t1", "--scenario", "random"]);
    assert_ne!(code, Some(0));
    assert!(err.contains("standing or getup-back"), "{err}");
}

/// A config whose `[robust] physics` has `server` (session 14: experiments on the official
/// server), in a temporary directory next to a copy of the T1 stand.
fn server_config(dir_name: &str, physics: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("{dir_name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    std::fs::copy(behavior_path("t1/getup_back_diag.xml"), d.join("getup.xml")).unwrap();
    let cfg = d.join("server.toml");
    std::fs::write(
        &cfg,
        format!(
            "behavior = \"getup.xml\"\ntype = \"SlotBehavior\"\nobjective = \"get_up_shaped\"\nalgorithm = \"cmaes\"\nnum_exp = 2\nnum_thread = 1\nn_max = 1\nmin_change = -1.0\nmax_change = 1.0\nmin_change_delta = -0.01\nmax_change_delta = 0.01\nseed = 1\nsigma0 = 1.0\npopsize = 2\nslots = [4]\n\n[robust]\nconfirm_experiments = 0\nphysics = {physics}\n"
        ),
    )
    .unwrap();
    cfg
}

/// `skillopt optimize CFG --no-motion EXTRA...` into a run directory beside `cfg`: it must be
/// refused; its stderr.
fn refused_optimize(cfg: &std::path::Path, extra: &[&str]) -> String {
    let out = cfg.parent().unwrap().join("run");
    let mut args = vec![
        "optimize",
        cfg.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--no-motion",
    ];
    args.extend_from_slice(extra);
    let (code, _, err) = run(&args);
    assert_ne!(code, Some(0), "{args:?} ran");
    err
}

#[test]
fn server_experiments_need_servers_and_servers_need_server_experiments() {
    let cfg = server_config("skillopt-server-cfg", "[\"default\", \"server\"]");
    let err = refused_optimize(&cfg, &[]);
    assert!(
        err.contains("server.toml") && err.contains("`server`") && err.contains("--servers N"),
        "{err}"
    );
    let plain = server_config("skillopt-server-cfg-plain", "[\"default\"]");
    let err = refused_optimize(&plain, &["--servers", "1"]);
    assert!(
        err.contains("--servers 1") && err.contains("plays no experiment on the server"),
        "{err}"
    );
    // `server` is whole: combined with a term the config is refused with its line.
    let bad = server_config("skillopt-server-cfg-bad", "[\"server+substeps_8\"]");
    let err = refused_optimize(&bad, &[]);
    assert!(
        err.contains("server.toml:") && err.contains("combines with nothing"),
        "{err}"
    );
    for d in [cfg, plain, bad] {
        let _ = std::fs::remove_dir_all(d.parent().unwrap());
    }
}
