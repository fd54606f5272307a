//! A whole simulated plant: mechanics (Rapier or analytic), the actuators
//! (the paper's eq. 1b or the servo-hydraulic legs) and the sensors, stepped
//! at a fixed period.

use nalgebra::{Vector3, Vector6};
use stewart_model::dynamics::RigidBodyModel;
use stewart_model::geometry::Geometry;
use stewart_model::pose::{Pose, Twist};
use stewart_rig::sample::SampleFields;

use crate::actuator::hydraulic::{HydraulicActuators, HydraulicParameters, HydraulicTruth};
use crate::actuator::{Actuators, PaperActuator, PaperActuatorParameters};
use crate::error::SimError;
use crate::mechanics::{LegMotion, Mechanics};
use crate::sensors::{LegSample, LegSensors, PressureSample, PressureSensors, SensorSettings};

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
    /// Actuator positions `qm` [m]: the paper's actuator coordinate, on a
    /// hydraulic leg the displaced-oil position `q + F/K_h`.
    pub actuator_position: Vector6<f64>,
    /// Actuator velocities `q̇m` [m/s].
    pub actuator_velocity: Vector6<f64>,
    /// Axial leg forces [N]: `K (qm − q)`, or oil force less friction.
    pub leg_forces: Vector6<f64>,
    /// Leg stiffness `K` [N/m]: the paper's constant, or the hydraulic
    /// stiffness `K_h(q)` of the chambers now.
    pub leg_stiffness: Vector6<f64>,
    /// Largest loop-closure gap [m].
    pub closure_gap: f64,
    /// Pressures, spools and supply of a hydraulic plant.
    pub hydraulics: Option<HydraulicTruth>,
}

/// A plant: mechanics `M` driven by actuators `A`, stepped at a fixed period.
///
/// Each period: the mechanics advanced with the actuators' drive (their leg
/// force, its stiffness implicit in `q`), then the actuators advanced with
/// the legs' motion over the step.
pub struct Plant<M: Mechanics, A: Actuators> {
    mechanics: M,
    actuators: A,
    sensors: LegSensors,
    pressure_sensors: Option<PressureSensors>,
    /// Deflection transducers `z1`, `ż1` (paper-model plants whose rig has
    /// them).
    deflection_sensors: Option<LegSensors>,
    period: f64,
    time: f64,
}

/// The paper-model plant: eq. (1a) in `M` (Rapier or analytic), eq. (1b) in
/// [`PaperActuator`], input `τ` [N] per leg.
pub type PaperPlant<M> = Plant<M, PaperActuator>;

/// The hydraulic plant: input valve current [A] per leg.
pub type HydraulicPlant<M> = Plant<M, HydraulicActuators>;

fn check_period(period: f64) -> Result<(), SimError> {
    if period.is_finite() && period > 0.0 {
        Ok(())
    } else {
        Err(SimError::BadParameter {
            field: "period",
            value: period,
            why: "must be finite and positive",
        })
    }
}

/// Leg forces [N] that hold the mechanics still at its present pose.
fn static_forces<M: Mechanics>(
    mechanics: &M,
    geometry: &Geometry,
) -> Result<Vector6<f64>, SimError> {
    let still = Twist {
        linear: Vector3::zeros(),
        angular: Vector3::zeros(),
    };
    RigidBodyModel::new(geometry.clone())
        .inverse_dynamics(&mechanics.pose(), &still, &Vector6::zeros())
        .map_err(|source| SimError::Singular {
            time_s: 0.0,
            source,
        })
}

impl<M: Mechanics> Plant<M, PaperActuator> {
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
        check_period(period)?;
        let forces = static_forces(&mechanics, geometry)?;
        let actuator = PaperActuator::holding(parameters, &mechanics.legs().length, &forces)?;
        Ok(Self {
            mechanics,
            actuators: actuator,
            sensors: LegSensors::new(sensors)?,
            pressure_sensors: None,
            deflection_sensors: sensors
                .deflection_chain()
                .map(LegSensors::new)
                .transpose()?,
            period,
            time: 0.0,
        })
    }
}

