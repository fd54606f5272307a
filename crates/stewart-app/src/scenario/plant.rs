//! `[plant]`: mechanics, actuators (with the hydraulic model file and the
//! oil temperature), control period.

use std::path::Path;

use anyhow::Result;
use stewart_rig::channels::Unit;
use stewart_rig::description::RigDescription;
use stewart_sim::actuator::hydraulic::HydraulicParameters;

use super::checks::{bad, positive};
use super::file::PlantSection;

/// Which mechanics simulates the rig.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MechanicsKind {
    /// The Rapier multibody.
    Rapier,
    /// The analytic leg-space model.
    Analytic,
}

/// Which actuators drive the legs.
#[derive(Debug, Clone, PartialEq)]
pub enum ActuatorKind {
    /// The paper's eq. (1b) with the reference parameters.
    Paper,
    /// Servo-hydraulic legs.
    Hydraulic(Box<HydraulicParameters>),
}

impl ActuatorKind {
    /// True for the hydraulic legs.
    pub fn is_hydraulic(&self) -> bool {
        matches!(self, ActuatorKind::Hydraulic(_))
    }
}

/// `[plant]` checked: mechanics, actuators and the control period [s].
pub(super) fn parse(p: &Path, plant: &PlantSection) -> Result<(MechanicsKind, ActuatorKind, f64)> {
    let mechanics = match plant.mechanics.as_str() {
        "rapier" => MechanicsKind::Rapier,
        "analytic" => MechanicsKind::Analytic,
        other => {
            return Err(bad(
                p,
                "plant.mechanics",
                format!("{other:?}"),
                "expected \"rapier\" or \"analytic\"",
            ));
        }
    };
    let actuator = match plant.actuator.as_str() {
        "paper" => ActuatorKind::Paper,
        "hydraulic" => ActuatorKind::Hydraulic(Box::new(hydraulics(p, plant)?)),
        other => {
            return Err(bad(
                p,
                "plant.actuator",
                format!("{other:?}"),
                "expected \"paper\" or \"hydraulic\"",
            ));
        }
    };
    let period = positive(p, "plant.period_ms", plant.period_ms)? * 1e-3;
    if !(1e-4..=0.01).contains(&period) {
        return Err(bad(
            p,
            "plant.period_ms",
            plant.period_ms,
            "must be within 0.1…10 ms",
        ));
    }
    Ok((mechanics, actuator, period))
}

/// The rig description `[plant]` names (the built-in one that fits the
/// actuators when it names none), checked against the model's stroke
/// (`length_min`, `length_max` [m] per leg) and the actuators' amplifier.
pub(super) fn rig(
    path: &Path,
    plant: &PlantSection,
    actuator: &ActuatorKind,
    length_min: &[f64; 6],
    length_max: &[f64; 6],
) -> Result<RigDescription> {
    let rig = match &plant.rig {
        Some(name) => {
            let file = path.parent().unwrap_or(Path::new(".")).join(name);
            RigDescription::load(&file)
                .map_err(|e| bad(path, "plant.rig", format!("{name:?}"), &e.to_string()))?
        }
        None if actuator.is_hydraulic() => RigDescription::reference(),
        None => RigDescription::paper_model(),
    };
    let name = format!("{:?}", plant.rig.as_deref().unwrap_or(&rig.source));
    rig.check_stroke(length_min, length_max)
        .map_err(|e| bad(path, "plant.rig", &name, &e.to_string()))?;
    let (wanted, what) = if actuator.is_hydraulic() {
        (Unit::Ampere, "hydraulic legs need valve channels in \"A\"")
    } else {
        (
            Unit::Newton,
            "paper-model actuators need force channels in \"N\"",
        )
    };
    if rig.valve[0].unit != wanted {
        return Err(bad(
            path,
            "plant.rig",
            &name,
            &format!("{}: {what}", rig.source),
        ));
    }
    Ok(rig)
}

/// The hydraulic parameters `[plant]` names, with its oil temperature.
fn hydraulics(path: &Path, plant: &PlantSection) -> Result<HydraulicParameters> {
    let mut parameters = match &plant.hydraulics {
        Some(name) => {
            let file = path.parent().unwrap_or(Path::new(".")).join(name);
            HydraulicParameters::load(&file).map_err(|e| {
                bad(
                    path,
                    "plant.hydraulics",
                    format!("{name:?}"),
                    &e.to_string(),
                )
            })?
        }
        None => HydraulicParameters::reference(),
    };
    if let Some(t) = plant.oil_temperature_c {
        if !(t.is_finite() && (10.0..=50.0).contains(&t)) {
            return Err(bad(
                path,
                "plant.oil_temperature_c",
                t,
                "must be within 10…50 °C",
            ));
        }
        parameters.temperature = t;
    }
    Ok(parameters)
}
