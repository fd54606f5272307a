//! `stewart dynamics`: leg forces of a motion (inverse dynamics).

use std::process::ExitCode;

use anyhow::{Context, Result};
use stewart_model::dynamics::RigidBodyModel;
use stewart_model::pose::Twist;
use stewart_model::workspace::check_reachable;

use crate::args::ModelArg;
use stewart_app::units::{parse_list, pose_from_mm_deg, si_from_mm_deg};

/// Flags of `stewart dynamics`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Pose `x,y,z,roll,pitch,yaw` in mm and degrees relative to the neutral
    /// pose, as in `stewart ik`.
    #[arg(long, allow_hyphen_values = true)]
    pub pose: String,
    /// Platform velocity `vx,vy,vz,wx,wy,wz`: the platform origin's velocity
    /// [mm/s] and the angular velocity about the base axes [deg/s].
    #[arg(long, allow_hyphen_values = true, default_value = "0,0,0,0,0,0")]
    pub velocity: String,
    /// Platform acceleration `ax,ay,az,αx,αy,αz` [mm/s², deg/s²], the time
    /// derivative of `--velocity`.
    #[arg(long, allow_hyphen_values = true, default_value = "0,0,0,0,0,0")]
    pub acceleration: String,
    /// Payload mass [kg]; the model's payload scaled to it (same shape and
    /// centre of mass). The model file's payload when absent.
    #[arg(long, value_name = "KG", allow_hyphen_values = true)]
    pub payload_kg: Option<f64>,
    #[command(flatten)]
    pub model: ModelArg,
    /// Print JSON (`leg_forces_n`).
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> Result<ExitCode> {
    let geometry = args.model.load()?;
    let pose = pose_from_mm_deg(
        &geometry.neutral_pose,
        &parse_list::<6>("--pose", &args.pose)?,
    );
    check_reachable(&geometry, &pose).with_context(|| format!("--pose {}", args.pose))?;
    let twist = Twist::from_vector(&si_from_mm_deg(&parse_list::<6>(
        "--velocity",
        &args.velocity,
    )?));
    let twist_rate = si_from_mm_deg(&parse_list::<6>("--acceleration", &args.acceleration)?);
    let mut model = RigidBodyModel::new(geometry);
    if let Some(mass) = args.payload_kg {
        let payload = model
            .geometry()
            .payload_scaled_to(mass)
            .map_err(|e| anyhow::anyhow!("--payload-kg: {e}"))?;
        model.set_payload(&payload);
    }
    let forces = model.inverse_dynamics(&pose, &twist, &twist_rate)?;
    if args.json {
        let out = serde_json::json!({ "leg_forces_n": forces.as_slice() });
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        println!("leg  force [N] (positive extends the leg)");
        for (i, f) in forces.iter().enumerate() {
            println!("{:>3}  {f:>10.2}", i + 1);
        }
        println!(
            "platform and payload weight: {:.1} N",
            model.parameters().platform_mass() * model.gravity
        );
    }
    Ok(ExitCode::SUCCESS)
}
