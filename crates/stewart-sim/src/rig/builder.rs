//! Assembling a simulated rig from its parts: mechanics, actuators, sensors,
//! period, supervisor. Every runner, benchmark and test that needs a rig
//! builds it here, so they all fly the same plant.

use nalgebra::Vector6;
use stewart_model::geometry::Geometry;
use stewart_model::pose::Pose;
use stewart_rig::channels::{AnalogChannel, Unit};
use stewart_rig::description::RigDescription;
use stewart_rig::rig::{Lifecycle, Rig, RigError, RigInfo, Tick};
use stewart_rig::sample::{SensorSample, ValveCommand};
use stewart_rig::supervisor::{SafetyConfig, Supervisor};

use super::{PlantFault, SimRig, TruthObserver};
use crate::actuator::hydraulic::{HydraulicActuators, HydraulicParameters};
use crate::actuator::{PaperActuator, PaperActuatorParameters};
use crate::analytic::{AnalyticMechanics, AnalyticSettings};
use crate::error::SimError;
use crate::plant::{Plant, PlantTruth};
use crate::rapier::{RapierMechanics, RapierSettings};
use crate::sensors::{SensorFault, SensorSettings};

/// Which mechanics simulates the platform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MechanicsChoice {
    /// The Rapier multibody with its settings.
    Rapier(RapierSettings),
    /// The analytic leg-space model with its settings.
    Analytic(AnalyticSettings),
}

/// Which actuators drive the legs.
#[derive(Debug, Clone, PartialEq)]
pub enum ActuatorChoice {
    /// The paper's eq. (1b), per leg.
    Paper([PaperActuatorParameters; 6]),
    /// The servo-hydraulic legs.
    Hydraulic(Box<HydraulicParameters>),
}

/// A supervised simulated rig in the making. Defaults: analytic mechanics,
/// the paper's actuators built to their rig's rating, the rig description
/// that fits the actuators ([`RigDescription::paper_model`] for the paper's,
/// [`RigDescription::reference`] for the hydraulic legs: the sensor
/// channels, the D/A and the amplifiers come from it) with the sensor
/// defaults of [`SensorSettings::for_rig`], a 1 ms period, the start at the
/// neutral pose, [`SafetyConfig::default`].
#[must_use]
#[derive(Debug, Clone)]
pub struct SimRigBuilder {
    geometry: Geometry,
    start: Pose,
    mechanics: MechanicsChoice,
    actuators: ActuatorChoice,
    /// The rig file; `None` for the one that fits the actuators.
    rig: Option<RigDescription>,
    sensors: SensorSettings,
    period: f64,
    safety: SafetyConfig,
}

impl SimRigBuilder {
    /// A builder for the rig `geometry` (the plant's true payload in it).
    pub fn new(geometry: &Geometry) -> Self {
        let rig = RigDescription::paper_model();
        Self {
            geometry: geometry.clone(),
            start: geometry.neutral_pose,
            mechanics: MechanicsChoice::Analytic(AnalyticSettings::default()),
            actuators: ActuatorChoice::Paper([PaperActuatorParameters::rated(&rig.rating); 6]),
            sensors: SensorSettings::for_rig(&rig),
            rig: None,
            period: 1e-3,
            safety: SafetyConfig::default(),
        }
    }

    /// The mechanics.
    pub fn mechanics(mut self, mechanics: MechanicsChoice) -> Self {
        self.mechanics = mechanics;
        self
    }

    /// The actuators.
    pub fn actuators(mut self, actuators: ActuatorChoice) -> Self {
        self.actuators = actuators;
        self
    }

    /// The rig's cards and channels: the sensors' channels, the D/A and the
    /// amplifiers come from it.
    pub fn rig(mut self, rig: RigDescription) -> Self {
        self.rig = Some(rig);
        self
    }

    /// Changes the sensor settings in place: noise, delay, dropout, seed
    /// (the channels are the rig description's, set when the rig is built).
    pub fn with_sensors(mut self, change: impl FnOnce(&mut SensorSettings)) -> Self {
        change(&mut self.sensors);
        self
    }

    /// The control period [s].
    pub fn period(mut self, period: f64) -> Self {
        self.period = period;
        self
    }

