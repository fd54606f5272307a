//! The `stewart` command: scenario runs, sweeps, benchmarks, kinematics and
//! workspace of a hydraulic Stewart platform test bench. The work is done by
//! the `stewart-app` library; this crate holds flags, printing and exit codes.
//!
//! Exit codes: 0 success (or every pass criterion met), 1 a pass criterion
//! failed, 2 an error (bad input, unreachable pose, failed run), 3 a run
//! interrupted by Ctrl-C or SIGTERM (parked, outputs kept).

mod args;
mod commands;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Test bench for hydraulic 6-DOF Stewart platforms.
#[derive(Debug, Parser)]
#[command(name = "stewart", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Leg lengths of a pose (inverse kinematics).
    Ik(commands::ik::Args),
    /// Pose of a set of leg lengths (forward kinematics).
    Fk(commands::fk::Args),
    /// Run a scenario headless: metrics, time series, verdict.
    Run(commands::run::Args),
    /// One scenario over a grid or a Monte Carlo of varied figures, in parallel.
    Sweep(commands::sweep::Args),
    /// One scenario flown by several controllers side by side (and per sweep cell).
    Compare(commands::compare::Args),
    /// The bench's own performance figures in one table.
    Bench(commands::bench::Args),
    /// Leg forces of a pose, velocity and acceleration (inverse dynamics).
    Dynamics(commands::dynamics::Args),
    /// Single-axis excursions of the model beside Table 1 of the seed paper.
    Workspace(commands::workspace::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Ik(args) => commands::ik::run(&args),
        Command::Fk(args) => commands::fk::run(&args),
        Command::Run(args) => commands::run::run(&args),
        Command::Bench(args) => commands::bench::run(&args),
        Command::Sweep(args) => commands::sweep::run(&args),
        Command::Compare(args) => commands::compare::run(&args),
        Command::Dynamics(args) => commands::dynamics::run(&args),
        Command::Workspace(args) => commands::workspace::run(&args),
    };
    match result {
        Ok(code) => code,
        Err(error) => {
            eprintln!("error: {error:#}");
            ExitCode::from(2)
        }
    }
}
