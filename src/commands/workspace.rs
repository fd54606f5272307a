//! `stewart workspace`: the single-axis excursion table beside Table 1.

use std::process::ExitCode;

use anyhow::Result;
use stewart_model::reference::{TABLE1_EXCURSIONS, relative_deviation};
use stewart_model::workspace::table1_excursions;

use crate::args::ModelArg;

/// Flags of `stewart workspace`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub model: ModelArg,
    /// Print JSON: an object keyed by axis, each `[min, max]` in mm or degrees,
    /// heave counted from the settled pose as Table 1 counts it.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> Result<ExitCode> {
    let geometry = args.model.load()?;
    let excursions = table1_excursions(&geometry)?;
    let display = |rotation: bool, v: f64| if rotation { v.to_degrees() } else { v * 1e3 };
    if args.json {
        let mut out = serde_json::Map::new();
        for e in &excursions {
            let r = e.axis.is_rotation();
            out.insert(
                e.axis.name().into(),
                serde_json::json!([display(r, e.min), display(r, e.max)]),
            );
        }
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(ExitCode::SUCCESS);
    }
    println!(
        "single-axis excursions from the neutral pose (heave from the settled pose, as Table 1)"
    );
    println!(
        "axis    unit        model min   model max   Table 1 min  Table 1 max  worst dev  binding (min / max)"
    );
    let mut worst: f64 = 0.0;
    for (e, (_, lo, hi)) in excursions.iter().zip(TABLE1_EXCURSIONS.iter()) {
        let r = e.axis.is_rotation();
        let dev = relative_deviation(e.axis, e.min, *lo)
            .abs()
            .max(relative_deviation(e.axis, e.max, *hi).abs());
        worst = worst.max(dev);
        println!(
            "{:<7} {:<10} {:>10.3}  {:>10.3}  {:>11.3}  {:>11.3}  {:>8.2}%  {} / {}",
            e.axis.name(),
            if r { "deg" } else { "mm" },
            display(r, e.min),
            display(r, e.max),
            display(r, *lo),
            display(r, *hi),
            dev * 100.0,
            e.binding_min,
            e.binding_max
        );
    }
    println!("worst deviation from Table 1: {:.2}%", worst * 100.0);
    Ok(ExitCode::SUCCESS)
}
