//! A simulated plant behind the [`Rig`] trait: the servo amplifier turns
//! the D/A's volts into the actuator input (force for the paper model,
//! valve current for the hydraulic legs), `wait` advances the physics one
//! period.

use nalgebra::Vector6;
use stewart_model::geometry::Geometry;
use stewart_rig::rig::{Lifecycle, Rig, RigError, RigInfo, Severity};
use stewart_rig::sample::{SensorSample, ValveCommand};

use crate::actuator::PaperActuator;
use crate::hydraulics::HydraulicFault;
use crate::mechanics::Mechanics;
use crate::plant::{Actuators, Plant, PlantTruth};
use crate::sensor::SensorFault;

/// A fault a scenario injects at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PlantFault {
    /// In the sensor chain.
    Sensor(SensorFault),
    /// In the hydraulics (hydraulic plants only).
    Hydraulic(HydraulicFault),
}

/// Called with the truth after every period.
type TruthHook = Box<dyn FnMut(&PlantTruth)>;

/// Full scale of the D/A [V].
pub const MAX_VOLTS: f64 = 10.0;

/// A simulated plant as a rig. The amplifier maps volts to the actuators'
/// input by `input_per_volt`: `τ` [N/V] on the paper model, valve current
/// [A/V] on the hydraulic legs.
pub struct SimRig<M: Mechanics, A: Actuators = PaperActuator> {
    plant: Plant<M, A>,
    input_per_volt: f64,
    command: Vector6<f64>,
    state: Lifecycle,
    length_min: [f64; 6],
    length_max: [f64; 6],
    extremes: Option<(Vector6<f64>, Vector6<f64>)>,
    scheduled: Vec<(f64, PlantFault)>,
    truth_log: Option<Vec<PlantTruth>>,
    truth_hook: Option<TruthHook>,
}

impl<M: Mechanics, A: Actuators> SimRig<M, A> {
    /// The rig around `plant`, for the rig `geometry`.
    pub fn new(plant: Plant<M, A>, geometry: &Geometry, input_per_volt: f64) -> Self {
        Self {
            plant,
            input_per_volt,
            command: Vector6::zeros(),
            state: Lifecycle::Unconfigured,
            length_min: geometry.lengths_min(),
            length_max: geometry.lengths_max(),
            extremes: None,
            scheduled: Vec::new(),
            truth_log: None,
            truth_hook: None,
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
        self.scheduled.push((at, fault));
        Ok(())
    }

    /// Keeps the truth of every period from now on, for metrics.
    pub fn record_truth(&mut self) {
        self.truth_log.get_or_insert_with(Vec::new);
    }

    /// Calls `hook` with the truth after every period (a recorder streaming
    /// the run).
    pub fn on_truth(&mut self, hook: impl FnMut(&PlantTruth) + 'static) {
        self.truth_hook = Some(Box::new(hook));
    }

    /// The truth of every period since [`SimRig::record_truth`].
    pub fn truth_log(&self) -> &[PlantTruth] {
        self.truth_log.as_deref().unwrap_or(&[])
    }

    /// Injects a sensor fault (scenario faults, tests).
    pub fn inject_sensor_fault(&mut self, fault: SensorFault) {
        self.plant.sensors_mut().inject(fault);
    }

    /// The amplifier gain: [N/V] on the paper model, [A/V] on the hydraulic
    /// legs.
    pub fn input_per_volt(&self) -> f64 {
        self.input_per_volt
    }

    /// The plant, to change oil temperature or inject actuator faults.
    pub fn plant_mut(&mut self) -> &mut Plant<M, A> {
        &mut self.plant
    }

    fn expect(&self, call: &'static str, allowed: &[Lifecycle]) -> Result<(), RigError> {
        if allowed.contains(&self.state) {
            Ok(())
        } else {
            Err(RigError::Lifecycle {
                call,
                state: self.state,
            })
        }
    }
}

impl<M: Mechanics, A: Actuators> Rig for SimRig<M, A> {
    fn info(&self) -> RigInfo {
        RigInfo {
            period: self.plant.period(),
            length_min: self.length_min,
            length_max: self.length_max,
            max_volts: MAX_VOLTS,
        }
    }

    fn state(&self) -> Lifecycle {
        self.state
    }

    fn configure(&mut self) -> Result<(), RigError> {
        self.expect("configure", &[Lifecycle::Unconfigured, Lifecycle::Inactive])?;
        self.command = Vector6::zeros();
        self.state = Lifecycle::Inactive;
        Ok(())
    }

    fn activate(&mut self) -> Result<(), RigError> {
        self.expect("activate", &[Lifecycle::Inactive])?;
        self.state = Lifecycle::Active;
        Ok(())
    }

    fn read(&mut self) -> Result<SensorSample, RigError> {
        self.expect(
            "read",
            &[Lifecycle::Inactive, Lifecycle::Active, Lifecycle::Parking],
        )?;
        let truth = self.plant.truth();
        let s = self.plant.sample_of(&truth);
        let pressures = self.plant.pressures_of(&truth);
        Ok(SensorSample {
            time: truth.time,
            leg_length: s.length,
            leg_rate: s.rate,
            dropped: s.dropped,
            // Deflection transducers on the paper-model rig; on the hydraulic
            // one the oil force over K_h, which the pressures and the leg
            // model give. Both read exactly.
            deflection: Some(truth.actuator_position - truth.legs.length),
            deflection_rate: Some(truth.actuator_velocity - truth.legs.rate),
            chamber_pressure: pressures.map(|p| [p.chamber_a, p.chamber_b]),
            supply_pressure: pressures.map(|p| p.supply),
        })
    }

    fn write(&mut self, command: &ValveCommand) -> Result<(), RigError> {
        self.expect("write", &[Lifecycle::Active, Lifecycle::Parking])?;
        self.command = command.volts;
        Ok(())
    }

    fn wait(&mut self) -> Result<(), RigError> {
        self.expect("wait", &[Lifecycle::Active, Lifecycle::Parking])?;
        let input = self.command * self.input_per_volt;
        self.plant.step(&input).map_err(|e| RigError::Hardware {
            message: e.to_string(),
            severity: Severity::Stop,
        })?;
        let truth = self.plant.truth();
        let q = truth.legs.length;
        let plant = &mut self.plant;
        self.scheduled.retain(|(at, fault)| {
            if truth.time + 1e-12 >= *at {
                match fault {
                    PlantFault::Sensor(f) => plant.sensors_mut().inject(*f),
                    PlantFault::Hydraulic(f) => {
                        plant.actuators_mut().inject(f);
                    }
                }
                false
            } else {
                true
            }
        });
        if let Some(log) = &mut self.truth_log {
            log.push(truth);
        }
        if let Some(hook) = &mut self.truth_hook {
            hook(&truth);
        }
        self.extremes = Some(match self.extremes {
            None => (q, q),
            Some((lo, hi)) => (lo.inf(&q), hi.sup(&q)),
        });
        Ok(())
    }

    fn park(&mut self) -> Result<(), RigError> {
        self.expect("park", &[Lifecycle::Active])?;
        self.state = Lifecycle::Parking;
        Ok(())
    }

    fn deactivate(&mut self) -> Result<(), RigError> {
        self.command = Vector6::zeros();
        if matches!(self.state, Lifecycle::Active | Lifecycle::Parking) {
            self.state = Lifecycle::Inactive;
        }
        Ok(())
    }
}
