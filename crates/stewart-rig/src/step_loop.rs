//! The one loop every run uses, simulated or real: read, update, write,
//! wait. Only `wait` differs between simulated and wall-clock time; the loop
//! runs to the duration on the rig's own clock.
//!
//! # When the loop falls behind
//! A period is late when its sample is lost (a [`Severity::Retry`] read) or
//! when [`Rig::wait`] reports missed ticks. The loop then holds the command
//! the valves already have and goes on, for up to
//! [`LoopConfig::max_late_periods`] late periods in a row; one more and the
//! supervisor parks ([`FaultReason::LateTooLong`]). An on-time period
//! resets the count. A rig error that asks to park ([`Severity::Park`])
//! parks; one that says the rig is not usable ([`Severity::Stop`]) zeroes
//! the outputs and deactivates without a parking move.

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
    /// Length of the run on the rig's clock [s].
    pub duration: f64,
    /// Wall-clock deadline of one period's work, read to write [s]. `None`:
    /// the period.
    pub deadline: Option<f64>,
    /// Late periods in a row the loop rides out before it parks. Default 3.
    pub max_late_periods: u64,
}

impl LoopConfig {
    /// A run of `duration` [s] with the default deadline and tolerance.
    pub fn new(duration: f64) -> Self {
        Self {
            duration,
            deadline: None,
            max_late_periods: 3,
        }
    }
}

/// How a run ended.
#[derive(Debug, Clone, Default, PartialEq)]
pub enum RunOutcome {
    /// The whole duration ran.
    #[default]
    Completed,
    /// A fault stopped the run; the rig parked or stopped.
    Faulted(SafetyEvent),
    /// A stop was requested; the rig parked.
    Interrupted,
}

/// What a run did; the default is a run that has not started.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunReport {
    /// How it ended.
    pub outcome: RunOutcome,
    /// Control periods run before any parking (late ones included).
    pub periods: usize,
    /// Periods spent parking or holding.
    pub parking_periods: usize,
    /// Periods whose work, read to write, took longer than the period.
    pub overruns: usize,
    /// Longest controller update [s].
    pub worst_update: f64,
    /// Longest period's work, read to write [s].
    pub worst_period: f64,
    /// Ticks the rig reported missed.
    pub missed_ticks: u64,
    /// Periods whose sample was lost and the command held.
    pub retries: usize,
    /// Whether the rig parked (false when it stopped without a parking move).
    pub parked: bool,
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

/// What a failed call asks of the loop: the supervisor latches the fault,
/// a parking one or a stopping one by the error's severity.
fn rig_error(rig: &mut Supervisor<impl Rig>, time: f64, e: &RigError) {
    let reason = match e.severity() {
        Severity::Stop => FaultReason::RigStopped(e.to_string()),
        Severity::Retry | Severity::Park => FaultReason::Rig(e.to_string()),
    };
    rig.raise(time, None, reason);
}

/// Counts of late periods in a row, against the tolerance.
struct Lateness {
    in_a_row: u64,
    limit: u64,
}

impl Lateness {
    /// Adds `periods` late ones (none resets); true when past the limit.
    fn add(&mut self, periods: u64) -> bool {
        self.in_a_row = if periods == 0 {
            0
        } else {
            self.in_a_row + periods
        };
        self.in_a_row > self.limit
    }
}

/// Waits for the next period, counts it and its missed ticks, and applies
/// the late-period policy (`late_now` periods late before the wait). The
/// next period's time, or `None` when the loop must end, its fault latched.
fn advance<R: Rig>(
    rig: &mut Supervisor<R>,
    report: &mut RunReport,
    late: &mut Lateness,
    late_now: u64,
    time: f64,
) -> Option<f64> {
    let tick = match rig.wait() {
        Ok(tick) => tick,
        Err(e) => {
            rig_error(rig, time, &e);
            return None;
        }
    };
    report.periods += 1;
    report.missed_ticks += tick.missed;
    if late.add(late_now + tick.missed) {
        let periods = late.in_a_row;
        rig.raise(tick.time, None, FaultReason::LateTooLong { periods });
        return None;
    }
    Some(tick.time)
}

