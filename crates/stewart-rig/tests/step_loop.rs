//! The step loop against a scripted rig (issue 17): it runs to the duration
//! on the rig's clock, rides out late periods holding the command and parks
//! past the limit, parks on a `Park` error, and stops without a parking move
//! on a `Stop` error; the outputs read zero at the end of every path.

use std::sync::atomic::AtomicBool;

use nalgebra::Vector6;
use stewart_rig::dummy::DummyRig;
use stewart_rig::lifecycle::Call;
use stewart_rig::prelude::*;
use stewart_rig::supervisor::FaultReason;

/// Asks for full scale, 10 V, on every valve: the supervisor's slew limit
/// (2 V a period) makes it a ramp 2, 4, 6, ... V.
struct Constant;

impl Controller for Constant {
    fn update(&mut self, _sample: &SensorSample, _reference: &Reference) -> ValveCommand {
        ValveCommand {
            volts: Vector6::repeat(10.0),
        }
    }
    fn reset(&mut self) {}
}

fn still(t: f64) -> Reference {
    Reference {
        time: t,
        leg: [
            Vector6::repeat(0.625),
            Vector6::zeros(),
            Vector6::zeros(),
            Vector6::zeros(),
            Vector6::zeros(),
        ],
    }
}

/// Runs `controller` for `duration` [s] on `rig` towards the still reference.
fn run_on(
    rig: &mut Supervisor<DummyRig>,
    controller: &mut impl Controller,
    duration: f64,
) -> Result<RunReport, RigError> {
    run(
        rig,
        controller,
        &still,
        &LoopConfig::new(duration),
        &AtomicBool::new(false),
        &mut NoObserver,
    )
}

/// Runs 0.1 s (100 periods) on the dummy as `script` sets it up.
fn fly(script: impl FnOnce(&mut DummyRig)) -> (RunReport, Supervisor<DummyRig>) {
    let mut dummy = DummyRig::example();
    script(&mut dummy);
    let mut rig = Supervisor::new(dummy, SafetyConfig::default());
    let report = run_on(&mut rig, &mut Constant, 0.1).unwrap();
    (report, rig)
}

/// The fault a run ended on.
fn fault(report: &RunReport) -> &FaultReason {
    match &report.outcome {
        RunOutcome::Faulted(f) => &f.reason,
        other => panic!("no fault: {other:?}"),
    }
}

/// The last write was zero and the rig is inactive.
fn assert_zeroed(rig: &Supervisor<DummyRig>) {
    let dummy = rig.inner();
    assert_eq!(dummy.written.last(), Some(&ValveCommand::zero()));
    assert!(dummy.deactivations >= 1);
    assert_eq!(dummy.state(), Lifecycle::Inactive);
}

#[test]
fn the_loop_runs_to_the_duration_on_the_rigs_clock() {
    let (report, rig) = fly(|_| {});
    assert_eq!(report.outcome, RunOutcome::Completed);
    assert_eq!(report.periods, 100);
    assert_eq!((report.missed_ticks, report.retries), (0, 0));
    assert_zeroed(&rig);
    // A tick that missed three periods: the clock still ends the run at
    // 0.1 s, three periods sooner by count, and three are within tolerance.
    let (report, rig) = fly(|d| d.late = [0, 0, 0, 0, 3].into());
    assert_eq!(report.outcome, RunOutcome::Completed);
    assert_eq!(report.periods, 97);
    assert_eq!(report.missed_ticks, 3);
    assert_eq!(rig.inner().calls(Call::Read) - report.parking_periods, 97);
}

#[test]
fn a_lost_sample_holds_the_command_and_the_run_goes_on() {
    let (report, rig) = fly(|d| d.failures = vec![(Call::Read, 2, Severity::Retry)]);
    assert_eq!(report.outcome, RunOutcome::Completed, "{:?}", report.events);
    assert_eq!(report.retries, 1);
    assert_eq!(report.periods, 100);
    // Period 2 wrote the command the valves already held: the ramp waits.
    let ramp: Vec<f64> = rig.inner().written[..5]
        .iter()
        .map(|c| c.volts[0])
        .collect();
    assert_eq!(ramp, [2.0, 4.0, 4.0, 6.0, 8.0]);
    assert_zeroed(&rig);
}

#[test]
fn too_many_late_periods_in_a_row_park() {
    let lost = (20..24).map(|k| (Call::Read, k, Severity::Retry)).collect();
    let (report, rig) = fly(|d| d.failures = lost);
    assert_eq!(fault(&report), &FaultReason::LateTooLong { periods: 4 });
    assert!(report.parked && report.parking_periods > 0);
    assert_zeroed(&rig);
    // The same from the clock: one tick that missed four periods.
    let (report, rig) = fly(|d| d.late = [0, 0, 4].into());
    assert_eq!(fault(&report), &FaultReason::LateTooLong { periods: 4 });
    assert!(report.parked);
    assert_zeroed(&rig);
}

