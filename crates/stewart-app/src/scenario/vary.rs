//! Changing one figure of a checked scenario, for sweeps: the result is
//! checked again (ranges, workspace, acceleration envelope).

use anyhow::{Result, anyhow, bail};
use stewart_control::computed_torque::ComputedTorqueGains;
use stewart_control::trajectory::Trajectory;

use std::path::Path;

use super::checks::bad;
use super::file::SweepSection;
use super::trajectory::check_envelope;
use super::{ControllerKind, Scenario};

/// The figures a sweep may vary, with their units.
pub const VARIABLES: [(&str, &str); 12] = [
    ("payload_kg", "true payload mass [kg]"),
    ("f", "circle angular frequency [rad/s] (table2-circle)"),
    ("radius_mm", "circle radius [mm] (table2-circle)"),
    (
        "stiffness_factor",
        "initial stiffness estimates over the true stiffness",
    ),
    ("noise_v", "sensor noise [V]"),
    (
        "gamma_r",
        "adaptive backstepping: rigid-body adaptation rate γ_r",
    ),
    (
        "gamma_k",
        "adaptive backstepping: stiffness adaptation rate Γ_k [N/m³]",
    ),
    (
        "gamma_k2",
        "adaptive backstepping: control-law stiffness adaptation rate Γ_k2",
    ),
    ("pid_kp", "PID: proportional gain [N/m]"),
    ("pid_ki", "PID: integral gain [N/(m·s)]"),
    ("pid_kd", "PID: derivative gain [N·s/m]"),
    (
        "ct_bandwidth",
        "computed torque: bandwidth ω of the triple pole [rad/s]",
    ),
];

/// A sweep declared in the scenario file (`[sweep]`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SweepSpec {
    /// `NAME=FROM..TO:COUNT` per varied figure, checked.
    pub vary: Vec<String>,
    /// Monte Carlo samples instead of the grid.
    pub monte_carlo: Option<usize>,
    /// Seed of the draw.
    pub seed: u64,
}

/// `[sweep]` checked: every range parses and names a known figure.
pub(super) fn parse_section(p: &Path, sweep: Option<&SweepSection>) -> Result<SweepSpec> {
    let Some(w) = sweep else {
        return Ok(SweepSpec::default());
    };
    for (i, v) in w.vary.iter().enumerate() {
        parse_range(v).map_err(|e| {
            bad(
                p,
                &format!("sweep.vary[{i}]"),
                format!("{v:?}"),
                &e.to_string(),
            )
        })?;
    }
    if w.monte_carlo == Some(0) {
        return Err(bad(p, "sweep.monte_carlo", 0, "must be at least 1"));
    }
    Ok(SweepSpec {
        vary: w.vary.clone(),
        monte_carlo: w.monte_carlo,
        seed: w.seed.unwrap_or(0),
    })
}

/// One varied figure: `count` values from `from` to `to`.
#[derive(Debug, Clone, PartialEq)]
pub struct Range {
    /// The figure's name (see [`VARIABLES`]).
    pub name: String,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of values (grid).
    pub count: usize,
}

/// `NAME=FROM..TO:COUNT`.
///
/// # Errors
/// Text that does not follow the form, or a name not in [`VARIABLES`].
pub fn parse_range(text: &str) -> Result<Range> {
    let err = || anyhow!("--vary {text}: expected NAME=FROM..TO:COUNT, e.g. payload_kg=0..500:6");
    let (name, rest) = text.split_once('=').ok_or_else(err)?;
    let (span, count) = rest.split_once(':').ok_or_else(err)?;
    let (from, to) = span.split_once("..").ok_or_else(err)?;
    let (from, to): (f64, f64) = (
        from.trim().parse().map_err(|_| err())?,
        to.trim().parse().map_err(|_| err())?,
    );
    let count: usize = count.trim().parse().map_err(|_| err())?;
    if count == 0 || !from.is_finite() || !to.is_finite() {
        return Err(err());
    }
    let name = name.trim();
    if !VARIABLES.iter().any(|(n, _)| *n == name) {
        let known: Vec<&str> = VARIABLES.iter().map(|(n, _)| *n).collect();
        bail!(
            "--vary {text}: unknown figure {name:?}, expected one of {}",
            known.join(", ")
        );
    }
    Ok(Range {
        name: name.to_string(),
        from,
        to,
        count,
    })
}