/// Runs `controller` on `rig` along `reference` until the rig's clock
/// reaches `config.duration`, then parks; on a fault or when `stop` is set,
/// parks (or stops) early. The rig is left deactivated (outputs zero) in
/// every case.
///
/// # Errors
/// [`RigError::MissingSignal`], before anything is configured, when the
/// controller needs a sample field the rig does not provide; [`RigError`]
/// when the rig cannot be configured, activated or deactivated; faults
/// during the run are reported in the [`RunReport`] instead.
pub fn run<R: Rig, C: Controller>(
    rig: &mut Supervisor<R>,
    controller: &mut C,
    reference: &dyn Fn(f64) -> Reference,
    config: &LoopConfig,
    stop: &AtomicBool,
    observer: &mut dyn Observer,
) -> Result<RunReport, RigError> {
    if let Some(field) = rig.info().provides.first_missing(&controller.needs()) {
        return Err(RigError::MissingSignal { field });
    }
    rig.configure()?;
    rig.activate()?;
    let period = rig.info().period;
    let deadline = config.deadline.unwrap_or(period);
    // The last period starts before the end, to half a period's rounding.
    let end = config.duration - 0.5 * period;
    let mut report = RunReport::default();
    let mut late = Lateness {
        in_a_row: 0,
        limit: config.max_late_periods,
    };
    let mut seen_events = 0;
    let mut now: Option<f64> = None;
    while now.is_none_or(|t| t < end) {
        let time = now.unwrap_or(0.0);
        let started = Instant::now();
        let sample = match rig.read() {
            Ok(s) => s,
            Err(e) if e.severity() == Severity::Retry => {
                // The sample is lost: hold what the valves have, next period.
                report.retries += 1;
                let held = rig.applied_command();
                if let Err(e) = rig.write(&held) {
                    rig_error(rig, time, &e);
                    break;
                }
                match advance(rig, &mut report, &mut late, 1, time) {
                    Some(t) => now = Some(t),
                    None => break,
                }
                continue;
            }
            Err(e) => {
                rig_error(rig, time, &e);
                break;
            }
        };
        if stop.load(Ordering::SeqCst) {
            rig.raise(sample.time, None, FaultReason::Interrupted);
        }
        let r = reference(sample.time);
        rig.follow(&r.leg[0]);
        if rig.fault().is_some() {
            break;
        }
        let update_started = Instant::now();
        let update = catch_unwind(AssertUnwindSafe(|| controller.update(&sample, &r)));
        report.worst_update = report
            .worst_update
            .max(update_started.elapsed().as_secs_f64());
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
        if let Err(e) = rig.write(&command) {
            rig_error(rig, sample.time, &e);
            break;
        }
        controller.applied(&rig.applied_command());
        let took = started.elapsed().as_secs_f64();
        report.worst_period = report.worst_period.max(took);
        if took > period {
            report.overruns += 1;
        }
        if took > deadline {
            rig.raise(
                sample.time,
                None,
                FaultReason::DeadlineMissed { took, deadline },
            );
        }
        observer.on_period(&sample, &r, &command, controller);
        for event in &rig.events()[seen_events..] {
            observer.on_event(event);
        }
        seen_events = rig.events().len();
        match advance(rig, &mut report, &mut late, 0, sample.time) {
            Some(t) => now = Some(t),
            None => break,
        }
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
    let unusable = rig
        .fault()
        .is_some_and(|f| matches!(f.reason, FaultReason::RigStopped(_)));
    if !unusable {
        report.parked = park(rig, &mut report, observer);
    }
    for event in &rig.events()[seen_events..] {
        observer.on_event(event);
    }
    report.events = rig.events().to_vec();
    rig.deactivate()?;
    Ok(report)
}

/// The parking move (or stop) until it reports done; false when the rig
/// would not park.
fn park<R: Rig>(
    rig: &mut Supervisor<R>,
    report: &mut RunReport,
    observer: &mut dyn Observer,
) -> bool {
    if rig.park().is_err() {
        return false;
    }
    loop {
        let Ok(sample) = rig.read() else { return true };
        let (command, done) = rig.parking_command(&sample);
        if rig.write(&command).is_err() {
            return true;
        }
        observer.on_parking(&sample, &command);
        report.parking_periods += 1;
        if done || rig.wait().is_err() {
            return true;
        }
    }
}
