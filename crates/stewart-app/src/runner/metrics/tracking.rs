//! Figures from what the rig reports, which a run on the real cards has
//! too: the measured leg lengths against the reference over the window. An
//! observer of the step loop.

use stewart_rig::prelude::*;

use super::stats::Stats;

/// The measured tracking figures of a run so far.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackingMetrics {
    window_start: f64,
    /// Per leg, desired − measured length over the window [m].
    pub legs: [Stats; 6],
    /// Controlled periods seen.
    pub periods: usize,
}

impl TrackingMetrics {
    /// Figures over the window from `window_start` [s].
    pub fn new(window_start: f64) -> Self {
        Self {
            window_start,
            legs: [Stats::default(); 6],
            periods: 0,
        }
    }
}

impl Observer for TrackingMetrics {
    fn on_period(
        &mut self,
        sample: &SensorSample,
        reference: &Reference,
        _command: &ValveCommand,
        _controller: &dyn Controller,
    ) {
        self.periods += 1;
        if sample.time >= self.window_start {
            for (i, stats) in self.legs.iter_mut().enumerate() {
                stats.push(reference.leg[0][i] - sample.leg_length[i]);
            }
        }
    }
}
