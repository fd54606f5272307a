//! `stewart fk`: pose of a set of leg lengths.

use std::process::ExitCode;

use anyhow::{Result, bail};
use nalgebra::Vector6;
use stewart_model::kinematics::ForwardKinematics;

use crate::args::ModelArg;
use stewart_app::units::{parse_list, pose_to_mm_deg};

/// Flags of `stewart fk`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Leg lengths `l1,…,l6` in mm, joint centre to joint centre.
    #[arg(long)]
    pub legs: String,
    #[command(flatten)]
    pub model: ModelArg,
    /// Print JSON (`pose` with `x`, `y`, `z` in mm and `roll`, `pitch`, `yaw` in degrees).
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> Result<ExitCode> {
    let geometry = args.model.load()?;
    let mm = parse_list::<6>("--legs", &args.legs)?;
    for (i, (l, leg)) in mm.iter().zip(geometry.legs.iter()).enumerate() {
        let (lo, hi) = (leg.length_min * 1e3, leg.length_max * 1e3);
        if !(lo..=hi).contains(l) {
            bail!(
                "--legs: leg {} length {l} mm is outside its stroke [{lo:.3}, {hi:.3}] mm",
                i + 1
            );
        }
    }
    let lengths = Vector6::from_iterator(mm.iter().map(|l| l * 1e-3));
    let solution =
        ForwardKinematics::default().solve(&geometry, &lengths, &geometry.neutral_pose)?;
    let [x, y, z, roll, pitch, yaw] = pose_to_mm_deg(&geometry.neutral_pose, &solution.pose);
    if args.json {
        let out = serde_json::json!({
            "pose": { "x": x, "y": y, "z": z, "roll": roll, "pitch": pitch, "yaw": yaw },
            "iterations": solution.iterations,
            "residual_m": solution.residual,
            "condition_number": solution.condition,
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        println!("pose relative to neutral (R = Rz(yaw)·Ry(pitch)·Rx(roll)):");
        println!("  x (surge) {x:10.4} mm   roll  {roll:9.5}°");
        println!("  y (sway)  {y:10.4} mm   pitch {pitch:9.5}°");
        println!("  z (heave) {z:10.4} mm   yaw   {yaw:9.5}°");
        println!(
            "{} Newton iterations, residual {:.2e} m, Jacobian condition {:.2}",
            solution.iterations, solution.residual, solution.condition
        );
    }
    Ok(ExitCode::SUCCESS)
}
