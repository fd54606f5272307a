//! `[criteria]`: the pass criteria of a run, in SI.

use std::path::Path;

use anyhow::Result;

use super::checks::{bad, positive};
use super::file::CriteriaSection;

/// Pass criteria, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Criteria {
    /// Largest RMS leg error over the window [m].
    pub rms_leg_error: Option<f64>,
    /// Largest leg error over the window [m].
    pub max_leg_error: Option<f64>,
    /// Window start [s].
    pub window_start: f64,
    /// A supervisor fault fails the run.
    pub no_supervisor_fault: bool,
    /// A supervisor fault is expected.
    pub expect_supervisor_fault: bool,
    /// Least time at full pump flow [s].
    pub min_pump_saturated: Option<f64>,
    /// Largest settling time after the step's end [s], with its band [m].
    pub settling: Option<(f64, f64)>,
    /// Largest RMS translation error of the platform over the window [m].
    pub rms_translation_error: Option<f64>,
    /// Largest RMS rotation error of the platform over the window [rad].
    pub rms_rotation_error: Option<f64>,
    /// Largest RMS change of the command from one period to the next [V].
    pub command_rms_step: Option<f64>,
    /// Largest fraction of controlled periods with a command clipped to
    /// the D/A's range.
    pub saturated_fraction: Option<f64>,
    /// Largest fraction of controlled periods with a command slew-limited.
    pub slew_limited_fraction: Option<f64>,
}

/// A fraction in [0, 1].
fn fraction(p: &Path, field: &str, value: f64) -> Result<f64> {
    if (0.0..=1.0).contains(&value) {
        Ok(value)
    } else {
        Err(bad(p, field, value, "must be a fraction in 0…1"))
    }
}

/// `[criteria]` checked for a run of `duration` [s] on hydraulic legs or not.
pub(super) fn parse(
    p: &Path,
    c: Option<&CriteriaSection>,
    hydraulic: bool,
    duration: f64,
) -> Result<Criteria> {
    let mm = |v: Option<f64>, field: &str| -> Result<Option<f64>> {
        v.map(|x| positive(p, field, x).map(|x| x * 1e-3))
            .transpose()
    };
    let criteria = Criteria {
        rms_leg_error: mm(
            c.and_then(|c| c.rms_leg_error_mm),
            "criteria.rms_leg_error_mm",
        )?,
        max_leg_error: mm(
            c.and_then(|c| c.max_leg_error_mm),
            "criteria.max_leg_error_mm",
        )?,
        window_start: c.and_then(|c| c.window_start_s).unwrap_or(0.0),
        no_supervisor_fault: c.and_then(|c| c.no_supervisor_fault).unwrap_or(true),
        expect_supervisor_fault: c.and_then(|c| c.expect_supervisor_fault).unwrap_or(false),
        min_pump_saturated: c
            .and_then(|c| c.min_pump_saturated_s)
            .map(|v| positive(p, "criteria.min_pump_saturated_s", v))
            .transpose()?,
        rms_translation_error: mm(
            c.and_then(|c| c.rms_translation_error_mm),
            "criteria.rms_translation_error_mm",
        )?,
        rms_rotation_error: c
            .and_then(|c| c.rms_rotation_error_deg)
            .map(|v| positive(p, "criteria.rms_rotation_error_deg", v).map(f64::to_radians))
            .transpose()?,
        command_rms_step: c
            .and_then(|c| c.command_rms_step_v)
            .map(|v| positive(p, "criteria.command_rms_step_v", v))
            .transpose()?,
        saturated_fraction: c
            .and_then(|c| c.saturated_fraction)
            .map(|v| fraction(p, "criteria.saturated_fraction", v))
            .transpose()?,
        slew_limited_fraction: c
            .and_then(|c| c.slew_limited_fraction)
            .map(|v| fraction(p, "criteria.slew_limited_fraction", v))
            .transpose()?,
        settling: match c.and_then(|c| c.settling_time_s) {
            None => None,
            Some(limit) => Some((
                positive(p, "criteria.settling_time_s", limit)?,
                positive(
                    p,
                    "criteria.settling_band_mm",
                    c.and_then(|c| c.settling_band_mm).unwrap_or(0.5),
                )? * 1e-3,
            )),
        },
    };
    if let Some(v) = criteria.min_pump_saturated
        && !hydraulic
    {
        return Err(bad(
            p,
            "criteria.min_pump_saturated_s",
            v,
            "needs plant.actuator = \"hydraulic\"",
        ));
    }
    if !(0.0..duration).contains(&criteria.window_start) {
        return Err(bad(
            p,
            "criteria.window_start_s",
            criteria.window_start,
            "must lie within the run",
        ));
    }
    Ok(criteria)
}
