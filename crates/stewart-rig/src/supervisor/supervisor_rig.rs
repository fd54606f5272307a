//! The supervisor itself: checks, limits, the latched fault, parking.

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
    last_command: Vector6<f64>,
    hold: Vector6<f64>,
    parking: Option<Parking>,
    stop_since: Option<f64>,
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
            last_command: Vector6::zeros(),
            hold: Vector6::zeros(),
            parking: None,
            stop_since: None,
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

    /// The command of the parking move (or of the stop's hold) for `sample`,
    /// and whether it is over. Call after [`Rig::park`].
    pub fn parking_command(&mut self, sample: &SensorSample) -> (ValveCommand, bool) {
        let sensor_fault = self
            .fault
            .as_ref()
            .is_some_and(|f| f.reason.is_sensor_fault());
        if sensor_fault {
            // Its own sensor is bad: hold the last good command, then stop.
            let since = *self.stop_since.get_or_insert(sample.time);
            return (
                ValveCommand { volts: self.hold },
                sample.time - since >= self.config.hold_time,
            );
        }
        let info = self.info;
        let margin = self.config.park_margin;
        let hold = self.hold;
        let parking = self.parking.get_or_insert_with(|| {
            Parking::new(
                sample,
                Vector6::from_fn(|i, _| info.length_min[i] + margin),
                hold,
            )
        });
        parking.command(sample, &self.config, info.period)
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
}

impl<R: Rig> Drop for Supervisor<R> {
    fn drop(&mut self) {
        if matches!(self.inner.state(), Lifecycle::Active | Lifecycle::Parking) {
            // Valves to zero whatever brought us here; nothing to report to.
            let _ = self.inner.deactivate();
        }
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::Vector6;

    use super::*;
    use crate::dummy::DummyRig;

    fn dummy() -> Supervisor<DummyRig> {
        let mut s = Supervisor::new(DummyRig::example(), SafetyConfig::default());
        s.configure().unwrap();
        s.activate().unwrap();
        s
    }

    #[test]
    fn the_supervisor_follows_the_lifecycle_of_its_rig() {
        crate::lifecycle::check_conformance(|| {
            Supervisor::new(DummyRig::example(), SafetyConfig::default())
        });
    }

    #[test]
    fn commands_are_saturated_and_slew_limited() {
        let mut s = dummy();
        for _ in 0..20 {
            s.write(&ValveCommand {
                volts: Vector6::repeat(25.0),
            })
            .unwrap();
        }
        let written: Vec<f64> = s.inner().written.iter().map(|c| c.volts[0]).collect();
        // 2000 V/s at 1 ms: 2 V per period, then the ±10 V full scale.
        assert_eq!(&written[..6], &[2.0, 4.0, 6.0, 8.0, 10.0, 10.0]);
        // Every command was clipped to ±10 V; the first four also slewed.
        let limits = s.command_limits();
        assert_eq!(
            (
                limits.periods,
                limits.saturated,
                limits.slew_limited,
                limits.limited
            ),
            (20, 20, 4, 20)
        );
        // Within the range, a step larger than the slew limit counts as slew only.
        s.write(&ValveCommand {
            volts: Vector6::repeat(5.0),
        })
        .unwrap();
        let limits = s.command_limits();
        assert_eq!(
            (limits.saturated, limits.slew_limited, limits.limited),
            (20, 5, 21)
        );
        assert!(s.fault().is_none(), "saturation alone is no fault");
        // Parking's commands are not the controller's: not counted.
        s.park().unwrap();
        s.write(&ValveCommand {
            volts: Vector6::repeat(-25.0),
        })
        .unwrap();
        assert_eq!(s.inner().written.last().unwrap().volts[0], 6.0);
        assert_eq!(s.command_limits().periods, 21);
    }

    #[test]
    fn sample_checks_name_leg_and_reason() {
        let mut s = dummy();
        s.read().unwrap();
        s.inner_mut().sample.leg_length[2] = 0.80;
        s.read().unwrap();
        let f = s.fault().unwrap();
        assert_eq!(f.leg, Some(3));
        assert!(
            matches!(f.reason, FaultReason::SensorOutOfRange { length } if length == 0.80),
            "{f}"
        );

        let mut s = dummy();
        s.inner_mut().sample.leg_rate[4] = 0.5;
        s.read().unwrap();
        assert!(
            s.events()
                .iter()
                .any(|e| e.leg == Some(5) && matches!(e.reason, FaultReason::LegSpeed { .. }))
        );
        // 0.5 m/s towards the long end from 125 mm away: braking at 5 m/s²
        // takes 25 mm, well short of the soft limit 10 mm before the end.
        assert!(
            !s.events()
                .iter()
                .any(|e| matches!(e.reason, FaultReason::StrokeSoftLimit { .. }))
        );

        let mut s = dummy();
        s.inner_mut().sample.leg_length[0] = 0.735;
        s.inner_mut().sample.leg_rate[0] = 0.25;
        s.read().unwrap();
        // Stops at 0.735 + 0.25²/10 = 0.74125, past the soft limit 0.75 − 0.01.
        let f = s.fault().unwrap();
        assert!(
            matches!(f.reason, FaultReason::StrokeSoftLimit { stopping_length } if (stopping_length - 0.74125).abs() < 1e-12),
            "{f}"
        );
    }

    #[test]
    fn dropouts_are_tolerated_up_to_the_limit() {
        let mut s = dummy();
        s.inner_mut().sample.dropped[1] = true;
        for _ in 0..SafetyConfig::default().max_dropped {
            s.read().unwrap();
        }
        assert!(s.fault().is_none());
        s.read().unwrap();
        assert!(matches!(
            s.fault().unwrap().reason,
            FaultReason::SensorDropout { samples: 11 }
        ));
    }
}
