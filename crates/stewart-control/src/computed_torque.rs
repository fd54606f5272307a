//! Computed torque on the controller's rated model, with integral action.
//!
//! `τ = M̂(q)(q̈_d + Kd ė + Kp e + Ki ∫e) + Ĉ(q, q̇) q̇ + Ĝ(q)` in leg space;
//! the integral takes out what the rated model leaves (an unknown payload's
//! weight) without a steady error. The Stewart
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

/// Gains of [`ComputedTorque`]: the error dynamics
/// `e⃛ + Kd ë + Kp ė + Ki e = 0` on a perfect model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComputedTorqueGains {
    /// `Kp` [1/s²].
    pub proportional: f64,
    /// `Kd` [1/s].
    pub derivative: f64,
    /// `Ki` [1/s³].
    pub integral: f64,
    /// Largest `|Ki ∫e|` per leg [m/s²] (anti-windup).
    pub integral_limit: f64,
}

/// The default bandwidth of [`ComputedTorqueGains::from_bandwidth`] [rad/s]:
/// the best of the tuning sweep in `docs/baselines.md`.
pub const DEFAULT_BANDWIDTH: f64 = 45.0;

impl ComputedTorqueGains {
    /// The triple pole at `−ω` [rad/s]: `Kd = 3ω`, `Kp = 3ω²`, `Ki = ω³`;
    /// the integral limited to 20 m/s² (2 g) per leg.
    pub fn from_bandwidth(omega: f64) -> Self {
        Self {
            proportional: 3.0 * omega * omega,
            derivative: 3.0 * omega,
            integral: omega * omega * omega,
            integral_limit: 20.0,
        }
    }
}

impl Default for ComputedTorqueGains {
    fn default() -> Self {
        Self::from_bandwidth(DEFAULT_BANDWIDTH)
    }
}

/// Computed torque on the controller's nominal model.
pub struct ComputedTorque {
    gains: ComputedTorqueGains,
    model: RigidBodyModel,
    estimator: PoseEstimator,
    newtons_per_volt: f64,
    last_error: Vector6<f64>,
    /// `∫e` [m·s].
    integral: Vector6<f64>,
    last_time: Option<f64>,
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
            integral: Vector6::zeros(),
            last_time: None,
        }
    }
}

impl Controller for ComputedTorque {
    fn update(&mut self, sample: &SensorSample, reference: &Reference) -> ValveCommand {
        let (pose, twist) = self.estimator.update(&sample.leg_length, &sample.leg_rate);
        let error = reference.leg[0] - sample.leg_length;
        let rate_error = reference.leg[1] - sample.leg_rate;
        let g = self.gains;
        let dt = self.last_time.map_or(0.0, |t| (sample.time - t).max(0.0));
        let limit = g.integral_limit / g.integral.max(f64::MIN_POSITIVE);
        self.integral = (self.integral + (error + self.last_error) * (0.5 * dt))
            .map(|v| v.clamp(-limit, limit));
        self.last_time = Some(sample.time);
        self.last_error = error;
        let Ok(t) = self.model.leg_space_terms(&pose, &twist) else {
            return ValveCommand {
                volts: Vector6::repeat(f64::NAN),
            };
        };
        let accel = reference.leg[2]
            + rate_error * g.derivative
            + error * g.proportional
            + self.integral * g.integral;
        let force = t.mass * accel + t.coriolis * t.leg_rates + t.gravity;
        ValveCommand {
            volts: force / self.newtons_per_volt,
        }
    }

    fn reset(&mut self) {
        self.last_error = Vector6::zeros();
        self.integral = Vector6::zeros();
        self.last_time = None;
        self.estimator.reset();
    }

    fn signals(&self) -> Signals {
        crate::pid::leg_error_signals(&self.last_error)
    }
}
