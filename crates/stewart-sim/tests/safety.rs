//! Every fault path of the safety supervisor on the simulated rig (issue 6):
//! the platform parks or stops without reaching an end stop, and the event
//! says when, which leg and why.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use nalgebra::{Vector3, Vector6};
use stewart_model::dynamics::RigidBodyModel;
use stewart_model::geometry::Geometry;
use stewart_model::kinematics::{leg_lengths, leg_rates};
use stewart_model::pose::Twist;
use stewart_rig::prelude::*;
use stewart_rig::supervisor::FaultReason;
use stewart_sim::rig::{MechanicsChoice, SimRigBuilder, SimulatedRig};
use stewart_sim::sensors::SensorFault;

mod common;
use common::rig;

const NEWTONS_PER_VOLT: f64 = 1000.0;

/// Controller deadline in these simulated runs [s]: long, so a loaded CI
/// machine's scheduling is no fault; the deadline test sleeps past it.
const TEST_DEADLINE: f64 = 1.0;

/// The analytic paper-model rig at the neutral pose, sensor seed 7.
fn builder(g: &Geometry) -> SimRigBuilder {
    SimRigBuilder::new(g).with_sensors(|s| s.seed = 7)
}

fn sim_rig(g: &Geometry) -> SimulatedRig {
    builder(g).build_unsupervised().unwrap()
}

fn supervised(g: &Geometry) -> Supervisor<SimulatedRig> {
    builder(g).build().unwrap()
}

/// Per-leg PD about the static forces: the kind of controller a rig ships with.
struct LegPd {
    hold: Vector6<f64>,
    fail_at: Option<(f64, &'static str)>,
}

impl LegPd {
    fn new(g: &Geometry) -> Self {
        let still = Twist {
            linear: Vector3::zeros(),
            angular: Vector3::zeros(),
        };
        let hold = RigidBodyModel::new(g.clone())
            .inverse_dynamics(&g.neutral_pose, &still, &Vector6::zeros())
            .unwrap();
        Self {
            hold,
            fail_at: None,
        }
    }
}

impl Controller for LegPd {
    fn update(&mut self, sample: &SensorSample, reference: &Reference) -> ValveCommand {
        match self.fail_at {
            Some((t, "panic")) if sample.time >= t => panic!("controller bug at t = {t}"),
            Some((t, "nan")) if sample.time >= t => {
                return ValveCommand {
                    volts: Vector6::repeat(f64::NAN),
                };
            }
            Some((t, "slow")) if sample.time >= t => {
                std::thread::sleep(std::time::Duration::from_millis(1200))
            }
            _ => {}
        }
        let force = self.hold
            + (reference.leg[0] - sample.leg_length) * 3e5
            + (reference.leg[1] - sample.leg_rate) * 3e4;
        ValveCommand {
            volts: force / NEWTONS_PER_VOLT,
        }
    }
    fn reset(&mut self) {}
}

/// Heave of `amplitude` [m] at 0.5 Hz about neutral, as a leg-space reference.
fn heave(g: &Geometry, amplitude: f64) -> impl Fn(f64) -> Reference + '_ {
    move |t| {
        let w = std::f64::consts::PI;
        let pose = g.neutral_pose.offset_by(&Vector6::new(
            0.0,
            0.0,
            amplitude * (w * t).sin(),
            0.0,
            0.0,
            0.0,
        ));
        let twist = Twist {
            linear: Vector3::new(0.0, 0.0, amplitude * w * (w * t).cos()),
            angular: Vector3::zeros(),
        };
        Reference {
            time: t,
            leg: [
                leg_lengths(g, &pose),
                leg_rates(g, &pose, &twist),
                Vector6::zeros(),
                Vector6::zeros(),
                Vector6::zeros(),
            ],
        }
    }
}

/// Runs and checks the common promises: parked or stopped, outputs zero,
/// no leg within 1 mm of an end stop at any time, the expected event.
fn run_and_check(
    g: &Geometry,
    rig: &mut Supervisor<SimulatedRig>,
    controller: &mut LegPd,
    reference: &dyn Fn(f64) -> Reference,
    stop: &AtomicBool,
    observer: &mut dyn Observer,
) -> RunReport {
    let report = run(
        rig,
        controller,
        reference,
        &LoopConfig {
            deadline: Some(TEST_DEADLINE),
            ..LoopConfig::new(3.0)
        },
        stop,
        observer,
    )
    .unwrap();
    assert_eq!(
        rig.state(),
        Lifecycle::Inactive,
        "deactivated after the run"
    );
    let (lo, hi) = rig.inner().stroke_extremes().unwrap();
    for i in 0..6 {
        assert!(
            lo[i] > g.legs[i].length_min + 1e-3,
            "leg {} reached {} (stop at {})",
            i + 1,
            lo[i],
            g.legs[i].length_min
        );
        assert!(
            hi[i] < g.legs[i].length_max - 1e-3,
            "leg {} reached {} (stop at {})",
            i + 1,
            hi[i],
            g.legs[i].length_max
        );
    }
    report
}