    /// The pose the plant starts (and is settled) at.
    pub fn start_at(mut self, pose: Pose) -> Self {
        self.start = pose;
        self
    }

    /// The rig description the rig will be built with.
    pub fn rig_description(&self) -> RigDescription {
        self.rig.clone().unwrap_or_else(|| match self.actuators {
            ActuatorChoice::Paper(_) => RigDescription::paper_model(),
            ActuatorChoice::Hydraulic(_) => RigDescription::reference(),
        })
    }

    /// The supervisor's limits.
    pub fn safety(mut self, safety: SafetyConfig) -> Self {
        self.safety = safety;
        self
    }

    /// The rig, settled at the start pose, without its supervisor.
    ///
    /// # Errors
    /// [`SimError`] for bad parameters, a singular start pose or a load the
    /// hydraulic supply cannot hold.
    pub fn build_unsupervised(self) -> Result<SimulatedRig, SimError> {
        let g = &self.geometry;
        let rig = self.rig_description();
        rig.check_stroke(&g.lengths_min(), &g.lengths_max())
            .map_err(|e| SimError::RigDescription(e.to_string()))?;
        // The amplifier the actuators need: force for eq. (1b), current for
        // the valves.
        let wanted = match self.actuators {
            ActuatorChoice::Paper(_) => Unit::Newton,
            ActuatorChoice::Hydraulic(_) => Unit::Ampere,
        };
        if rig.valve[0].unit != wanted {
            return Err(SimError::RigDescription(format!(
                "{}: valve.unit = {:?}: these actuators need their amplifier in {:?}",
                rig.source,
                rig.valve[0].unit.symbol(),
                wanted.symbol()
            )));
        }
        let sensors = SensorSettings {
            length: rig.leg_length,
            rate: rig.leg_rate,
            pressure: rig.pressure,
            deflection: rig.deflection,
            ..self.sensors
        };
        let (pose, period) = (&self.start, self.period);
        let dac = rig.valve;
        let gain = Vector6::from_fn(|i, _| rig.valve[i].si_per_volt);
        Ok(match (self.mechanics, self.actuators) {
            (MechanicsChoice::Rapier(s), ActuatorChoice::Paper(p)) => {
                let plant =
                    Plant::settled(RapierMechanics::at_pose(g, pose, s), g, p, sensors, period)?;
                SimulatedRig::RapierPaper(Box::new(paper_rig(plant, g, gain, dac)))
            }
            (MechanicsChoice::Analytic(s), ActuatorChoice::Paper(p)) => {
                let mechanics = AnalyticMechanics::at_pose(g, pose, s);
                let plant = Plant::settled(mechanics, g, p, sensors, period)?;
                SimulatedRig::AnalyticPaper(Box::new(paper_rig(plant, g, gain, dac)))
            }
            (MechanicsChoice::Rapier(s), ActuatorChoice::Hydraulic(h)) => {
                let mechanics = RapierMechanics::at_pose(g, pose, s);
                let (plant, hold) = Plant::settled_hydraulic(mechanics, g, *h, sensors, period)?;
                SimulatedRig::RapierHydraulic(Box::new(hydraulic_rig(plant, g, &hold, gain, dac)))
            }
            (MechanicsChoice::Analytic(s), ActuatorChoice::Hydraulic(h)) => {
                let mechanics = AnalyticMechanics::at_pose(g, pose, s);
                let (plant, hold) = Plant::settled_hydraulic(mechanics, g, *h, sensors, period)?;
                SimulatedRig::AnalyticHydraulic(Box::new(hydraulic_rig(plant, g, &hold, gain, dac)))
            }
        })
    }

    /// The rig behind its safety supervisor.
    ///
    /// # Errors
    /// As [`SimRigBuilder::build_unsupervised`].
    pub fn build(self) -> Result<Supervisor<SimulatedRig>, SimError> {
        let safety = self.safety;
        Ok(Supervisor::new(self.build_unsupervised()?, safety))
    }
}

fn paper_rig<M: crate::mechanics::Mechanics>(
    plant: Plant<M, PaperActuator>,
    g: &Geometry,
    newtons_per_volt: Vector6<f64>,
    dac: [AnalogChannel; 6],
) -> SimRig<M, PaperActuator> {
    let hold = plant.truth().leg_forces;
    let mut rig = SimRig::new(plant, g, newtons_per_volt, dac);
    rig.hold_input = hold;
    rig
}

