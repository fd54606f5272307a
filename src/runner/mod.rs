//! Running a scenario: the plant, the supervisor and the controller wired
//! together, the step loop, then metrics and time series written out.

pub mod metrics;

use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use anyhow::{Context, Result};
use stewart_control::adaptive::{AdaptiveBackstepping, AdaptiveGains, Estimates};
use stewart_control::computed_torque::{ComputedTorque, ComputedTorqueGains};
use stewart_control::pid::LegPid;
use stewart_model::dynamics::{InertialParameters, RigidBodyModel};
use stewart_model::inertia::MassProperties;
use stewart_rig::prelude::*;
use stewart_sim::actuator::PaperActuatorParameters;
use stewart_sim::analytic::{AnalyticMechanics, AnalyticSettings};
use stewart_sim::mechanics::Mechanics;
use stewart_sim::plant::{Actuators, HydraulicPlant, PaperPlant};
use stewart_sim::rapier::{RapierMechanics, RapierSettings};
use stewart_sim::rig::SimRig;
use stewart_sim::sensor::SensorSettings;

use crate::scenario::{ActuatorKind, ControllerKind, MechanicsKind, Scenario};
pub use metrics::Metrics;

/// Controller deadline on simulated rigs [s]: long enough that a CI machine
/// running many simulations at once never trips it (a 20 ms deadline did),
/// short enough to catch a hung controller.
const SIMULATION_DEADLINE: f64 = 1.0;

/// Shows progress on a terminal and counts periods for the progress bar.
struct Progress {
    bar: indicatif::ProgressBar,
    every: usize,
    count: usize,
}

impl Observer for Progress {
    fn on_period(&mut self, _: &SensorSample, _: &Reference, _: &ValveCommand, _: &dyn Controller) {
        self.count += 1;
        if self.count.is_multiple_of(self.every) {
            self.bar.set_position(self.count as u64);
        }
    }
}

/// Runs `scenario`, writes `metrics.json` and `timeseries.csv` into `out`.
///
/// # Errors
/// When the plant cannot be built or the outputs cannot be written; a fault
/// during the run is reported in the metrics instead.
pub fn run_scenario(
    scenario: &Scenario,
    out: &Path,
    stop: &AtomicBool,
    quiet: bool,
) -> Result<Metrics> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let start = scenario.trajectory.pose(&scenario.geometry, 0.0);
    match scenario.mechanics {
        MechanicsKind::Rapier => run_on(
            scenario,
            RapierMechanics::at_pose(&scenario.geometry, &start, RapierSettings::default()),
            out,
            stop,
            quiet,
        ),
        MechanicsKind::Analytic => run_on(
            scenario,
            AnalyticMechanics::at_pose(&scenario.geometry, &start, AnalyticSettings::default()),
            out,
            stop,
            quiet,
        ),
    }
}

fn run_on<M: Mechanics>(
    scenario: &Scenario,
    mechanics: M,
    out: &Path,
    stop: &AtomicBool,
    quiet: bool,
) -> Result<Metrics> {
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
            run_rig(scenario, sim, out, stop, quiet)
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
            run_rig(scenario, sim, out, stop, quiet)
        }
    }
}

fn run_rig<M: Mechanics, A: Actuators>(
    scenario: &Scenario,
    mut sim: SimRig<M, A>,
    out: &Path,
    stop: &AtomicBool,
    quiet: bool,
) -> Result<Metrics> {
    let g = &scenario.geometry;
    sim.record_truth();
    for f in &scenario.faults {
        sim.schedule_sensor_fault(f.at, f.fault);
    }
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
                AdaptiveGains::default(),
                initial,
                &rated,
                scenario.newtons_per_volt,
            ))
        }
    };
    let total = (scenario.duration / scenario.period).round() as u64;
    let bar = if quiet {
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
    let report = run(
        &mut rig,
        &mut BoxedController(controller.as_mut()),
        &reference,
        &config,
        stop,
        &mut progress,
    )?;
    let wall_time = wall.elapsed().as_secs_f64();
    progress.bar.finish_and_clear();
    let metrics = Metrics::compute(
        scenario,
        &report,
        rig.inner().truth_log(),
        rig.saturated_periods(),
        wall_time,
    );
    metrics.write(out, scenario, rig.inner().truth_log())?;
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
