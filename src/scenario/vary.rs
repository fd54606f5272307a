//! Changing one figure of a checked scenario, for sweeps: the result is
//! checked again (ranges, workspace, acceleration envelope).

use anyhow::{Result, bail};
use stewart_control::trajectory::Trajectory;

use super::{Scenario, check_envelope};

/// The figures a sweep may vary, with their units.
pub const VARIABLES: [(&str, &str); 5] = [
    ("payload_kg", "true payload mass [kg]"),
    ("f", "circle angular frequency [rad/s] (table2-circle)"),
    ("radius_mm", "circle radius [mm] (table2-circle)"),
    (
        "stiffness_factor",
        "initial stiffness estimates over the true stiffness",
    ),
    ("noise_v", "sensor noise [V]"),
];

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
                let base = self.rated_geometry.payload;
                let scale = if base.mass > 0.0 {
                    value / base.mass
                } else {
                    0.0
                };
                s.geometry.payload.mass = value;
                s.geometry.payload.inertia_at_com = base.inertia_at_com * scale;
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
