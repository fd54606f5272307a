//! The parking move: every leg ramps to its parking length at the parking
//! speed, tracked by a PD law about the hold command.

use nalgebra::Vector6;

use super::config::SafetyConfig;
use crate::sample::{SensorSample, ValveCommand};

/// State of one parking move.
#[derive(Debug, Clone)]
pub(crate) struct Parking {
    target: Vector6<f64>,
    reference: Vector6<f64>,
    hold: Vector6<f64>,
    started: f64,
}

impl Parking {
    /// A move from `sample` to `target` [m], about the hold command `hold` [V].
    pub(crate) fn new(sample: &SensorSample, target: Vector6<f64>, hold: Vector6<f64>) -> Self {
        Self {
            target,
            reference: sample.leg_length,
            hold,
            started: sample.time,
        }
    }

    /// The command for this period and whether the move is complete.
    pub(crate) fn command(
        &mut self,
        sample: &SensorSample,
        config: &SafetyConfig,
        period: f64,
    ) -> (ValveCommand, bool) {
        let step = config.park_speed * period;
        let mut rate = Vector6::zeros();
        for i in 0..6 {
            let delta = (self.target[i] - self.reference[i]).clamp(-step, step);
            self.reference[i] += delta;
            rate[i] = delta / period;
        }
        let volts = self.hold
            + (self.reference - sample.leg_length) * config.park_position_gain
            + (rate - sample.leg_rate) * config.park_velocity_gain;
        let arrived = (self.reference - self.target).amax() < 1e-12
            && (sample.leg_length - self.target).amax() < 2e-3
            && sample.leg_rate.amax() < 2e-3;
        let timed_out = sample.time - self.started > config.park_timeout;
        (ValveCommand { volts }, arrived || timed_out)
    }
}
