//! Sessions recorded from the real rcssserver3d (tests/data/README.md) replayed against
//! `skillopt serve`: every percept must have the real one's layout (the same perceptors in
//! the same order, the same GS fields, 2 decimals), the monitor must send one message per
//! cycle, full exactly where the real server sent a full state, with the play mode change
//! and the torso where both readers of the scene graph find it.

mod common;

use common::{Raw, Running, options};
use skillopt_serve::simspark::Options;
use skillopt_simspark::SceneTracker;
use skillopt_simspark::sexp::{self, Limits, Sexp};

fn load(name: &str) -> Vec<(String, String)> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let v: Vec<(String, String)> =
        serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
    v
}

/// The percept's layout: each item's head and `(n name)`, without `See` (its cadence
/// depends on when the robot was created) and `FRP` (contact), which are checked apart.
fn layout(text: &str) -> (Vec<String>, Vec<String>) {
    let items = sexp::parse(text, Limits::AGENT).expect("percept parses");
    let mut order = Vec::new();
    let mut frp_after = Vec::new();
    let mut last = String::new();
    for it in &items {
        let head = it.head().unwrap().to_string();
        let name = it
            .find("n")
            .and_then(|n| n.list()?.get(1)?.atom())
            .unwrap_or("")
            .to_string();
        match head.as_str() {
            "See" => {}
            "FRP" => frp_after.push(format!("{name} after {last}")),
            "GS" => {
                let keys: Vec<&str> = it.list().unwrap()[1..]
                    .iter()
                    .filter_map(Sexp::head)
                    .collect();
                order.push(format!("GS {}", keys.join(" ")));
            }
            _ => {
                last = name.clone();
                order.push(format!("{head} {name}"));
            }
        }
    }
    (order, frp_after)
}

/// Every number of the percept (outside GS's integers) has 2 decimals.
fn two_decimals(text: &str) -> bool {
    let items = sexp::parse(text, Limits::AGENT).unwrap();
    fn go(s: &Sexp, ok: &mut bool) {
        match s {
            Sexp::Atom(a) => {
                if a.parse::<f64>().is_ok() && !a.chars().all(|c| c.is_ascii_digit()) {
                    let frac = a.split_once('.').map(|(_, f)| f.len());
                    *ok &= frac == Some(2);
                }
            }
            Sexp::List(l) => l.iter().for_each(|x| go(x, ok)),
        }
    }
    let mut ok = true;
    for it in items.iter().filter(|i| i.head() != Some("GS")) {
        go(it, &mut ok);
    }
    ok
}

fn pm_of(text: &str) -> String {
    let items = sexp::parse(text, Limits::AGENT).unwrap();
    let gs = items.iter().find(|i| i.head() == Some("GS")).unwrap();
    gs.find("pm").unwrap().list().unwrap()[1]
        .atom()
        .unwrap()
        .to_string()
}

fn header_keys(text: &str) -> Vec<String> {
    let items = sexp::parse(text, Limits::MONITOR).unwrap();
    items[0]
        .list()
        .unwrap()
        .iter()
        .filter_map(|s| s.head().map(String::from))
        .collect()
}

/// The objects of `See` (no lines, no mypos/myorien): name -> (distance, h-angle, v-angle);
/// a robot's parts as `P<team>.<id>.<part>`.
fn see_objects(text: &str) -> Option<Vec<(String, [f64; 3])>> {
    let items = sexp::parse(text, Limits::AGENT).unwrap();
    let it = items.iter().find(|i| i.head() == Some("See"))?;
    let mut out = Vec::new();
    for d in &it.list().unwrap()[1..] {
        match d.head().unwrap() {
            "L" | "mypos" | "myorien" => {}
            "P" => {
                let team = d.find("team").unwrap().list().unwrap()[1].atom().unwrap();
                let id = d.find("id").unwrap().list().unwrap()[1].atom().unwrap();
                for part in &d.list().unwrap()[1..] {
                    if let Some(pol) = part.find("pol") {
                        let name = format!("P{team}.{id}.{}", part.head().unwrap());
                        out.push((name, pol.numbers::<3>().unwrap()));
                    }
                }
            }
            name => out.push((
                name.to_string(),
                d.find("pol").unwrap().numbers::<3>().unwrap(),
            )),
        }
    }
    Some(out)
}

/// The field lines of `See`, in order: (begin, end), each (distance, h-angle, v-angle).
fn see_lines(text: &str) -> Option<Vec<[[f64; 3]; 2]>> {
    let items = sexp::parse(text, Limits::AGENT).unwrap();
    let it = items.iter().find(|i| i.head() == Some("See"))?;
    let lines = it.list().unwrap()[1..]
        .iter()
        .filter(|d| d.head() == Some("L"))
        .map(|d| {
            let pols = &d.list().unwrap()[1..];
            [0, 1].map(|k| pols[k].numbers::<3>().unwrap())
        })
        .collect();
    Some(lines)
}