impl<M: Mechanics> Plant<M, HydraulicActuators> {
    /// A hydraulic plant at rest: chamber pressures hold the mechanics'
    /// current pose, the supply where the pump meets the leakage. Returns
    /// the plant and the valve currents [A] that hold it.
    ///
    /// # Errors
    /// [`SimError`] for bad parameters, a singular start pose or a load the
    /// supply cannot hold.
    pub fn settled_hydraulic(
        mechanics: M,
        geometry: &Geometry,
        parameters: HydraulicParameters,
        sensors: SensorSettings,
        period: f64,
    ) -> Result<(Self, Vector6<f64>), SimError> {
        check_period(period)?;
        let forces = static_forces(&mechanics, geometry)?;
        let (actuators, current) = HydraulicActuators::holding(
            parameters,
            geometry.lengths_min(),
            geometry.lengths_max(),
            &mechanics.legs().length,
            &forces,
        )?;
        let pressure_sensors = sensors.pressure.map(|channels| {
            PressureSensors::new(sensors.seed ^ 0x5eed, sensors.noise_volts, channels)
        });
        Ok((
            Self {
                mechanics,
                actuators,
                sensors: LegSensors::new(sensors)?,
                pressure_sensors,
                // A hydraulic leg has no compliance to measure across.
                deflection_sensors: None,
                period,
                time: 0.0,
            },
            current,
        ))
    }
}

impl<M: Mechanics, A: Actuators> Plant<M, A> {
    /// The control period [s].
    pub fn period(&self) -> f64 {
        self.period
    }

    /// Advances one period with the actuator inputs `input` held (`τ` [N]
    /// for the paper model, valve current [A] for the hydraulic one).
    ///
    /// # Errors
    /// [`SimError`] when the state stops being finite.
    pub fn step(&mut self, input: &Vector6<f64>) -> Result<(), SimError> {
        if let Some(i) = input.iter().position(|t| !t.is_finite()) {
            return Err(SimError::NotFinite {
                time_s: self.time,
                what: format!("input of leg {}", i + 1),
            });
        }
        let before = self.mechanics.legs();
        let drive = self.actuators.drive(&before);
        self.mechanics.step(&drive, self.period)?;
        let after = self.mechanics.legs();
        self.actuators
            .advance(input, &before, &after, self.period)
            .map_err(|e| match e {
                SimError::NotFinite { what, .. } => SimError::NotFinite {
                    time_s: self.time + self.period,
                    what,
                },
                other => other,
            })?;
        self.time += self.period;
        Ok(())
    }

    /// What the A/D reads now.
    pub fn sample(&mut self) -> LegSample {
        let legs = self.mechanics.legs();
        self.sensors.sample(&legs)
    }

    /// What the A/D reads of `truth`, a [`Plant::truth`] taken this period
    /// (saves computing the legs twice when both are needed).
    pub fn sample_of(&mut self, truth: &PlantTruth) -> LegSample {
        self.sensors.sample(&truth.legs)
    }

    /// What the deflection transducers read of `truth` (`length` is `z1`
    /// [m], `rate` is `ż1` [m/s]), on a paper-model plant whose rig has them.
    pub fn deflection_of(&mut self, truth: &PlantTruth) -> Option<LegSample> {
        let deflection = LegMotion {
            length: truth.actuator_position - truth.legs.length,
            rate: truth.actuator_velocity - truth.legs.rate,
        };
        Some(self.deflection_sensors.as_mut()?.sample(&deflection))
    }

    /// The optional sample fields this plant's sensors fill.
    pub fn provides(&self) -> SampleFields {
        SampleFields {
            deflection: self.deflection_sensors.is_some(),
            pressure: self.pressure_sensors.is_some(),
        }
    }

    /// The deflection transducers' chain (fault injection), where there is one.
    pub fn deflection_sensors_mut(&mut self) -> Option<&mut LegSensors> {
        self.deflection_sensors.as_mut()
    }

    /// What the pressure transducers read of `truth`, on a hydraulic plant.
    pub fn pressures_of(&mut self, truth: &PlantTruth) -> Option<PressureSample> {
        let hydraulics = truth.hydraulics?;
        Some(self.pressure_sensors.as_mut()?.sample(&hydraulics))
    }

    /// The full simulated state (recorder and tests only).
    pub fn truth(&self) -> PlantTruth {
        let legs = self.mechanics.legs();
        let (actuator_position, actuator_velocity) = self.actuators.actuator_state(&legs);
        PlantTruth {
            time: self.time,
            pose: self.mechanics.pose(),
            twist: self.mechanics.twist(),
            legs,
            actuator_position,
            actuator_velocity,
            leg_forces: self.actuators.leg_forces(&legs),
            leg_stiffness: self.actuators.leg_stiffness(&legs),
            closure_gap: self.mechanics.closure_gap(),
            hydraulics: self.actuators.hydraulics(&legs),
        }
    }

    /// The sensor chain (fault injection).
    pub fn sensors_mut(&mut self) -> &mut LegSensors {
        &mut self.sensors
    }

    /// The actuators.
    pub fn actuators(&self) -> &A {
        &self.actuators
    }

    /// The actuators, to change the oil temperature or inject faults.
    pub fn actuators_mut(&mut self) -> &mut A {
        &mut self.actuators
    }

    /// The mechanics, to swap the payload or read more.
    pub fn mechanics_mut(&mut self) -> &mut M {
        &mut self.mechanics
    }
}
