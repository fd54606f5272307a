//! The hardware interface and its lifecycle.
//!
//! | state | reached by | `read` | `write` | `wait` |
//! |---|---|---|---|---|
//! | `Unconfigured` | construction | no | no | no |
//! | `Inactive` | `configure`, `deactivate` | yes (sensors live) | zero only | no |
//! | `Active` | `activate` | yes | yes | yes |
//! | `Parking` | `park` | yes | yes (the supervisor's parking move) | yes |
//! | `Finalized` | `shutdown` | no | no | no |
//!
//! `deactivate` always writes zero to every channel first. An implementation
//! returns [`RigError::Lifecycle`] for a call its state does not allow.

use crate::sample::{SensorSample, ValveCommand};

/// Lifecycle state of a rig.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lifecycle {
    /// Built, not yet configured.
    Unconfigured,
    /// Configured, outputs at zero.
    Inactive,
    /// Running: commands reach the valves.
    Active,
    /// Parking after a fault or a stop request.
    Parking,
    /// Shut down; no further calls.
    Finalized,
}

/// What a rig error asks of the caller.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// Failed this time; the next period may succeed (a late sample).
    Retry,
    /// The rig is usable but must not run on: park.
    Park,
    /// The rig is not usable: outputs to zero and stop.
    Stop,
}

/// Errors of a rig.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RigError {
    /// A call the lifecycle state does not allow.
    #[error("{call} not allowed in state {state:?}")]
    Lifecycle {
        /// The call.
        call: &'static str,
        /// The state the rig was in.
        state: Lifecycle,
    },
    /// The hardware (or the simulation behind it) failed.
    #[error("rig hardware: {message}")]
    Hardware {
        /// What failed.
        message: String,
        /// What to do about it.
        severity: Severity,
    },
}

impl RigError {
    /// What the error asks of the caller.
    pub fn severity(&self) -> Severity {
        match self {
            RigError::Lifecycle { .. } => Severity::Stop,
            RigError::Hardware { severity, .. } => *severity,
        }
    }
}

/// Static facts about a rig the supervisor and the loop need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigInfo {
    /// Control period [s].
    pub period: f64,
    /// Shortest leg lengths [m].
    pub length_min: [f64; 6],
    /// Longest leg lengths [m].
    pub length_max: [f64; 6],
    /// Largest command the D/A takes [V].
    pub max_volts: f64,
}

/// A rig: the valve cards of a real platform, or a simulated plant behind the
/// same calls. See the module docs for the lifecycle.
pub trait Rig {
    /// Facts about the rig.
    fn info(&self) -> RigInfo;

    /// The lifecycle state.
    fn state(&self) -> Lifecycle;

    /// `Unconfigured → Inactive`: open the hardware, outputs at zero.
    ///
    /// # Errors
    /// [`RigError`] when the hardware cannot be set up.
    fn configure(&mut self) -> Result<(), RigError>;

    /// `Inactive → Active`.
    ///
    /// # Errors
    /// [`RigError::Lifecycle`] from another state.
    fn activate(&mut self) -> Result<(), RigError>;

    /// Reads the sensors.
    ///
    /// # Errors
    /// [`RigError`]; a [`Severity::Retry`] error means this sample is late or lost.
    fn read(&mut self) -> Result<SensorSample, RigError>;

    /// Writes the valve commands, held until the next write.
    ///
    /// # Errors
    /// [`RigError`] when the command cannot be sent.
    fn write(&mut self, command: &ValveCommand) -> Result<(), RigError>;

    /// Waits for the start of the next control period (sleeps on a real rig,
    /// advances the physics by one period in simulation).
    ///
    /// # Errors
    /// [`RigError`] when the rig fails meanwhile.
    fn wait(&mut self) -> Result<(), RigError>;

    /// `Active → Parking`: the caller will now drive the parking move.
    ///
    /// # Errors
    /// [`RigError::Lifecycle`] from another state.
    fn park(&mut self) -> Result<(), RigError>;

    /// `Active | Parking → Inactive`, writing zero to every channel first.
    ///
    /// # Errors
    /// [`RigError`] when zero cannot be written.
    fn deactivate(&mut self) -> Result<(), RigError>;
}
