//! Pressure transducers on the A/D: one per chamber and one on the supply,
//! each on the channel (range, resolution, calibration) the rig description
//! gives it; the reference rig's read 0…16 MPa gauge as 0…10 V on ±10 V.

use nalgebra::Vector6;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use stewart_rig::channels::AnalogChannel;
use stewart_rig::description::PressureChannels;

use crate::actuator::hydraulic::HydraulicTruth;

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

/// The thirteen pressure channels: transducer → noise → A/D.
#[derive(Debug, Clone)]
pub struct PressureSensors {
    rng: ChaCha8Rng,
    noise_volts: f64,
    channels: PressureChannels,
}

impl PressureSensors {
    /// The `channels` with Gaussian noise of `noise_volts` [V] standard
    /// deviation.
    pub fn new(seed: u64, noise_volts: f64, channels: PressureChannels) -> Self {
        Self {
            rng: ChaCha8Rng::seed_from_u64(seed),
            noise_volts,
            channels,
        }
    }

    fn channel(&mut self, channel: &AnalogChannel, absolute: f64) -> f64 {
        let u1: f64 = self.rng.random_range(f64::EPSILON..1.0);
        let u2: f64 = self.rng.random_range(0.0..1.0);
        let noise = (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos();
        let volts = channel.volts_of_si(absolute) + self.noise_volts * noise;
        channel.si_of_counts(channel.volts_to_counts(volts))
    }

    /// What the A/D reads of `truth`.
    pub fn sample(&mut self, truth: &HydraulicTruth) -> PressureSample {
        let c = self.channels;
        PressureSample {
            chamber_a: Vector6::from_fn(|i, _| self.channel(&c.chamber_a[i], truth.pressure_a[i])),
            chamber_b: Vector6::from_fn(|i, _| self.channel(&c.chamber_b[i], truth.pressure_b[i])),
            supply: self.channel(&c.supply, truth.supply_pressure),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use stewart_rig::description::RigDescription;

    #[test]
    fn readings_are_within_one_count_without_noise() {
        let channels = RigDescription::reference().pressure.unwrap();
        let mut s = PressureSensors::new(1, 0.0, channels);
        let count = channels.supply.resolution();
        assert!((count - 2.0 * 16e6 / 4096.0).abs() < 1e-6);
        for p in [2e5, 1.3e6, 4.6e6] {
            let r = s.channel(&channels.supply, p);
            assert!((r - p).abs() <= count, "{p} → {r}");
        }
    }
}
