//! The rig's leg sensors as the A/D card sees them: a position and a velocity
//! transducer per leg, each on the channel the rig description gives it
//! (range, resolution, calibration), with noise, delay and dropout. A
//! paper-model rig's deflection transducers are the same chain over `z1`
//! and `ż1` ([`SensorSettings::deflection_chain`]).

use std::collections::VecDeque;

use nalgebra::Vector6;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use stewart_rig::channels::AnalogChannel;
use stewart_rig::description::{DeflectionChannels, PressureChannels, RigDescription};

use crate::error::SimError;
use crate::mechanics::LegMotion;

/// Sensor settings: the rig's channels and what the simulation adds to them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorSettings {
    /// The leg length channels [m], legs 1…6.
    pub length: [AnalogChannel; 6],
    /// The leg rate channels [m/s], legs 1…6.
    pub rate: [AnalogChannel; 6],
    /// The pressure channels [Pa], where the rig has them (read on
    /// hydraulic plants only).
    pub pressure: Option<PressureChannels>,
    /// The deflection channels [m, m/s], where the rig has them (read on
    /// paper-model plants only).
    pub deflection: Option<DeflectionChannels>,
    /// Standard deviation of the voltage noise on each channel [V]. Default
    /// 0.005 (about one count on ±10 V).
    pub noise_volts: f64,
    /// Transport delay in samples. Default 0.
    pub delay_samples: usize,
    /// Probability that a sample is lost (the previous value is kept and the
    /// sample flagged). Default 0.
    pub dropout_probability: f64,
    /// Seed of the noise and dropout generator.
    pub seed: u64,
}

/// The default noise on every channel [V].
pub const DEFAULT_NOISE_VOLTS: f64 = 0.005;

impl SensorSettings {
    /// The channels of `rig`, with the documented defaults elsewhere.
    pub fn for_rig(rig: &RigDescription) -> Self {
        Self {
            length: rig.leg_length,
            rate: rig.leg_rate,
            pressure: rig.pressure,
            deflection: rig.deflection,
            noise_volts: DEFAULT_NOISE_VOLTS,
            delay_samples: 0,
            dropout_probability: 0.0,
            seed: 0,
        }
    }

    /// The settings of the deflection transducers' chain: their channels in
    /// place of the length and rate ones, the same noise, delay and dropout,
    /// a generator of their own (so adding them leaves the legs' readings as
    /// they were).
    pub fn deflection_chain(&self) -> Option<SensorSettings> {
        let d = self.deflection?;
        Some(SensorSettings {
            length: d.deflection,
            rate: d.rate,
            seed: self.seed ^ 0xdef1_ec70,
            ..*self
        })
    }

    /// Checks ranges.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] naming the field.
    pub fn validate(&self) -> Result<(), SimError> {
        let bad = |field, value, why| Err(SimError::BadParameter { field, value, why });
        if !(self.noise_volts.is_finite() && self.noise_volts >= 0.0) {
            return bad("noise_volts", self.noise_volts, "must be finite and ≥ 0");
        }
        if !(0.0..=1.0).contains(&self.dropout_probability) {
            return bad(
                "dropout_probability",
                self.dropout_probability,
                "must be in [0, 1]",
            );
        }
        Ok(())
    }
}

/// One sample of the leg sensors, in SI after the A/D.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegSample {
    /// Measured leg lengths [m].
    pub length: Vector6<f64>,
    /// Measured leg rates [m/s].
    pub rate: Vector6<f64>,
    /// Raw A/D counts of the length channels (0 … 2^bits − 1).
    pub length_counts: [u16; 6],
    /// True where this sample was lost and the previous one is repeated.
    pub dropped: [bool; 6],
}

/// A fault injected into one leg's length channel (legs 0-based here).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SensorFault {
    /// The channel repeats its last reading from now on.
    Freeze {
        /// Leg index 0…5.
        leg: usize,
    },
    /// The reading is offset by `offset` [m] from now on.
    Offset {
        /// Leg index 0…5.
        leg: usize,
        /// Offset [m].
        offset: f64,
    },
    /// The next `samples` samples of the channel are lost: the previous
    /// reading repeats and the sample is flagged dropped.
    Dropout {
        /// Leg index 0…5.
        leg: usize,
        /// Samples lost.
        samples: usize,
    },
}

/// The sensor chain: transducer → noise → delay → A/D → dropout.
#[derive(Debug, Clone)]
pub struct LegSensors {
    faults: Vec<SensorFault>,
    settings: SensorSettings,
    rng: ChaCha8Rng,
    pipeline: VecDeque<LegMotion>,
    last: Option<LegSample>,
}

impl LegSensors {
    /// The sensor chain.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] for a setting out of range.
    pub fn new(settings: SensorSettings) -> Result<Self, SimError> {
        settings.validate()?;
        Ok(Self {
            faults: Vec::new(),
            settings,
            rng: ChaCha8Rng::seed_from_u64(settings.seed),
            pipeline: VecDeque::new(),
            last: None,
        })
    }

    /// Injects a fault from the next sample on.
    pub fn inject(&mut self, fault: SensorFault) {
        self.faults.push(fault);
    }

    /// The settings.
    pub fn settings(&self) -> &SensorSettings {
        &self.settings
    }

    fn gaussian(&mut self) -> f64 {
        // Box–Muller: two uniforms give one standard normal.
        let u1: f64 = self.rng.random_range(f64::EPSILON..1.0);
        let u2: f64 = self.rng.random_range(0.0..1.0);
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }

