//! The supply shared by the six legs: a pressure-compensated pump limited in
//! flow, a relief valve, the accumulator and line that hold pressure up
//! while demand exceeds the pump, and the dump valve that a safety stop opens
//! to take the pressure away.

use super::oil::Oil;

/// The power unit and its supply line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Supply {
    /// Compensator setting: the pump's flow falls to zero at this absolute
    /// pressure [Pa].
    pub pressure: f64,
    /// Largest pump flow [m³/s].
    pub pump_flow: f64,
    /// Pressure below `pressure` at which the pump gives its full flow [Pa].
    pub compensator_droop: f64,
    /// Relief valve cracking pressure, absolute [Pa].
    pub relief_pressure: f64,
    /// Rise above cracking at which the relief passes the full pump flow [Pa].
    pub relief_override: f64,
    /// Gas volume of the empty accumulator [m³].
    pub accumulator_volume: f64,
    /// Gas precharge, absolute [Pa].
    pub accumulator_precharge: f64,
    /// Polytropic exponent of the accumulator gas.
    pub polytropic_exponent: f64,
    /// Oil volume of the supply line and manifold [m³].
    pub line_volume: f64,
    /// Orifice coefficient of the open dump valve, supply to tank
    /// [m³/(s·√Pa)]. A safety stop opens it and stops the pump: the supply
    /// falls to tank and the legs sink through their valves onto their
    /// cushions.
    pub dump_coefficient: f64,
}

impl Supply {
    /// Oil stored in the supply [m³ at atmospheric pressure] at absolute
    /// pressure `pressure` [Pa], and the capacitance `ds/dp` [m³/Pa]: the
    /// line's liquid plus the accumulator's oil above its precharge.
    pub fn oil_at(&self, oil: &Oil, pressure: f64) -> (f64, f64) {
        let line = oil.oil_at(pressure, self.line_volume);
        let line_capacitance = self.line_volume / oil.bulk_modulus_at(pressure);
        if pressure <= self.accumulator_precharge {
            return (line, line_capacitance);
        }
        let n = self.polytropic_exponent;
        let gas_fraction = (self.accumulator_precharge / pressure).powf(1.0 / n);
        (
            line + self.accumulator_volume * (1.0 - gas_fraction),
            line_capacitance + self.accumulator_volume * gas_fraction / (n * pressure),
        )
    }

    /// Absolute pressure [Pa] of the supply holding `stored` [m³ at
    /// atmospheric pressure], by Newton's method from `guess` [Pa] (the
    /// stored oil rises monotonically with pressure).
    pub fn pressure(&self, oil: &Oil, stored: f64, guess: f64) -> f64 {
        let mut p = guess.max(oil.cavitation_pressure);
        for _ in 0..50 {
            let (s, c) = self.oil_at(oil, p);
            let step = (stored - s) / c;
            // Never more than halve the pressure in one step: the
            // capacitance jumps at the precharge and in cavitation.
            let next = (p + step).max(0.5 * p);
            if (next - p).abs() <= 1e-9 * p {
                return next;
            }
            p = next;
        }
        p
    }

    /// Pump flow into the supply [m³/s] at supply pressure `pressure` [Pa]
    /// and its slope [m³/(s·Pa)]: full below the compensator's droop band,
    /// falling linearly to zero at the setting.
    pub fn pump(&self, pressure: f64) -> (f64, f64) {
        let full_below = self.pressure - self.compensator_droop;
        if pressure <= full_below {
            (self.pump_flow, 0.0)
        } else if pressure >= self.pressure {
            (0.0, 0.0)
        } else {
            let slope = self.pump_flow / self.compensator_droop;
            (slope * (self.pressure - pressure), -slope)
        }
    }

    /// Relief flow to tank [m³/s] at supply pressure `pressure` [Pa] and its
    /// slope [m³/(s·Pa)].
    pub fn relief(&self, pressure: f64) -> (f64, f64) {
        if pressure <= self.relief_pressure {
            (0.0, 0.0)
        } else {
            let g = self.pump_flow / self.relief_override;
            (g * (pressure - self.relief_pressure), g)
        }
    }
}
