//! A whole simulated plant: mechanics (Rapier or analytic), the paper's
//! actuators (eq. 1b) and the leg sensors, stepped at a fixed period.

use nalgebra::{Vector3, Vector6};
use stewart_model::dynamics::RigidBodyModel;
use stewart_model::geometry::Geometry;
use stewart_model::pose::{Pose, Twist};

use crate::actuator::{PaperActuator, PaperActuatorParameters};
use crate::error::SimError;
use crate::mechanics::{LegDrive, LegMotion, Mechanics};
use crate::sensor::{LegSample, LegSensors, SensorSettings};

/// Everything the simulation knows, for the recorder and for tests. A
/// controller never sees this, only [`LegSample`]s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantTruth {
    /// Simulated time [s].
    pub time: f64,
    /// Platform pose.
    pub pose: Pose,
    /// Platform twist.
    pub twist: Twist,
    /// True leg lengths and rates.
    pub legs: LegMotion,
    /// Actuator positions `qm` [m].
    pub actuator_position: Vector6<f64>,
    /// Actuator velocities `q̇m` [m/s].
    pub actuator_velocity: Vector6<f64>,
    /// Axial leg forces `K (qm − q)` [N].
    pub leg_forces: Vector6<f64>,
    /// Largest loop-closure gap [m].
    pub closure_gap: f64,
}

/// The paper-model plant: eq. (1a) in `M` (Rapier or analytic), eq. (1b) in
/// [`PaperActuator`], input `τ` [N] per leg.
///
/// Each period: the mechanics advanced with the leg springs `K (qm − q)`
/// pulling towards the actuator positions (implicit in `q`), then the
/// actuators advanced exactly with the new leg lengths held.
pub struct PaperPlant<M: Mechanics> {
    mechanics: M,
    actuator: PaperActuator,
    sensors: LegSensors,
    period: f64,
    time: f64,
}

impl<M: Mechanics> PaperPlant<M> {
    /// A plant at rest: the actuators hold the mechanics' current pose
    /// against gravity (static forces from the rigid-body model of `geometry`).
    ///
    /// # Errors
    /// [`SimError`] for bad parameters or a singular start pose.
    pub fn settled(
        mechanics: M,
        geometry: &Geometry,
        parameters: [PaperActuatorParameters; 6],
        sensors: SensorSettings,
        period: f64,
    ) -> Result<Self, SimError> {
        if !(period.is_finite() && period > 0.0) {
            return Err(SimError::BadParameter {
                field: "period",
                value: period,
                why: "must be finite and positive",
            });
        }
        let still = Twist {
            linear: Vector3::zeros(),
            angular: Vector3::zeros(),
        };
        let forces = RigidBodyModel::new(geometry.clone())
            .inverse_dynamics(&mechanics.pose(), &still, &Vector6::zeros())
            .map_err(|source| SimError::Singular {
                time_s: 0.0,
                source,
            })?;
        let actuator = PaperActuator::holding(parameters, &mechanics.legs().length, &forces)?;
        Ok(Self {
            mechanics,
            actuator,
            sensors: LegSensors::new(sensors)?,
            period,
            time: 0.0,
        })
    }

    /// The control period [s].
    pub fn period(&self) -> f64 {
        self.period
    }

    /// Advances one period with actuator inputs `tau` [N] held.
    ///
    /// # Errors
    /// [`SimError`] when the state stops being finite.
    pub fn step(&mut self, tau: &Vector6<f64>) -> Result<(), SimError> {
        if let Some(i) = tau.iter().position(|t| !t.is_finite()) {
            return Err(SimError::NotFinite {
                time_s: self.time,
                what: format!("τ of leg {}", i + 1),
            });
        }
        let drive = LegDrive::spring(
            Vector6::zeros(),
            Vector6::from_fn(|i, _| self.actuator.parameters()[i].stiffness),
            *self.actuator.position(),
        );
        self.mechanics.step(&drive, self.period)?;
        self.actuator
            .step(tau, &self.mechanics.legs().length, self.period);
        self.time += self.period;
        Ok(())
    }

    /// What the A/D reads now.
    pub fn sample(&mut self) -> LegSample {
        let legs = self.mechanics.legs();
        self.sensors.sample(&legs)
    }

    /// What the A/D reads of `truth`, a [`PaperPlant::truth`] taken this period
    /// (saves computing the legs twice when both are needed).
    pub fn sample_of(&mut self, truth: &PlantTruth) -> LegSample {
        self.sensors.sample(&truth.legs)
    }

    /// The full simulated state (recorder and tests only).
    pub fn truth(&self) -> PlantTruth {
        let legs = self.mechanics.legs();
        PlantTruth {
            time: self.time,
            pose: self.mechanics.pose(),
            twist: self.mechanics.twist(),
            legs,
            actuator_position: *self.actuator.position(),
            actuator_velocity: *self.actuator.velocity(),
            leg_forces: self.actuator.leg_forces(&legs.length),
            closure_gap: self.mechanics.closure_gap(),
        }
    }

    /// The sensor chain (fault injection).
    pub fn sensors_mut(&mut self) -> &mut LegSensors {
        &mut self.sensors
    }

    /// The mechanics, to swap the payload or read more.
    pub fn mechanics_mut(&mut self) -> &mut M {
        &mut self.mechanics
    }
}
