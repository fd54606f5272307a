//! The scenario file as written: TOML in user units (suffixes in the keys:
//! `_s`, `_ms`, `_mm`, `_deg`, `_hz`, `_kg`, `_v`), every table closed to
//! unknown keys.

use serde::Deserialize;

/// A whole scenario file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Name, duration, seed.
    pub scenario: ScenarioSection,
    /// The plant.
    pub plant: PlantSection,
    /// The payload on the platform.
    #[serde(default)]
    pub payload: Option<PayloadSection>,
    /// The reference motion.
    pub trajectory: TrajectorySection,
    /// The controller.
    pub controller: ControllerSection,
    /// Sensor settings.
    #[serde(default)]
    pub sensors: Option<SensorSection>,
    /// Faults injected during the run.
    #[serde(default)]
    pub faults: Vec<FaultSection>,
    /// Pass criteria.
    #[serde(default)]
    pub criteria: Option<CriteriaSection>,
    /// The sweep `stewart sweep` runs when given no `--vary`.
    #[serde(default)]
    pub sweep: Option<SweepSection>,
}

/// `[sweep]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSection {
    /// Varied figures, `NAME=FROM..TO:COUNT` each, as `--vary` takes them.
    pub vary: Vec<String>,
    /// Seeded uniform samples instead of the grid.
    #[serde(default)]
    pub monte_carlo: Option<usize>,
    /// Seed of the Monte Carlo draw. Default 0.
    #[serde(default)]
    pub seed: Option<u64>,
}

/// `[scenario]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSection {
    /// Name used in outputs.
    pub name: String,
    /// Length of the run [s].
    pub duration_s: f64,
    /// Seed of every random generator.
    #[serde(default)]
    pub seed: u64,
}

/// `[plant]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantSection {
    /// `"rapier"` or `"analytic"`.
    pub mechanics: String,
    /// `"paper"` (eq. 1b) or `"hydraulic"` (servo valves, cylinders, supply).
    #[serde(default = "default_actuator")]
    pub actuator: String,
    /// Hydraulic model file, relative to the scenario file; the reference
    /// rig's `models/hydraulics.toml` if absent.
    #[serde(default)]
    pub hydraulics: Option<String>,
    /// Oil temperature [°C], 10…50, over the model file's.
    #[serde(default)]
    pub oil_temperature_c: Option<f64>,
    /// URDF path, relative to the scenario file; the reference rig if absent.
    #[serde(default)]
    pub model: Option<String>,
    /// Rig description (cards, channels, calibration, rating), relative to
    /// the scenario file; the reference rig's `models/reference-rig.toml`
    /// if absent.
    #[serde(default)]
    pub rig: Option<String>,
    /// Control period [ms]. Default 1.
    #[serde(default = "default_period")]
    pub period_ms: f64,
}

fn default_actuator() -> String {
    "paper".into()
}

fn default_period() -> f64 {
    1.0
}

/// `[payload]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PayloadSection {
    /// True payload mass [kg] (the model's payload scaled to it).
    pub mass_kg: f64,
    /// Centre of mass in the platform frame [mm]; the model's if absent.
    #[serde(default)]
    pub com_mm: Option<[f64; 3]>,
    /// Inertia about the centre of mass, platform axes, `[Ixx, Iyy, Izz,
    /// Ixy, Ixz, Iyz]` [kg·m²]; the model's scaled to the mass if absent.
    #[serde(default)]
    pub inertia_kg_m2: Option<[f64; 6]>,
}

/// `[trajectory]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrajectorySection {
    /// `"table2-circle"`, `"axis-sine"` or `"step"`.
    pub kind: String,
    /// Circle radius [mm] (table2-circle). Default 100.
    #[serde(default)]
    pub radius_mm: Option<f64>,
    /// Circle angular frequency [rad/s] (table2-circle). Default 0.5.
    #[serde(default)]
    pub frequency_rad_s: Option<f64>,
    /// Heave rise [mm] (table2-circle). Default 100.
    #[serde(default)]
    pub heave_mm: Option<f64>,
    /// Heave at start and end from neutral [mm] (table2-circle). Default −50.
    #[serde(default)]
    pub heave_base_mm: Option<f64>,
    /// Axis (axis-sine): surge, sway, heave, roll, pitch or yaw.
    #[serde(default)]
    pub axis: Option<String>,
    /// Amplitude [mm] for translations (axis-sine).
    #[serde(default)]
    pub amplitude_mm: Option<f64>,
    /// Amplitude [deg] for rotations (axis-sine).
    #[serde(default)]
    pub amplitude_deg: Option<f64>,
    /// Frequency [Hz] (axis-sine).
    #[serde(default)]
    pub frequency_hz: Option<f64>,
    /// Blend-in time from rest [s]. Default 5.
    #[serde(default)]
    pub blend_s: Option<f64>,
    /// Step start [s] (step). Default 1.
    #[serde(default)]
    pub start_s: Option<f64>,
    /// Step rise time [s] (step). Default 0.5.
    #[serde(default)]
    pub rise_s: Option<f64>,
    /// Pose file, relative to the scenario file (csv): columns `time_s,
    /// x_mm, y_mm, z_mm, roll_deg, pitch_deg, yaw_deg`, evenly spaced.
    #[serde(default)]
    pub file: Option<String>,
}

