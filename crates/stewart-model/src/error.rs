//! Errors of model loading and kinematics.

use std::path::PathBuf;

use crate::workspace::Limit;

/// A model file that cannot be turned into a rig geometry.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    /// The file could not be read or is not valid URDF.
    #[error("{path}: not a readable URDF: {message}")]
    Urdf {
        /// The model file.
        path: PathBuf,
        /// What the URDF parser said.
        message: String,
    },
    /// A link the loop-closure convention requires is absent.
    #[error("{path}: missing link `{link}` ({why})")]
    MissingLink {
        /// The model file.
        path: PathBuf,
        /// The link's name.
        link: String,
        /// What the link is for in the convention.
        why: &'static str,
    },
    /// A joint the convention requires is absent.
    #[error("{path}: missing joint `{joint}` ({why})")]
    MissingJoint {
        /// The model file.
        path: PathBuf,
        /// The joint's name.
        joint: String,
        /// What the joint is for in the convention.
        why: &'static str,
    },
    /// A joint exists but breaks the convention (type, parent, child, axis, offset).
    #[error("{path}: joint `{joint}`: {problem}")]
    BadJoint {
        /// The model file.
        path: PathBuf,
        /// The joint's name.
        joint: String,
        /// What is wrong with it, with the values found.
        problem: String,
    },
    /// A link exists but breaks the convention (mass, inertia, placement).
    #[error("{path}: link `{link}`: {problem}")]
    BadLink {
        /// The model file.
        path: PathBuf,
        /// The link's name.
        link: String,
        /// What is wrong with it, with the values found.
        problem: String,
    },
    /// The two anchor frames of a loop closure do not coincide in the model's
    /// zero configuration.
    #[error(
        "{path}: loop closure of leg {leg}: link `{rod_tip}` and link `{platform_anchor}` are {gap_m:.3e} m apart in the zero configuration (must coincide within {tolerance_m:.0e} m)"
    )]
    ClosureGap {
        /// The model file.
        path: PathBuf,
        /// Leg number, 1 to 6.
        leg: usize,
        /// The rod-side anchor link.
        rod_tip: String,
        /// The platform-side anchor link.
        platform_anchor: String,
        /// Distance between the two anchors [m].
        gap_m: f64,
        /// Allowed distance [m].
        tolerance_m: f64,
    },
}

/// Kinematics that has no valid answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum KinematicsError {
    /// Newton–Raphson did not reach the tolerance within the iteration limit.
    #[error(
        "forward kinematics did not converge: leg-length residual {residual_m:.3e} m after {iterations} iterations"
    )]
    NotConverged {
        /// Iterations done.
        iterations: usize,
        /// Largest leg-length residual left [m].
        residual_m: f64,
    },
    /// The Jacobian is singular or too badly conditioned to trust a solution.
    #[error("singular pose: Jacobian condition number {condition:.3e} exceeds {limit:.1e}")]
    Singular {
        /// Condition number found.
        condition: f64,
        /// Largest accepted.
        limit: f64,
    },
    /// The solution is not the rig's assembly mode (platform below the base, or
    /// turned over), so it is not a pose the rig can have.
    #[error("forward kinematics converged to another assembly mode ({why})")]
    OtherAssemblyMode {
        /// What gives it away.
        why: String,
    },
    /// An input is not a finite number.
    #[error("non-finite input: {what}")]
    NotFinite {
        /// Which input.
        what: String,
    },
    /// A pose outside the rig's workspace.
    #[error("pose unreachable: {}", describe(.violations))]
    Unreachable {
        /// Every limit violated, with by how much (negative margin, [m] or [rad]).
        violations: Vec<(Limit, f64)>,
    },
}

fn describe(violations: &[(Limit, f64)]) -> String {
    violations
        .iter()
        .map(|(limit, margin)| format!("{limit} exceeded by {}", limit.format_amount(-margin)))
        .collect::<Vec<_>>()
        .join("; ")
}

/// A payload mass the model cannot be given.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PayloadError {
    /// Not a finite mass within 0…[`MAX_BODY_MASS`](crate::urdf::MAX_BODY_MASS).
    #[error(
        "{} kg is not a payload mass (finite, 0…{} kg)",
        crate::urdf::validate::number(*mass_kg),
        crate::urdf::MAX_BODY_MASS
    )]
    NotAMass {
        /// The mass asked for [kg].
        mass_kg: f64,
    },
    /// The model has no payload body whose shape could be scaled.
    #[error("the model has no payload body to scale to {mass_kg} kg")]
    NoPayload {
        /// The mass asked for [kg].
        mass_kg: f64,
    },
}
