//! `[controller]`: which controller runs, its gains and what it assumes of
//! the rig.

use std::path::Path;

use anyhow::Result;
use stewart_control::adaptive::AdaptiveGains;
use stewart_control::computed_torque::{ComputedTorqueGains, DEFAULT_BANDWIDTH};
use stewart_control::pid::PidGains;

use super::checks::{bad, non_negative, positive};
use super::file::ControllerSection;
use super::plant::ActuatorKind;

/// Which controller runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ControllerKind {
    /// Per-leg PID with gravity feedforward.
    Pid,
    /// Computed torque with nominal parameters.
    ComputedTorque,
    /// The paper's adaptive backstepping controller.
    AdaptiveBackstepping,
    /// The same law with every adaptation rate at zero: it keeps its initial
    /// estimates (the ablation that shows what adaptation buys).
    AdaptiveFixed,
}

impl ControllerKind {
    /// The built-in controllers, in the order `stewart compare` lists them.
    pub const ALL: [ControllerKind; 4] = [
        ControllerKind::AdaptiveBackstepping,
        ControllerKind::AdaptiveFixed,
        ControllerKind::Pid,
        ControllerKind::ComputedTorque,
    ];

    /// The name scenario files and the command line use.
    pub fn name(self) -> &'static str {
        match self {
            ControllerKind::Pid => "pid",
            ControllerKind::ComputedTorque => "computed-torque",
            ControllerKind::AdaptiveBackstepping => "adaptive-backstepping",
            ControllerKind::AdaptiveFixed => "adaptive-fixed",
        }
    }

    /// The adaptive backstepping law, adapting or not.
    pub fn is_adaptive(self) -> bool {
        matches!(
            self,
            ControllerKind::AdaptiveBackstepping | ControllerKind::AdaptiveFixed
        )
    }

    /// The controller `name` names, if it is one.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }
}

/// `[controller]` checked.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct ControllerSettings {
    pub kind: ControllerKind,
    pub pid_gains: PidGains,
    pub ct_gains: ComputedTorqueGains,
    pub adaptive_gains: AdaptiveGains,
    pub newtons_per_volt: f64,
    pub stiffness_estimate_factor: f64,
}

/// Refuses a controller the actuators cannot take.
pub(super) fn check_fits(p: &Path, kind: ControllerKind, actuator: &ActuatorKind) -> Result<()> {
    if kind.is_adaptive() && actuator.is_hydraulic() {
        return Err(bad(
            p,
            "controller.kind",
            format!("{:?}", kind.name()),
            "needs plant.actuator = \"paper\": its (1b) estimates and bounds do not fit a \
             hydraulic leg's Jm and Bm (docs/hydraulics.md)",
        ));
    }
    Ok(())
}

/// `[controller]` checked against the plant's actuators.
pub(super) fn parse(
    p: &Path,
    c: &ControllerSection,
    actuator: &ActuatorKind,
) -> Result<ControllerSettings> {
    let kind = ControllerKind::from_name(&c.kind).ok_or_else(|| {
        bad(
            p,
            "controller.kind",
            format!("{:?}", c.kind),
            "expected \"pid\", \"computed-torque\", \"adaptive-backstepping\" or \"adaptive-fixed\"",
        )
    })?;
    check_fits(p, kind, actuator)?;
    let defaults = PidGains::default();
    let pid_gains = PidGains {
        proportional: positive(
            p,
            "controller.pid_proportional_n_per_m",
            c.pid_proportional_n_per_m.unwrap_or(defaults.proportional),
        )?,
        integral: non_negative(
            p,
            "controller.pid_integral_n_per_m_s",
            c.pid_integral_n_per_m_s.unwrap_or(defaults.integral),
        )?,
        derivative: non_negative(
            p,
            "controller.pid_derivative_n_s_per_m",
            c.pid_derivative_n_s_per_m.unwrap_or(defaults.derivative),
        )?,
        integral_limit: defaults.integral_limit,
    };
    if !kind.is_adaptive() {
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
    let adaptive_defaults = AdaptiveGains::default();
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
        c.newtons_per_volt.unwrap_or(1000.0),
    )?;
    let stiffness_estimate_factor = c.stiffness_estimate_factor.unwrap_or(1.0);
    if !(stiffness_estimate_factor.is_finite() && (0.4..=2.0).contains(&stiffness_estimate_factor))
    {
        return Err(bad(
            p,
            "controller.stiffness_estimate_factor",
            stiffness_estimate_factor,
            "must be within 0.4…2 (above the estimates' lower bound)",
        ));
    }
    let ct_gains = ComputedTorqueGains::from_bandwidth(positive(
        p,
        "controller.computed_torque_bandwidth_rad_s",
        c.computed_torque_bandwidth_rad_s
            .unwrap_or(DEFAULT_BANDWIDTH),
    )?);
    Ok(ControllerSettings {
        kind,
        pid_gains,
        ct_gains,
        adaptive_gains,
        newtons_per_volt,
        stiffness_estimate_factor,
    })
}