fn expect_fault(report: &RunReport, leg: Option<usize>, check: impl Fn(&FaultReason) -> bool) {
    match &report.outcome {
        RunOutcome::Faulted(event) => {
            assert!(check(&event.reason), "unexpected fault {event}");
            assert_eq!(event.leg, leg, "{event}");
            assert!(event.time > 0.0);
            assert_eq!(report.events.first(), Some(event));
        }
        other => panic!("expected a fault, got {other:?}"),
    }
}

fn assert_parked(g: &Geometry, rig: &Supervisor<SimulatedRig>) {
    let q = rig.inner().truth().legs.length;
    for i in 0..6 {
        let target = g.legs[i].length_min + SafetyConfig::default().park_margin;
        assert!(
            (q[i] - target).abs() < 3e-3,
            "leg {} parked at {} m, target {target} m",
            i + 1,
            q[i]
        );
    }
}

#[test]
fn healthy_run_completes_then_parks() {
    let g = rig();
    let mut rig = supervised(&g);
    let report = run_and_check(
        &g,
        &mut rig,
        &mut LegPd::new(&g),
        &heave(&g, 0.02),
        &AtomicBool::new(false),
        &mut NoObserver,
    );
    assert_eq!(report.outcome, RunOutcome::Completed, "{:?}", report.events);
    assert_eq!(report.periods, 3000);
    assert!(report.events.is_empty());
    assert_parked(&g, &rig);
}

/// Runs the PD controller made to fail with `failure` from `at` [s] on a
/// 20 mm heave; the run must park the rig with no leg near an end stop.
fn failing_controller_run(at: f64, failure: &'static str) -> RunReport {
    let g = rig();
    let mut rig = supervised(&g);
    let mut c = LegPd {
        fail_at: Some((at, failure)),
        ..LegPd::new(&g)
    };
    let report = run_and_check(
        &g,
        &mut rig,
        &mut c,
        &heave(&g, 0.02),
        &AtomicBool::new(false),
        &mut NoObserver,
    );
    assert!(report.parking_periods > 100);
    assert_parked(&g, &rig);
    report
}

#[test]
fn controller_panic_parks_the_platform() {
    let report = failing_controller_run(0.5, "panic");
    expect_fault(
        &report,
        None,
        |r| matches!(r, FaultReason::ControllerPanicked(m) if m.contains("controller bug")),
    );
}

#[test]
fn controller_missing_its_deadline_parks_the_platform() {
    let report = failing_controller_run(0.4, "slow");
    expect_fault(
        &report,
        None,
        |r| matches!(r, FaultReason::DeadlineMissed { took, deadline } if *took > 1.2 && *deadline == TEST_DEADLINE),
    );
    assert!(report.overruns >= 1);
}

#[test]
fn nan_command_parks_the_platform() {
    let report = failing_controller_run(0.7, "nan");
    expect_fault(&report, Some(1), |r| *r == FaultReason::CommandNotFinite);
}

/// Heave rising at `speed` [m/s] from neutral, without end.
fn heave_ramp(g: &Geometry, speed: f64) -> impl Fn(f64) -> Reference + '_ {
    move |t| {
        let pose = g
            .neutral_pose
            .offset_by(&Vector6::new(0.0, 0.0, speed * t, 0.0, 0.0, 0.0));
        let twist = Twist {
            linear: Vector3::new(0.0, 0.0, speed),
            angular: Vector3::zeros(),
        };
        Reference {
            time: t,
            leg: [
                leg_lengths(g, &pose),
                leg_rates(g, &pose, &twist),
                Vector6::zeros(),
                Vector6::zeros(),
                Vector6::zeros(),
            ],
        }
    }
}

#[test]
fn reference_into_the_stroke_end_trips_the_soft_limit_first() {
    // Heave rising at 60 mm/s drives every leg into its long end after 2 s.
    let g = rig();
    let mut rig = supervised(&g);
    let report = run_and_check(
        &g,
        &mut rig,
        &mut LegPd::new(&g),
        &heave_ramp(&g, 0.06),
        &AtomicBool::new(false),
        &mut NoObserver,
    );
    match &report.outcome {
        RunOutcome::Faulted(e) => assert!(
            matches!(e.reason, FaultReason::StrokeSoftLimit { .. }),
            "{e}"
        ),
        other => panic!("expected the soft limit, got {other:?}"),
    }
    assert_parked(&g, &rig);
}

