//! `[trajectory]`: the reference motion, and the check that all of it lies
//! inside the workspace, Table 1's acceleration envelope and the
//! supervisor's leg-speed limit.

use std::path::Path;

use anyhow::{Result, bail};
use nalgebra::Vector6;
use stewart_control::jet::Jet;
use stewart_control::trajectory::Trajectory;
use stewart_model::geometry::Geometry;
use stewart_model::workspace::check_reachable;

use super::checks::{bad, finite, positive};
use super::file::TrajectorySection;
use super::poses;

/// Largest linear acceleration of Table 1 [m/s²] (±1 g).
pub const MAX_ACCELERATION: f64 = 9.80665;
/// Largest angular acceleration of Table 1 [rad/s²] (±60 °/s²).
pub const MAX_ANGULAR_ACCELERATION: f64 = 60.0 * std::f64::consts::PI / 180.0;

/// `[trajectory]` checked for a run of `duration` [s].
pub(super) fn parse(
    p: &Path,
    t: &TrajectorySection,
    geometry: &Geometry,
    duration: f64,
) -> Result<Trajectory> {
    let blend = t.blend_s.unwrap_or(5.0);
    if !(blend.is_finite() && blend >= 0.0) {
        return Err(bad(p, "trajectory.blend_s", blend, "must be ≥ 0"));
    }
    match t.kind.as_str() {
        "table2-circle" => Ok(Trajectory::Table2Circle {
            radius: finite(p, "trajectory.radius_mm", t.radius_mm.unwrap_or(100.0))? * 1e-3,
            frequency: positive(
                p,
                "trajectory.frequency_rad_s",
                t.frequency_rad_s.unwrap_or(0.5),
            )?,
            heave: finite(p, "trajectory.heave_mm", t.heave_mm.unwrap_or(100.0))? * 1e-3,
            heave_base: finite(
                p,
                "trajectory.heave_base_mm",
                t.heave_base_mm.unwrap_or(-50.0),
            )? * 1e-3,
            duration,
            blend,
        }),
        "axis-sine" => {
            let (axis, amplitude) = axis_and_amplitude(p, t)?;
            let frequency = positive(p, "trajectory.frequency_hz", t.frequency_hz.unwrap_or(0.0))?;
            Ok(Trajectory::AxisSine {
                axis,
                amplitude,
                frequency,
                blend,
            })
        }
        "step" => {
            let (axis, amplitude) = axis_and_amplitude(p, t)?;
            let start = t.start_s.unwrap_or(1.0);
            if !(start.is_finite() && (0.0..duration).contains(&start)) {
                return Err(bad(
                    p,
                    "trajectory.start_s",
                    start,
                    "must lie within the run",
                ));
            }
            let rise = positive(p, "trajectory.rise_s", t.rise_s.unwrap_or(0.5))?;
            Ok(Trajectory::Step {
                axis,
                amplitude,
                start,
                rise,
            })
        }
        "csv" => {
            let name = t
                .file
                .as_ref()
                .ok_or_else(|| bad(p, "trajectory.file", "missing", "kind \"csv\" needs file"))?;
            let file = p.parent().unwrap_or(Path::new(".")).join(name);
            let table = poses::load(&file, Some(geometry))
                .map_err(|e| bad(p, "trajectory.file", format!("{name:?}"), &format!("{e:#}")))?;
            if table.end() + 1e-9 < duration {
                return Err(bad(
                    p,
                    "scenario.duration_s",
                    duration,
                    &format!("the pose file {name:?} ends at {} s", table.end()),
                ));
            }
            Ok(Trajectory::Table(std::sync::Arc::new(table)))
        }
        other => Err(bad(
            p,
            "trajectory.kind",
            format!("{other:?}"),
            "expected \"table2-circle\", \"axis-sine\", \"step\" or \"csv\"",
        )),
    }
}

/// The axis and the amplitude (SI) of a single-axis trajectory.
fn axis_and_amplitude(p: &Path, t: &TrajectorySection) -> Result<(usize, f64)> {
    let name = t.axis.as_deref().ok_or_else(|| {
        bad(
            p,
            "trajectory.axis",
            "missing",
            "a single-axis trajectory needs an axis",
        )
    })?;
    let axis = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
        .iter()
        .position(|a| *a == name)
        .ok_or_else(|| {
            bad(
                p,
                "trajectory.axis",
                format!("{name:?}"),
                "expected surge, sway, heave, roll, pitch or yaw",
            )
        })?;
    let amplitude = if axis < 3 {
        let mm = t.amplitude_mm.ok_or_else(|| {
            bad(
                p,
                "trajectory.amplitude_mm",
                "missing",
                "a translation needs amplitude_mm",
            )
        })?;
        finite(p, "trajectory.amplitude_mm", mm)? * 1e-3
    } else {
        let deg = t.amplitude_deg.ok_or_else(|| {
            bad(
                p,
                "trajectory.amplitude_deg",
                "missing",
                "a rotation needs amplitude_deg",
            )
        })?;
        finite(p, "trajectory.amplitude_deg", deg)?.to_radians()
    };
    Ok((axis, amplitude))
}

/// Samples the trajectory every 10 ms: every pose reachable, accelerations
/// within Table 1's envelope.
pub(crate) fn check_envelope(
    p: &Path,
    geometry: &Geometry,
    trajectory: &Trajectory,
    duration: f64,
) -> Result<()> {
    let steps = (duration / 0.01).ceil() as usize;
    for k in 0..=steps {
        let t = (k as f64 * 0.01).min(duration);
        let pose = trajectory.pose(geometry, t);
        if let Err(e) = check_reachable(geometry, &pose) {
            bail!(
                "{}: field `trajectory` leaves the workspace at t = {t:.2} s: {e}",
                p.display()
            );
        }
        let o = trajectory.offset(Jet::time(t));
        let accel = Vector6::from_fn(|i, _| o[i].derivative(2));
        let linear = accel.fixed_rows::<3>(0).norm();
        if linear > MAX_ACCELERATION {
            bail!(
                "{}: field `trajectory` accelerates at {linear:.2} m/s² at t = {t:.2} s, beyond Table 1's ±1 g",
                p.display()
            );
        }
        // The Euler angles' second derivatives: the angular acceleration
        // exactly for the single-axis rotations the trajectory kinds have.
        let angular = accel.fixed_rows::<3>(3).norm();
        if angular > MAX_ANGULAR_ACCELERATION {
            bail!(
                "{}: field `trajectory` turns at {:.1} °/s² at t = {t:.2} s, beyond Table 1's ±60 °/s²",
                p.display(),
                angular.to_degrees()
            );
        }
        // The supervisor would stop a leg moving faster than its limit.
        let max_speed = stewart_rig::supervisor::SafetyConfig::default().max_leg_speed;
        let rates = trajectory.reference(geometry, t).leg[1];
        if let Some(i) = rates.iter().position(|r| r.abs() > max_speed) {
            bail!(
                "{}: field `trajectory` drives leg {} at {:.3} m/s at t = {t:.2} s, beyond the supervisor's {max_speed} m/s",
                p.display(),
                i + 1,
                rates[i].abs()
            );
        }
    }
    Ok(())
}
