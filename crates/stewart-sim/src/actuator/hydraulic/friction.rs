//! Seal friction of a leg: Stribeck curve with viscous part.

/// Stribeck friction between rod and barrel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    /// Coulomb (sliding) force [N].
    pub coulomb: f64,
    /// Breakaway force [N], ≥ `coulomb`.
    pub breakaway: f64,
    /// Stribeck velocity [m/s]: the scale of the fall from breakaway to
    /// Coulomb.
    pub stribeck_velocity: f64,
    /// Viscous coefficient at 40 °C [N·s/m]; scales with oil viscosity.
    pub viscous: f64,
    /// Velocity over which the force turns through zero [m/s]: the smooth
    /// stand-in for sticking.
    pub smoothing_velocity: f64,
}

impl Friction {
    /// Friction force [N] opposing the leg rate `rate` [m/s] and its slope
    /// `dF/dv` [N·s/m], with the viscous part scaled by `viscosity_ratio`:
    ///
    /// `F = (F_c + (F_s − F_c) e^{−(v/v_s)²}) tanh(v/v_t) + b v`.
    pub fn force(&self, rate: f64, viscosity_ratio: f64) -> (f64, f64) {
        let b = self.viscous * viscosity_ratio;
        let s = rate / self.stribeck_velocity;
        let bump = (-s * s).exp();
        let level = self.coulomb + (self.breakaway - self.coulomb) * bump;
        let level_slope =
            -(self.breakaway - self.coulomb) * bump * 2.0 * s / self.stribeck_velocity;
        let t = (rate / self.smoothing_velocity).tanh();
        let t_slope = (1.0 - t * t) / self.smoothing_velocity;
        (level * t + b * rate, level_slope * t + level * t_slope + b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stribeck_curve_breaks_away_then_falls_to_coulomb_plus_viscous() {
        let f = Friction {
            coulomb: 150.0,
            breakaway: 250.0,
            stribeck_velocity: 5e-3,
            viscous: 1500.0,
            smoothing_velocity: 5e-4,
        };
        assert_eq!(f.force(0.0, 1.0).0, 0.0);
        let near = f.force(2e-3, 1.0).0;
        assert!(near > 200.0 && near < 250.0, "{near}");
        let fast = f.force(0.1, 1.0).0;
        assert!((fast - (150.0 + 150.0)).abs() < 1.0, "{fast}");
        assert_eq!(f.force(-0.1, 1.0).0, -fast);
        for v in [-0.02, -1e-3, 0.0, 3e-4, 4e-3, 0.05] {
            let h = 1e-8;
            let numeric = (f.force(v + h, 2.0).0 - f.force(v - h, 2.0).0) / (2.0 * h);
            let slope = f.force(v, 2.0).1;
            assert!(
                (numeric - slope).abs() <= 1e-5 * slope.abs().max(1.0),
                "{v}"
            );
        }
    }
}