/// Raises the injection flag once the run reaches `time` [s].
struct InjectAt {
    time: f64,
    pending: Arc<AtomicBool>,
}

impl Observer for InjectAt {
    fn on_period(
        &mut self,
        sample: &SensorSample,
        _: &Reference,
        _: &ValveCommand,
        _: &dyn Controller,
    ) {
        if sample.time >= self.time {
            self.pending.store(true, Ordering::SeqCst);
        }
    }
}

fn run_with_sensor_fault(fault: SensorFault) -> (RunReport, Geometry) {
    // The loop owns the rig while it runs, so the fault goes in through a
    // wrapper rig that injects it when the flag rises.
    struct Injecting {
        rig: SimulatedRig,
        pending: Arc<AtomicBool>,
        fault: SensorFault,
        done: bool,
    }
    impl Rig for Injecting {
        fn info(&self) -> RigInfo {
            self.rig.info()
        }
        fn state(&self) -> Lifecycle {
            self.rig.state()
        }
        fn configure(&mut self) -> Result<(), RigError> {
            self.rig.configure()
        }
        fn activate(&mut self) -> Result<(), RigError> {
            self.rig.activate()
        }
        fn read(&mut self) -> Result<SensorSample, RigError> {
            if !self.done && self.pending.load(Ordering::SeqCst) {
                self.rig.inject_sensor_fault(self.fault);
                self.done = true;
            }
            self.rig.read()
        }
        fn write(&mut self, c: &ValveCommand) -> Result<(), RigError> {
            self.rig.write(c)
        }
        fn wait(&mut self) -> Result<Tick, RigError> {
            self.rig.wait()
        }
        fn park(&mut self) -> Result<(), RigError> {
            self.rig.park()
        }
        fn deactivate(&mut self) -> Result<(), RigError> {
            self.rig.deactivate()
        }
        fn shutdown(&mut self) -> Result<(), RigError> {
            self.rig.shutdown()
        }
        fn dump_supply(&mut self) -> Result<(), RigError> {
            self.rig.dump_supply()
        }
    }
    let g = rig();
    let pending = Arc::new(AtomicBool::new(false));
    let sim = sim_rig(&g);
    let mut rig = Supervisor::new(
        Injecting {
            rig: sim,
            pending: pending.clone(),
            fault,
            done: false,
        },
        SafetyConfig::default(),
    );
    let mut observer = InjectAt { time: 0.5, pending };
    let report = run(
        &mut rig,
        &mut LegPd::new(&g),
        &heave(&g, 0.03),
        &LoopConfig {
            deadline: Some(TEST_DEADLINE),
            ..LoopConfig::new(3.0)
        },
        &AtomicBool::new(false),
        &mut observer,
    )
    .unwrap();
    let (lo, hi) = rig.inner().rig.stroke_extremes().unwrap();
    for i in 0..6 {
        assert!(
            lo[i] > g.legs[i].length_min + 1e-3 && hi[i] < g.legs[i].length_max - 1e-3,
            "leg {} met an end stop",
            i + 1
        );
    }
    assert_eq!(rig.state(), Lifecycle::Inactive);
    (report, g)
}

#[test]
fn frozen_sensor_is_caught_and_the_platform_stops() {
    let (report, _) = run_with_sensor_fault(SensorFault::Freeze { leg: 1 });
    expect_fault(&report, Some(2), |r| {
        matches!(r, FaultReason::SensorStuck { .. })
    });
    assert!(
        report.periods < 1000,
        "caught within half a second: {} periods",
        report.periods
    );
}

#[test]
fn jumping_sensor_is_caught_and_the_platform_stops() {
    let (report, _) = run_with_sensor_fault(SensorFault::Offset {
        leg: 3,
        offset: 0.02,
    });
    expect_fault(
        &report,
        Some(4),
        |r| matches!(r, FaultReason::SensorJump { jump } if *jump > 0.019),
    );
}

#[test]
fn interrupt_signal_parks_the_platform() {
    // A real SIGINT, handled the way the CLI does: a flag the loop polls.
    let g = rig();
    let stop = Arc::new(AtomicBool::new(false));
    signal_hook::flag::register(signal_hook::consts::SIGINT, stop.clone()).unwrap();
    struct RaiseAt(f64, bool);
    impl Observer for RaiseAt {
        fn on_period(
            &mut self,
            sample: &SensorSample,
            _: &Reference,
            _: &ValveCommand,
            _: &dyn Controller,
        ) {
            if sample.time >= self.0 && !self.1 {
                self.1 = true;
                signal_hook::low_level::raise(signal_hook::consts::SIGINT).unwrap();
            }
        }
    }
    let mut rig = supervised(&g);
    let report = run_and_check(
        &g,
        &mut rig,
        &mut LegPd::new(&g),
        &heave(&g, 0.02),
        &stop,
        &mut RaiseAt(0.5, false),
    );
    assert_eq!(report.outcome, RunOutcome::Interrupted);
    assert!(
        report
            .events
            .iter()
            .any(|e| e.reason == FaultReason::Interrupted && e.time >= 0.5 && e.time < 0.51)
    );
    assert_parked(&g, &rig);
}

