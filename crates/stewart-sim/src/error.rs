//! Errors of the simulated plants.

/// A simulation that cannot go on.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SimError {
    /// A state variable became NaN or infinite.
    #[error("plant state is not finite at t = {time_s:.6} s ({what})")]
    NotFinite {
        /// Simulated time [s].
        time_s: f64,
        /// Which variable.
        what: String,
    },
    /// The leg-space model is singular at the current pose.
    #[error("leg-space model singular at t = {time_s:.6} s: {source}")]
    Singular {
        /// Simulated time [s].
        time_s: f64,
        /// The model's error.
        source: stewart_model::error::KinematicsError,
    },
    /// A configuration value out of its range.
    #[error("{field} = {value}: {why}")]
    BadParameter {
        /// The field.
        field: &'static str,
        /// The value given.
        value: f64,
        /// What it must be.
        why: &'static str,
    },
    /// The rig description does not fit the plant, e.g. a length channel
    /// whose range falls short of the model's stroke.
    #[error("{0}")]
    RigDescription(String),
}