fn hydraulic_rig<M: crate::mechanics::Mechanics>(
    plant: Plant<M, HydraulicActuators>,
    g: &Geometry,
    hold: &Vector6<f64>,
    amperes_per_volt: Vector6<f64>,
    dac: [AnalogChannel; 6],
) -> SimRig<M, HydraulicActuators> {
    let mut rig = SimRig::new(plant, g, amperes_per_volt, dac);
    rig.hold_input = *hold;
    rig
}

/// A simulated rig of any mechanics and actuators, as the builder makes it
/// (boxed: the analytic plants carry their model inline).
pub enum SimulatedRig {
    /// Rapier mechanics, paper actuators.
    RapierPaper(Box<SimRig<RapierMechanics, PaperActuator>>),
    /// Analytic mechanics, paper actuators.
    AnalyticPaper(Box<SimRig<AnalyticMechanics, PaperActuator>>),
    /// Rapier mechanics, hydraulic legs.
    RapierHydraulic(Box<SimRig<RapierMechanics, HydraulicActuators>>),
    /// Analytic mechanics, hydraulic legs.
    AnalyticHydraulic(Box<SimRig<AnalyticMechanics, HydraulicActuators>>),
}

/// Calls the same method on whichever rig is inside.
macro_rules! each {
    ($self:expr, $rig:ident => $body:expr) => {
        match $self {
            SimulatedRig::RapierPaper($rig) => $body,
            SimulatedRig::AnalyticPaper($rig) => $body,
            SimulatedRig::RapierHydraulic($rig) => $body,
            SimulatedRig::AnalyticHydraulic($rig) => $body,
        }
    };
}

impl SimulatedRig {
    /// See [`SimRig::truth`].
    pub fn truth(&self) -> PlantTruth {
        each!(self, r => r.truth())
    }

    /// See [`SimRig::stroke_extremes`].
    pub fn stroke_extremes(&self) -> Option<(Vector6<f64>, Vector6<f64>)> {
        each!(self, r => r.stroke_extremes())
    }

    /// See [`SimRig::schedule_fault`].
    ///
    /// # Errors
    /// As [`SimRig::schedule_fault`].
    pub fn schedule_fault(&mut self, at: f64, fault: PlantFault) -> Result<(), RigError> {
        each!(self, r => r.schedule_fault(at, fault))
    }

    /// See [`SimRig::observe_truth`].
    pub fn observe_truth(&mut self, observer: Box<dyn TruthObserver>) {
        each!(self, r => r.observe_truth(observer))
    }

    /// See [`SimRig::inject_sensor_fault`].
    pub fn inject_sensor_fault(&mut self, fault: SensorFault) {
        each!(self, r => r.inject_sensor_fault(fault))
    }

    /// The command [V] that holds the settled start pose: the static leg
    /// forces (paper actuators) or the holding valve currents (hydraulic
    /// legs) over the amplifier gain.
    pub fn hold_command(&self) -> ValveCommand {
        each!(self, r => r.hold_command())
    }
}

impl Rig for SimulatedRig {
    fn info(&self) -> RigInfo {
        each!(self, r => r.info())
    }
    fn state(&self) -> Lifecycle {
        each!(self, r => r.state())
    }
    fn configure(&mut self) -> Result<(), RigError> {
        each!(self, r => r.configure())
    }
    fn activate(&mut self) -> Result<(), RigError> {
        each!(self, r => r.activate())
    }
    fn read(&mut self) -> Result<SensorSample, RigError> {
        each!(self, r => r.read())
    }
    fn write(&mut self, command: &ValveCommand) -> Result<(), RigError> {
        each!(self, r => r.write(command))
    }
    fn wait(&mut self) -> Result<Tick, RigError> {
        each!(self, r => r.wait())
    }
    fn park(&mut self) -> Result<(), RigError> {
        each!(self, r => r.park())
    }
    fn deactivate(&mut self) -> Result<(), RigError> {
        each!(self, r => r.deactivate())
    }
    fn shutdown(&mut self) -> Result<(), RigError> {
        each!(self, r => r.shutdown())
    }
    fn dump_supply(&mut self) -> Result<(), RigError> {
        each!(self, r => r.dump_supply())
    }
}
