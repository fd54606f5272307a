//! Scenarios: the TOML file in user units ([`file`]), checked and converted
//! into an SI [`Scenario`] before anything runs.

pub mod faults;
pub mod file;
pub mod poses;
pub mod vary;

use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow, bail};
use nalgebra::Vector6;
use stewart_control::adaptive::AdaptiveGains;
use stewart_control::jet::Jet;
use stewart_control::pid::PidGains;
use stewart_control::trajectory::Trajectory;
use stewart_model::geometry::Geometry;
use stewart_model::workspace::check_reachable;
use stewart_sim::hydraulics::HydraulicParameters;

use crate::model::ModelArg;

/// Largest linear acceleration of Table 1 [m/s²] (±1 g).
pub const MAX_ACCELERATION: f64 = 9.80665;
/// Largest angular acceleration of Table 1 [rad/s²] (±60 °/s²).
pub const MAX_ANGULAR_ACCELERATION: f64 = 60.0 * std::f64::consts::PI / 180.0;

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

/// Which controller runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ControllerKind {
    /// Per-leg PID with gravity feedforward.
    Pid,
    /// Computed torque with nominal parameters.
    ComputedTorque,
    /// The paper's adaptive backstepping controller.
    AdaptiveBackstepping,
}

pub use faults::TimedFault;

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
}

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
    /// The rig as its model file has it (rated payload).
    pub rated_geometry: Geometry,
    /// The model file's text, for the recorder's shapes.
    pub urdf: String,
    /// Mechanics.
    pub mechanics: MechanicsKind,
    /// Actuators.
    pub actuator: ActuatorKind,
    /// Control period [s].
    pub period: f64,
    /// Whether the controller knows the payload.
    pub payload_known: bool,
    /// The reference.
    pub trajectory: Trajectory,
    /// The controller.
    pub controller: ControllerKind,
    /// Amplifier gain the controller assumes [N/V]: on hydraulic legs the
    /// blocked-force gain of the (1b) mapping.
    pub newtons_per_volt: f64,
    /// PID gains.
    pub pid_gains: PidGains,
    /// Adaptive backstepping gains: the defaults with the file's rates.
    pub adaptive_gains: AdaptiveGains,
    /// Initial stiffness estimates over the true stiffness.
    pub stiffness_estimate_factor: f64,
    /// Sensor noise [V], delay [samples], dropout probability.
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

/// An error about field `field` with value `value` of the file at `path`.
fn bad(path: &Path, field: &str, value: impl std::fmt::Display, why: &str) -> anyhow::Error {
    anyhow!("{}: field `{field}` = {value}: {why}", path.display())
}

fn non_negative(path: &Path, field: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(bad(path, field, v, "must be a finite number ≥ 0"))
    }
}

/// The hydraulic parameters `[plant]` names, with its oil temperature.
fn hydraulics(path: &Path, plant: &file::PlantSection) -> Result<HydraulicParameters> {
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

fn positive(path: &Path, field: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(bad(path, field, v, "must be a finite positive number"))
    }
}

