//! Exploration: does ODE's joint give explain where SimSpark's feet are? Along a trace's own
//! states (SimSpark's joint angles and velocities, torso pose and rates), each joint's
//! anchors part by the centripetal term `h^2/2 (w_c x (w_c x r_c) - w_p x (w_p x r_p))` per
//! step, of which the next step corrects the world ERP (0.2): `e <- (1 - ERP) e + d`. The
//! left foot's predicted offset (the sum along the leg) is printed beside SimSpark's foot
//! minus the foot skillopt places from SimSpark's angles (`feet::foot_geometry`).
//! `cargo run --release -p skillopt-fidelity --example give -- TRACE [FROM TO] [ERP]`
use skillopt_fidelity::feet::foot_geometry;
use skillopt_fidelity::{one_step::state_of_rows, trace_world};
use skillopt_sim::PhysicsSettings;

type V = [f64; 3];
fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn add(a: V, b: V) -> V {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn scale(a: V, s: f64) -> V {
    [a[0] * s, a[1] * s, a[2] * s]
}
/// Rotates v by the unit quaternion (x, y, z, w).
fn rot(q: [f64; 4], v: V) -> V {
    let u = [q[0], q[1], q[2]];
    let t = scale(cross(u, v), 2.0);
    add(add(v, scale(t, q[3])), cross(u, t))
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = args.get(1).map_or("fcp_getup_back_t1", String::as_str);
    let from: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(140);
    let to: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(165);
    let erp: f64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(0.2);
    let h = 0.02;
    let nt = skillopt_fidelity::golden_trace(name).unwrap();
    let t = &nt.trace;
    let feet = foot_geometry(&nt).unwrap();
    let mut w = trace_world(&nt, PhysicsSettings::default()).unwrap();
    let model = w.model().clone();
    let nj = model.joints().len();
    let mut e = vec![[0.0; 3]; nj];
    for k in 1..t.rows.len().min(to + 1) {
        let st = state_of_rows(&t.rows[k - 1], &t.rows[k]);
        w.set_state(&st);
        let poses: Vec<(V, [f64; 4])> = w.link_poses().map(|(_, p, q)| (p, q)).collect();
        // Angular velocity of every body: the torso's, plus each joint's axis times its rate
        // down the tree (parents first: a body's index is above its parent's).
        let mut omega = vec![[0.0; 3]; model.bodies().len()];
        omega[0] = st.torso_angvel_rad_s;
        let mut order: Vec<usize> = (0..nj).collect();
        let depth = |mut b: usize| {
            let mut d = 0;
            while let Some(p) = model.bodies()[b].parent {
                b = p;
                d += 1;
            }
            d
        };
        order.sort_by_key(|&j| depth(model.joints()[j].child_body));
        for &j in &order {
            let s = &model.joints()[j];
            let axis = rot(poses[s.parent_body].1, s.axis);
            omega[s.child_body] = add(omega[s.parent_body], scale(axis, st.joint_rad_s[s.id]));
        }
        for &j in &order {
            let s = &model.joints()[j];
            let (xc, qc) = poses[s.child_body];
            let (xp, _) = poses[s.parent_body];
            let ca = model.bodies()[s.child_body].pos_m;
            let anchor = add(xc, rot(qc, sub(s.anchor_m, ca)));
            let (rc, rp) = (sub(anchor, xc), sub(anchor, xp));
            let (wc, wp) = (omega[s.child_body], omega[s.parent_body]);
            let d = scale(
                sub(cross(wc, cross(wc, rc)), cross(wp, cross(wp, rp))),
                h * h / 2.0,
            );
            e[j] = add(scale(e[j], 1.0 - erp), d);
        }
        if k < from {
            continue;
        }
        // The left foot's offset: the joints from the torso down to it.
        let foot = model.body_index("lfoot").unwrap();
        let mut off = [0.0; 3];
        let mut b = foot;
        while let Some(j) = model.joints().iter().position(|s| s.child_body == b) {
            off = add(off, e[j]);
            b = model.joints()[j].parent_body;
        }
        let m = feet.iter().find(|f| f.row == k && f.foot == 0);
        let measured = m.map(|f| scale(f.center_err_m, -1000.0));
        println!(
            "row {k}: predicted {:+.1} {:+.1} {:+.1} mm, SimSpark minus ours {} ",
            off[0] * 1000.0,
            off[1] * 1000.0,
            off[2] * 1000.0,
            measured.map_or("-".into(), |m| format!(
                "{:+.1} {:+.1} {:+.1} mm",
                m[0], m[1], m[2]
            ))
        );
    }
}
