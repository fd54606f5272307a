//! Running a scenario: the plant, the supervisor and the controller wired
//! together, the step loop, then metrics and time series written out.

pub mod metrics;

use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use anyhow::{Context, Result};
use nalgebra::Vector6;
use stewart_control::adaptive::{AdaptiveBackstepping, Estimates};
use stewart_control::computed_torque::{ComputedTorque, ComputedTorqueGains};
use stewart_control::pid::LegPid;
use stewart_model::dynamics::{InertialParameters, RigidBodyModel};
use stewart_model::inertia::MassProperties;
use stewart_rig::prelude::*;
use stewart_rig::step_loop;
use stewart_sim::actuator::PaperActuatorParameters;
use stewart_sim::analytic::{AnalyticMechanics, AnalyticSettings};
use stewart_sim::mechanics::Mechanics;
use stewart_sim::plant::{Actuators, HydraulicPlant, PaperPlant, PlantTruth};
use stewart_sim::rapier::{RapierMechanics, RapierSettings};
use stewart_sim::rig::SimRig;
use stewart_sim::sensor::SensorSettings;

use crate::recording::{
    self, ControlRecorder, FirstError, RecordingOptions, RerunTarget, TruthRecorder,
};
use crate::scenario::{ActuatorKind, ControllerKind, MechanicsKind, Scenario};
pub use metrics::Metrics;

/// Controller deadline on simulated rigs [s]: long enough that a CI machine
/// running many simulations at once never trips it (a 20 ms deadline did),
/// short enough to catch a hung controller.
const SIMULATION_DEADLINE: f64 = 1.0;

/// Shows progress on a terminal and passes each period to the recorder.
struct Progress {
    bar: indicatif::ProgressBar,
    every: usize,
    count: usize,
    recorder: Option<ControlRecorder>,
}

impl Observer for Progress {
    fn on_period(
        &mut self,
        sample: &SensorSample,
        reference: &Reference,
        command: &ValveCommand,
        controller: &dyn Controller,
    ) {
        self.count += 1;
        if self.count.is_multiple_of(self.every) {
            self.bar.set_position(self.count as u64);
        }
        if let Some(r) = &mut self.recorder {
            r.on_period(sample, reference, command, controller);
        }
    }

    fn on_parking(&mut self, sample: &SensorSample, command: &ValveCommand) {
        if let Some(r) = &mut self.recorder {
            r.on_parking(sample, command);
        }
    }

    fn on_event(&mut self, event: &SafetyEvent) {
        if let Some(r) = &mut self.recorder {
            r.on_event(event);
        }
    }
}

/// Runs `scenario`, writes `metrics.json` and `timeseries.csv` into `out`,
/// and records it for Rerun when `recording` says so.
///
/// # Errors
/// When the plant cannot be built or the outputs cannot be written; a fault
/// during the run is reported in the metrics instead.
pub fn run_scenario(
    scenario: &Scenario,
    out: &Path,
    stop: &AtomicBool,
    quiet: bool,
    recording: Option<&RecordingOptions>,
) -> Result<Metrics> {
    let run = Run {
        scenario,
        out,
        stop,
        quiet,
        recording,
    };
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let start = scenario.trajectory.pose(&scenario.geometry, 0.0);
    match scenario.mechanics {
        MechanicsKind::Rapier => run_on(
            &run,
            RapierMechanics::at_pose(&scenario.geometry, &start, RapierSettings::default()),
        ),
        MechanicsKind::Analytic => run_on(
            &run,
            AnalyticMechanics::at_pose(&scenario.geometry, &start, AnalyticSettings::default()),
        ),
    }
}

/// One run's inputs.
struct Run<'a> {
    scenario: &'a Scenario,
    out: &'a Path,
    stop: &'a AtomicBool,
    quiet: bool,
    recording: Option<&'a RecordingOptions>,
}

fn run_on<M: Mechanics>(run: &Run, mechanics: M) -> Result<Metrics> {
    let scenario = run.scenario;
    let g = &scenario.geometry;
    let sensors = SensorSettings {
        noise_volts: scenario.sensor_noise,
        delay_samples: scenario.sensor_delay,
        dropout_probability: scenario.dropout,
        seed: scenario.seed,
        ..SensorSettings::for_stroke(g.legs[0].length_min, g.legs[0].length_max)
    };
    match &scenario.actuator {
        ActuatorKind::Paper => {
            let plant = PaperPlant::settled(
                mechanics,
                g,
                [PaperActuatorParameters::default(); 6],
                sensors,
                scenario.period,
            )?;
            let sim = SimRig::new(plant, g, scenario.newtons_per_volt);
            let stiffness = Vector6::repeat(PaperActuatorParameters::default().stiffness);
            run_rig(run, sim, move |_| stiffness)
        }
        ActuatorKind::Hydraulic(parameters) => {
            let (plant, _) = HydraulicPlant::settled_hydraulic(
                mechanics,
                g,
                **parameters,
                sensors,
                scenario.period,
            )?;
            let sim = SimRig::new(plant, g, parameters.valve.amplifier_gain);
            run_rig(run, sim, |t: &PlantTruth| {
                t.hydraulics.map_or(Vector6::zeros(), |h| h.stiffness)
            })
        }
    }
}

