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

/// Largest velocity component [mm/s or deg/s]: 100 m/s, 100 000 °/s, far
/// beyond any rig yet small enough that the forces stay finite.
const MAX_VELOCITY: f64 = 1e5;
/// Largest acceleration component [mm/s² or deg/s²]: about 1000 g.
const MAX_ACCELERATION: f64 = 1e7;

/// The six values of `option`, each at most `max` in magnitude.
fn bounded(option: &str, text: &str, max: f64) -> Result<[f64; 6]> {
    let values = parse_list::<6>(option, text)?;
    if let Some(i) = values.iter().position(|v| v.abs() > max) {
        let raw = text.split(',').nth(i).unwrap_or_default().trim();
        anyhow::bail!("{option}: value {} `{raw}` exceeds ±{max:e}", i + 1);
    }
    Ok(values)
}

/// Runs the command.
pub fn run(args: &Args) -> Result<ExitCode> {
    let geometry = args.model.load()?;
    let pose = pose_from_mm_deg(
        &geometry.neutral_pose,
        &parse_list::<6>("--pose", &args.pose)?,
    );
    check_reachable(&geometry, &pose).with_context(|| format!("--pose {}", args.pose))?;
    let velocity = bounded("--velocity", &args.velocity, MAX_VELOCITY)?;
    let twist = Twist::from_vector(&si_from_mm_deg(&velocity));
    let twist_rate = si_from_mm_deg(&bounded(
        "--acceleration",
        &args.acceleration,
        MAX_ACCELERATION,
    )?);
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
