//! A recorded motion: poses sampled at a fixed step, made C⁴ by an
//! interpolating quintic B-spline so that the backstepping controller gets
//! four continuous derivatives.
//!
//! The spline `q(t) = Σ c_k B₅(t/h − k)` passes through every sample; its
//! coefficients solve the pentadiagonal system `(c_{k−2} + 26 c_{k−1} +
//! 66 c_k + 26 c_{k+1} + c_{k+2}) / 120 = p_k`, diagonally dominant
//! (66 > 54), so elimination needs no pivoting. Three copies of the first
//! and last sample pad each end: the motion leaves and returns to rest.

use crate::jet::Jet;

/// Padding samples at each end.
const PAD: usize = 3;

/// Poses `[x, y, z, roll, pitch, yaw]` ([m], [rad], offsets from neutral)
/// at times `start + k·step`, as spline coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseTable {
    start: f64,
    step: f64,
    coefficients: Vec<[f64; 6]>,
    samples: usize,
}

/// Why a table cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PoseTableError {
    /// Fewer than two samples.
    #[error("needs at least 2 samples, has {0}")]
    TooShort(usize),
    /// The step is not positive or not uniform.
    #[error("sample {index} at t = {time} s breaks the uniform step of {step} s")]
    Uneven {
        /// Sample index (0-based).
        index: usize,
        /// Its time [s].
        time: f64,
        /// The step from the first two samples [s].
        step: f64,
    },
}

/// The centred quintic B-spline `B₅(x)`, support `[−3, 3]`, as the sum of
/// truncated powers `(1/120) Σᵢ (−1)ⁱ C(6, i) (x + 3 − i)₊⁵`.
fn b5(x: Jet) -> Jet {
    const BINOMIAL: [f64; 7] = [1.0, 6.0, 15.0, 20.0, 15.0, 6.0, 1.0];
    let mut sum = Jet::constant(0.0);
    for (i, c) in BINOMIAL.iter().enumerate() {
        let a = x + Jet::constant(3.0 - i as f64);
        if a.value() > 0.0 {
            let a2 = a * a;
            let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
            sum = sum + a2 * a2 * a * (sign * c);
        }
    }
    sum * (1.0 / 120.0)
}

impl PoseTable {
    /// The spline through `samples` of `(time [s], pose offset)`, evenly spaced.
    ///
    /// # Errors
    /// [`PoseTableError`] for fewer than two samples or an uneven step (1 µs
    /// of slack).
    pub fn new(samples: &[(f64, [f64; 6])]) -> Result<Self, PoseTableError> {
        if samples.len() < 2 {
            return Err(PoseTableError::TooShort(samples.len()));
        }
        let start = samples[0].0;
        let step = samples[1].0 - samples[0].0;
        for (index, (time, _)) in samples.iter().enumerate() {
            if !(step > 0.0 && (time - (start + index as f64 * step)).abs() <= 1e-6) {
                return Err(PoseTableError::Uneven {
                    index,
                    time: *time,
                    step,
                });
            }
        }
        let mut p: Vec<[f64; 6]> = Vec::with_capacity(samples.len() + 2 * PAD);
        p.extend(std::iter::repeat_n(samples[0].1, PAD));
        p.extend(samples.iter().map(|s| s.1));
        p.extend(std::iter::repeat_n(samples[samples.len() - 1].1, PAD));
        Ok(Self {
            start: start - PAD as f64 * step,
            step,
            coefficients: solve_pentadiagonal(&p),
            samples: samples.len(),
        })
    }

    /// Time of the last sample [s].
    pub fn end(&self) -> f64 {
        self.start + (self.samples + PAD - 1) as f64 * self.step
    }

    /// The offset at `t` with four derivatives; held at the ends outside.
    pub fn offset(&self, t: Jet) -> [Jet; 6] {
        let u = (t - Jet::constant(self.start)) * (1.0 / self.step);
        let last = (self.coefficients.len() - 1) as f64;
        if u.value() <= 0.0 || u.value() >= last {
            let k = if u.value() <= 0.0 {
                0
            } else {
                self.coefficients.len() - 1
            };
            // Outside the padding the spline is flat: the end value, at rest.
            let held = self.value_at(Jet::constant(k as f64));
            return held.map(|v| Jet::constant(v.value()));
        }
        self.value_at(u)
    }

    fn value_at(&self, u: Jet) -> [Jet; 6] {
        let centre = u.value().floor() as i64;
        let mut out = [Jet::constant(0.0); 6];
        for k in (centre - 2)..=(centre + 3) {
            let Some(c) = usize::try_from(k)
                .ok()
                .and_then(|k| self.coefficients.get(k))
            else {
                continue;
            };
            let w = b5(u - Jet::constant(k as f64));
            for (o, ci) in out.iter_mut().zip(c) {
                *o = *o + w * *ci;
            }
        }
        out
    }
}

