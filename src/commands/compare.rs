//! `stewart compare`: one scenario flown by several controllers on the same
//! plant, seed and sensors, each with its own gains, side by side (and per
//! cell of a sweep with `--vary`). The comparison itself is
//! `stewart_app::compare`; this is its flags and printing.

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use anyhow::{Context, Result, anyhow};
use stewart_app::compare::{self, Comparison};
use stewart_app::scenario::vary::{Range, parse_range};
use stewart_app::scenario::{ControllerKind, Scenario};

/// Flags of `stewart compare`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scenario file.
    pub scenario: PathBuf,
    /// The controllers, comma-separated: adaptive-backstepping,
    /// adaptive-fixed (its adaptation rates at zero), pid, computed-torque.
    /// Default: every one the plant takes.
    #[arg(long, value_delimiter = ',')]
    pub controllers: Vec<String>,
    /// A varied figure `NAME=FROM..TO:COUNT`, as `stewart sweep` takes it:
    /// every controller flies every cell.
    #[arg(long = "vary", value_name = "NAME=FROM..TO:COUNT")]
    pub vary: Vec<String>,
    /// Draw this many seeded uniform cells in the ranges instead of the grid.
    #[arg(long, value_name = "N")]
    pub monte_carlo: Option<usize>,
    /// Seed of the Monte Carlo draw.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Output folder. Default `out/<scenario name>-compare`.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print `compare.json` instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command: 0 when every run ran to its end (whatever its
/// criteria say: the table is the answer), 3 when interrupted.
pub fn run(args: &Args) -> Result<ExitCode> {
    let stop = Arc::new(AtomicBool::new(false));
    for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        signal_hook::flag::register(signal, stop.clone())
            .context("installing the signal handler")?;
    }
    let base = Scenario::load(&args.scenario)?;
    let controllers: Vec<ControllerKind> = if args.controllers.is_empty() {
        ControllerKind::ALL
            .into_iter()
            .filter(|k| base.with_controller(*k).is_ok())
            .collect()
    } else {
        args.controllers
            .iter()
            .map(|name| {
                ControllerKind::from_name(name).ok_or_else(|| {
                    anyhow!(
                        "--controllers {name:?}: expected adaptive-backstepping, \
                         adaptive-fixed, pid or computed-torque"
                    )
                })
            })
            .collect::<Result<_>>()?
    };
    let ranges: Vec<Range> = args
        .vary
        .iter()
        .map(|v| parse_range(v))
        .collect::<Result<_>>()?;
    // Every run checked before any runs.
    let entries = compare::plan(&base, &controllers, &ranges, args.monte_carlo, args.seed)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{}-compare", base.name)));
    let bar = indicatif::ProgressBar::new(entries.len() as u64);
    if !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        bar.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    let rows = compare::run_all(&entries, &out, !ranges.is_empty(), &stop, &|| bar.inc(1));
    bar.finish_and_clear();
    let table = Comparison::new(&ranges, &rows?);
    let path = table.write(&out)?;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&table.json)?);
    } else {
        print_aligned(&table);
        println!(
            "{} runs{}; table: {} (and compare.json)",
            table.lines.len(),
            if table.complete {
                ""
            } else {
                ", INCOMPLETE (interrupted)"
            },
            path.display()
        );
    }
    Ok(if table.complete {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(super::run::INTERRUPTED)
    })
}

/// The table in columns as wide as their widest cell.
fn print_aligned(table: &Comparison) {
    let rows: Vec<Vec<&str>> = std::iter::once(table.header.as_str())
        .chain(table.lines.iter().map(String::as_str))
        .map(|l| l.split(',').collect())
        .collect();
    let widths: Vec<usize> = (0..rows[0].len())
        .map(|c| {
            rows.iter()
                .map(|r| r.get(c).map_or(0, |s| s.len()))
                .max()
                .unwrap_or(0)
        })
        .collect();
    for r in rows {
        let cells: Vec<String> = r
            .iter()
            .zip(&widths)
            .map(|(s, w)| format!("{s:>w$}"))
            .collect();
        println!("{}", cells.join("  "));
    }
}
