//! Leg lengths from the length and rate transducers together: a
//! complementary filter.
//!
//! A 12-bit length channel resolves one count (55 µm on the reference rig's
//! stroke) and carries about a count of noise; the rate channel resolves
//! 0.24 mm/s. Fed to `s = ė + Λe`, the length's count-sized steps dominate:
//! `Λ·55 µm` is 1.7 mm/s at Λ = 30 /s. The filter integrates the measured
//! rate (trapezoidal rule) and pulls the integral toward the measured length
//! at the crossover `ω_c`:
//!
//! ```text
//! l̂⁻ = l̂ + h (q̇ₖ₋₁ + q̇ₖ)/2,    l̂ = l̂⁻ + min(ω_c h, 1) (qₖ − l̂⁻)
//! ```
//!
//! Below `ω_c` the estimate follows the length channel; above it, the rate
//! channel, whose noise integrates to little. A constant rate bias `b` leaves
//! a length bias of `b/ω_c`. Channels flagged as dropped skip the correction
//! (their sample is a repeat). `ω_c h ≥ 1` passes the lengths through.

use nalgebra::Vector6;

/// Complementary filter of six leg lengths (see [the module](self)).
#[derive(Debug, Clone, PartialEq)]
pub struct LengthFilter {
    crossover: f64,
    state: Option<State>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct State {
    time: f64,
    length: Vector6<f64>,
    rate: Vector6<f64>,
}

impl LengthFilter {
    /// A filter with crossover `crossover` [rad/s]; it starts at the first
    /// sample it is given.
    pub fn new(crossover: f64) -> Self {
        Self {
            crossover,
            state: None,
        }
    }

    /// Forgets the past: the next sample starts the filter again.
    pub fn reset(&mut self) {
        self.state = None;
    }

    /// The length estimate [m] at `time` [s] from measured lengths [m] and
    /// rates [m/s]; `dropped` marks channels whose sample is a repeat.
    pub fn update(
        &mut self,
        time: f64,
        length: &Vector6<f64>,
        rate: &Vector6<f64>,
        dropped: &[bool; 6],
    ) -> Vector6<f64> {
        let estimate = match self.state {
            Some(last) if time > last.time => {
                let h = time - last.time;
                let gain = (self.crossover * h).min(1.0);
                let predicted = last.length + (last.rate + rate) * (0.5 * h);
                Vector6::from_fn(|i, _| {
                    if dropped[i] {
                        predicted[i]
                    } else {
                        predicted[i] + gain * (length[i] - predicted[i])
                    }
                })
            }
            Some(last) => last.length,
            None => *length,
        };
        self.state = Some(State {
            time,
            length: estimate,
            rate: *rate,
        });
        estimate
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const H: f64 = 1e-3;

    #[test]
    fn a_ramp_with_its_exact_rate_is_followed_without_lag() {
        let mut f = LengthFilter::new(30.0);
        let rate = Vector6::repeat(0.05);
        for k in 0..2000 {
            let t = k as f64 * H;
            let out = f.update(t, &(Vector6::repeat(0.6) + rate * t), &rate, &[false; 6]);
            // The trapezoidal integral of a constant rate is exact: only
            // rounding remains.
            assert!((out - (Vector6::repeat(0.6) + rate * t)).amax() < 1e-12);
        }
    }

    #[test]
    fn a_length_offset_decays_at_the_crossover() {
        // Estimate starts 1 mm high; with exact zero rates the error
        // shrinks by (1 − ω_c h) a step: after 1/ω_c it is e^-1 of the start
        // within the discretisation (ω_c h = 0.03: (0.97)^33 = 0.366).
        let mut f = LengthFilter::new(30.0);
        f.update(0.0, &Vector6::repeat(0.601), &Vector6::zeros(), &[false; 6]);
        let mut out = Vector6::zeros();
        for k in 1..=33 {
            out = f.update(
                k as f64 * H,
                &Vector6::repeat(0.6),
                &Vector6::zeros(),
                &[false; 6],
            );
        }
        let left = (out[0] - 0.6) / 1e-3;
        assert!((left - 0.97f64.powi(33)).abs() < 1e-9, "{left}");
    }

    #[test]
    fn white_length_noise_is_attenuated_as_a_first_order_low_pass() {
        // Length noise of variance σ² through the recursion x ← (1−g)x + g n
        // has variance σ² g/(2−g): g = 0.03 gives 0.0152 σ² (std 0.123 σ).
        let mut f = LengthFilter::new(30.0);
        let sigma = 55e-6;
        // A deterministic, decorrelated ±σ sequence: a linear congruential
        // generator's sign bits.
        let mut state = 12345u64;
        let (mut sum2, mut n) = (0.0, 0);
        for k in 0..200_000 {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let noise = if state >> 63 == 1 { sigma } else { -sigma };
            let out = f.update(
                k as f64 * H,
                &Vector6::repeat(noise),
                &Vector6::zeros(),
                &[false; 6],
            );
            if k > 1000 {
                sum2 += out[0] * out[0];
                n += 1;
            }
        }
        let ratio = (sum2 / n as f64).sqrt() / sigma;
        let expected = (0.03f64 / 1.97).sqrt();
        assert!(
            (ratio / expected - 1.0).abs() < 0.05,
            "{ratio} vs {expected}"
        );
    }

    #[test]
    fn dropped_channels_coast_on_the_rate() {
        let mut f = LengthFilter::new(30.0);
        let rate = Vector6::repeat(0.1);
        f.update(0.0, &Vector6::repeat(0.6), &rate, &[false; 6]);
        let mut dropped = [false; 6];
        dropped[2] = true;
        // The repeated sample says 0.6 m; the leg has moved 0.1 mm.
        let out = f.update(H, &Vector6::repeat(0.6), &rate, &dropped);
        assert!((out[2] - 0.6001).abs() < 1e-12);
        assert!(out[0] < 0.6001 && out[0] > 0.6);
    }

    #[test]
    fn a_crossover_above_the_sample_rate_passes_lengths_through() {
        let mut f = LengthFilter::new(1e4);
        f.update(
            0.0,
            &Vector6::repeat(0.6),
            &Vector6::repeat(1.0),
            &[false; 6],
        );
        let out = f.update(H, &Vector6::repeat(0.7), &Vector6::repeat(1.0), &[false; 6]);
        assert_eq!(out, Vector6::repeat(0.7));
    }
}