    /// Samples the true leg motion `truth`; returns what the A/D reads.
    pub fn sample(&mut self, truth: &LegMotion) -> LegSample {
        self.pipeline.push_back(*truth);
        while self.pipeline.len() > self.settings.delay_samples + 1 {
            self.pipeline.pop_front();
        }
        let seen = *self.pipeline.front().expect("just pushed");
        let s = self.settings;
        let mut out = LegSample {
            length: Vector6::zeros(),
            rate: Vector6::zeros(),
            length_counts: [0; 6],
            dropped: [false; 6],
        };
        for i in 0..6 {
            let dropped = s.dropout_probability > 0.0
                && self.rng.random_range(0.0..1.0) < s.dropout_probability;
            if let (true, Some(last)) = (dropped, self.last) {
                out.length[i] = last.length[i];
                out.rate[i] = last.rate[i];
                out.length_counts[i] = last.length_counts[i];
                out.dropped[i] = true;
                continue;
            }
            let (length, rate) = (&s.length[i], &s.rate[i]);
            let volts = length.volts_of_si(seen.length[i]);
            let counts = length.volts_to_counts(volts + s.noise_volts * self.gaussian());
            out.length_counts[i] = counts;
            out.length[i] = length.si_of_counts(counts);
            let rate_volts = rate.volts_of_si(seen.rate[i]) + s.noise_volts * self.gaussian();
            out.rate[i] = rate.si_of_counts(rate.volts_to_counts(rate_volts));
        }
        for fault in &mut self.faults {
            let repeat = |out: &mut LegSample, leg: usize| {
                if let Some(last) = self.last {
                    out.length[leg] = last.length[leg];
                    out.rate[leg] = last.rate[leg];
                    out.length_counts[leg] = last.length_counts[leg];
                }
            };
            match fault {
                SensorFault::Freeze { leg } => repeat(&mut out, *leg),
                SensorFault::Offset { leg, offset } => out.length[*leg] += *offset,
                SensorFault::Dropout { leg, samples } => {
                    if *samples > 0 {
                        repeat(&mut out, *leg);
                        out.dropped[*leg] = true;
                        *samples -= 1;
                    }
                }
            }
        }
        self.last = Some(out);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reference rig's channels with the length channels over
    /// `[min, max]` [m] on ±10 V.
    fn over_stroke(min: f64, max: f64) -> SensorSettings {
        let mut s = SensorSettings::for_rig(&RigDescription::reference());
        for c in &mut s.length {
            c.offset = 0.5 * (min + max);
            c.si_per_volt = (max - min) / 20.0;
        }
        s
    }

    fn motion(length: f64, rate: f64) -> LegMotion {
        LegMotion {
            length: Vector6::repeat(length),
            rate: Vector6::repeat(rate),
        }
    }

    #[test]
    fn quantisation_error_is_at_most_half_a_count() {
        let settings = SensorSettings {
            noise_volts: 0.0,
            ..over_stroke(0.5, 0.75)
        };
        let mut s = LegSensors::new(settings).unwrap();
        let lsb = 0.25 / 4096.0;
        for k in 0..1000 {
            let l = 0.5 + 0.25 * k as f64 / 1000.0;
            let m = s.sample(&motion(l, 0.1));
            assert!(
                (m.length[0] - l).abs() <= 0.5 * lsb + 1e-15,
                "{l}: {}",
                m.length[0]
            );
        }
        assert_eq!(s.sample(&motion(0.4, 0.0)).length_counts[0], 0);
        assert_eq!(s.sample(&motion(0.8, 0.0)).length_counts[0], 4095);
    }

    #[test]
    fn injected_dropout_lasts_its_samples() {
        let settings = SensorSettings {
            noise_volts: 0.0,
            ..over_stroke(0.5, 0.75)
        };
        let mut s = LegSensors::new(settings).unwrap();
        s.sample(&motion(0.6, 0.0));
        s.inject(SensorFault::Dropout { leg: 2, samples: 3 });
        let flags: Vec<bool> = (0..5)
            .map(|k| s.sample(&motion(0.6 + 0.001 * k as f64, 0.0)).dropped[2])
            .collect();
        assert_eq!(flags, [true, true, true, false, false]);
    }

    #[test]
    fn delay_and_dropout_behave_as_set() {
        let settings = SensorSettings {
            noise_volts: 0.0,
            delay_samples: 3,
            ..over_stroke(0.5, 0.75)
        };
        let mut s = LegSensors::new(settings).unwrap();
        let readings: Vec<f64> = (0..8)
            .map(|k| s.sample(&motion(0.5 + 0.01 * k as f64, 0.0)).length[0])
            .collect();
        assert!((readings[7] - 0.54).abs() < 1e-4, "{readings:?}");
        let settings = SensorSettings {
            dropout_probability: 1.0,
            ..over_stroke(0.5, 0.75)
        };
        let mut s = LegSensors::new(settings).unwrap();
        let first = s.sample(&motion(0.6, 0.0));
        let second = s.sample(&motion(0.7, 0.0));
        assert!(second.dropped.iter().all(|d| *d));
        assert_eq!(first.length, second.length);
        assert!(
            LegSensors::new(SensorSettings {
                dropout_probability: 2.0,
                ..settings
            })
            .is_err()
        );
    }
}