impl Scenario {
    /// This scenario with `name` set to `value` (units as in [`VARIABLES`]).
    ///
    /// # Errors
    /// An unknown name, a value out of range, or a trajectory that leaves
    /// the workspace or the acceleration envelope.
    pub fn with(&self, name: &str, value: f64) -> Result<Scenario> {
        let mut s = self.clone();
        let p = self.path.display();
        if !value.is_finite() {
            bail!("{p}: --vary {name} = {value}: not a finite number");
        }
        match name {
            "payload_kg" => {
                if !(0.0..=2000.0).contains(&value) {
                    bail!("{p}: --vary payload_kg = {value}: must be within 0…2000 kg");
                }
                // The model's payload scaled, the file's centre of mass kept.
                let scaled = self
                    .model_geometry
                    .payload_scaled_to(value)
                    .map_err(|e| anyhow!("{p}: --vary payload_kg = {value}: {e}"))?;
                s.geometry.payload.mass = scaled.mass;
                s.geometry.payload.inertia_at_com = scaled.inertia_at_com;
            }
            "f" | "radius_mm" => match &mut s.trajectory {
                Trajectory::Table2Circle {
                    frequency, radius, ..
                } => {
                    if value <= 0.0 {
                        bail!("{p}: --vary {name} = {value}: must be positive");
                    }
                    if name == "f" {
                        *frequency = value;
                    } else {
                        *radius = value * 1e-3;
                    }
                }
                _ => bail!("{p}: --vary {name}: the scenario's trajectory is not a table2-circle"),
            },
            "stiffness_factor" => {
                if !(0.4..=2.0).contains(&value) {
                    bail!("{p}: --vary stiffness_factor = {value}: must be within 0.4…2");
                }
                s.stiffness_estimate_factor = value;
            }
            "noise_v" => {
                if !(0.0..=1.0).contains(&value) {
                    bail!("{p}: --vary noise_v = {value}: must be within 0…1 V");
                }
                s.sensor_noise = value;
            }
            "gamma_r" | "gamma_k" | "gamma_k2" => {
                if s.controller != ControllerKind::AdaptiveBackstepping {
                    bail!(
                        "{p}: --vary {name}: the scenario's controller is not adaptive-backstepping"
                    );
                }
                if !(value.is_finite() && value >= 0.0) {
                    bail!("{p}: --vary {name} = {value}: must be ≥ 0");
                }
                match name {
                    "gamma_r" => s.adaptive_gains.gamma_r = value,
                    "gamma_k" => s.adaptive_gains.gamma_k = value,
                    _ => s.adaptive_gains.gamma_k2 = value,
                }
            }
            "pid_kp" | "pid_ki" | "pid_kd" => {
                if s.controller != ControllerKind::Pid {
                    bail!("{p}: --vary {name}: the scenario's controller is not pid");
                }
                let positive_only = name == "pid_kp";
                if !(value.is_finite() && (value > 0.0 || (!positive_only && value == 0.0))) {
                    bail!("{p}: --vary {name} = {value}: must be finite and ≥ 0 (> 0 for pid_kp)");
                }
                match name {
                    "pid_kp" => s.pid_gains.proportional = value,
                    "pid_ki" => s.pid_gains.integral = value,
                    _ => s.pid_gains.derivative = value,
                }
            }
            "ct_bandwidth" => {
                if s.controller != ControllerKind::ComputedTorque {
                    bail!(
                        "{p}: --vary ct_bandwidth: the scenario's controller is not computed-torque"
                    );
                }
                if !(value.is_finite() && value > 0.0 && value <= 1000.0) {
                    bail!("{p}: --vary ct_bandwidth = {value}: must be within (0, 1000] rad/s");
                }
                s.ct_gains = ComputedTorqueGains::from_bandwidth(value);
            }
            other => {
                let known: Vec<&str> = VARIABLES.iter().map(|v| v.0).collect();
                bail!(
                    "{p}: --vary {other}: unknown figure (known: {})",
                    known.join(", ")
                )
            }
        }
        check_envelope(&self.path, &s.geometry, &s.trajectory, s.duration)?;
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn base() -> Scenario {
        let text = include_str!("../../../../tests/fixtures/short-sine.toml")
            .replace("kind = \"axis-sine\"\naxis = \"heave\"\namplitude_mm = 20.0\nfrequency_hz = 0.5\nblend_s = 1.0", "kind = \"table2-circle\"");
        Scenario::parse(Path::new("short.toml"), &text).unwrap()
    }

    #[test]
    fn ranges_parse_and_bad_ones_are_named() {
        let r = parse_range("payload_kg=0..500:6").unwrap();
        assert_eq!(
            (r.name.as_str(), r.from, r.to, r.count),
            ("payload_kg", 0.0, 500.0, 6)
        );
        for bad in [
            "payload_kg",
            "payload_kg=0..500",
            "payload_kg=0-500:6",
            "payload_kg=0..500:0",
            "payload_kg=nan..1:2",
        ] {
            let e = parse_range(bad).unwrap_err().to_string();
            assert!(e.contains("expected NAME=FROM..TO:COUNT"), "{bad}: {e}");
        }
        let e = parse_range("mass=0..1:2").unwrap_err().to_string();
        assert!(e.contains("unknown figure \"mass\""), "{e}");
    }

    #[test]
    fn varied_figures_reach_the_scenario_and_bad_values_are_named() {
        let s = base();
        let heavy = s.with("payload_kg", 250.0).unwrap();
        assert_eq!(
            heavy.geometry.payload,
            s.model_geometry.payload_scaled_to(250.0).unwrap()
        );
        let fast = s.with("f", 1.0).unwrap();
        assert!(
            matches!(fast.trajectory, Trajectory::Table2Circle { frequency, .. } if frequency == 1.0)
        );
        for (name, value, expected) in [
            ("payload_kg", 3000.0, "must be within 0…2000 kg"),
            ("f", -1.0, "must be positive"),
            ("stiffness_factor", 0.1, "must be within 0.4…2"),
            ("noise_v", 2.0, "must be within 0…1 V"),
            ("gamma_r", 0.1, "not adaptive-backstepping"),
            ("f", f64::NAN, "not a finite number"),
        ] {
            let e = s.with(name, value).unwrap_err().to_string();
            assert!(
                e.contains("short.toml") && e.contains(expected),
                "{name} = {value}: {e}"
            );
        }
        // A circle too fast for Table 1's envelope is refused like a file's.
        let e = s.with("f", 20.0).unwrap_err().to_string();
        assert!(e.contains("beyond"), "{e}");
    }
}
