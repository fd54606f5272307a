//! Computed torque with nominal parameters.
//!
//! `τ = M̂(q)(q̈_d + Kd ė + Kp e) + Ĉ(q, q̇) q̇ + Ĝ(q)` in leg space. The Stewart
//! platform is a closed chain: the controller copes by working in leg
//! coordinates, where the leg-space model already folds the loops in through
//! the leg Jacobian; the pose comes from forward kinematics of the measured
//! legs each period. It is valid away from singular poses, and it ignores the
//! legs' compliance (it treats `τ` as the leg force), which the adaptive
//! backstepping controller does not.

use nalgebra::Vector6;
use stewart_model::dynamics::RigidBodyModel;
use stewart_rig::controller::{Controller, Reference, Signals};
use stewart_rig::sample::{SensorSample, ValveCommand};

use crate::estimator::PoseEstimator;

/// Gains of [`ComputedTorque`]: the error dynamics `ë + Kd ė + Kp e = 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComputedTorqueGains {
    /// `Kp` [1/s²]. Default 900 (ω = 30 rad/s).
    pub proportional: f64,
    /// `Kd` [1/s]. Default 60 (critically damped).
    pub derivative: f64,
}

impl Default for ComputedTorqueGains {
    fn default() -> Self {
        Self {
            proportional: 900.0,
            derivative: 60.0,
        }
    }
}

/// Computed torque on the controller's nominal model.
pub struct ComputedTorque {
    gains: ComputedTorqueGains,
    model: RigidBodyModel,
    estimator: PoseEstimator,
    newtons_per_volt: f64,
    last_error: Vector6<f64>,
}

impl ComputedTorque {
    /// On the nominal `model`, driving an amplifier of `newtons_per_volt` [N/V].
    pub fn new(model: RigidBodyModel, gains: ComputedTorqueGains, newtons_per_volt: f64) -> Self {
        let estimator = PoseEstimator::new(model.geometry().clone());
        Self {
            gains,
            model,
            estimator,
            newtons_per_volt,
            last_error: Vector6::zeros(),
        }
    }
}

impl Controller for ComputedTorque {
    fn update(&mut self, sample: &SensorSample, reference: &Reference) -> ValveCommand {
        let (pose, twist) = self.estimator.update(&sample.leg_length, &sample.leg_rate);
        let error = reference.leg[0] - sample.leg_length;
        let rate_error = reference.leg[1] - sample.leg_rate;
        self.last_error = error;
        let Ok(t) = self.model.leg_space_terms(&pose, &twist) else {
            return ValveCommand {
                volts: Vector6::repeat(f64::NAN),
            };
        };
        let accel =
            reference.leg[2] + rate_error * self.gains.derivative + error * self.gains.proportional;
        let force = t.mass * accel + t.coriolis * t.leg_rates + t.gravity;
        ValveCommand {
            volts: force / self.newtons_per_volt,
        }
    }

    fn reset(&mut self) {
        self.last_error = Vector6::zeros();
        self.estimator.reset();
    }

    fn signals(&self) -> Signals {
        crate::pid::leg_error_signals(&self.last_error)
    }
}