/// Runs the rig `sim`; `stiffness` gives the plant's true leg stiffness
/// [N/m] from its truth, for the recording.
fn run_rig<M: Mechanics, A: Actuators>(
    run: &Run,
    mut sim: SimRig<M, A>,
    stiffness: impl Fn(&PlantTruth) -> Vector6<f64> + 'static,
) -> Result<Metrics> {
    let scenario = run.scenario;
    let g = &scenario.geometry;
    sim.record_truth();
    for f in &scenario.faults {
        sim.schedule_fault(f.at, f.fault)?;
    }
    let errors = FirstError::default();
    let (stream, control) = match run.recording {
        Some(options) => {
            let stream = recording::open(&options.target, &scenario.name)?;
            let mut truth = TruthRecorder::new(
                &stream,
                &scenario.urdf,
                g,
                &scenario.trajectory,
                options.rate,
                errors.clone(),
            )?;
            sim.on_truth(move |t| truth.record(t, &stiffness));
            let control = ControlRecorder::new(&stream, options.rate, errors.clone())?;
            (Some(stream), Some(control))
        }
        None => (None, None),
    };
    let mut rig = Supervisor::new(sim, SafetyConfig::default());
    let mut nominal = RigidBodyModel::new(g.clone());
    if !scenario.payload_known {
        nominal.set_payload(&MassProperties::zero());
    }
    let mut controller: Box<dyn Controller> = match scenario.controller {
        ControllerKind::Pid => Box::new(LegPid::new(
            nominal,
            scenario.pid_gains,
            scenario.newtons_per_volt,
        )),
        ControllerKind::ComputedTorque => Box::new(ComputedTorque::new(
            nominal,
            ComputedTorqueGains::default(),
            scenario.newtons_per_volt,
        )),
        ControllerKind::AdaptiveBackstepping => {
            let actuator = PaperActuatorParameters::default();
            let initial = Estimates::uniform(
                nominal.parameters().theta,
                actuator.stiffness * scenario.stiffness_estimate_factor,
                actuator.inertia,
                actuator.damping,
            );
            // Adaptation rates scale with the rig's rated parameters (its model
            // file's own payload), not with the scenario's true one.
            let rated = InertialParameters::from_geometry(&scenario.rated_geometry).theta;
            Box::new(AdaptiveBackstepping::new(
                g.clone(),
                scenario.adaptive_gains,
                initial,
                &rated,
                scenario.newtons_per_volt,
            ))
        }
    };
    let total = (scenario.duration / scenario.period).round() as u64;
    let bar = if run.quiet {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(total)
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} periods ({eta})")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_message(scenario.name.clone());
    let mut progress = Progress {
        bar,
        every: 100,
        count: 0,
        recorder: control,
    };
    let reference = |t: f64| scenario.trajectory.reference(g, t);
    let wall = Instant::now();
    // Simulated time waits for the controller, so wall-clock jitter of a
    // busy machine is no fault here: the watchdog catches a hung or runaway
    // controller (20 ms) instead. On the real rig the deadline is the period.
    let config = LoopConfig {
        duration: scenario.duration,
        deadline: Some(SIMULATION_DEADLINE.max(scenario.period)),
    };
    let report = step_loop::run(
        &mut rig,
        &mut BoxedController(controller.as_mut()),
        &reference,
        &config,
        run.stop,
        &mut progress,
    );
    // However the loop ended, what was recorded is flushed first.
    if let Some(stream) = &stream {
        let path = match &run
            .recording
            .expect("recording options with a stream")
            .target
        {
            RerunTarget::Save(p) => Some(p.as_path()),
            _ => None,
        };
        recording::finish(stream, path)?;
        if let Some(e) = errors.borrow().as_ref() {
            anyhow::bail!("recording: {e}");
        }
    }
    let report = report?;
    let wall_time = wall.elapsed().as_secs_f64();
    progress.bar.finish_and_clear();
    let metrics = Metrics::compute(
        scenario,
        &report,
        rig.inner().truth_log(),
        rig.saturated_periods(),
        wall_time,
    );
    metrics.write(run.out, scenario, rig.inner().truth_log())?;
    Ok(metrics)
}

/// A boxed controller behind the trait, so the loop stays generic.
struct BoxedController<'a>(&'a mut dyn Controller);

impl Controller for BoxedController<'_> {
    fn update(&mut self, sample: &SensorSample, reference: &Reference) -> ValveCommand {
        self.0.update(sample, reference)
    }
    fn reset(&mut self) {
        self.0.reset()
    }
    fn signals(&self) -> Signals {
        self.0.signals()
    }
}
