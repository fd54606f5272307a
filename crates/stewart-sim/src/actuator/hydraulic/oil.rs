//! The hydraulic oil: density, effective bulk modulus, viscosity against
//! temperature, and the equation of state that turns the oil held in a
//! volume into its pressure.

/// Atmospheric pressure, the tank's [Pa absolute].
pub const ATMOSPHERIC_PRESSURE: f64 = 101_325.0;

/// Oil properties. Pressures are absolute throughout the hydraulics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oil {
    /// Density at atmospheric pressure [kg/m³].
    pub density: f64,
    /// Effective bulk modulus above `cavitation_pressure` [Pa]: oil with its
    /// entrained air and the compliance of hoses and barrels.
    pub bulk_modulus: f64,
    /// Kinematic viscosity at 40 °C [m²/s].
    pub viscosity_40c: f64,
    /// Kinematic viscosity at 100 °C [m²/s].
    pub viscosity_100c: f64,
    /// Absolute pressure below which gas comes out of solution [Pa]: below
    /// it the oil expands like a gas, so no pressure ever reaches zero.
    pub cavitation_pressure: f64,
}

impl Oil {
    /// Kinematic viscosity [m²/s] at `temperature` [°C], by Walther's
    /// equation (ASTM D341), `log log (ν + 0.7) = A − B log T` with ν in cSt
    /// and T in K, through the 40 °C and 100 °C points.
    pub fn kinematic_viscosity(&self, temperature: f64) -> f64 {
        let walther = |nu: f64| (nu * 1e6 + 0.7).log10().log10();
        let (t40, t100) = (313.15_f64.log10(), 373.15_f64.log10());
        let (y40, y100) = (walther(self.viscosity_40c), walther(self.viscosity_100c));
        let slope = (y40 - y100) / (t100 - t40);
        let y = y40 - slope * ((temperature + 273.15).log10() - t40);
        (10f64.powf(10f64.powf(y)) - 0.7) * 1e-6
    }

    /// Viscosity at `temperature` [°C] relative to 40 °C: leakage scales
    /// with its inverse, viscous friction with it.
    pub fn viscosity_ratio(&self, temperature: f64) -> f64 {
        self.kinematic_viscosity(temperature) / self.viscosity_40c
    }

    /// Absolute pressure [Pa] of `oil` [m³ at atmospheric pressure, i.e.
    /// mass over density] held in `volume` [m³].
    ///
    /// Linear in the volumetric strain with the bulk modulus down to the
    /// cavitation pressure `p_c`; below it `p = p_c² / (2 p_c − p_lin)`, gas-like
    /// (pressure inversely proportional to the stretch), which joins with the
    /// same slope and stays positive however far the chamber is stretched.
    pub fn pressure(&self, oil: f64, volume: f64) -> f64 {
        let linear = ATMOSPHERIC_PRESSURE + self.bulk_modulus * (oil / volume - 1.0);
        let pc = self.cavitation_pressure;
        if linear >= pc {
            linear
        } else {
            pc * pc / (2.0 * pc - linear)
        }
    }

    /// The oil [m³ at atmospheric pressure] that `volume` [m³] holds at
    /// absolute pressure `pressure` [Pa]; the inverse of [`Oil::pressure`].
    pub fn oil_at(&self, pressure: f64, volume: f64) -> f64 {
        let pc = self.cavitation_pressure;
        let linear = if pressure >= pc {
            pressure
        } else {
            2.0 * pc - pc * pc / pressure
        };
        volume * (1.0 + (linear - ATMOSPHERIC_PRESSURE) / self.bulk_modulus)
    }

    /// Effective bulk modulus [Pa] at absolute `pressure` [Pa]: `V dp/dV`.
    pub fn bulk_modulus_at(&self, pressure: f64) -> f64 {
        let pc = self.cavitation_pressure;
        if pressure >= pc {
            self.bulk_modulus
        } else {
            self.bulk_modulus * (pressure / pc).powi(2)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vg46() -> Oil {
        Oil {
            density: 870.0,
            bulk_modulus: 1.0e9,
            viscosity_40c: 46e-6,
            viscosity_100c: 6.8e-6,
            cavitation_pressure: 20e3,
        }
    }

    #[test]
    fn viscosity_passes_through_its_reference_points_and_falls_with_temperature() {
        let oil = vg46();
        assert!((oil.kinematic_viscosity(40.0) / 46e-6 - 1.0).abs() < 1e-12);
        assert!((oil.kinematic_viscosity(100.0) / 6.8e-6 - 1.0).abs() < 1e-12);
        // ISO VG46 (VI ≈ 100) data sheets give about 30 cSt at 50 °C and a
        // few hundred at 10 °C.
        let nu50 = oil.kinematic_viscosity(50.0) * 1e6;
        let nu10 = oil.kinematic_viscosity(10.0) * 1e6;
        assert!((27.0..33.0).contains(&nu50), "{nu50} cSt");
        assert!((200.0..350.0).contains(&nu10), "{nu10} cSt");
    }

    #[test]
    fn equation_of_state_round_trips_and_never_reaches_zero() {
        let oil = vg46();
        let v = 3e-4;
        for p in [1e3, 2e4, 1e5, 4.5e6, 1e7] {
            let back = oil.pressure(oil.oil_at(p, v), v);
            assert!((back / p - 1.0).abs() < 1e-9, "{p} → {back}");
        }
        // Stretched to twice its volume with no oil added: still positive.
        let p = oil.pressure(oil.oil_at(1e5, v), 2.0 * v);
        assert!(p > 0.0 && p < 1e3, "{p}");
        // The bulk modulus is the slope: V dp/dV at fixed oil.
        for p in [5e3, 1e6] {
            let s = oil.oil_at(p, v);
            let dv = v * 1e-9;
            let slope = -v * (oil.pressure(s, v + dv) - oil.pressure(s, v - dv)) / (2.0 * dv);
            assert!(
                (slope / oil.bulk_modulus_at(p) - 1.0).abs() < 1e-3,
                "{p}: {slope}"
            );
        }
        // Slope continuous at the cavitation pressure.
        let dp = 1.0;
        let pc = oil.cavitation_pressure;
        let above = (oil.oil_at(pc + dp, v) - oil.oil_at(pc, v)) / dp;
        let below = (oil.oil_at(pc, v) - oil.oil_at(pc - dp, v)) / dp;
        assert!((above / below - 1.0).abs() < 1e-3);
    }
}
