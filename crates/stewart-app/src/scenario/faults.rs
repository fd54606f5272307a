//! `[[faults]]`: sensor faults on any plant, hydraulic faults on hydraulic
//! ones, checked and converted to SI.

use std::path::Path;

use anyhow::Result;
use stewart_sim::actuator::hydraulic::HydraulicFault;
use stewart_sim::actuator::hydraulic::oil::ATMOSPHERIC_PRESSURE;
use stewart_sim::rig::PlantFault;
use stewart_sim::sensors::SensorFault;

use super::checks::bad;
use super::file::FaultSection;

/// A fault at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimedFault {
    /// When [s].
    pub at: f64,
    /// What.
    pub fault: PlantFault,
}

const KINDS: &str = "expected \"sensor-freeze\", \"sensor-offset\", \"sensor-dropout\", \
                     \"stuck-valve\", \"leaking-leg\" or \"supply-drop\"";

/// Fault `i` of the file at `path`, in a run of `duration` [s] on a plant
/// with (`hydraulic`) or without hydraulics.
pub(super) fn parse(
    path: &Path,
    i: usize,
    f: &FaultSection,
    duration: f64,
    hydraulic: bool,
) -> Result<TimedFault> {
    let field = |name: &str| format!("faults[{i}].{name}");
    let missing = |name: &str, why: &str| bad(path, &field(name), "missing", why);
    if !(f.at_s.is_finite() && (0.0..duration).contains(&f.at_s)) {
        return Err(bad(path, &field("at_s"), f.at_s, "must lie within the run"));
    }
    let leg = || -> Result<usize> {
        let leg = f
            .leg
            .ok_or_else(|| missing("leg", &format!("{} needs leg", f.kind)))?;
        if (1..=6).contains(&leg) {
            Ok(leg - 1)
        } else {
            Err(bad(path, &field("leg"), leg, "must be 1…6"))
        }
    };
    let needs_hydraulics = || {
        if hydraulic {
            Ok(())
        } else {
            Err(bad(
                path,
                &field("kind"),
                format!("{:?}", f.kind),
                "a hydraulic fault needs plant.actuator = \"hydraulic\"",
            ))
        }
    };
    let fault = match f.kind.as_str() {
        "sensor-freeze" => PlantFault::Sensor(SensorFault::Freeze { leg: leg()? }),
        "sensor-dropout" => {
            let samples = f
                .samples
                .ok_or_else(|| missing("samples", "sensor-dropout needs samples"))?;
            PlantFault::Sensor(SensorFault::Dropout {
                leg: leg()?,
                samples,
            })
        }
        "sensor-offset" => {
            let mm = f
                .offset_mm
                .ok_or_else(|| missing("offset_mm", "sensor-offset needs offset_mm"))?;
            if !(mm.is_finite() && mm.abs() <= 1000.0) {
                return Err(bad(
                    path,
                    &field("offset_mm"),
                    mm,
                    "must be finite and within ±1000 mm",
                ));
            }
            PlantFault::Sensor(SensorFault::Offset {
                leg: leg()?,
                offset: mm * 1e-3,
            })
        }
        "stuck-valve" => {
            needs_hydraulics()?;
            let opening = match f.opening {
                Some(x) if !(x.is_finite() && (-1.0..=1.0).contains(&x)) => {
                    return Err(bad(
                        path,
                        &field("opening"),
                        x,
                        "must be a spool opening within −1…1",
                    ));
                }
                other => other,
            };
            PlantFault::Hydraulic(HydraulicFault::StuckValve {
                leg: leg()?,
                opening,
            })
        }
        "leaking-leg" => {
            needs_hydraulics()?;
            let leakage = f.leakage_ml_per_min_per_mpa.ok_or_else(|| {
                missing(
                    "leakage_ml_per_min_per_mpa",
                    "leaking-leg needs leakage_ml_per_min_per_mpa",
                )
            })?;
            if !(leakage.is_finite() && leakage > 0.0 && leakage <= 1e5) {
                return Err(bad(
                    path,
                    &field("leakage_ml_per_min_per_mpa"),
                    leakage,
                    "must be within (0, 1e5] mL/min per MPa",
                ));
            }
            PlantFault::Hydraulic(HydraulicFault::LeakingLeg {
                leg: leg()?,
                conductance: leakage * 1e-6 / 60.0 / 1e6,
            })
        }
        "supply-drop" => {
            needs_hydraulics()?;
            let mpa = f
                .pressure_mpa
                .ok_or_else(|| missing("pressure_mpa", "supply-drop needs pressure_mpa"))?;
            if !(mpa.is_finite() && (0.2..=10.0).contains(&mpa)) {
                return Err(bad(
                    path,
                    &field("pressure_mpa"),
                    mpa,
                    "must be within 0.2…10 MPa (gauge)",
                ));
            }
            PlantFault::Hydraulic(HydraulicFault::SupplyDrop {
                pressure: mpa * 1e6 + ATMOSPHERIC_PRESSURE,
            })
        }
        other => return Err(bad(path, &field("kind"), format!("{other:?}"), KINDS)),
    };
    let fault = match (f.channel.as_deref(), fault) {
        (None | Some("length"), fault) => fault,
        (Some("deflection"), PlantFault::Sensor(s)) if !hydraulic => {
            PlantFault::DeflectionSensor(s)
        }
        (Some("deflection"), PlantFault::Sensor(_)) => {
            return Err(bad(
                path,
                &field("channel"),
                "\"deflection\"",
                "a hydraulic rig has no deflection transducers",
            ));
        }
        (Some("deflection"), _) => {
            return Err(bad(
                path,
                &field("channel"),
                "\"deflection\"",
                "only sensor faults have a channel",
            ));
        }
        (Some(other), _) => {
            return Err(bad(
                path,
                &field("channel"),
                format!("{other:?}"),
                "expected \"length\" or \"deflection\"",
            ));
        }
    };
    Ok(TimedFault { at: f.at_s, fault })
}
