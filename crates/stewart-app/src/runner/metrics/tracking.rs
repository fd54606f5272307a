//! Figures from what the rig reports, which a run on the real cards has
//! too: the measured leg lengths against the reference over the window, and
//! how much the command moves from one period to the next. An observer of
//! the step loop.

use nalgebra::Vector6;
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
    /// Σ over periods and legs of the command's change from the period
    /// before, squared [V²].
    command_step_squares: f64,
    /// Changes summed (legs × periods after the first).
    command_steps: usize,
    last_command: Option<Vector6<f64>>,
}

impl TrackingMetrics {
    /// Figures over the window from `window_start` [s].
    pub fn new(window_start: f64) -> Self {
        Self {
            window_start,
            legs: [Stats::default(); 6],
            periods: 0,
            command_step_squares: 0.0,
            command_steps: 0,
            last_command: None,
        }
    }

    /// RMS change of the controller's command from one controlled period
    /// to the next, over the six legs [V]; `None` before two periods.
    pub fn rms_command_step(&self) -> Option<f64> {
        (self.command_steps > 0)
            .then(|| (self.command_step_squares / self.command_steps as f64).sqrt())
    }
}

impl Observer for TrackingMetrics {
    fn on_period(
        &mut self,
        sample: &SensorSample,
        reference: &Reference,
        command: &ValveCommand,
        _controller: &dyn Controller,
    ) {
        self.periods += 1;
        // What the controller asked for: the chatter is its own, whatever
        // the supervisor then let through.
        if let Some(last) = self.last_command {
            self.command_step_squares += (command.volts - last).norm_squared();
            self.command_steps += 6;
        }
        self.last_command = Some(command.volts);
        if sample.time >= self.window_start {
            for (i, stats) in self.legs.iter_mut().enumerate() {
                stats.push(reference.leg[0][i] - sample.leg_length[i]);
            }
        }
    }
}
