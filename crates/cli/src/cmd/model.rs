//! `skillopt model [--robot nao|t1] [--robot-type N] [--json]`: the loaded robot model.

use skillopt_sim::{RobotModel, T1Model};

/// Which robot: SimSpark's Nao (its types by `--robot-type`) or RCSSServerMJ's Booster T1.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum RobotArg {
    #[default]
    Nao,
    T1,
}

#[derive(clap::Args)]
pub struct Args {
    #[arg(long, value_enum, default_value = "nao")]
    pub robot: RobotArg,
    /// Heterogeneous robot type 0-4.
    #[arg(long, default_value_t = 0)]
    pub robot_type: u8,
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    if args.robot == RobotArg::T1 {
        return run_t1(args.json);
    }
    let m = RobotModel::nao(args.robot_type)?;
    let joints: Vec<_> = m
        .joints()
        .iter()
        .map(|j| {
            serde_json::json!({
                "name": j.name, "id": j.id, "axis": j.axis,
                "min_deg": j.min_deg, "max_deg": j.max_deg,
                "max_speed_rad_s": j.max_speed_rad_s, "max_torque_nm": j.max_torque_nm,
            })
        })
        .collect();
    let bodies: Vec<_> = m
        .bodies()
        .iter()
        .map(|b| serde_json::json!({ "name": b.name, "mass_kg": b.mass_kg }))
        .collect();
    if args.json {
        let v = serde_json::json!({
            "robot_type": args.robot_type,
            "total_mass_kg": m.total_mass_kg(),
            "standing_torso_height_m": m.standing_torso_height_m(),
            "bodies": bodies,
            "joints": joints,
        });
        println!("{v}");
    } else {
        println!(
            "Nao type {}: {} bodies, {:.4} kg, standing torso height {:.4} m",
            args.robot_type,
            m.bodies().len(),
            m.total_mass_kg(),
            m.standing_torso_height_m()
        );
        for j in m.joints() {
            println!(
                "  {:>2} {:<5} axis [{:>7.4} {:>7.4} {:>7.4}]  {:>7.2} .. {:>7.2} deg  {:.4} rad/s  {} N m",
                j.id,
                j.name,
                j.axis[0],
                j.axis[1],
                j.axis[2],
                j.min_deg,
                j.max_deg,
                j.max_speed_rad_s,
                j.max_torque_nm
            );
        }
    }
    Ok(())
}

/// The T1's facts with the Nao's keys (`axis` in the torso frame at the zero pose; no speed
/// limit: `max_speed_rad_s` null) plus the MuJoCo joint parameters.
fn run_t1(json: bool) -> anyhow::Result<()> {
    let m = T1Model::builtin()?;
    let frames = m.body_frames(&[]);
    let rotate = |q: [f64; 4], v: [f64; 3]| {
        let [w, x, y, z] = q;
        let t = [
            2.0 * (y * v[2] - z * v[1]),
            2.0 * (z * v[0] - x * v[2]),
            2.0 * (x * v[1] - y * v[0]),
        ];
        [
            v[0] + w * t[0] + y * t[2] - z * t[1],
            v[1] + w * t[1] + z * t[0] - x * t[2],
            v[2] + w * t[2] + x * t[1] - y * t[0],
        ]
    };
    let joints: Vec<_> = m
        .joints()
        .iter()
        .enumerate()
        .map(|(id, j)| {
            serde_json::json!({
                "name": j.name, "id": id, "effector": j.effector, "perceptor": j.perceptor,
                "axis": rotate(frames[j.body].1, j.axis),
                "min_deg": j.range_rad[0].to_degrees(), "max_deg": j.range_rad[1].to_degrees(),
                "min_rad": j.range_rad[0], "max_rad": j.range_rad[1],
                "max_speed_rad_s": null, "max_torque_nm": j.force_limit_nm,
                "armature_kg_m2": j.armature_kg_m2, "damping_nm_s_rad": j.damping_nm_s_rad,
                "frictionloss_nm": j.frictionloss_nm,
            })
        })
        .collect();
    let bodies: Vec<_> = m
        .bodies()
        .iter()
        .map(|b| serde_json::json!({ "name": b.name, "mass_kg": b.mass_kg }))
        .collect();
    let max_torque = m
        .joints()
        .iter()
        .map(|j| j.force_limit_nm)
        .fold(0.0, f64::max);
    if json {
        let v = serde_json::json!({
            "robot": "t1",
            "robot_type": null,
            "total_mass_kg": m.total_mass_kg(),
            "standing_torso_height_m": m.standing_torso_height_m(),
            "max_torque_nm": max_torque,
            "bodies": bodies,
            "joints": joints,
            "colliders": m.colliders().len(),
        });
        println!("{v}");
    } else {
        println!(
            "Booster T1 (rcsssmj 0.2.1): {} bodies, {:.4} kg, {} hinges, {} colliders, zero-pose torso height {:.4} m",
            m.bodies().len(),
            m.total_mass_kg(),
            m.joints().len(),
            m.colliders().len(),
            m.standing_torso_height_m()
        );
        for (id, j) in m.joints().iter().enumerate() {
            println!(
                "  {:>2} {:<5} {:<20} {:>8.2} .. {:>7.2} deg  {:>4} N m",
                id,
                j.effector,
                j.name,
                j.range_rad[0].to_degrees(),
                j.range_rad[1].to_degrees(),
                j.force_limit_nm
            );
        }
    }
    Ok(())
}