impl Scenario {
    /// Reads, checks and converts the scenario at `path`.
    ///
    /// # Errors
    /// A message naming the file, the field and the value: unreadable file,
    /// TOML syntax, unknown or missing keys, values out of range, a trajectory
    /// leaving the workspace or Table 1's acceleration envelope.
    pub fn load(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| anyhow!("{}: {e}", path.display()))?;
        let raw: file::ScenarioFile =
            toml::from_str(&text).map_err(|e| anyhow!("{}: {e}", path.display()))?;
        let p = path;
        let s = &raw.scenario;
        let duration = positive(p, "scenario.duration_s", s.duration_s)?;
        let mechanics = match raw.plant.mechanics.as_str() {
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
        let actuator = match raw.plant.actuator.as_str() {
            "paper" => ActuatorKind::Paper,
            "hydraulic" => ActuatorKind::Hydraulic(Box::new(hydraulics(p, &raw.plant)?)),
            other => {
                return Err(bad(
                    p,
                    "plant.actuator",
                    format!("{other:?}"),
                    "expected \"paper\" or \"hydraulic\"",
                ));
            }
        };
        let period = positive(p, "plant.period_ms", raw.plant.period_ms)? * 1e-3;
        if period > 0.01 {
            return Err(bad(
                p,
                "plant.period_ms",
                raw.plant.period_ms,
                "must be at most 10 ms",
            ));
        }
        let model = ModelArg {
            model: raw
                .plant
                .model
                .as_ref()
                .map(|m| path.parent().unwrap_or(Path::new(".")).join(m)),
        };
        let mut geometry = model.load()?;
        let urdf = model.urdf_text()?;
        let rated_geometry = geometry.clone();
        let mut payload_known = true;
        if let Some(payload) = &raw.payload {
            let mass = payload.mass_kg;
            if !(mass.is_finite() && (0.0..=2000.0).contains(&mass)) {
                return Err(bad(p, "payload.mass_kg", mass, "must be within 0…2000 kg"));
            }
            let scale = if geometry.payload.mass > 0.0 {
                mass / geometry.payload.mass
            } else {
                0.0
            };
            geometry.payload.mass = mass;
            geometry.payload.inertia_at_com *= scale;
            if let Some(com) = payload.com_mm {
                if com.iter().any(|v| !v.is_finite() || v.abs() > 2000.0) {
                    return Err(bad(
                        p,
                        "payload.com_mm",
                        format!("{com:?}"),
                        "must be finite and within ±2000 mm",
                    ));
                }
                geometry.payload.center_of_mass = nalgebra::Vector3::from(com) * 1e-3;
            }
            if let Some(i) = payload.inertia_kg_m2 {
                let [ixx, iyy, izz, ixy, ixz, iyz] = i;
                let tensor = nalgebra::Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
                let eig = tensor.symmetric_eigenvalues();
                let (a, b, c) = (eig[0], eig[1], eig[2]);
                if eig.iter().any(|e| !e.is_finite() || *e <= 0.0)
                    || a + b < c
                    || a + c < b
                    || b + c < a
                {
                    return Err(bad(
                        p,
                        "payload.inertia_kg_m2",
                        format!("{i:?}"),
                        "not a physical inertia tensor",
                    ));
                }
                geometry.payload.inertia_at_com = tensor;
            }
            payload_known = payload.known_to_controller;
        }
        let trajectory = trajectory(p, &raw.trajectory, duration)?;
        let controller = match raw.controller.kind.as_str() {
            "pid" => ControllerKind::Pid,
            "computed-torque" => ControllerKind::ComputedTorque,
            "adaptive-backstepping" => ControllerKind::AdaptiveBackstepping,
            other => {
                return Err(bad(
                    p,
                    "controller.kind",
                    format!("{other:?}"),
                    "expected \"pid\", \"computed-torque\" or \"adaptive-backstepping\"",
                ));
            }
        };
        if controller == ControllerKind::AdaptiveBackstepping
            && matches!(actuator, ActuatorKind::Hydraulic(_))
        {
            return Err(bad(
                p,
                "controller.kind",
                "\"adaptive-backstepping\"",
                "needs plant.actuator = \"paper\": its (1b) estimates and bounds do not fit a \
                 hydraulic leg's Jm and Bm (docs/hydraulics.md)",
            ));
        }
        let defaults = PidGains::default();
        let pid_gains = PidGains {
            proportional: positive(
                p,
                "controller.pid_proportional_n_per_m",
                raw.controller
                    .pid_proportional_n_per_m
                    .unwrap_or(defaults.proportional),
            )?,
            integral: non_negative(
                p,
                "controller.pid_integral_n_per_m_s",
                raw.controller
                    .pid_integral_n_per_m_s
                    .unwrap_or(defaults.integral),
            )?,
            derivative: non_negative(
                p,
                "controller.pid_derivative_n_s_per_m",
                raw.controller
                    .pid_derivative_n_s_per_m
                    .unwrap_or(defaults.derivative),
            )?,
            integral_limit: defaults.integral_limit,
        };
        let adaptive_defaults = AdaptiveGains::default();
        let c = &raw.controller;
        if controller != ControllerKind::AdaptiveBackstepping {
            for (field, value) in [
                ("adaptive_rigid_body_rate", c.adaptive_rigid_body_rate),
                (
                    "adaptive_stiffness_rate_n_per_m3",
                    c.adaptive_stiffness_rate_n_per_m3,
                ),
                ("adaptive_damping_rate_per_s", c.adaptive_damping_rate_per_s),
            ] {
                if let Some(v) = value {
                    return Err(bad(
                        p,
                        &format!("controller.{field}"),
                        v,
                        "applies to kind = \"adaptive-backstepping\" only",
                    ));
                }
            }
        }
        let adaptive_gains = AdaptiveGains {
            gamma_r: non_negative(
                p,
                "controller.adaptive_rigid_body_rate",
                c.adaptive_rigid_body_rate
                    .unwrap_or(adaptive_defaults.gamma_r),
            )?,
            gamma_k: non_negative(
                p,
                "controller.adaptive_stiffness_rate_n_per_m3",
                c.adaptive_stiffness_rate_n_per_m3
                    .unwrap_or(adaptive_defaults.gamma_k),
            )?,
            damping_rate: positive(
                p,
                "controller.adaptive_damping_rate_per_s",
                c.adaptive_damping_rate_per_s
                    .unwrap_or(adaptive_defaults.damping_rate),
            )?,
            ..adaptive_defaults
        };
        let newtons_per_volt = positive(
            p,
            "controller.newtons_per_volt",
            raw.controller.newtons_per_volt.unwrap_or(1000.0),
        )?;
        let stiffness_estimate_factor = raw.controller.stiffness_estimate_factor.unwrap_or(1.0);
        if !(stiffness_estimate_factor.is_finite()
            && (0.4..=2.0).contains(&stiffness_estimate_factor))
        {
            return Err(bad(
                p,
                "controller.stiffness_estimate_factor",
                stiffness_estimate_factor,
                "must be within 0.4…2 (above the estimates' lower bound)",
            ));
        }
        let sensors = raw.sensors.as_ref();
        let sensor_noise = sensors.and_then(|s| s.noise_v).unwrap_or(0.005);
        if !(sensor_noise.is_finite() && (0.0..=1.0).contains(&sensor_noise)) {
            return Err(bad(
                p,
                "sensors.noise_v",
                sensor_noise,
                "must be within 0…1 V",
            ));
        }
        let dropout = sensors.and_then(|s| s.dropout_probability).unwrap_or(0.0);
        if !(0.0..=1.0).contains(&dropout) {
            return Err(bad(
                p,
                "sensors.dropout_probability",
                dropout,
                "must be within 0…1",
            ));
        }
        let sensor_delay = sensors.and_then(|s| s.delay_samples).unwrap_or(0);
        let hydraulic = matches!(actuator, ActuatorKind::Hydraulic(_));
        let faults = raw
            .faults
            .iter()
            .enumerate()
            .map(|(i, f)| faults::parse(p, i, f, duration, hydraulic))
            .collect::<Result<Vec<_>>>()?;
        let c = raw.criteria.as_ref();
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
        if criteria.min_pump_saturated.is_some() && !hydraulic {
            return Err(bad(
                p,
                "criteria.min_pump_saturated_s",
                criteria.min_pump_saturated.unwrap_or(0.0),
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
        check_envelope(p, &geometry, &trajectory, duration)?;
        let sweep = match &raw.sweep {
            None => SweepSpec::default(),
            Some(w) => {
                for (i, v) in w.vary.iter().enumerate() {
                    vary::parse_range(v).map_err(|e| {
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
                SweepSpec {
                    vary: w.vary.clone(),
                    monte_carlo: w.monte_carlo,
                    seed: w.seed.unwrap_or(0),
                }
            }
        };
        Ok(Self {
            path: path.to_owned(),
            name: s.name.clone(),
            duration,
            seed: s.seed,
            geometry,
            rated_geometry,
            urdf,
            mechanics,
            actuator,
            period,
            payload_known,
            trajectory,
            controller,
            newtons_per_volt,
            pid_gains,
            adaptive_gains,
            stiffness_estimate_factor,
            sensor_noise,
            sensor_delay,
            dropout,
            faults,
            criteria,
            sweep,
        })
    }
}

fn trajectory(p: &Path, t: &file::TrajectorySection, duration: f64) -> Result<Trajectory> {
    let blend = t.blend_s.unwrap_or(5.0);
    if !(blend.is_finite() && blend >= 0.0) {
        return Err(bad(p, "trajectory.blend_s", blend, "must be ≥ 0"));
    }
    match t.kind.as_str() {
        "table2-circle" => Ok(Trajectory::Table2Circle {
            radius: t.radius_mm.unwrap_or(100.0) * 1e-3,
            frequency: t.frequency_rad_s.unwrap_or(0.5),
            heave: t.heave_mm.unwrap_or(100.0) * 1e-3,
            heave_base: t.heave_base_mm.unwrap_or(-50.0) * 1e-3,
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
            let table = poses::load(&file)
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
fn axis_and_amplitude(p: &Path, t: &file::TrajectorySection) -> Result<(usize, f64)> {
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
        t.amplitude_mm.ok_or_else(|| {
            bad(
                p,
                "trajectory.amplitude_mm",
                "missing",
                "a translation needs amplitude_mm",
            )
        })? * 1e-3
    } else {
        t.amplitude_deg
            .ok_or_else(|| {
                bad(
                    p,
                    "trajectory.amplitude_deg",
                    "missing",
                    "a rotation needs amplitude_deg",
                )
            })?
            .to_radians()
    };
    Ok((axis, amplitude))
}

/// Samples the trajectory every 10 ms: every pose reachable, accelerations
/// within Table 1's envelope.
fn check_envelope(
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
