//! The two-stage servo valve: the spool as a second-order system driven by
//! the valve current, and the four-way critical-centre metering it does.

use nalgebra::{Matrix2, Vector2};

/// One servo valve, driven by its current (the amplifier that makes the
/// current from the D/A's volts is the rig's: its valve channels'
/// calibration in the rig description).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoValve {
    /// Current that opens the spool fully [A].
    pub rated_current: f64,
    /// Flow at full opening and `rated_drop` [m³/s].
    pub rated_flow: f64,
    /// Total drop across the valve (both metering lands) at which
    /// `rated_flow` is measured [Pa].
    pub rated_drop: f64,
    /// Natural frequency of the spool [rad/s].
    pub natural_frequency: f64,
    /// Damping ratio of the spool.
    pub damping_ratio: f64,
    /// Leakage from supply to tank through the spool lands at null and
    /// `rated_drop` [m³/s]; laminar, so proportional to the drop.
    pub null_leakage: f64,
    /// Flow of the pilot stage from supply to tank at `rated_drop` [m³/s]
    /// (flapper-nozzle, turbulent).
    pub pilot_flow: f64,
    /// Drop below which orifice flow turns laminar [Pa].
    pub laminar_transition: f64,
}

impl ServoValve {
    /// Orifice coefficient of one metering land at full opening
    /// [m³/(s·√Pa)]: the rated drop splits over two lands.
    pub fn land_coefficient(&self) -> f64 {
        self.rated_flow / (0.5 * self.rated_drop).sqrt()
    }

    /// Laminar conductance of one land at null [m³/(s·Pa)]: the null leakage
    /// path supply → A (or B) → tank has two lands in series, and there are two
    /// such paths.
    pub fn land_leakage(&self) -> f64 {
        self.null_leakage / self.rated_drop
    }

    /// Orifice coefficient of the pilot stage [m³/(s·√Pa)].
    pub fn pilot_coefficient(&self) -> f64 {
        self.pilot_flow / self.rated_drop.sqrt()
    }

    /// Spool opening the current `current` [A] asks for in steady state,
    /// −1…1.
    pub fn opening_for(&self, current: f64) -> f64 {
        (current / self.rated_current).clamp(-1.0, 1.0)
    }
}

/// The exact one-step map of the spool `ẍ = ω² (u − x) − 2ζω ẋ` over a step
/// with `u` held: `(x, ẋ) ← Φ (x, ẋ) + Γ u`. The spool's 120 Hz pole pair is
/// stiff against a 0.25 ms substep only mildly, but exactness costs nothing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpoolStep {
    phi: Matrix2<f64>,
    gamma: Vector2<f64>,
}

impl SpoolStep {
    /// The map of `valve`'s spool over `h` [s].
    pub fn new(valve: &ServoValve, h: f64) -> Self {
        let w = valve.natural_frequency;
        let a = Matrix2::new(0.0, 1.0, -w * w, -2.0 * valve.damping_ratio * w);
        let phi = (a * h).exp();
        let b = Vector2::new(0.0, w * w);
        let gamma = a.try_inverse().expect("ω > 0") * (phi - Matrix2::identity()) * b;
        Self { phi, gamma }
    }

    /// Advances the spool (`opening` −1…1, `rate` [1/s]) with the commanded
    /// opening `u` held; the spool stops at its end travel.
    pub fn advance(&self, opening: &mut f64, rate: &mut f64, u: f64) {
        let x = self.phi * Vector2::new(*opening, *rate) + self.gamma * u;
        if x[0].abs() > 1.0 {
            *opening = x[0].signum();
            *rate = 0.0;
        } else {
            *opening = x[0];
            *rate = x[1];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn moog() -> ServoValve {
        ServoValve {
            rated_current: 15e-3,
            rated_flow: 38.0 / 60_000.0,
            rated_drop: 7e6,
            natural_frequency: 2.0 * std::f64::consts::PI * 120.0,
            damping_ratio: 0.7,
            null_leakage: 0.3 / 60_000.0,
            pilot_flow: 0.5 / 60_000.0,
            laminar_transition: 1e4,
        }
    }

    #[test]
    fn spool_settles_at_the_commanded_opening_with_second_order_overshoot() {
        let valve = moog();
        let h = 2.5e-4;
        let step = SpoolStep::new(&valve, h);
        let (mut x, mut v) = (0.0, 0.0);
        let mut peak: f64 = 0.0;
        for _ in 0..400 {
            step.advance(&mut x, &mut v, 0.5);
            peak = peak.max(x);
        }
        assert!((x - 0.5).abs() < 1e-9);
        // Overshoot of a second-order step: exp(−ζπ/√(1−ζ²)) = 4.6 % at ζ = 0.7.
        let zeta: f64 = valve.damping_ratio;
        let overshoot = (-zeta * std::f64::consts::PI / (1.0 - zeta * zeta).sqrt()).exp();
        assert!((peak / 0.5 - 1.0 - overshoot).abs() < 2e-3, "{peak}");
        // Twice the rated current drives the spool onto its end travel.
        for _ in 0..400 {
            step.advance(&mut x, &mut v, 2.0);
        }
        assert_eq!(x, 1.0);
    }
}
