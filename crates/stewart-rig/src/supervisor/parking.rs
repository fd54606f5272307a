//! What the supervisor drives after a fault, by what the fault left usable:
//! - a parking move: every leg ramps to its parking length at the parking
//!   speed, tracked by a PD law about the hold command;
//! - a brake, when a leg's own sensor is bad: the faulted legs hold the last
//!   good command, the others hold still where they are, for the hold time;
//! - a settle, after the supply is dumped for a leg its valve no longer
//!   drives: every valve centred, the other legs hold their oil while the
//!   free leg lets the platform settle through its end cushion.

use nalgebra::Vector6;

use super::config::SafetyConfig;
use crate::sample::{SensorSample, ValveCommand};

/// Which of the three moves.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Move {
    Park,
    Brake { faulted: [bool; 6] },
    Settle,
}

/// One period of the move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Step {
    /// The command for this period.
    pub command: ValveCommand,
    /// Whether the move is over.
    pub done: bool,
    /// A leg (0-based) farther from the parking move than its following
    /// limit, and by how much [m]: its valve does not drive it.
    pub undriven: Option<(usize, f64)>,
}

/// State of one parking move, brake or settle.
#[derive(Debug, Clone)]
pub(crate) struct Parking {
    kind: Move,
    target: Vector6<f64>,
    reference: Vector6<f64>,
    hold: Vector6<f64>,
    started: f64,
    /// Since when every leg has stood still (settle) [s].
    still_since: Option<f64>,
}

impl Parking {
    /// A move from `sample` to `target` [m], about the hold command `hold` [V].
    pub(crate) fn new(sample: &SensorSample, target: Vector6<f64>, hold: Vector6<f64>) -> Self {
        Self {
            kind: Move::Park,
            target,
            reference: sample.leg_length,
            hold,
            started: sample.time,
            still_since: None,
        }
    }

    /// A brake from `sample`: the `faulted` legs on `hold` [V], the others
    /// held where they are.
    pub(crate) fn brake(sample: &SensorSample, faulted: [bool; 6], hold: Vector6<f64>) -> Self {
        Self {
            kind: Move::Brake { faulted },
            ..Self::new(sample, sample.leg_length, hold)
        }
    }

    /// Turns the move into a settle from `sample` on (after a supply dump).
    pub(crate) fn settle(&mut self, sample: &SensorSample) {
        self.kind = Move::Settle;
        self.started = sample.time;
    }

    /// The command for this period, whether the move is over, and a leg
    /// that does not follow it.
    pub(crate) fn command(
        &mut self,
        sample: &SensorSample,
        config: &SafetyConfig,
        period: f64,
    ) -> Step {
        let elapsed = sample.time - self.started;
        match self.kind {
            Move::Park => {
                let step = config.park_speed * period;
                let mut rate = Vector6::zeros();
                for i in 0..6 {
                    let delta = (self.target[i] - self.reference[i]).clamp(-step, step);
                    self.reference[i] += delta;
                    rate[i] = delta / period;
                }
                let volts = self.pd(sample, &rate, config);
                let error = self.reference - sample.leg_length;
                let worst = error.iamax();
                let undriven = (error[worst].abs() > config.park_following_error)
                    .then_some((worst, error[worst]));
                let arrived = (self.reference - self.target).amax() < 1e-12
                    && (sample.leg_length - self.target).amax() < 2e-3
                    && sample.leg_rate.amax() < 2e-3;
                Step {
                    command: ValveCommand { volts },
                    done: arrived || elapsed > config.park_timeout,
                    undriven,
                }
            }
            Move::Brake { faulted } => {
                let braked = self.pd(sample, &Vector6::zeros(), config);
                let volts =
                    Vector6::from_fn(|i, _| if faulted[i] { self.hold[i] } else { braked[i] });
                Step {
                    command: ValveCommand { volts },
                    done: elapsed >= config.hold_time,
                    undriven: None,
                }
            }
            Move::Settle => {
                // Every valve centred: with the supply dumped only the
                // undriven leg moves, as its jammed spool lets the load's oil
                // out, onto its end cushion; the others hold their oil.
                let volts = Vector6::zeros();
                let still = sample.leg_rate.amax() < 1e-3;
                let since = if still {
                    *self.still_since.get_or_insert(sample.time)
                } else {
                    self.still_since = None;
                    sample.time
                };
                Step {
                    command: ValveCommand { volts },
                    done: sample.time - since >= config.hold_time || elapsed > config.park_timeout,
                    undriven: None,
                }
            }
        }
    }

    /// The PD law about the hold command towards the reference, at `rate`.
    fn pd(
        &self,
        sample: &SensorSample,
        rate: &Vector6<f64>,
        config: &SafetyConfig,
    ) -> Vector6<f64> {
        self.hold
            + (self.reference - sample.leg_length) * config.park_position_gain
            + (rate - sample.leg_rate) * config.park_velocity_gain
    }
}
