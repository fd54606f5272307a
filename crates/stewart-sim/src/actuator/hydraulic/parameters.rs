//! The hydraulic parameters of a rig and the model file that holds them
//! (`models/hydraulics.toml`), whose keys carry their units.

use std::path::Path;

use serde::Deserialize;

use super::cylinder::Cylinder;
use super::friction::Friction;
use super::oil::Oil;
use super::supply::Supply;
use super::valve::ServoValve;

/// Everything the hydraulic leg model needs, in SI (pressures absolute).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HydraulicParameters {
    /// The oil.
    pub oil: Oil,
    /// Oil temperature [°C], 10…50: sets viscosity, and with it leakage and
    /// viscous friction.
    pub temperature: f64,
    /// Each leg's cylinder.
    pub cylinder: Cylinder,
    /// Each leg's seal friction.
    pub friction: Friction,
    /// Each leg's servo valve.
    pub valve: ServoValve,
    /// The shared supply.
    pub supply: Supply,
    /// Hydraulic substeps per plant step.
    pub substeps: usize,
}

/// A model file that cannot be used: names the file, the field and the value.
#[derive(Debug, thiserror::Error)]
pub enum HydraulicsFileError {
    /// The file cannot be read.
    #[error("{file}: {reason}")]
    Read {
        /// The file.
        file: String,
        /// Why.
        reason: std::io::Error,
    },
    /// Not valid TOML, an unknown key or a missing one.
    #[error("{file}: {message}")]
    Parse {
        /// The file.
        file: String,
        /// The parser's message, with line and key.
        message: String,
    },
    /// A value out of its range.
    #[error("{file}: {field} = {value}: {why}")]
    Range {
        /// The file.
        file: String,
        /// `table.key`.
        field: String,
        /// The value as written.
        value: f64,
        /// The allowed range.
        why: String,
    },
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    oil: OilFile,
    cylinder: CylinderFile,
    friction: FrictionFile,
    valve: ValveFile,
    supply: SupplyFile,
    integration: IntegrationFile,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct OilFile {
    density_kg_per_m3: f64,
    bulk_modulus_gpa: f64,
    viscosity_40c_cst: f64,
    viscosity_100c_cst: f64,
    cavitation_pressure_kpa_abs: f64,
    temperature_c: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CylinderFile {
    bore_mm: f64,
    rod_mm: f64,
    dead_volume_a_cm3: f64,
    dead_volume_b_cm3: f64,
    internal_leakage_ml_per_min_per_mpa: f64,
    external_leakage_ml_per_min_per_mpa: f64,
    cushion_length_mm: f64,
    cushion_bleed_l_per_min_at_1mpa: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FrictionFile {
    coulomb_n: f64,
    breakaway_n: f64,
    stribeck_velocity_mm_per_s: f64,
    viscous_n_s_per_m: f64,
    smoothing_velocity_mm_per_s: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ValveFile {
    rated_current_ma: f64,
    rated_flow_l_per_min: f64,
    rated_drop_mpa: f64,
    natural_frequency_hz: f64,
    damping_ratio: f64,
    null_leakage_l_per_min: f64,
    pilot_flow_l_per_min: f64,
    laminar_transition_kpa: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SupplyFile {
    pressure_mpa: f64,
    pump_flow_l_per_min: f64,
    compensator_droop_mpa: f64,
    relief_pressure_mpa: f64,
    relief_override_mpa: f64,
    accumulator_volume_l: f64,
    accumulator_precharge_mpa: f64,
    polytropic_exponent: f64,
    line_volume_l: f64,
    dump_flow_l_per_min_at_1mpa: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct IntegrationFile {
    substeps: usize,
}

const LITRE_PER_MIN: f64 = 1e-3 / 60.0;
const ML_PER_MIN_PER_MPA: f64 = 1e-6 / 60.0 / 1e6;
const ATM: f64 = super::oil::ATMOSPHERIC_PRESSURE;

impl HydraulicParameters {
    /// Reads and checks a model file.
    ///
    /// # Errors
    /// [`HydraulicsFileError`] naming the file, and the field and value
    /// where one is wrong.
    pub fn load(path: &Path) -> Result<Self, HydraulicsFileError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|reason| HydraulicsFileError::Read {
            file: file.clone(),
            reason,
        })?;
        Self::parse(&text, &file)
    }

    /// The reference rig's parameters (`models/hydraulics.toml`, built in).
    pub fn reference() -> Self {
        Self::parse(
            include_str!("../../../../../models/hydraulics.toml"),
            "models/hydraulics.toml",
        )
        .expect("the shipped model file is valid")
    }

    /// Parses the text of a model file called `file` (for messages).
    ///
    /// # Errors
    /// As [`HydraulicParameters::load`].
    pub fn parse(text: &str, file: &str) -> Result<Self, HydraulicsFileError> {
        let f: File = toml::from_str(text).map_err(|e| HydraulicsFileError::Parse {
            file: file.to_owned(),
            message: e.to_string(),
        })?;
        let check = Checker { file };
        let (o, c, fr, v, s) = (&f.oil, &f.cylinder, &f.friction, &f.valve, &f.supply);
        check.within("oil.density_kg_per_m3", o.density_kg_per_m3, 700.0, 1100.0)?;
        check.within("oil.bulk_modulus_gpa", o.bulk_modulus_gpa, 0.1, 2.5)?;
        check.within("oil.viscosity_40c_cst", o.viscosity_40c_cst, 5.0, 500.0)?;
        check.within(
            "oil.viscosity_100c_cst",
            o.viscosity_100c_cst,
            1.0,
            o.viscosity_40c_cst,
        )?;
        check.within(
            "oil.cavitation_pressure_kpa_abs",
            o.cavitation_pressure_kpa_abs,
            1.0,
            100.0,
        )?;
        check.within("oil.temperature_c", o.temperature_c, 10.0, 50.0)?;
        check.within("cylinder.bore_mm", c.bore_mm, 10.0, 500.0)?;
        check.within("cylinder.rod_mm", c.rod_mm, 5.0, c.bore_mm * 0.95)?;
        check.within("cylinder.dead_volume_a_cm3", c.dead_volume_a_cm3, 1.0, 1e4)?;
        check.within("cylinder.dead_volume_b_cm3", c.dead_volume_b_cm3, 1.0, 1e4)?;
        check.within(
            "cylinder.internal_leakage_ml_per_min_per_mpa",
            c.internal_leakage_ml_per_min_per_mpa,
            0.0,
            1e4,
        )?;
        check.within(
            "cylinder.external_leakage_ml_per_min_per_mpa",
            c.external_leakage_ml_per_min_per_mpa,
            0.0,
            1e4,
        )?;
        check.within(
            "cylinder.cushion_length_mm",
            c.cushion_length_mm,
            1.0,
            100.0,
        )?;
        check.within(
            "cylinder.cushion_bleed_l_per_min_at_1mpa",
            c.cushion_bleed_l_per_min_at_1mpa,
            1e-3,
            100.0,
        )?;
        check.within("friction.coulomb_n", fr.coulomb_n, 0.0, 1e5)?;
        check.within("friction.breakaway_n", fr.breakaway_n, fr.coulomb_n, 1e5)?;
        check.within(
            "friction.stribeck_velocity_mm_per_s",
            fr.stribeck_velocity_mm_per_s,
            0.01,
            1e3,
        )?;
        check.within("friction.viscous_n_s_per_m", fr.viscous_n_s_per_m, 0.0, 1e6)?;
        check.within(
            "friction.smoothing_velocity_mm_per_s",
            fr.smoothing_velocity_mm_per_s,
            1e-3,
            fr.stribeck_velocity_mm_per_s,
        )?;
        check.within("valve.rated_current_ma", v.rated_current_ma, 1.0, 500.0)?;
        check.within(
            "valve.rated_flow_l_per_min",
            v.rated_flow_l_per_min,
            0.1,
            1e3,
        )?;
        check.within("valve.rated_drop_mpa", v.rated_drop_mpa, 0.5, 35.0)?;
        check.within(
            "valve.natural_frequency_hz",
            v.natural_frequency_hz,
            5.0,
            1e3,
        )?;
        check.within("valve.damping_ratio", v.damping_ratio, 0.1, 2.0)?;
        check.within(
            "valve.null_leakage_l_per_min",
            v.null_leakage_l_per_min,
            1e-4,
            10.0,
        )?;
        check.within(
            "valve.pilot_flow_l_per_min",
            v.pilot_flow_l_per_min,
            0.0,
            10.0,
        )?;
        check.within(
            "valve.laminar_transition_kpa",
            v.laminar_transition_kpa,
            0.1,
            1e3,
        )?;
        check.within("supply.pressure_mpa", s.pressure_mpa, 0.5, 35.0)?;
        check.within(
            "supply.pump_flow_l_per_min",
            s.pump_flow_l_per_min,
            1.0,
            1e3,
        )?;
        check.within(
            "supply.compensator_droop_mpa",
            s.compensator_droop_mpa,
            0.01,
            s.pressure_mpa * 0.5,
        )?;
        check.within(
            "supply.relief_pressure_mpa",
            s.relief_pressure_mpa,
            s.pressure_mpa,
            50.0,
        )?;
        check.within(
            "supply.relief_override_mpa",
            s.relief_override_mpa,
            0.01,
            10.0,
        )?;
        check.within(
            "supply.dump_flow_l_per_min_at_1mpa",
            s.dump_flow_l_per_min_at_1mpa,
            1.0,
            1e4,
        )?;
        check.within(
            "supply.accumulator_volume_l",
            s.accumulator_volume_l,
            0.0,
            100.0,
        )?;
        check.within(
            "supply.accumulator_precharge_mpa",
            s.accumulator_precharge_mpa,
            0.1,
            s.pressure_mpa,
        )?;
        check.within(
            "supply.polytropic_exponent",
            s.polytropic_exponent,
            1.0,
            1.67,
        )?;
        check.within("supply.line_volume_l", s.line_volume_l, 0.01, 100.0)?;
        check.within(
            "integration.substeps",
            f.integration.substeps as f64,
            1.0,
            1000.0,
        )?;
        Ok(Self {
            oil: Oil {
                density: o.density_kg_per_m3,
                bulk_modulus: o.bulk_modulus_gpa * 1e9,
                viscosity_40c: o.viscosity_40c_cst * 1e-6,
                viscosity_100c: o.viscosity_100c_cst * 1e-6,
                cavitation_pressure: o.cavitation_pressure_kpa_abs * 1e3,
            },
            temperature: o.temperature_c,
            cylinder: Cylinder {
                bore: c.bore_mm * 1e-3,
                rod: c.rod_mm * 1e-3,
                dead_volume_a: c.dead_volume_a_cm3 * 1e-6,
                dead_volume_b: c.dead_volume_b_cm3 * 1e-6,
                internal_leakage: c.internal_leakage_ml_per_min_per_mpa * ML_PER_MIN_PER_MPA,
                external_leakage: c.external_leakage_ml_per_min_per_mpa * ML_PER_MIN_PER_MPA,
                cushion_length: c.cushion_length_mm * 1e-3,
                cushion_bleed: c.cushion_bleed_l_per_min_at_1mpa * LITRE_PER_MIN / 1e3,
            },
            friction: Friction {
                coulomb: fr.coulomb_n,
                breakaway: fr.breakaway_n,
                stribeck_velocity: fr.stribeck_velocity_mm_per_s * 1e-3,
                viscous: fr.viscous_n_s_per_m,
                smoothing_velocity: fr.smoothing_velocity_mm_per_s * 1e-3,
            },
            valve: ServoValve {
                rated_current: v.rated_current_ma * 1e-3,
                rated_flow: v.rated_flow_l_per_min * LITRE_PER_MIN,
                rated_drop: v.rated_drop_mpa * 1e6,
                natural_frequency: 2.0 * std::f64::consts::PI * v.natural_frequency_hz,
                damping_ratio: v.damping_ratio,
                null_leakage: v.null_leakage_l_per_min * LITRE_PER_MIN,
                pilot_flow: v.pilot_flow_l_per_min * LITRE_PER_MIN,
                laminar_transition: v.laminar_transition_kpa * 1e3,
            },
            supply: Supply {
                // Gauge settings in the file, absolute inside.
                pressure: s.pressure_mpa * 1e6 + ATM,
                pump_flow: s.pump_flow_l_per_min * LITRE_PER_MIN,
                compensator_droop: s.compensator_droop_mpa * 1e6,
                relief_pressure: s.relief_pressure_mpa * 1e6 + ATM,
                relief_override: s.relief_override_mpa * 1e6,
                accumulator_volume: s.accumulator_volume_l * 1e-3,
                accumulator_precharge: s.accumulator_precharge_mpa * 1e6 + ATM,
                polytropic_exponent: s.polytropic_exponent,
                line_volume: s.line_volume_l * 1e-3,
                dump_coefficient: s.dump_flow_l_per_min_at_1mpa * LITRE_PER_MIN / 1e3,
            },
            substeps: f.integration.substeps,
        })
    }
}

struct Checker<'a> {
    file: &'a str,
}

impl Checker<'_> {
    fn within(&self, field: &str, value: f64, lo: f64, hi: f64) -> Result<(), HydraulicsFileError> {
        if value.is_finite() && (lo..=hi).contains(&value) {
            Ok(())
        } else {
            Err(HydraulicsFileError::Range {
                file: self.file.to_owned(),
                field: field.to_owned(),
                value,
                why: format!("must be in [{lo}, {hi}]"),
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_file_loads_in_si() {
        let p = HydraulicParameters::reference();
        assert!((p.cylinder.bore - 0.063).abs() < 1e-12);
        assert!((p.supply.pump_flow - 65.0 / 60_000.0).abs() < 1e-12);
        assert!((p.supply.pressure - (4.5e6 + ATM)).abs() < 1e-6);
    }

    #[test]
    fn bad_values_and_unknown_keys_are_named() {
        let text = include_str!("../../../../../models/hydraulics.toml");
        let e = HydraulicParameters::parse(
            &text.replace("temperature_c = 40", "temperature_c = 80"),
            "h.toml",
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("h.toml") && e.contains("oil.temperature_c = 80"),
            "{e}"
        );
        let e = HydraulicParameters::parse(&text.replace("bore_mm", "bore_in"), "h.toml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("h.toml") && e.contains("bore_in"), "{e}");
    }
}
