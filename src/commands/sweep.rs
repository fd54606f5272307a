//! `stewart sweep`: one scenario over a grid or a seeded Monte Carlo of
//! varied figures, in parallel on all cores, with a summary table and CSV;
//! `--shard K/N` runs one slice for a batch scheduler, `--merge` joins them.
//! The sweep itself is `stewart_app::sweep`; this is its flags and printing.
//! Ctrl-C stops it: runs in progress park, no new one starts, the table is
//! written with an `interrupted` or `not-run` outcome where they stopped,
//! and the command exits 3.

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use anyhow::{Context, Result, anyhow, bail};
use stewart_app::scenario::vary::{Range, parse_range};
use stewart_app::scenario::{ControllerKind, Scenario};
use stewart_app::sweep::{self, Table, parse_shard};

use crate::args::RerunArgs;

/// Flags of `stewart sweep`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scenario file to vary (ignored with `--merge`).
    pub scenario: Option<PathBuf>,
    /// A varied figure `NAME=FROM..TO:COUNT`: payload_kg, f, radius_mm,
    /// stiffness_factor, noise_v; gamma_r, gamma_k, gamma_k2 on
    /// adaptive-backstepping;
    /// pid_kp, pid_ki, pid_kd on pid; ct_bandwidth on computed-torque.
    #[arg(long = "vary", value_name = "NAME=FROM..TO:COUNT")]
    pub vary: Vec<String>,
    /// Fly the scenario with this built-in controller instead of its own
    /// (same plant, seed, sensors and rated model), e.g. to tune a baseline.
    #[arg(long, value_name = "NAME")]
    pub controller: Option<String>,
    /// Draw this many seeded uniform samples in the ranges instead of the grid.
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub monte_carlo: Option<usize>,
    /// Seed of the Monte Carlo draw; each run's own seed is the scenario's
    /// plus its index.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Run only slice K of N (1-based): runs whose index is K−1 modulo N.
    #[arg(long, value_name = "K/N", allow_hyphen_values = true)]
    pub shard: Option<String>,
    /// Output folder. Default `out/<scenario name>-sweep`.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Join the shard CSVs `FILES…` into `--out`'s `sweep.csv`.
    #[arg(long, value_name = "FILES", num_args = 1..)]
    pub merge: Vec<PathBuf>,
    /// Rerun recording of every run.
    #[command(flatten)]
    pub rerun: RerunArgs,
}

/// Runs the command: 0 when every run passes, 1 when any fails.
pub fn run(args: &Args) -> Result<ExitCode> {
    if !args.merge.is_empty() {
        return merge(args);
    }
    // Ctrl-C and SIGTERM stop the sweep, from here on (planning included): no
    // run starts, the running ones park, and the table is written with what ran.
    let stop = Arc::new(AtomicBool::new(false));
    for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        signal_hook::flag::register(signal, stop.clone())
            .context("installing the signal handler")?;
    }
    let path = args
        .scenario
        .as_ref()
        .ok_or_else(|| anyhow!("stewart sweep needs a scenario file (or --merge)"))?;
    let mut base = Scenario::load(path)?;
    if let Some(name) = &args.controller {
        let kind = ControllerKind::from_name(name).ok_or_else(|| {
            anyhow!(
                "--controller {name:?}: expected adaptive-backstepping, adaptive-fixed, pid or \
                 computed-torque"
            )
        })?;
        base = base.with_controller(kind)?;
    }
    // The command line's ranges, or else the file's `[sweep]`.
    let (ranges, monte_carlo, seed): (Vec<Range>, _, _) = if args.vary.is_empty() {
        (
            base.sweep
                .vary
                .iter()
                .map(|v| parse_range(v))
                .collect::<Result<_>>()?,
            args.monte_carlo.or(base.sweep.monte_carlo),
            if args.seed == 0 {
                base.sweep.seed
            } else {
                args.seed
            },
        )
    } else {
        (
            args.vary
                .iter()
                .map(|v| parse_range(v))
                .collect::<Result<_>>()?,
            args.monte_carlo,
            args.seed,
        )
    };
    if ranges.is_empty() {
        bail!("stewart sweep needs at least one --vary (or a [sweep] section with vary)");
    }
    let shard = args.shard.as_deref().map(parse_shard).transpose()?;
    let recording = args.rerun.options()?;
    // Check every run before running any.
    let runs = sweep::plan(&base, &ranges, monte_carlo, seed, shard)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{}-sweep", base.name)));
    let bar = indicatif::ProgressBar::new(runs.len() as u64);
    if !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    let rows = sweep::run_all(&runs, &out, recording.as_ref(), &stop, &|| bar.inc(1));
    bar.finish_and_clear();
    let table = Table::new(&ranges, &rows?);
    println!("{}", table.header.replace(',', "  "));
    for line in &table.lines {
        println!("{}", line.replace(',', "  "));
    }
    let path = table.write(&out, shard)?;
    let verdict = match (table.complete, table.all_pass) {
        (false, _) => "INCOMPLETE (interrupted)",
        (true, true) => "all pass",
        (true, false) => "some FAIL",
    };
    println!(
        "{} runs, {verdict}; table: {}",
        table.lines.len(),
        path.display()
    );
    Ok(if !table.complete {
        ExitCode::from(super::run::INTERRUPTED)
    } else if table.all_pass {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn merge(args: &Args) -> Result<ExitCode> {
    let out = args.out.clone().unwrap_or_else(|| PathBuf::from("."));
    let (path, count) = sweep::merge(&args.merge, &out)?;
    println!("merged {count} runs into {}", path.display());
    Ok(ExitCode::SUCCESS)
}
