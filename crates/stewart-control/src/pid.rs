//! Independent per-leg PID with gravity feedforward: what such rigs ship with.

use nalgebra::{Vector3, Vector6};
use stewart_model::dynamics::RigidBodyModel;
use stewart_model::pose::Twist;
use stewart_rig::controller::{Controller, Reference, Signals};
use stewart_rig::sample::{SensorSample, ValveCommand};

use crate::estimator::PoseEstimator;

/// The per-leg errors `q_d − q` [m] as signals `leg{i}/error_m`.
pub(crate) fn leg_error_signals(errors: &Vector6<f64>) -> Signals {
    let mut s = Signals::default();
    for (i, e) in errors.iter().enumerate() {
        s.push(format!("leg{}/error_m", i + 1), *e);
    }
    s
}

/// Gains of [`LegPid`], the same on every leg.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PidGains {
    /// Proportional gain [N/m].
    pub proportional: f64,
    /// Integral gain [N/(m·s)].
    pub integral: f64,
    /// Derivative gain [N·s/m].
    pub derivative: f64,
    /// Largest integral action [N] (anti-windup).
    pub integral_limit: f64,
}

impl Default for PidGains {
    /// The best of the tuning sweeps on `paper-circle.toml`
    /// (`docs/baselines.md`, with the commands that reproduce them): the
    /// lowest worst-leg RMS error with the command slew-limited in at most
    /// 1% of the periods.
    fn default() -> Self {
        Self {
            proportional: 3.0e6,
            integral: 2.5e7,
            derivative: 5.0e4,
            integral_limit: 2000.0,
        }
    }
}

/// `τ = G(q) + Kp e + Ki ∫e + Kd ė` per leg, `e = q_d − q`, with the gravity
/// feedforward `G` from the controller's own nominal model at the measured
/// pose; volts `= τ / newtons_per_volt`.
pub struct LegPid {
    gains: PidGains,
    model: RigidBodyModel,
    estimator: PoseEstimator,
    newtons_per_volt: f64,
    integral: Vector6<f64>,
    last_time: Option<f64>,
    last_error: Vector6<f64>,
}

impl LegPid {
    /// A PID on the nominal `model`, driving an amplifier of
    /// `newtons_per_volt` [N/V].
    pub fn new(model: RigidBodyModel, gains: PidGains, newtons_per_volt: f64) -> Self {
        let estimator = PoseEstimator::new(model.geometry().clone());
        Self {
            gains,
            model,
            estimator,
            newtons_per_volt,
            integral: Vector6::zeros(),
            last_time: None,
            last_error: Vector6::zeros(),
        }
    }
}

impl Controller for LegPid {
    fn update(&mut self, sample: &SensorSample, reference: &Reference) -> ValveCommand {
        let (pose, _) = self.estimator.update(&sample.leg_length, &sample.leg_rate);
        let still = Twist {
            linear: Vector3::zeros(),
            angular: Vector3::zeros(),
        };
        let gravity = self
            .model
            .leg_space_terms(&pose, &still)
            .map(|t| t.gravity)
            .unwrap_or_else(|_| Vector6::zeros());
        let error = reference.leg[0] - sample.leg_length;
        let rate_error = reference.leg[1] - sample.leg_rate;
        let dt = self.last_time.map_or(0.0, |t| (sample.time - t).max(0.0));
        let limit = self.gains.integral_limit / self.gains.integral.max(f64::MIN_POSITIVE);
        self.integral = (self.integral + (error + self.last_error) * (0.5 * dt))
            .map(|v| v.clamp(-limit, limit));
        self.last_time = Some(sample.time);
        self.last_error = error;
        let force = gravity
            + error * self.gains.proportional
            + self.integral * self.gains.integral
            + rate_error * self.gains.derivative;
        ValveCommand {
            volts: force / self.newtons_per_volt,
        }
    }

    fn reset(&mut self) {
        self.integral = Vector6::zeros();
        self.last_time = None;
        self.last_error = Vector6::zeros();
        self.estimator.reset();
    }

    fn signals(&self) -> Signals {
        leg_error_signals(&self.last_error)
    }
}
