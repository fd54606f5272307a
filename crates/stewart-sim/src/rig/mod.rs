//! A simulated plant behind the [`Rig`] trait: the servo amplifier turns
//! the D/A's volts into the actuator input (force for the paper model,
//! valve current for the hydraulic legs), `wait` advances the physics one
//! period. What only a simulation has, the plant's truth, goes to
//! [`TruthObserver`]s after every period; [`SimRigBuilder`] assembles a
//! supervised rig from its parts.

mod builder;
mod truth;

pub use builder::{ActuatorChoice, MechanicsChoice, SimRigBuilder, SimulatedRig};
pub use truth::{TruthLog, TruthObserver};

use nalgebra::Vector6;
use stewart_model::geometry::Geometry;
use stewart_rig::channels::AnalogChannel;
use stewart_rig::lifecycle::{Call, transition};
use stewart_rig::rig::{Lifecycle, Rig, RigError, RigInfo, Severity, Tick};
use stewart_rig::sample::{SensorSample, ValveCommand};

use crate::actuator::hydraulic::HydraulicFault;
use crate::actuator::{Actuators, PaperActuator};
use crate::mechanics::Mechanics;
use crate::plant::{Plant, PlantTruth};
use crate::sensors::SensorFault;

/// A fault a scenario injects at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PlantFault {
    /// In a leg's length or rate channels.
    Sensor(SensorFault),
    /// In a leg's deflection channels (a paper-model rig that has them);
    /// an offset is in metres of deflection.
    DeflectionSensor(SensorFault),
    /// In the hydraulics (hydraulic plants only).
    Hydraulic(HydraulicFault),
}

/// A simulated plant as a rig. The amplifier maps each leg's volts to its
/// actuator's input by `input_per_volt`: `τ` [N/V] on the paper model, valve
/// current [A/V] on the hydraulic legs (the rig description's valve
/// channels).
pub struct SimRig<M: Mechanics, A: Actuators = PaperActuator> {
    plant: Plant<M, A>,
    input_per_volt: Vector6<f64>,
    /// The D/A channels the valve commands go out on.
    valve: [AnalogChannel; 6],
    /// The command the D/A puts out [V]: what was written, on the
    /// converter's codes.
    command: Vector6<f64>,
    state: Lifecycle,
    length_min: [f64; 6],
    length_max: [f64; 6],
    extremes: Option<(Vector6<f64>, Vector6<f64>)>,
    scheduled: Vec<(f64, PlantFault)>,
    observers: Vec<Box<dyn TruthObserver>>,
    /// The actuator input that holds the settled start [N or A].
    hold_input: Vector6<f64>,
    /// The truth `wait` computed, for the next `read` (nothing moves in
    /// between); cleared wherever the plant may change.
    truth_after_wait: Option<PlantTruth>,
}

impl<M: Mechanics, A: Actuators> SimRig<M, A> {
    /// The rig around `plant`, for the rig `geometry`, its amplifiers'
    /// gains `input_per_volt` [N/V or A/V per leg] and the D/A channels
    /// `valve` (their span and resolution; the rig description's).
    pub fn new(
        plant: Plant<M, A>,
        geometry: &Geometry,
        input_per_volt: Vector6<f64>,
        valve: [AnalogChannel; 6],
    ) -> Self {
        Self {
            plant,
            input_per_volt,
            valve,
            command: Vector6::zeros(),
            state: Lifecycle::Unconfigured,
            length_min: geometry.lengths_min(),
            length_max: geometry.lengths_max(),
            extremes: None,
            scheduled: Vec::new(),
            observers: Vec::new(),
            hold_input: Vector6::zeros(),
            truth_after_wait: None,
        }
    }

    /// The simulation's full state, for recorders and tests; never for a
    /// controller.
    pub fn truth(&self) -> PlantTruth {
        self.plant.truth()
    }

    /// The shortest and longest true leg lengths reached so far [m], to check
    /// that no leg met an end stop.
    pub fn stroke_extremes(&self) -> Option<(Vector6<f64>, Vector6<f64>)> {
        self.extremes
    }

    /// Schedules a fault at simulated time `at` [s].
    ///
    /// # Errors
    /// [`RigError::Hardware`] for a hydraulic fault on a plant without
    /// hydraulics.
    pub fn schedule_fault(&mut self, at: f64, fault: PlantFault) -> Result<(), RigError> {
        if let PlantFault::Hydraulic(h) = &fault {
            // A paper-model plant has no hydraulics to fault.
            if self.plant.truth().hydraulics.is_none() {
                return Err(RigError::Hardware {
                    message: format!("{h:?} needs a hydraulic plant"),
                    severity: Severity::Stop,
                });
            }
        }
        if let PlantFault::DeflectionSensor(f) = &fault
            && self.plant.deflection_sensors_mut().is_none()
        {
            return Err(RigError::Hardware {
                message: format!("{f:?} needs a rig with deflection transducers"),
                severity: Severity::Stop,
            });
        }
        self.scheduled.push((at, fault));
        Ok(())
    }

    /// Hands the truth of every later period to `observer` (metrics,
    /// recorders, tests), with the lifecycle state the period ran in:
    /// `Active` while the controller drives, `Parking` after.
    pub fn observe_truth(&mut self, observer: Box<dyn TruthObserver>) {
        self.observers.push(observer);
    }