fn replay(file: &str, robot_type: u8) {
    let log = load(file);
    let srv = Running::start(Options {
        see_mypos: true,
        robot_type,
        ..options()
    });
    let mut mon = Raw::connect(&srv.monitor);
    let mut agent: Option<Raw> = None;
    let (mut real_tracker, mut our_tracker) = (SceneTracker::new(), SceneTracker::new());
    // The real server free-runs until the agent's first (syn) and sends several monitor
    // messages during the handshake; skillopt serve sends one at connect and then one per
    // cycle. So the monitor is compared from the beam's cycle on: real message after
    // agent percept k against ours after percept k.
    let mut handshake = true;
    let mut compared = (0, 0);
    let mut prev_time: Option<(f64, f64)> = None;
    let mut last_real_percept = String::new();
    let mut see_compared = 0;
    let mut last_real_see: Option<Vec<(String, [f64; 3])>> = None;
    let mut worst_see = [0.0f64; 3];
    let mut worst_line = [0.0f64; 3];
    let (mut last_real_lines, mut lines_compared) = (None, 0);
    let mut i = 0;
    while i < log.len() {
        let (who, text) = (&log[i].0, &log[i].1);
        match who.as_str() {
            "monitor<" => {
                real_tracker
                    .handle(text)
                    .expect("real monitor message parses");
                if handshake {
                    if i == 0 {
                        let ours = mon.recv().unwrap();
                        our_tracker.handle(&ours).unwrap();
                        assert!(ours.contains("(RSG 0 1)") && text.contains("(RSG 0 1)"));
                        assert_eq!(header_keys(&ours), header_keys(text), "full-state header");
                    }
                } else {
                    let ours = mon.recv().unwrap();
                    let u = our_tracker
                        .handle(&ours)
                        .expect("our monitor message parses");
                    let real_full = text.contains("(RSG 0 1)");
                    assert_eq!(
                        u.full,
                        real_full,
                        "message {i}: full/delta as the real server's\n{}",
                        &ours[..200.min(ours.len())]
                    );
                    if real_full {
                        assert_eq!(
                            header_keys(&ours),
                            header_keys(text),
                            "message {i}: full-state header"
                        );
                    } else {
                        assert_eq!(
                            header_keys(&ours),
                            header_keys(text),
                            "message {i}: delta header (play_mode only when it changed)"
                        );
                    }
                    let (rt, ot) = (real_tracker.torso().unwrap(), our_tracker.torso().unwrap());
                    assert!(
                        (rt.pos_m[0] - ot.pos_m[0]).abs() < 0.05
                            && (rt.pos_m[1] - ot.pos_m[1]).abs() < 0.05,
                        "message {i}: torso real {rt:?} ours {ot:?}"
                    );
                    assert!(
                        (rt.up_z - ot.up_z).abs() < 0.05,
                        "message {i}: torso up real {rt:?} ours {ot:?}"
                    );
                    compared.1 += 1;
                }
            }
            "monitor>" => mon.send(text).unwrap(),
            "agent>" => {
                if agent.is_none() {
                    agent = Some(Raw::connect(&srv.agent));
                }
                agent.as_mut().unwrap().send(text).unwrap();
                if text.contains("(beam") {
                    handshake = false;
                    // Ours sent nothing more during the handshake than the connect message
                    // and the cycle of (init)(syn): drain that one.
                    let m = mon.recv().unwrap();
                    our_tracker.handle(&m).unwrap();
                }
            }
            "agent<" => {
                let ours = agent.as_mut().unwrap().recv().unwrap();
                let (lr, fr) = layout(text);
                let (lo, fo) = layout(&ours);
                assert_eq!(
                    lo, lr,
                    "message {i}: percept layout\nreal: {text}\nours: {ours}"
                );
                for f in &fo {
                    let allowed = [
                        "rf after rlj5",
                        "lf after llj5",
                        "rf1 after rlj6",
                        "lf1 after llj6",
                    ];
                    assert!(
                        allowed.contains(&f.as_str()),
                        "FRP placed as the real server does: {f}"
                    );
                }
                for f in &fr {
                    assert!(
                        [
                            "rf after rlj5",
                            "lf after llj5",
                            "rf1 after rlj6",
                            "lf1 after llj6"
                        ]
                        .contains(&f.as_str()),
                        "the recording's FRP: {f}"
                    );
                }
                assert!(two_decimals(&ours), "message {i}: 2 decimals: {ours}");
                assert!(two_decimals(text));
                assert_eq!(
                    pm_of(&ours),
                    pm_of(text),
                    "message {i}: play mode in the percept"
                );
                let t = |m: &str| {
                    let items = sexp::parse(m, Limits::AGENT).unwrap();
                    items[0].find("now").unwrap().numbers::<1>().unwrap()[0]
                };
                if !handshake {
                    if let Some((pr, po)) = prev_time {
                        assert!(
                            ((t(text) - pr) - (t(&ours) - po)).abs() < 1e-6,
                            "message {i}: 20 ms per cycle"
                        );
                    }
                    prev_time = Some((t(text), t(&ours)));
                }
                // Vision: what is in view and where, against the real server's (its noise on:
                // sigma 0.1 % of the distance and 0.15 deg, a calibration error of up to 5 mm,
                // which is up to 1.5 deg at the 0.19 m of the robot's own lower arms).
                // The cadence: every 3rd cycle on both, from the robot's creation on the real
                // one, from the server's start here: ours is compared with the real one's last.
                if let Some(sr) = see_objects(text) {
                    last_real_see = Some(sr);
                    last_real_lines = see_lines(text);
                }
                // Field lines: the same segments in the same order, end points within the
                // noise (a clipped end point sits on the view's edge, where it moves along the
                // line with the head's pose).
                if !handshake
                    && let (Some(lr), Some(lo)) = (last_real_lines.clone(), see_lines(&ours))
                {
                    assert_eq!(
                        lo.len(),
                        lr.len(),
                        "message {i}: lines in view\nreal: {text}\nours: {ours}"
                    );
                    for (j, (r, o)) in lr.iter().zip(&lo).enumerate() {
                        for end in 0..2 {
                            let (r, o) = (r[end], o[end]);
                            assert!(
                                (r[0] - o[0]).abs() <= 0.02 * r[0] + 0.05
                                    && (r[1] - o[1]).abs() < 1.5
                                    && (r[2] - o[2]).abs() < 1.5,
                                "message {i}: line {j} end {end}: real {r:?} ours {o:?}"
                            );
                            for k in 0..3 {
                                worst_line[k] = worst_line[k].max((r[k] - o[k]).abs());
                            }
                        }
                    }
                    lines_compared += lo.len();
                }
                if !handshake
                    && let (Some(sr), Some(so)) = (last_real_see.clone(), see_objects(&ours))
                {
                    let names = |v: &[(String, [f64; 3])]| {
                        let mut n: Vec<String> = v.iter().map(|(n, _)| n.clone()).collect();
                        n.sort();
                        n
                    };
                    assert_eq!(
                        names(&so),
                        names(&sr),
                        "message {i}: in view
real: {text}
ours: {ours}"
                    );
                    // Distances and angles within the real server's noise. (Until session 7
                    // the absolute angles were 13-29 deg off: a beam after a step left the
                    // robot's colliders at the old place for one step, and rapier's contact
                    // recycling twisted the robot there; `sim/tests/teleport.rs`.)
                    let get = |v: &[(String, [f64; 3])], n: &str| {
                        v.iter().find(|(m, _)| m == n).map(|(_, p)| *p)
                    };
                    for (name, r) in &sr {
                        let o = get(&so, name).unwrap();
                        let d = r[0];
                        assert!(
                            (r[0] - o[0]).abs() <= 0.01 * d + 0.03,
                            "message {i}: {name} real {r:?} ours {o:?}"
                        );
                        if !name.starts_with('P') {
                            for k in 0..3 {
                                worst_see[k] = worst_see[k].max((r[k] - o[k]).abs());
                            }
                            // Landmarks and ball 2-23 m away: the noise (0.15 deg, a
                            // calibration error of up to 5 mm) is well under a degree.
                            assert!(
                                (r[1] - o[1]).abs() < 1.5 && (r[2] - o[2]).abs() < 1.5,
                                "message {i}: {name}'s angles: real {r:?} ours {o:?}"
                            );
                        }
                    }
                    for (a, b) in [("G1R", "G2R"), ("F1R", "F2R"), ("G1R", "B"), ("F1R", "B")] {
                        if let (Some(ra), Some(rb), Some(oa), Some(ob)) =
                            (get(&sr, a), get(&sr, b), get(&so, a), get(&so, b))
                        {
                            let (dr, dq) = (ra[1] - rb[1], oa[1] - ob[1]);
                            assert!(
                                (dr - dq).abs() < 1.5,
                                "message {i}: h-angle {a} - {b}: real {dr:.2} ours {dq:.2}"
                            );
                        }
                    }
                    see_compared += 1;
                }
                last_real_percept = text.clone();
                compared.0 += 1;
            }
            w => panic!("unknown entry {w}"),
        }
        i += 1;
    }
    assert!(!last_real_percept.is_empty());
    assert_eq!(compared, (15, 13), "percepts and monitor messages compared");
    assert!(see_compared >= 4, "See compared in {see_compared} percepts");
    assert!(lines_compared >= 20, "{lines_compared} lines compared");
    eprintln!(
        "{file}: See in {see_compared} percepts, flags/goals/ball worst |d| {:.3} m, absolute |h| \
         {:.2} deg, |v| {:.2} deg; {lines_compared} field lines, end points worst |d| {:.3} m, \
         |h| {:.2} deg, |v| {:.2} deg",
        worst_see[0], worst_see[1], worst_see[2], worst_line[0], worst_line[1], worst_line[2]
    );
    drop(agent);
    drop(mon);
    srv.stop();
}

#[test]
fn type_0_session_has_the_real_servers_structure() {
    replay("real_session_t0.json", 0);
}

#[test]
fn type_4_session_has_the_real_servers_structure() {
    replay("real_session_t4.json", 4);
}
