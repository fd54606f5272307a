//! The one loop every run uses, simulated or real: read, update, write, wait.
//! Only `wait` differs between simulated and wall-clock time.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use crate::controller::{Controller, Reference};
use crate::rig::{Rig, RigError, Severity};
use crate::sample::{SensorSample, ValveCommand};
use crate::supervisor::{FaultReason, SafetyEvent, Supervisor};

/// Settings of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopConfig {
    /// Length of the run [s].
    pub duration: f64,
    /// Wall-clock deadline of one controller update [s]. Default: the period.
    pub deadline: Option<f64>,
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum RunOutcome {
    /// The whole duration ran.
    Completed,
    /// A fault stopped the run; the rig parked or stopped.
    Faulted(SafetyEvent),
    /// A stop was requested; the rig parked.
    Interrupted,
}

/// What a run did.
#[derive(Debug, Clone, PartialEq)]
pub struct RunReport {
    /// How it ended.
    pub outcome: RunOutcome,
    /// Control periods run before any parking.
    pub periods: usize,
    /// Periods spent parking or holding.
    pub parking_periods: usize,
    /// Periods in which the controller update took longer than the period.
    pub overruns: usize,
    /// Longest controller update [s].
    pub worst_update: f64,
    /// Every safety event.
    pub events: Vec<SafetyEvent>,
}

/// Hooks the loop calls; every method has a no-op default. The recorder and
/// metrics implement it.
pub trait Observer {
    /// After each controlled period's write.
    fn on_period(
        &mut self,
        _sample: &SensorSample,
        _reference: &Reference,
        _command: &ValveCommand,
        _controller: &dyn Controller,
    ) {
    }
    /// After each parking period's write.
    fn on_parking(&mut self, _sample: &SensorSample, _command: &ValveCommand) {}
    /// When the supervisor raises an event.
    fn on_event(&mut self, _event: &SafetyEvent) {}
}

/// An observer that observes nothing.
pub struct NoObserver;
impl Observer for NoObserver {}

fn rig_error(rig: &mut Supervisor<impl Rig>, time: f64, e: &RigError) {
    rig.raise(time, None, FaultReason::Rig(e.to_string()));
}

/// Runs `controller` on `rig` along `reference` for `config.duration`, then
/// parks; on a fault or when `stop` is set, parks (or stops) early. The rig
/// is left deactivated (outputs zero) in every case.
///
/// # Errors
/// [`RigError`] when the rig cannot be configured, activated or deactivated;
/// faults during the run are reported in the [`RunReport`] instead.
pub fn run<R: Rig, C: Controller>(
    rig: &mut Supervisor<R>,
    controller: &mut C,
    reference: &dyn Fn(f64) -> Reference,
    config: &LoopConfig,
    stop: &AtomicBool,
    observer: &mut dyn Observer,
) -> Result<RunReport, RigError> {
    rig.configure()?;
    rig.activate()?;
    let period = rig.info().period;
    let deadline = config.deadline.unwrap_or(period);
    let total = (config.duration / period).round() as usize;
    let mut report = RunReport {
        outcome: RunOutcome::Completed,
        periods: 0,
        parking_periods: 0,
        overruns: 0,
        worst_update: 0.0,
        events: Vec::new(),
    };
    let mut seen_events = 0;
    let mut last_sample = None;
    for _ in 0..total {
        let sample = match rig.read() {
            Ok(s) => s,
            Err(e) if e.severity() == Severity::Retry => continue,
            Err(e) => {
                rig_error(rig, last_sample.map_or(0.0, |s: SensorSample| s.time), &e);
                break;
            }
        };
        last_sample = Some(sample);
        if stop.load(Ordering::SeqCst) {
            rig.raise(sample.time, None, FaultReason::Interrupted);
        }
        if rig.fault().is_some() {
            break;
        }
        let r = reference(sample.time);
        let started = Instant::now();
        let update = catch_unwind(AssertUnwindSafe(|| controller.update(&sample, &r)));
        let took = started.elapsed().as_secs_f64();
        report.worst_update = report.worst_update.max(took);
        if took > period {
            report.overruns += 1;
        }
        let command = match update {
            Ok(c) => c,
            Err(panic) => {
                let message = panic
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| panic.downcast_ref::<String>().cloned())
                    .unwrap_or_default();
                rig.raise(sample.time, None, FaultReason::ControllerPanicked(message));
                break;
            }
        };
        if took > deadline {
            rig.raise(
                sample.time,
                None,
                FaultReason::DeadlineMissed { took, deadline },
            );
        }
        if let Err(e) = rig.write(&command) {
            rig_error(rig, sample.time, &e);
            break;
        }
        observer.on_period(&sample, &r, &command, controller);
        for event in &rig.events()[seen_events..] {
            observer.on_event(event);
        }
        seen_events = rig.events().len();
        if let Err(e) = rig.wait() {
            rig_error(rig, sample.time, &e);
            break;
        }
        report.periods += 1;
    }
    for event in &rig.events()[seen_events..] {
        observer.on_event(event);
    }
    seen_events = rig.events().len();
    report.outcome = match rig.fault() {
        None => RunOutcome::Completed,
        Some(f) if f.reason == FaultReason::Interrupted => RunOutcome::Interrupted,
        Some(f) => RunOutcome::Faulted(f.clone()),
    };
    park(rig, &mut report, observer);
    for event in &rig.events()[seen_events..] {
        observer.on_event(event);
    }
    report.events = rig.events().to_vec();
    rig.deactivate()?;
    Ok(report)
}

/// The parking move (or stop) until it reports done.
fn park<R: Rig>(rig: &mut Supervisor<R>, report: &mut RunReport, observer: &mut dyn Observer) {
    if rig.park().is_err() {
        return;
    }
    loop {
        let Ok(sample) = rig.read() else { return };
        let (command, done) = rig.parking_command(&sample);
        if rig.write(&command).is_err() {
            return;
        }
        observer.on_parking(&sample, &command);
        report.parking_periods += 1;
        if done || rig.wait().is_err() {
            return;
        }
    }
}
