//! `skillopt model --robot-type N [--json]`: the loaded robot model.

use skillopt_sim::RobotModel;

#[derive(clap::Args)]
pub struct Args {
    /// Heterogeneous robot type 0-4.
    #[arg(long, default_value_t = 0)]
    pub robot_type: u8,
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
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
