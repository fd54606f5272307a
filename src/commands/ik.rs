//! `stewart ik`: leg lengths of a pose.

use std::process::ExitCode;

use anyhow::{Context, Result};
use stewart_model::kinematics::leg_lengths;
use stewart_model::workspace::{binding_limit, check_reachable};

use crate::args::ModelArg;
use stewart_app::units::{parse_list, pose_from_mm_deg};

/// Flags of `stewart ik`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Pose `x,y,z,roll,pitch,yaw` in mm and degrees relative to the neutral
    /// pose (x surge, y sway, z heave; roll about x, pitch about y, yaw about z).
    #[arg(long, allow_hyphen_values = true)]
    pub pose: String,
    #[command(flatten)]
    pub model: ModelArg,
    /// Print JSON (`leg_lengths_mm`, `binding_limit`, `margin`).
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> Result<ExitCode> {
    let geometry = args.model.load()?;
    let c = parse_list::<6>("--pose", &args.pose)?;
    let pose = pose_from_mm_deg(&geometry.neutral_pose, &c);
    check_reachable(&geometry, &pose).with_context(|| format!("--pose {}", args.pose))?;
    let lengths = leg_lengths(&geometry, &pose);
    let (limit, margin) = binding_limit(&geometry, &pose);
    let mm: Vec<f64> = lengths.iter().map(|l| l * 1e3).collect();
    if args.json {
        let out = serde_json::json!({
            "leg_lengths_mm": mm,
            "binding_limit": limit.to_string(),
            "margin": limit.format_amount(margin),
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        println!("leg  length [mm]  stroke used [mm]");
        for (i, (l, leg)) in mm.iter().zip(geometry.legs.iter()).enumerate() {
            println!(
                "{:>3}  {:>11.3}  {:>16.3}",
                i + 1,
                l,
                l - leg.length_min * 1e3
            );
        }
        println!(
            "closest limit: {limit}, margin {}",
            limit.format_amount(margin)
        );
    }
    Ok(ExitCode::SUCCESS)
}