/// A rig that only records what reaches it.
struct Recording(Arc<std::sync::Mutex<Vec<String>>>, Lifecycle);

impl Rig for Recording {
    fn info(&self) -> RigInfo {
        RigInfo {
            period: 1e-3,
            length_min: [0.5; 6],
            length_max: [0.75; 6],
            max_volts: 10.0,
            provides: Default::default(),
            supply_dump: false,
        }
    }
    fn state(&self) -> Lifecycle {
        self.1
    }
    fn configure(&mut self) -> Result<(), RigError> {
        self.1 = Lifecycle::Inactive;
        Ok(())
    }
    fn activate(&mut self) -> Result<(), RigError> {
        self.1 = Lifecycle::Active;
        Ok(())
    }
    fn read(&mut self) -> Result<SensorSample, RigError> {
        Ok(SensorSample {
            time: 0.0,
            leg_length: Vector6::repeat(0.6),
            leg_rate: Vector6::zeros(),
            dropped: [false; 6],
            deflection: None,
            deflection_rate: None,
            chamber_pressure: None,
            supply_pressure: None,
        })
    }
    fn write(&mut self, c: &ValveCommand) -> Result<(), RigError> {
        self.0.lock().unwrap().push(format!("write {}", c.volts[0]));
        Ok(())
    }
    fn wait(&mut self) -> Result<Tick, RigError> {
        Ok(Tick {
            time: 0.0,
            missed: 0,
        })
    }
    fn park(&mut self) -> Result<(), RigError> {
        self.1 = Lifecycle::Parking;
        Ok(())
    }
    fn deactivate(&mut self) -> Result<(), RigError> {
        self.0.lock().unwrap().push("zero".into());
        self.1 = Lifecycle::Inactive;
        Ok(())
    }
    fn shutdown(&mut self) -> Result<(), RigError> {
        self.1 = Lifecycle::Finalized;
        Ok(())
    }
    fn dump_supply(&mut self) -> Result<(), RigError> {
        self.0.lock().unwrap().push("dump_supply".into());
        Ok(())
    }
}

#[test]
fn dropping_an_active_supervisor_zeroes_the_outputs_even_when_unwinding() {
    let log = Arc::new(std::sync::Mutex::new(Vec::new()));
    let mut rig = Supervisor::new(
        Recording(log.clone(), Lifecycle::Unconfigured),
        SafetyConfig::default(),
    );
    rig.configure().unwrap();
    rig.activate().unwrap();
    rig.write(&ValveCommand {
        volts: Vector6::repeat(1.0),
    })
    .unwrap();
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(move || {
        let _owned = rig;
        panic!("something upstream failed");
    }));
    assert!(result.is_err());
    assert_eq!(
        *log.lock().unwrap(),
        vec!["write 1".to_string(), "zero".to_string()]
    );
}

#[test]
fn controller_panic_parks_the_rapier_plant_too() {
    use stewart_sim::rapier::RapierSettings;
    let g = rig();
    let mut rig = builder(&g)
        .mechanics(MechanicsChoice::Rapier(RapierSettings::default()))
        .build()
        .unwrap();
    let mut c = LegPd {
        fail_at: Some((0.5, "panic")),
        ..LegPd::new(&g)
    };
    let report = run(
        &mut rig,
        &mut c,
        &heave(&g, 0.02),
        &LoopConfig {
            deadline: Some(TEST_DEADLINE),
            ..LoopConfig::new(1.0)
        },
        &AtomicBool::new(false),
        &mut NoObserver,
    )
    .unwrap();
    expect_fault(&report, None, |r| {
        matches!(r, FaultReason::ControllerPanicked(_))
    });
    let (lo, hi) = rig.inner().stroke_extremes().unwrap();
    for i in 0..6 {
        assert!(
            lo[i] > g.legs[i].length_min + 1e-3 && hi[i] < g.legs[i].length_max - 1e-3,
            "leg {} met an end stop",
            i + 1
        );
        let q = rig.inner().truth().legs.length[i];
        assert!(
            (q - g.legs[i].length_min - SafetyConfig::default().park_margin).abs() < 3e-3,
            "leg {} parked at {q}",
            i + 1
        );
    }
    assert_eq!(rig.state(), Lifecycle::Inactive);
}
