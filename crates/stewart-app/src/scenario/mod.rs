//! Scenarios: the TOML file in user units ([`file`]), checked and converted
//! into an SI [`Scenario`] before anything runs. Each section parses and
//! checks itself in its own module; every error names the file, the field
//! and the value.

mod checks;
mod controller;
mod criteria;
pub mod faults;
pub mod file;
mod payload;
mod plant;
pub mod poses;
mod sensors;
mod trajectory;
pub mod vary;

#[cfg(test)]
mod tests;

use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow};
use stewart_control::adaptive::AdaptiveGains;
use stewart_control::computed_torque::ComputedTorqueGains;
use stewart_control::pid::PidGains;
use stewart_control::trajectory::Trajectory;
use stewart_model::geometry::Geometry;
use stewart_rig::description::RigDescription;

use crate::model::ModelSource;
pub use controller::ControllerKind;
pub use criteria::Criteria;
pub use faults::TimedFault;
pub use payload::MAX_PAYLOAD;
pub use plant::{ActuatorKind, MechanicsKind};
pub use trajectory::{MAX_ACCELERATION, MAX_ANGULAR_ACCELERATION};
pub use vary::SweepSpec;

/// Longest run a scenario may ask for [s]: the pre-run trajectory check
/// samples it at 100 Hz and the time series holds a row per 10 periods.
pub const MAX_DURATION: f64 = 3600.0;

/// Largest scenario file read [bytes].
pub const MAX_FILE_BYTES: u64 = crate::files::MAX_SCENARIO_BYTES;

/// A checked scenario in SI units.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The file it came from.
    pub path: PathBuf,
    /// Its name.
    pub name: String,
    /// Length [s].
    pub duration: f64,
    /// Seed.
    pub seed: u64,
    /// The rig, its payload set to the true one.
    pub geometry: Geometry,
    /// The rig as its model file has it, with the model's payload.
    pub model_geometry: Geometry,
    /// The controller's rated model: the model file with the payload of
    /// `[controller] rated_payload_kg` (a declared input, never the plant).
    pub rated_geometry: Geometry,
    /// The model file's text, for the recorder's shapes.
    pub urdf: String,
    /// Mechanics.
    pub mechanics: MechanicsKind,
    /// Actuators.
    pub actuator: ActuatorKind,
    /// Control period [s].
    pub period: f64,
    /// The rig's cards, channels, calibration and actuator rating.
    pub rig: RigDescription,
    /// The reference.
    pub trajectory: Trajectory,
    /// The controller.
    pub controller: ControllerKind,
    /// Amplifier gain the controller assumes [N/V]: on hydraulic legs the
    /// blocked-force gain of the (1b) mapping.
    pub newtons_per_volt: f64,
    /// PID gains.
    pub pid_gains: PidGains,
    /// Computed-torque gains.
    pub ct_gains: ComputedTorqueGains,
    /// Adaptive backstepping gains: the defaults with the file's rates.
    pub adaptive_gains: AdaptiveGains,
    /// Initial stiffness estimates over the true stiffness.
    pub stiffness_estimate_factor: f64,
    /// Sensor noise [V].
    pub sensor_noise: f64,
    /// Sensor delay [samples].
    pub sensor_delay: usize,
    /// Dropout probability.
    pub dropout: f64,
    /// Faults.
    pub faults: Vec<TimedFault>,
    /// Criteria.
    pub criteria: Criteria,
    /// The file's own sweep.
    pub sweep: SweepSpec,
}

impl Scenario {
    /// The same scenario flown by the built-in controller `kind`: plant,
    /// seed, sensors and rated model unchanged; the gains are the file's
    /// for that kind where it gives them, the documented defaults otherwise.
    ///
    /// # Errors
    /// A controller the plant's actuators cannot take.
    pub fn with_controller(&self, kind: ControllerKind) -> Result<Scenario> {
        controller::check_fits(&self.path, kind, &self.actuator)?;
        Ok(Scenario {
            controller: kind,
            ..self.clone()
        })
    }

    /// Reads, checks and converts the scenario at `path`.
    ///
    /// # Errors
    /// A message naming the file, the field and the value: unreadable file,
    /// TOML syntax, unknown or missing keys, values out of range, a trajectory
    /// leaving the workspace or Table 1's acceleration envelope.
    pub fn load(path: &Path) -> Result<Self> {
        let text = crate::files::read_capped(path, MAX_FILE_BYTES, "scenario file")?;
        Self::parse(path, &text)
    }

    /// Checks and converts scenario `text`, read from `path` (which names
    /// the file in messages and anchors its relative paths).
    ///
    /// # Errors
    /// As [`Scenario::load`].
    pub fn parse(path: &Path, text: &str) -> Result<Self> {
        let raw: file::ScenarioFile =
            toml::from_str(text).map_err(|e| anyhow!("{}: {e}", path.display()))?;
        let p = path;
        let s = &raw.scenario;
        let duration = checks::positive(p, "scenario.duration_s", s.duration_s)?;
        if duration > MAX_DURATION {
            return Err(checks::bad(
                p,
                "scenario.duration_s",
                duration,
                "must be at most 3600 s",
            ));
        }
        checks::file_name(p, "scenario.name", &s.name)?;
        let (mechanics, actuator, period) = plant::parse(p, &raw.plant)?;
        let model = ModelSource {
            path: raw
                .plant
                .model
                .as_ref()
                .map(|m| path.parent().unwrap_or(Path::new(".")).join(m)),
        };
        let model_geometry = model.load()?;
        let urdf = model.urdf_text()?;
        let rig = plant::rig(
            p,
            &raw.plant,
            &actuator,
            &model_geometry.lengths_min(),
            &model_geometry.lengths_max(),
        )?;
        let mut geometry = model_geometry.clone();
        payload::apply(p, &mut geometry, raw.payload.as_ref())?;
        let rated_geometry = payload::rated(p, &model_geometry, raw.controller.rated_payload_kg)?;
        let trajectory = trajectory::parse(p, &raw.trajectory, &geometry, duration)?;
        let control = controller::parse(p, &raw.controller, &actuator)?;
        let sensors = sensors::parse(p, raw.sensors.as_ref())?;
        let hydraulic = actuator.is_hydraulic();
        let faults = raw
            .faults
            .iter()
            .enumerate()
            .map(|(i, f)| faults::parse(p, i, f, duration, hydraulic))
            .collect::<Result<Vec<_>>>()?;
        let criteria = criteria::parse(p, raw.criteria.as_ref(), hydraulic, duration)?;
        trajectory::check_envelope(p, &geometry, &trajectory, duration)?;
        let sweep = vary::parse_section(p, raw.sweep.as_ref())?;
        Ok(Self {
            path: path.to_owned(),
            name: s.name.clone(),
            duration,
            seed: s.seed,
            geometry,
            model_geometry,
            rated_geometry,
            urdf,
            mechanics,
            actuator,
            period,
            rig,
            trajectory,
            controller: control.kind,
            newtons_per_volt: control.newtons_per_volt,
            pid_gains: control.pid_gains,
            ct_gains: control.ct_gains,
            adaptive_gains: control.adaptive_gains,
            stiffness_estimate_factor: control.stiffness_estimate_factor,
            sensor_noise: sensors.noise,
            sensor_delay: sensors.delay,
            dropout: sensors.dropout,
            faults,
            criteria,
            sweep,
        })
    }
}
