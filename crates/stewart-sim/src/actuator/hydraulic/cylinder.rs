//! The double-acting cylinder of one leg: areas, chamber volumes over the
//! stroke, leakage across the piston and past the rod seal, and the
//! end-of-stroke cushions.

use std::f64::consts::PI;

/// One leg's cylinder. Chamber A is the cap (full-bore) side, which extends
/// the leg; chamber B the rod (annulus) side.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylinder {
    /// Piston diameter [m].
    pub bore: f64,
    /// Rod diameter [m].
    pub rod: f64,
    /// Oil in chamber A at full retraction: hose, port and end cap [m³].
    pub dead_volume_a: f64,
    /// Oil in chamber B at full extension [m³].
    pub dead_volume_b: f64,
    /// Laminar leakage across the piston at 40 °C [m³/(s·Pa)].
    pub internal_leakage: f64,
    /// Laminar leakage past the rod seal (chamber B to drain) at 40 °C
    /// [m³/(s·Pa)].
    pub external_leakage: f64,
    /// Length of each end cushion [m].
    pub cushion_length: f64,
    /// Orifice coefficient of a cushion fully engaged, its bleed
    /// [m³/(s·√Pa)].
    pub cushion_bleed: f64,
}

impl Cylinder {
    /// Piston area, chamber A [m²].
    pub fn area_a(&self) -> f64 {
        PI * self.bore * self.bore / 4.0
    }

    /// Annulus area, chamber B [m²].
    pub fn area_b(&self) -> f64 {
        PI * (self.bore * self.bore - self.rod * self.rod) / 4.0
    }

    /// Rod area, on which the atmosphere acts [m²].
    pub fn area_rod(&self) -> f64 {
        PI * self.rod * self.rod / 4.0
    }

    /// Chamber volumes `(V_A, V_B)` [m³] at `extension` [m] from full
    /// retraction, `stroke` [m] the full travel. Outside the stroke the
    /// volumes are held at their end values (the end stops carry the leg).
    pub fn volumes(&self, extension: f64, stroke: f64) -> (f64, f64) {
        let x = extension.clamp(0.0, stroke);
        (
            self.dead_volume_a + self.area_a() * x,
            self.dead_volume_b + self.area_b() * (stroke - x),
        )
    }

    /// Axial force of the oil [N], extending positive, at absolute chamber
    /// pressures `p_a`, `p_b` [Pa] with the atmosphere `p_atm` [Pa] on the
    /// rod end.
    pub fn force(&self, p_a: f64, p_b: f64, p_atm: f64) -> f64 {
        p_a * self.area_a() - p_b * self.area_b() - p_atm * self.area_rod()
    }

    /// Hydraulic stiffness `K_h = β_A A_A²/V_A + β_B A_B²/V_B` [N/m] with the
    /// chambers' effective bulk moduli [Pa] and volumes [m³].
    pub fn stiffness(&self, beta_a: f64, beta_b: f64, v_a: f64, v_b: f64) -> f64 {
        beta_a * self.area_a().powi(2) / v_a + beta_b * self.area_b().powi(2) / v_b
    }

    /// Coefficient of the cushion restricting the flow out of a chamber
    /// `distance` [m] from its end of stroke [m³/(s·√Pa)]; infinite outside
    /// the cushion. The spear closes the port progressively, from open at
    /// entry to the bleed at the end.
    pub fn cushion(&self, distance: f64, valve_coefficient: f64) -> f64 {
        if distance >= self.cushion_length {
            f64::INFINITY
        } else {
            let d = distance.max(0.0);
            self.cushion_bleed + valve_coefficient * d / (self.cushion_length - d)
        }
    }
}
