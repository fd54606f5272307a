//! Running a scenario. [`run_rig`] is the one runner: any [`Rig`] (a
//! simulated one today, the valve cards later) behind the safety
//! supervisor, the controller, the step loop, the tracking metrics.
//! [`run_scenario`] builds the scenario's simulated rig, adds what only a
//! simulation has (the truth metrics, the time series, the truth side of the
//! recording) as observers of its truth, and runs it.

mod chain;
mod controllers;
pub mod metrics;
mod recorder;
mod simulated;

use std::cell::RefCell;
use std::path::Path;
use std::rc::Rc;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use anyhow::{Context, Result};
use stewart_rig::pacer::Paced;
use stewart_rig::prelude::*;
use stewart_rig::step_loop;
use stewart_rig::supervisor::CommandLimits;

use crate::recording::RecordingOptions;
use crate::scenario::Scenario;
use chain::Chain;
pub use controllers::controller_for;
pub use metrics::{LoopFigures, Metrics, TimeSeries, TrackingMetrics, TruthMetrics};
pub use simulated::{rig_builder, simulated_rig};

/// Controller deadline on simulated rigs [s]: long enough that a CI machine
/// running many simulations at once never trips it (a 20 ms deadline did),
/// short enough to catch a hung controller.
const SIMULATION_DEADLINE: f64 = 1.0;

/// What a caller adds to a run. All default to none.
#[derive(Default)]
pub struct RunHooks<'a> {
    /// Sees every period after the built-in metrics (a progress display).
    pub observer: Option<&'a mut dyn Observer>,
    /// Records the run for Rerun (needs the crate's `rerun` feature).
    pub recording: Option<&'a RecordingOptions>,
    /// Paces the simulated rig to the wall clock ([`Paced`]), with the
    /// period as the loop's deadline and the jitter in the metrics.
    pub realtime: bool,
}

/// The step loop's settings for `scenario`: on simulated time a generous
/// deadline, so a busy CI machine's scheduling is no fault and only a hung
/// or runaway controller trips it; paced to the wall clock (and on the real
/// rig) the period.
pub fn loop_config(scenario: &Scenario, realtime: bool) -> LoopConfig {
    LoopConfig {
        deadline: Some(if realtime {
            scenario.period
        } else {
            SIMULATION_DEADLINE.max(scenario.period)
        }),
        ..LoopConfig::new(scenario.duration)
    }
}

/// What [`run_rig`] returns: the loop's report and the measured figures.
#[derive(Debug, Clone)]
pub struct RigRun {
    /// The step loop's report.
    pub report: RunReport,
    /// Tracking figures from the rig's samples.
    pub tracking: TrackingMetrics,
    /// How often the supervisor saturated or slew-limited the commands.
    pub limits: CommandLimits,
    /// Wall-clock time of the loop [s].
    pub wall_time: f64,
}

impl RigRun {
    /// The loop's figures, for [`Metrics::assemble`].
    pub fn figures(&self) -> LoopFigures<'_> {
        LoopFigures {
            report: &self.report,
            limits: self.limits,
            wall_time: self.wall_time,
            jitter: None,
            recorded: None,
        }
    }
}

/// Runs `controller` on `rig` along `scenario`'s trajectory for
/// `config.duration` on the rig's clock, behind the safety supervisor, then
/// parks and shuts the rig down; `stop` ends it early.
///
/// # Errors
/// When the rig cannot be configured, activated or deactivated; faults
/// during the run are in the report instead.
pub fn run_rig<R: Rig>(
    scenario: &Scenario,
    rig: R,
    controller: &mut dyn Controller,
    config: &LoopConfig,
    stop: &AtomicBool,
    observer: Option<&mut dyn Observer>,
) -> Result<RigRun> {
    let mut rig = Supervisor::new(rig, SafetyConfig::default());
    let g = &scenario.geometry;
    let reference = |t: f64| scenario.trajectory.reference(g, t);
    let mut tracking = TrackingMetrics::new(scenario.criteria.window_start);
    let mut chain = Chain {
        first: Some(&mut tracking),
        second: observer,
    };
    let wall = Instant::now();
    let report = step_loop::run(
        &mut rig,
        &mut &mut *controller,
        &reference,
        config,
        stop,
        &mut chain,
    )?;
    rig.shutdown()?;
    Ok(RigRun {
        report,
        tracking,
        limits: rig.command_limits(),
        wall_time: wall.elapsed().as_secs_f64(),
    })
}

/// Runs `scenario` on its simulated rig with its controller, streams
/// `timeseries.csv` into `out`, writes `metrics.json` there, and records the
/// run for Rerun when `hooks` asks.
///
/// # Errors
/// When the plant cannot be built or the outputs cannot be written; a fault
/// during the run is reported in the metrics instead.
pub fn run_scenario(
    scenario: &Scenario,
    out: &Path,
    stop: &AtomicBool,
    hooks: &mut RunHooks,
) -> Result<Metrics> {
    let mut controller = controller_for(scenario);
    run_scenario_with(scenario, out, stop, hooks, controller.as_mut())
}

/// [`run_scenario`] with a controller of the caller's.
///
/// # Errors
/// As [`run_scenario`].
pub fn run_scenario_with(
    scenario: &Scenario,
    out: &Path,
    stop: &AtomicBool,
    hooks: &mut RunHooks,
    controller: &mut dyn Controller,
) -> Result<Metrics> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let mut rig = simulated_rig(scenario)?;
    let truth = Rc::new(RefCell::new(TruthMetrics::new(scenario)));
    rig.observe_truth(Box::new(truth.clone()));
    let series = Rc::new(RefCell::new(TimeSeries::create(
        out,
        &scenario.geometry,
        &scenario.trajectory,
    )?));
    rig.observe_truth(Box::new(series.clone()));
    let mut recording = recorder::Recording::start(hooks.recording, scenario, &mut rig)?;
    let mut chain = Chain {
        first: recording.observer(),
        second: hooks
            .observer
            .as_mut()
            .map(|o| &mut **o as &mut dyn Observer),
    };
    let config = loop_config(scenario, hooks.realtime);
    let mut jitter = None;
    let run = if hooks.realtime {
        let mut paced = Paced::new(rig);
        let run = run_rig(
            scenario,
            &mut paced,
            controller,
            &config,
            stop,
            Some(&mut chain),
        );
        jitter = paced.jitter();
        run
    } else {
        run_rig(scenario, rig, controller, &config, stop, Some(&mut chain))
    };
    // However the loop ended, what was recorded is flushed first.
    let recorded = recording.finish()?;
    series.borrow_mut().finish()?;
    let run = run?;
    let metrics = Metrics::assemble(
        scenario,
        &LoopFigures {
            jitter,
            recorded,
            ..run.figures()
        },
        &run.tracking,
        Some(&truth.borrow()),
    );
    metrics.write(out)?;
    Ok(metrics)
}
