//! `stewart run`: play a scenario headless, write its figures, give a verdict.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use anyhow::{Context, Result};

use crate::args::RerunArgs;
use stewart_app::runner::{RunHooks, run_scenario};

use super::progress::Progress;
use stewart_app::scenario::Scenario;

/// Flags of `stewart run`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The scenario file (TOML, see docs/scenarios.md).
    pub scenario: PathBuf,
    /// Output folder for metrics.json and timeseries.csv. Default
    /// `out/<scenario name>`.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Pace the run to the wall clock (absolute deadlines on the monotonic
    /// clock), as the real rig runs; the period jitter goes into the
    /// metrics (`loop.jitter_us`) and a run that falls behind for more than
    /// three periods in a row parks.
    #[arg(long)]
    pub realtime: bool,
    /// Rerun recording.
    #[command(flatten)]
    pub rerun: RerunArgs,
}

/// Runs the command: 0 when every criterion passes, 1 when one fails, 3
/// when the run was interrupted.
pub fn run(args: &Args) -> Result<ExitCode> {
    let scenario = Scenario::load(&args.scenario)?;
    let recording = args.rerun.options()?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(&scenario.name));
    // Ctrl-C and SIGTERM set the flag; the loop parks the rig and the
    // metrics are still written, marked incomplete.
    let stop = Arc::new(AtomicBool::new(false));
    for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        signal_hook::flag::register(signal, stop.clone())
            .context("installing the signal handler")?;
    }
    let mut progress = Progress::new(&scenario, !std::io::stderr().is_terminal());
    let mut hooks = RunHooks {
        observer: Some(&mut progress),
        recording: recording.as_ref(),
        realtime: args.realtime,
    };
    let metrics = run_scenario(&scenario, &out, &stop, &mut hooks);
    progress.finish();
    let metrics = metrics?;
    let m = &metrics.json;
    println!(
        "{}: {} after {:.1} s simulated ({:.0}x real time); worst leg RMS error {:.4} mm; {}",
        scenario.name,
        m["outcome"].as_str().unwrap_or("?"),
        m["simulated_s"].as_f64().unwrap_or(0.0),
        m["real_time_factor"].as_f64().unwrap_or(0.0),
        m["legs"].as_array().map_or(0.0, |l| l
            .iter()
            .filter_map(|x| x["rms_error_mm"].as_f64())
            .fold(0.0, f64::max)),
        if metrics.pass { "PASS" } else { "FAIL" }
    );
    for c in m["criteria"].as_array().into_iter().flatten() {
        let (value, verdict) = match c["value"].as_f64() {
            None => ("-".to_string(), "not evaluated"),
            Some(v) if c["pass"].as_bool() == Some(true) => (format!("{v:.4}"), "pass"),
            Some(v) => (format!("{v:.4}"), "FAIL"),
        };
        println!(
            "  {:<28} limit {:>10.4}  value {value:>10}  {verdict}",
            c["name"].as_str().unwrap_or(""),
            c["limit"].as_f64().unwrap_or(0.0),
        );
    }
    println!("metrics: {}", out.join("metrics.json").display());
    if let Some(stewart_app::recording::RerunTarget::Save(path)) =
        recording.as_ref().map(|r| &r.target)
    {
        println!("recording: {}", path.display());
    }
    Ok(if m["outcome"] == "interrupted" {
        ExitCode::from(INTERRUPTED)
    } else if metrics.pass {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// Exit code of a run stopped by Ctrl-C or SIGTERM: parked, its outputs
/// kept and marked incomplete, its criteria not a verdict.
pub const INTERRUPTED: u8 = 3;
