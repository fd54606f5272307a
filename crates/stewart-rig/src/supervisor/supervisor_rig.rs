//! The supervisor itself: checks, limits, the latched fault, parking.

use std::collections::VecDeque;

use nalgebra::Vector6;

use super::config::SafetyConfig;
use super::event::{FaultReason, SafetyEvent};
use super::parking::Parking;
use crate::rig::{Lifecycle, Rig, RigError, RigInfo, Tick};
use crate::sample::{SensorSample, ValveCommand};

/// How often the supervisor changed the controller's commands, over the
/// controlled periods (parking's commands are its own and not counted).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CommandLimits {
    /// Controlled periods written.
    pub periods: usize,
    /// Periods with a command clipped to the D/A's range on some leg.
    pub saturated: usize,
    /// Periods with a command held back by the slew limit on some leg.
    pub slew_limited: usize,
    /// Periods with either.
    pub limited: usize,
}

/// A [`Rig`] wrapping `R` with the safety checks of [the module](super).
pub struct Supervisor<R: Rig> {
    inner: R,
    config: SafetyConfig,
    info: RigInfo,
    events: Vec<SafetyEvent>,
    fault: Option<SafetyEvent>,
    last_sample: Option<SensorSample>,
    unchanged: [usize; 6],
    dropped_run: [usize; 6],
    /// Per leg, the last (length, rate) readings [m, m/s] of the
    /// consistency window, dropped samples excluded.
    window: [VecDeque<(f64, f64)>; 6],
    /// Per leg, whether it has come within the following limit yet.
    following: [bool; 6],
    /// Whether this parking move has found a leg not driven.
    undriven_found: bool,
    last_command: Vector6<f64>,
    hold: Vector6<f64>,
    parking: Option<Parking>,
    limits: CommandLimits,
}

impl<R: Rig> Supervisor<R> {
    /// Wraps `inner`.
    pub fn new(inner: R, config: SafetyConfig) -> Self {
        let info = inner.info();
        Self {
            inner,
            config,
            info,
            events: Vec::new(),
            fault: None,
            last_sample: None,
            unchanged: [0; 6],
            dropped_run: [0; 6],
            window: Default::default(),
            following: [false; 6],
            undriven_found: false,
            last_command: Vector6::zeros(),
            hold: Vector6::zeros(),
            parking: None,
            limits: CommandLimits::default(),
        }
    }

    /// The wrapped rig.
    pub fn inner(&self) -> &R {
        &self.inner
    }

    /// The wrapped rig, mutably (for simulated rigs' fault injection).
    pub fn inner_mut(&mut self) -> &mut R {
        &mut self.inner
    }

    /// Every event so far, oldest first.
    pub fn events(&self) -> &[SafetyEvent] {
        &self.events
    }

    /// The latched fault, if any.
    pub fn fault(&self) -> Option<&SafetyEvent> {
        self.fault.as_ref()
    }

    /// The command the valves hold now, after saturation and slew limits
    /// [V].
    pub fn applied_command(&self) -> ValveCommand {
        ValveCommand {
            volts: self.last_command,
        }
    }

    /// How often the commands were saturated or slew-limited, over the
    /// controlled periods (parking excluded).
    pub fn command_limits(&self) -> CommandLimits {
        self.limits
    }

    /// Records an event; the first one latches as the fault.
    pub fn raise(&mut self, time: f64, leg: Option<usize>, reason: FaultReason) {
        let event = SafetyEvent { time, leg, reason };
        if self.fault.is_none() {
            self.fault = Some(event.clone());
        }
        self.events.push(event);
    }