/// `[controller]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerSection {
    /// `"pid"`, `"computed-torque"` or `"adaptive-backstepping"`.
    pub kind: String,
    /// Amplifier gain the controller assumes [N/V]. Default 1000.
    #[serde(default)]
    pub newtons_per_volt: Option<f64>,
    /// The payload the controller's rated model carries [kg], 0…2000: the
    /// model file's payload body scaled to it; the model file's own payload
    /// if absent. Never the plant's.
    #[serde(default)]
    pub rated_payload_kg: Option<f64>,
    /// The adaptive controller's initial leg stiffness estimates as a
    /// fraction of the true stiffness. Default 1.
    #[serde(default)]
    pub stiffness_estimate_factor: Option<f64>,
    /// Computed torque's bandwidth ω [rad/s]: the triple pole at −ω
    /// (`ComputedTorqueGains::from_bandwidth`); the tuned default if absent.
    #[serde(default)]
    pub computed_torque_bandwidth_rad_s: Option<f64>,
    /// PID proportional gain [N/m]; the paper-model tuning if absent.
    #[serde(default)]
    pub pid_proportional_n_per_m: Option<f64>,
    /// PID integral gain [N/(m·s)].
    #[serde(default)]
    pub pid_integral_n_per_m_s: Option<f64>,
    /// PID derivative gain [N·s/m].
    #[serde(default)]
    pub pid_derivative_n_s_per_m: Option<f64>,
    /// Adaptive backstepping: rigid-body adaptation rate `γ_r`
    /// ([`AdaptiveGains::gamma_r`](stewart_control::adaptive::AdaptiveGains)).
    #[serde(default)]
    pub adaptive_rigid_body_rate: Option<f64>,
    /// Adaptive backstepping: stiffness adaptation rate `Γ_k` [N/m³].
    #[serde(default)]
    pub adaptive_stiffness_rate_n_per_m3: Option<f64>,
    /// Adaptive backstepping: `κ` of `K_s = κ M̄` [1/s].
    #[serde(default)]
    pub adaptive_damping_rate_per_s: Option<f64>,
}

/// `[sensors]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorSection {
    /// Voltage noise, one standard deviation [V]. Default 0.005.
    #[serde(default)]
    pub noise_v: Option<f64>,
    /// Delay [samples]. Default 0.
    #[serde(default)]
    pub delay_samples: Option<usize>,
    /// Probability of a lost sample. Default 0.
    #[serde(default)]
    pub dropout_probability: Option<f64>,
}

/// `[[faults]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaultSection {
    /// When [s].
    pub at_s: f64,
    /// `"sensor-freeze"`, `"sensor-offset"`, `"sensor-dropout"`,
    /// `"stuck-valve"`, `"leaking-leg"` or `"supply-drop"`.
    pub kind: String,
    /// Leg number 1…6 (all but supply-drop).
    #[serde(default)]
    pub leg: Option<usize>,
    /// Offset [mm] (sensor-offset).
    #[serde(default)]
    pub offset_mm: Option<f64>,
    /// Which of the leg's transducers a sensor fault hits: `"length"`
    /// (default: the length and rate channels) or `"deflection"` (the
    /// paper-model rig's deflection channels).
    #[serde(default)]
    pub channel: Option<String>,
    /// Samples lost (sensor-dropout).
    #[serde(default)]
    pub samples: Option<usize>,
    /// Extra leakage across the piston at 40 °C [mL/min per MPa]
    /// (leaking-leg).
    #[serde(default)]
    pub leakage_ml_per_min_per_mpa: Option<f64>,
    /// New supply pressure setting, gauge [MPa] (supply-drop).
    #[serde(default)]
    pub pressure_mpa: Option<f64>,
    /// Spool opening the valve jams at, a fraction of full travel −1…1,
    /// positive extending (stuck-valve); where it is when absent.
    #[serde(default)]
    pub opening: Option<f64>,
}

/// `[criteria]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CriteriaSection {
    /// Largest RMS leg error over the evaluation window [mm].
    #[serde(default)]
    pub rms_leg_error_mm: Option<f64>,
    /// Largest leg error over the evaluation window [mm].
    #[serde(default)]
    pub max_leg_error_mm: Option<f64>,
    /// Start of the evaluation window [s]. Default 0.
    #[serde(default)]
    pub window_start_s: Option<f64>,
    /// Largest RMS error of the platform's translations over the window [mm]
    /// (worst of surge, sway, heave).
    #[serde(default)]
    pub rms_translation_error_mm: Option<f64>,
    /// Largest RMS error of the platform's rotations over the window [deg]
    /// (worst of roll, pitch, yaw).
    #[serde(default)]
    pub rms_rotation_error_deg: Option<f64>,
    /// Largest RMS change of the controller's command from one controlled
    /// period to the next [V].
    #[serde(default)]
    pub command_rms_step_v: Option<f64>,
    /// Largest fraction of controlled periods with a command clipped to the
    /// D/A's range, 0…1.
    #[serde(default)]
    pub saturated_fraction: Option<f64>,
    /// Largest fraction of controlled periods with a command held back by
    /// the supervisor's slew limit, 0…1.
    #[serde(default)]
    pub slew_limited_fraction: Option<f64>,
    /// Largest settling time after a step [s]: from the step's end until
    /// every leg stays within `settling_band_mm` of the reference.
    #[serde(default)]
    pub settling_time_s: Option<f64>,
    /// Band of the settling time [mm]. Default 0.5.
    #[serde(default)]
    pub settling_band_mm: Option<f64>,
    /// Whether any supervisor fault fails the run. Default true.
    #[serde(default)]
    pub no_supervisor_fault: Option<bool>,
    /// Whether a supervisor fault is expected (fault scenarios). Default false.
    #[serde(default)]
    pub expect_supervisor_fault: Option<bool>,
    /// Least time the pump must run at its full flow [s] (flow-limited
    /// scenarios, hydraulic plants).
    #[serde(default)]
    pub min_pump_saturated_s: Option<f64>,
}
