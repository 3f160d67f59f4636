//! Exploration: a weightless, contact-free Nao whose joints are driven must keep its angular
//! momentum about its centre of mass (only internal forces act): printed per step.
//! `cargo run --release -p skillopt-fidelity --example momentum`
use rapier3d::prelude::*;
use skillopt_sim::{PhysicsSettings, StartState, World, WorldConfig};

type V3 = [f64; 3];
fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// (mass, world com, world inertia-times-omega helper data) per body.
fn bodies(w: &World) -> Vec<(f64, V3, Rotation, Vector)> {
    let (mb, set) = w.multibody_and_bodies();
    mb.links()
        .map(|l| {
            let rb = &set[l.rigid_body_handle()];
            let mp = &rb.mass_properties().local_mprops;
            let pose = *rb.position();
            let com = pose * mp.local_com;
            (
                mp.mass() as f64,
                [com.x as f64, com.y as f64, com.z as f64],
                pose.rotation * mp.principal_inertia_local_frame,
                mp.principal_inertia(),
            )
        })
        .collect()
}

fn main() {
    let mut physics = PhysicsSettings {
        root_damping: 0.0,
        joint_damping: 0.0,
        ..PhysicsSettings::default()
    };
    if let Some(v) = std::env::var("ARM").ok().and_then(|v| v.parse().ok()) {
        physics.joint_armature = v;
    }
    if let Some(v) = std::env::var("SUB").ok().and_then(|v| v.parse().ok()) {
        physics.substeps = v;
    }
    let cfg = WorldConfig {
        physics,
        ..WorldConfig::default()
    };
    let mut w = World::new(&cfg).unwrap();
    w.reset(StartState::StandingZero, 0);
    w.float_weightless(1.5);
    let names: Vec<String> = w.model().joints().iter().map(|j| j.name.clone()).collect();
    let cmd: Vec<f64> = names
        .iter()
        .map(|n| match n.as_str() {
            "laj1" | "raj1" => 6.0,
            "llj3" | "rlj3" => -5.0,
            "llj4" | "rlj4" => 4.0,
            "laj2" => 3.0,
            "raj2" => -3.0,
            _ => 0.0,
        })
        .collect();
    let h = 0.02;
    let mut prev = bodies(&w);
    for k in 0..12 {
        w.step(&cmd).unwrap();
        let now = bodies(&w);
        let m: f64 = now.iter().map(|b| b.0).sum();
        let mut c = [0.0; 3];
        let mut c0 = [0.0; 3];
        for (b, p) in now.iter().zip(&prev) {
            for i in 0..3 {
                c[i] += b.0 * b.1[i] / m;
                c0[i] += p.0 * p.1[i] / m;
            }
        }
        let vc = sub(c, c0).map(|x| x / h);
        let mut l = [0.0; 3];
        for (b, p) in now.iter().zip(&prev) {
            let v = sub(b.1, p.1).map(|x| x / h);
            let r = sub(b.1, c);
            let lin = cross(r, sub(v, vc));
            // body angular velocity from the two orientations (world axes)
            let dq = b.2 * p.2.inverse();
            let aa = dq.to_scaled_axis() / h as f32;
            // I_world * omega with I = R diag(I) R^T
            let local = b.2.inverse() * aa;
            let il = Vector::new(local.x * b.3.x, local.y * b.3.y, local.z * b.3.z);
            let iw = b.2 * il;
            for i in 0..3 {
                l[i] += b.0 * lin[i] + iw[i] as f64;
            }
        }
        println!(
            "step {k}: L about com = ({:+.5}, {:+.5}, {:+.5}) kg m^2/s, com v ({:+.4}, {:+.4}, {:+.4})",
            l[0], l[1], l[2], vc[0], vc[1], vc[2]
        );
        prev = now;
    }
}