    fn check_sample(&mut self, s: &SensorSample) {
        let c = self.config;
        let previous = self.last_sample;
        for i in 0..6 {
            let leg = Some(i + 1);
            let (lo, hi) = (self.info.length_min[i], self.info.length_max[i]);
            let q = s.leg_length[i];
            let rate = s.leg_rate[i];
            self.dropped_run[i] = if s.dropped[i] {
                self.dropped_run[i] + 1
            } else {
                0
            };
            if self.dropped_run[i] > c.max_dropped {
                self.raise(
                    s.time,
                    leg,
                    FaultReason::SensorDropout {
                        samples: self.dropped_run[i],
                    },
                );
            }
            if !q.is_finite() || q < lo - c.range_tolerance || q > hi + c.range_tolerance {
                self.raise(s.time, leg, FaultReason::SensorOutOfRange { length: q });
                continue;
            }
            if let Some(p) = previous {
                let jump = (q - p.leg_length[i]).abs();
                if jump > c.max_leg_speed * self.info.period + c.jump_tolerance {
                    self.raise(s.time, leg, FaultReason::SensorJump { jump });
                }
                let same = q == p.leg_length[i] && !s.dropped[i];
                self.unchanged[i] = if same && rate.abs() > c.stuck_rate {
                    self.unchanged[i] + 1
                } else {
                    0
                };
                if self.unchanged[i] >= c.stuck_samples {
                    self.raise(
                        s.time,
                        leg,
                        FaultReason::SensorStuck {
                            samples: self.unchanged[i],
                        },
                    );
                }
            }
            self.check_consistency(s, i);
            if rate.abs() > c.max_leg_speed {
                self.raise(s.time, leg, FaultReason::LegSpeed { speed: rate.abs() });
            }
            // Where would the leg stop if braked now?
            let stopping = q + rate * rate.abs() / (2.0 * c.braking_deceleration);
            if self.parking.is_none()
                && (stopping > hi - c.soft_margin || stopping < lo + c.soft_margin)
            {
                self.raise(
                    s.time,
                    leg,
                    FaultReason::StrokeSoftLimit {
                        stopping_length: stopping,
                    },
                );
            }
        }
    }

    /// Leg `i`'s length change over the window against its rate reading's
    /// integral (trapezoidal, exact for a rate linear in time).
    fn check_consistency(&mut self, s: &SensorSample, i: usize) {
        let c = self.config;
        let window = &mut self.window[i];
        if s.dropped[i] {
            window.clear();
            return;
        }
        window.push_back((s.leg_length[i], s.leg_rate[i]));
        if window.len() > c.consistency_samples + 1 {
            window.pop_front();
        }
        if window.len() <= c.consistency_samples {
            return;
        }
        let moved = window[window.len() - 1].0 - window[0].0;
        let integrated: f64 = (1..window.len())
            .map(|k| 0.5 * (window[k].1 + window[k - 1].1) * self.info.period)
            .sum();
        if (moved - integrated).abs() > c.consistency_tolerance {
            window.clear();
            self.raise(
                s.time,
                Some(i + 1),
                FaultReason::SensorRateMismatch { moved, integrated },
            );
        }
    }

    /// Checks the last sample against the lengths the controller is
    /// commanded to follow now, `desired` [m]: the following error, on each
    /// leg from the first sample within the limit on. The step loop calls
    /// it every controlled period, after [`Rig::read`].
    pub fn follow(&mut self, desired: &Vector6<f64>) {
        let Some(s) = self.last_sample else { return };
        for i in 0..6 {
            let error = desired[i] - s.leg_length[i];
            // Armed once the leg has come within the limit: a run that starts
            // away from its reference closes that gap first.
            self.following[i] |= error.abs() <= self.config.following_error;
            if self.following[i] && !s.dropped[i] && error.abs() > self.config.following_error {
                self.raise(s.time, Some(i + 1), FaultReason::FollowingError { error });
            }
        }
    }

    /// Legs (0-based) whose own sensor raised an event.
    fn faulted_sensors(&self) -> [bool; 6] {
        let mut faulted = [false; 6];
        for e in self.events.iter().filter(|e| e.reason.is_sensor_fault()) {
            match e.leg {
                Some(leg) => faulted[leg - 1] = true,
                None => faulted = [true; 6],
            }
        }
        faulted
    }

