//! Pressure transducers on the A/D: one per chamber and one on the supply,
//! 0…16 MPa gauge as 0…10 V on the card's 12-bit ±10 V range.

use nalgebra::Vector6;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::actuator::hydraulic::HydraulicTruth;
use crate::actuator::hydraulic::oil::ATMOSPHERIC_PRESSURE;
use crate::sensors::{FULL_SCALE_VOLTS, counts_to_volts, volts_to_counts};

/// Gauge pressure at 10 V [Pa].
pub const PRESSURE_FULL_SCALE: f64 = 16e6;

/// One reading of the pressure transducers, absolute [Pa] after the A/D.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressureSample {
    /// Chamber A (cap side) pressures [Pa].
    pub chamber_a: Vector6<f64>,
    /// Chamber B (rod side) pressures [Pa].
    pub chamber_b: Vector6<f64>,
    /// Supply pressure [Pa].
    pub supply: f64,
}

/// The thirteen pressure channels: transducer → noise → 12-bit A/D.
#[derive(Debug, Clone)]
pub struct PressureSensors {
    rng: ChaCha8Rng,
    noise_volts: f64,
}

impl PressureSensors {
    /// Channels with Gaussian noise of `noise_volts` [V] standard deviation.
    pub fn new(seed: u64, noise_volts: f64) -> Self {
        Self {
            rng: ChaCha8Rng::seed_from_u64(seed),
            noise_volts,
        }
    }

    fn channel(&mut self, absolute: f64) -> f64 {
        let u1: f64 = self.rng.random_range(f64::EPSILON..1.0);
        let u2: f64 = self.rng.random_range(0.0..1.0);
        let noise = (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos();
        let volts = (absolute - ATMOSPHERIC_PRESSURE) / PRESSURE_FULL_SCALE * FULL_SCALE_VOLTS
            + self.noise_volts * noise;
        counts_to_volts(volts_to_counts(volts)) / FULL_SCALE_VOLTS * PRESSURE_FULL_SCALE
            + ATMOSPHERIC_PRESSURE
    }

    /// What the A/D reads of `truth`.
    pub fn sample(&mut self, truth: &HydraulicTruth) -> PressureSample {
        PressureSample {
            chamber_a: truth.pressure_a.map(|p| self.channel(p)),
            chamber_b: truth.pressure_b.map(|p| self.channel(p)),
            supply: self.channel(truth.supply_pressure),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn readings_are_within_one_count_without_noise() {
        let mut s = PressureSensors::new(1, 0.0);
        let count = 2.0 * PRESSURE_FULL_SCALE / 4096.0;
        for p in [2e5, 1.3e6, 4.6e6] {
            let r = s.channel(p);
            assert!((r - p).abs() <= count, "{p} → {r}");
        }
    }
}