#[test]
fn a_park_error_parks() {
    let (report, rig) = fly(|d| d.failures = vec![(Call::Write, 30, Severity::Park)]);
    assert!(
        matches!(fault(&report), FaultReason::Rig(_)),
        "{:?}",
        report.outcome
    );
    assert!(report.parked && report.parking_periods > 0);
    assert_eq!(rig.inner().calls(Call::Park), 1);
    assert_zeroed(&rig);
}

#[test]
fn a_stop_error_zeroes_the_outputs_without_a_parking_move() {
    let (report, rig) = fly(|d| d.failures = vec![(Call::Wait, 30, Severity::Stop)]);
    assert!(
        matches!(fault(&report), FaultReason::RigStopped(_)),
        "{:?}",
        report.outcome
    );
    assert!(!report.parked);
    assert_eq!(report.parking_periods, 0);
    assert_eq!(rig.inner().calls(Call::Park), 0);
    // Thirty-one commands, then zero: nothing in between.
    assert_eq!(rig.inner().written.len(), 32);
    assert_zeroed(&rig);
}

#[test]
fn a_slow_observer_off_the_loop_thread_does_not_hold_the_loop_up() {
    use std::sync::Arc;
    use std::sync::atomic::AtomicUsize;
    use stewart_rig::offload::Offloaded;
    let applied = Arc::new(AtomicUsize::new(0));
    let count = applied.clone();
    let mut slow = Offloaded::spawn(16, None, move |_record| {
        std::thread::sleep(std::time::Duration::from_millis(10));
        count.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    });
    let mut rig = Supervisor::new(DummyRig::example(), SafetyConfig::default());
    let started = std::time::Instant::now();
    let report = run(
        &mut rig,
        &mut Constant,
        &still,
        // A loaded test machine may stall one period for milliseconds; the
        // deadline is not what this test is about.
        &LoopConfig {
            deadline: Some(1.0),
            ..LoopConfig::new(30.0)
        },
        &AtomicBool::new(false),
        &mut slow,
    )
    .unwrap();
    let took = started.elapsed().as_secs_f64();
    // 30 000 periods and the parking move's 3000 (the dummy's legs do not
    // follow it, which stops it once 60 mm behind): inline, 10 ms a record would take over
    // five minutes.
    let calls = report.periods + report.parking_periods;
    assert!(calls > 30_000, "{calls}: {:?}", report.events);
    assert!(took < 2.0, "the loop took {took:.2} s");
    let stats = slow.finish();
    // A record per period and per event.
    assert_eq!(stats.sent + stats.dropped, calls + report.events.len());
    assert!(stats.sent >= 16 && stats.dropped > 29_000, "{stats:?}");
    assert_eq!(
        applied.load(std::sync::atomic::Ordering::SeqCst),
        stats.sent
    );
    assert_zeroed(&rig);
}

/// Needs the deflection the dummy does not report.
struct NeedsDeflection;

impl Controller for NeedsDeflection {
    fn update(&mut self, _sample: &SensorSample, _reference: &Reference) -> ValveCommand {
        ValveCommand::zero()
    }
    fn reset(&mut self) {}
    fn needs(&self) -> SampleFields {
        SampleFields {
            deflection: true,
            ..SampleFields::default()
        }
    }
}

#[test]
fn a_controller_needing_what_the_rig_lacks_is_refused_before_any_call() {
    let mut rig = Supervisor::new(DummyRig::example(), SafetyConfig::default());
    let e = run_on(&mut rig, &mut NeedsDeflection, 0.1).unwrap_err();
    assert!(
        matches!(
            e,
            RigError::MissingSignal {
                field: "deflection"
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("`SensorSample::deflection`"), "{e}");
    // Nothing was configured, activated or written.
    for call in [Call::Configure, Call::Activate, Call::Write] {
        assert_eq!(rig.inner().calls(call), 0, "{call:?}");
    }
    // The same controller runs on a rig that provides the field.
    let example = DummyRig::example();
    let mut info = example.info();
    info.provides.deflection = true;
    let mut rig = Supervisor::new(DummyRig::new(info, example.sample), SafetyConfig::default());
    let report = run_on(&mut rig, &mut NeedsDeflection, 0.1).unwrap();
    assert_eq!(report.outcome, RunOutcome::Completed);
}

/// Asks for 10 V and remembers what the valves got.
#[derive(Default)]
struct Remembers(Vec<f64>);

impl Controller for Remembers {
    fn update(&mut self, _sample: &SensorSample, _reference: &Reference) -> ValveCommand {
        ValveCommand {
            volts: Vector6::repeat(10.0),
        }
    }
    fn reset(&mut self) {}
    fn applied(&mut self, command: &ValveCommand) {
        self.0.push(command.volts[0]);
    }
}

#[test]
fn the_controller_learns_the_command_the_supervisor_let_through() {
    let mut rig = Supervisor::new(DummyRig::example(), SafetyConfig::default());
    let mut controller = Remembers::default();
    run_on(&mut rig, &mut controller, 0.01).unwrap();
    // The slew limit's ramp, 2 V a period, then full scale.
    assert_eq!(&controller.0[..6], &[2.0, 4.0, 6.0, 8.0, 10.0, 10.0]);
    assert_eq!(controller.0.len(), 10);
}
