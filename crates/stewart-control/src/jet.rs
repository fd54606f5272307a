//! Truncated Taylor series of order 4 ("jets"): exact derivatives up to the
//! fourth of smooth functions of time, which the backstepping reference needs
//! (`q_d … q⁗_d`). num-dual's duals stop at third order for nalgebra types,
//! so the few operations a reference needs are written out here.

use std::ops::{Add, Mul, Neg, Sub};

/// Highest derivative carried.
pub const ORDER: usize = 4;

/// A function of time near `t₀` as Taylor coefficients `a_k = f⁽ᵏ⁾(t₀)/k!`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jet {
    a: [f64; ORDER + 1],
}

const FACTORIAL: [f64; ORDER + 1] = [1.0, 1.0, 2.0, 6.0, 24.0];

impl Jet {
    /// A constant.
    pub fn constant(value: f64) -> Self {
        let mut a = [0.0; ORDER + 1];
        a[0] = value;
        Self { a }
    }

    /// Time itself at `t₀`.
    pub fn time(t0: f64) -> Self {
        let mut a = [0.0; ORDER + 1];
        a[0] = t0;
        a[1] = 1.0;
        Self { a }
    }

    /// The value `f(t₀)`.
    pub fn value(&self) -> f64 {
        self.a[0]
    }

    /// The `k`-th derivative `f⁽ᵏ⁾(t₀)`, `k ≤ 4`.
    pub fn derivative(&self, k: usize) -> f64 {
        self.a[k] * FACTORIAL[k]
    }

    /// `sin` and `cos` together (their recurrences need each other).
    pub fn sin_cos(self) -> (Self, Self) {
        let mut s = [0.0; ORDER + 1];
        let mut c = [0.0; ORDER + 1];
        s[0] = self.a[0].sin();
        c[0] = self.a[0].cos();
        for k in 1..=ORDER {
            let (mut sk, mut ck) = (0.0, 0.0);
            for j in 1..=k {
                let w = j as f64 * self.a[j];
                sk += w * c[k - j];
                ck -= w * s[k - j];
            }
            s[k] = sk / k as f64;
            c[k] = ck / k as f64;
        }
        (Self { a: s }, Self { a: c })
    }

    /// `√f`, for `f(t₀) > 0`.
    pub fn sqrt(self) -> Self {
        let mut g = [0.0; ORDER + 1];
        g[0] = self.a[0].sqrt();
        for k in 1..=ORDER {
            let cross: f64 = (1..k).map(|j| g[j] * g[k - j]).sum();
            g[k] = (self.a[k] - cross) / (2.0 * g[0]);
        }
        Self { a: g }
    }
}

impl Add for Jet {
    type Output = Jet;
    fn add(self, o: Jet) -> Jet {
        Jet {
            a: std::array::from_fn(|k| self.a[k] + o.a[k]),
        }
    }
}

impl Sub for Jet {
    type Output = Jet;
    fn sub(self, o: Jet) -> Jet {
        Jet {
            a: std::array::from_fn(|k| self.a[k] - o.a[k]),
        }
    }
}

impl Neg for Jet {
    type Output = Jet;
    fn neg(self) -> Jet {
        Jet {
            a: self.a.map(|v| -v),
        }
    }
}

impl Mul for Jet {
    type Output = Jet;
    fn mul(self, o: Jet) -> Jet {
        Jet {
            a: std::array::from_fn(|k| (0..=k).map(|j| self.a[j] * o.a[k - j]).sum()),
        }
    }
}

impl Mul<f64> for Jet {
    type Output = Jet;
    fn mul(self, c: f64) -> Jet {
        Jet {
            a: self.a.map(|v| v * c),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_of_known_functions() {
        let t0 = 0.7;
        let t = Jet::time(t0);
        let (s, c) = (t * 3.0).sin_cos();
        // d⁴/dt⁴ sin(3t) = 81 sin(3t); d³ cos(3t) = 27 sin(3t).
        assert!((s.derivative(4) - 81.0 * (3.0 * t0).sin()).abs() < 1e-12);
        assert!((c.derivative(3) - 27.0 * (3.0 * t0).sin()).abs() < 1e-12);
        let r = (t * t + Jet::constant(1.0)).sqrt();
        // d²/dt² √(t²+1) = (t²+1)^(-3/2).
        assert!((r.derivative(2) - (t0 * t0 + 1.0f64).powf(-1.5)).abs() < 1e-12);
        let p = t * t * t * t;
        assert!((p.derivative(4) - 24.0).abs() < 1e-12);
        assert!((p.derivative(1) - 4.0 * t0.powi(3)).abs() < 1e-12);
    }
}