    /// The command [V] that holds the settled start; zero when the rig was
    /// not made by [`SimRigBuilder`].
    pub fn hold_command(&self) -> ValveCommand {
        ValveCommand {
            volts: self.hold_input.component_div(&self.input_per_volt),
        }
    }

    /// Injects a sensor fault (scenario faults, tests).
    pub fn inject_sensor_fault(&mut self, fault: SensorFault) {
        self.plant.sensors_mut().inject(fault);
    }

    /// The amplifier gain per leg: [N/V] on the paper model, [A/V] on the
    /// hydraulic legs.
    pub fn input_per_volt(&self) -> Vector6<f64> {
        self.input_per_volt
    }

    /// The plant, to change oil temperature or inject actuator faults.
    pub fn plant_mut(&mut self) -> &mut Plant<M, A> {
        self.truth_after_wait = None;
        &mut self.plant
    }

    /// The state after `call`, or the lifecycle error (crate `stewart-rig`'s
    /// table).
    fn next(&self, call: Call) -> Result<Lifecycle, RigError> {
        transition(call, self.state)
    }
}

impl<M: Mechanics, A: Actuators> Rig for SimRig<M, A> {
    fn info(&self) -> RigInfo {
        RigInfo {
            period: self.plant.period(),
            length_min: self.length_min,
            length_max: self.length_max,
            max_volts: stewart_rig::channels::common_top(&self.valve),
            provides: self.plant.provides(),
            supply_dump: self.plant.actuators().has_supply_dump(),
        }
    }

    fn state(&self) -> Lifecycle {
        self.state
    }

    fn configure(&mut self) -> Result<(), RigError> {
        self.state = self.next(Call::Configure)?;
        self.command = Vector6::zeros();
        Ok(())
    }

    fn activate(&mut self) -> Result<(), RigError> {
        self.state = self.next(Call::Activate)?;
        Ok(())
    }

    fn read(&mut self) -> Result<SensorSample, RigError> {
        self.next(Call::Read)?;
        let truth = self
            .truth_after_wait
            .take()
            .unwrap_or_else(|| self.plant.truth());
        let s = self.plant.sample_of(&truth);
        let pressures = self.plant.pressures_of(&truth);
        let deflection = self.plant.deflection_of(&truth);
        Ok(SensorSample {
            time: truth.time,
            leg_length: s.length,
            leg_rate: s.rate,
            dropped: s.dropped,
            // Through the deflection transducers' A/D where the rig has them
            // (the paper-model rig); a hydraulic rig has none.
            deflection: deflection.map(|d| d.length),
            deflection_rate: deflection.map(|d| d.rate),
            chamber_pressure: pressures.map(|p| [p.chamber_a, p.chamber_b]),
            supply_pressure: pressures.map(|p| p.supply),
        })
    }

    fn write(&mut self, command: &ValveCommand) -> Result<(), RigError> {
        self.next(Call::Write)?;
        // The D/A puts out its nearest code, saturating at its range.
        self.command = Vector6::from_fn(|i, _| {
            let channel = &self.valve[i];
            channel.output_volts(channel.output_counts(command.volts[i]))
        });
        Ok(())
    }

    fn wait(&mut self) -> Result<Tick, RigError> {
        self.next(Call::Wait)?;
        let input = self.command.component_mul(&self.input_per_volt);
        self.plant.step(&input).map_err(|e| RigError::Hardware {
            message: e.to_string(),
            severity: Severity::Stop,
        })?;
        let truth = self.plant.truth();
        let q = truth.legs.length;
        let plant = &mut self.plant;
        let pending = self.scheduled.len();
        self.scheduled.retain(|(at, fault)| {
            if truth.time + 1e-12 >= *at {
                match fault {
                    PlantFault::Sensor(f) => plant.sensors_mut().inject(*f),
                    PlantFault::DeflectionSensor(f) => {
                        if let Some(s) = plant.deflection_sensors_mut() {
                            s.inject(*f);
                        }
                    }
                    PlantFault::Hydraulic(f) => {
                        plant.actuators_mut().inject(f);
                    }
                }
                false
            } else {
                true
            }
        });
        for observer in &mut self.observers {
            observer.on_truth(&truth, self.state);
        }
        self.extremes = Some(match self.extremes {
            None => (q, q),
            Some((lo, hi)) => (lo.inf(&q), hi.sup(&q)),
        });
        // A fault injected now changes the plant after this truth was taken.
        self.truth_after_wait = (self.scheduled.len() == pending).then_some(truth);
        // Simulated time waits for the loop: no tick is ever missed.
        Ok(Tick {
            time: truth.time,
            missed: 0,
        })
    }

    fn park(&mut self) -> Result<(), RigError> {
        self.state = self.next(Call::Park)?;
        Ok(())
    }

    fn deactivate(&mut self) -> Result<(), RigError> {
        // Zero first, whatever the state: it is the one safe output.
        self.command = Vector6::zeros();
        self.state = self.next(Call::Deactivate)?;
        Ok(())
    }

    fn shutdown(&mut self) -> Result<(), RigError> {
        self.state = self.next(Call::Shutdown)?;
        Ok(())
    }

    fn dump_supply(&mut self) -> Result<(), RigError> {
        if self.plant.actuators_mut().dump_supply() {
            Ok(())
        } else {
            Err(RigError::Hardware {
                message: "the simulated plant has no hydraulic supply to dump".into(),
                severity: Severity::Stop,
            })
        }
    }
}