/// Solves `(c_{k−2} + 26 c_{k−1} + 66 c_k + 26 c_{k+1} + c_{k+2}) / 120 = p_k`
/// (terms beyond the ends dropped) by Gaussian elimination on the band.
fn solve_pentadiagonal(p: &[[f64; 6]]) -> Vec<[f64; 6]> {
    let n = p.len();
    // Rows of the band: [k−2, k−1, k, k+1, k+2].
    let mut band: Vec<[f64; 5]> = (0..n)
        .map(|_| {
            [
                1.0 / 120.0,
                26.0 / 120.0,
                66.0 / 120.0,
                26.0 / 120.0,
                1.0 / 120.0,
            ]
        })
        .collect();
    let mut rhs: Vec<[f64; 6]> = p.to_vec();
    for k in 0..n {
        let pivot = band[k][2];
        for j in 1..=2 {
            let row = k + j;
            if row >= n {
                break;
            }
            let factor = band[row][2 - j] / pivot;
            // Row `row`'s entries at columns k..k+2 sit at band offsets
            // 2 − j … 4 − j.
            for m in 0..=2 {
                let col = 2 - j + m;
                if col <= 4 && 2 + m <= 4 {
                    band[row][col] -= factor * band[k][2 + m];
                }
            }
            let (head, tail) = rhs.split_at_mut(row);
            for (t, h) in tail[0].iter_mut().zip(&head[k]) {
                *t -= factor * h;
            }
        }
    }
    let mut c = vec![[0.0; 6]; n];
    for k in (0..n).rev() {
        let mut v = rhs[k];
        for m in 1..=2 {
            if k + m < n {
                for (vi, ci) in v.iter_mut().zip(&c[k + m]) {
                    *vi -= band[k][2 + m] * ci;
                }
            }
        }
        c[k] = v.map(|x| x / band[k][2]);
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(f: impl Fn(f64) -> f64, step: f64, count: usize) -> PoseTable {
        let samples: Vec<(f64, [f64; 6])> = (0..count)
            .map(|k| {
                let t = k as f64 * step;
                (t, [f(t), 0.0, 0.0, 0.0, 0.0, 0.0])
            })
            .collect();
        PoseTable::new(&samples).unwrap()
    }

    #[test]
    fn passes_through_every_sample() {
        let f = |t: f64| 0.02 * (1.3 * t).sin() + 0.01 * t;
        let t = table(f, 0.01, 500);
        for k in [0, 1, 7, 250, 498, 499] {
            let time = k as f64 * 0.01;
            let v = t.offset(Jet::time(time))[0].value();
            assert!((v - f(time)).abs() < 1e-12, "{k}: {v} vs {}", f(time));
        }
    }

    #[test]
    fn derivatives_match_a_smooth_motion_and_are_continuous() {
        // Sampled at 100 Hz, a 1 Hz sine: the spline's error falls as h⁶
        // for the value, h^(6−k) for the k-th derivative; away from the
        // padded ends the fourth derivative (ω⁴ A = 1.56 m/s⁴) is within 1%.
        let (a, w) = (0.01, 2.0 * std::f64::consts::PI);
        let t = table(|t| a * (w * t).sin(), 0.01, 400);
        for time in [1.003, 2.0, 2.5071] {
            let j = t.offset(Jet::time(time))[0];
            let exact = [
                a * (w * time).sin(),
                a * w * (w * time).cos(),
                -a * w * w * (w * time).sin(),
                -a * w.powi(3) * (w * time).cos(),
                a * w.powi(4) * (w * time).sin(),
            ];
            for (k, e) in exact.iter().enumerate() {
                let scale = a * w.powi(k as i32);
                assert!(
                    (j.derivative(k) - e).abs() < 0.01 * scale,
                    "t {time}, derivative {k}: {} vs {e}",
                    j.derivative(k)
                );
            }
        }
        // Across a knot the fourth derivative does not jump.
        let knot = 2.0;
        let (left, right) = (
            t.offset(Jet::time(knot - 1e-9))[0].derivative(4),
            t.offset(Jet::time(knot + 1e-9))[0].derivative(4),
        );
        assert!((left - right).abs() < 1e-4 * a * w.powi(4));
    }

    #[test]
    fn uneven_steps_are_refused() {
        let samples = [(0.0, [0.0; 6]), (0.1, [0.0; 6]), (0.25, [0.0; 6])];
        assert_eq!(
            PoseTable::new(&samples).unwrap_err(),
            PoseTableError::Uneven {
                index: 2,
                time: 0.25,
                step: 0.1
            }
        );
    }
}