    /// The command of the parking move (or of the brake, or of the settle
    /// after a dump) for `sample`, and whether it is over. Call after
    /// [`Rig::park`].
    pub fn parking_command(&mut self, sample: &SensorSample) -> (ValveCommand, bool) {
        let sensor_fault = self
            .fault
            .as_ref()
            .is_some_and(|f| f.reason.is_sensor_fault());
        let info = self.info;
        let margin = self.config.park_margin;
        let hold = self.hold;
        let faulted = self.faulted_sensors();
        let parking = self.parking.get_or_insert_with(|| {
            if sensor_fault {
                // Its own sensor is bad: that leg on the last good command,
                // the others held still, then stop.
                Parking::brake(sample, faulted, hold)
            } else {
                Parking::new(
                    sample,
                    Vector6::from_fn(|i, _| info.length_min[i] + margin),
                    hold,
                )
            }
        });
        let step = parking.command(sample, &self.config, info.period);
        // A leg that tripped the following limit running away from its
        // command faster than the parking speed is not driven either: no
        // need to wait for it to leave the parking move.
        let runaway = match self.fault.as_ref().map(|f| (f.leg, &f.reason)) {
            Some((Some(leg), &FaultReason::FollowingError { error })) if !self.undriven_found => {
                let rate = sample.leg_rate[leg - 1];
                (error * rate < 0.0 && rate.abs() > self.config.park_speed)
                    .then_some((leg - 1, error))
            }
            _ => None,
        };
        let Some((leg, error)) = step.undriven.or(runaway) else {
            return (step.command, step.done);
        };
        self.undriven_found = true;
        self.raise(
            sample.time,
            Some(leg + 1),
            FaultReason::LegNotDriven { error },
        );
        if info.supply_dump && self.inner.dump_supply().is_ok() {
            self.raise(sample.time, None, FaultReason::SupplyDumped);
            let parking = self.parking.as_mut().expect("set above");
            parking.settle(sample);
            let step = parking.command(sample, &self.config, info.period);
            (step.command, step.done)
        } else {
            // Nothing else can hold it: valves to zero (centred) now.
            (ValveCommand::zero(), true)
        }
    }
}

impl<R: Rig> Rig for Supervisor<R> {
    fn info(&self) -> RigInfo {
        self.info
    }

    fn state(&self) -> Lifecycle {
        self.inner.state()
    }

    fn configure(&mut self) -> Result<(), RigError> {
        self.inner.configure()
    }

    fn activate(&mut self) -> Result<(), RigError> {
        self.inner.activate()
    }

    fn read(&mut self) -> Result<SensorSample, RigError> {
        let sample = self.inner.read()?;
        self.check_sample(&sample);
        self.last_sample = Some(sample);
        Ok(sample)
    }

    fn write(&mut self, command: &ValveCommand) -> Result<(), RigError> {
        let time = self.last_sample.map_or(0.0, |s| s.time);
        let mut volts = command.volts;
        if let Some(i) = volts.iter().position(|v| !v.is_finite()) {
            self.raise(time, Some(i + 1), FaultReason::CommandNotFinite);
            volts = self.hold;
        }
        let max = self.info.max_volts;
        let step = self.config.slew_volts_per_second * self.info.period;
        let (mut saturated, mut slew_limited) = (false, false);
        for i in 0..6 {
            let clipped = volts[i].clamp(-max, max);
            let limited = clipped.clamp(self.last_command[i] - step, self.last_command[i] + step);
            saturated |= clipped != volts[i];
            slew_limited |= limited != clipped;
            volts[i] = limited;
        }
        // The limits are figures of the controlled run; the parking move's
        // commands are the supervisor's own.
        if self.inner.state() == Lifecycle::Active {
            let l = &mut self.limits;
            l.periods += 1;
            l.saturated += usize::from(saturated);
            l.slew_limited += usize::from(slew_limited);
            l.limited += usize::from(saturated || slew_limited);
        }
        if self.fault.is_none() {
            // The hold command follows the commands of a healthy run slowly
            // (time constant 50 ms), so a stop holds what held the rig.
            let alpha = (self.info.period / 0.05).min(1.0);
            self.hold += (volts - self.hold) * alpha;
        }
        self.last_command = volts;
        self.inner.write(&ValveCommand { volts })
    }

    fn wait(&mut self) -> Result<Tick, RigError> {
        self.inner.wait()
    }

    fn park(&mut self) -> Result<(), RigError> {
        self.inner.park()
    }

    fn deactivate(&mut self) -> Result<(), RigError> {
        self.last_command = Vector6::zeros();
        self.inner.deactivate()
    }

    fn shutdown(&mut self) -> Result<(), RigError> {
        self.inner.shutdown()
    }

    fn dump_supply(&mut self) -> Result<(), RigError> {
        self.inner.dump_supply()
    }
}

impl<R: Rig> Drop for Supervisor<R> {
    fn drop(&mut self) {
        if matches!(self.inner.state(), Lifecycle::Active | Lifecycle::Parking) {
            // Valves to zero whatever brought us here; nothing to report to.
            let _ = self.inner.deactivate();
        }
    }
}
