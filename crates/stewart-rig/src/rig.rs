//! The hardware interface and its lifecycle.
//!
//! Each call in each state, and where it leads (– refused with
//! [`RigError::Lifecycle`], the state unchanged):
//!
//! | call | `Unconfigured` | `Inactive` | `Active` | `Parking` | `Finalized` |
//! |---|---|---|---|---|---|
//! | `configure` | `Inactive` | `Inactive` | – | – | – |
//! | `activate` | – | `Active` | – | – | – |
//! | `read` | – | yes (sensors live) | yes | yes | – |
//! | `write` | – | – | yes | yes (the supervisor's parking move) | – |
//! | `wait` | – | – | yes | yes | – |
//! | `park` | – | – | `Parking` | – | – |
//! | `deactivate` | – | `Inactive` | `Inactive` | `Inactive` | – |
//! | `shutdown` | `Finalized` | `Finalized` | – | – | – |
//!
//! `deactivate` always writes zero to every channel; `shutdown` releases the
//! hardware and allows nothing after it. The table is data
//! ([`crate::lifecycle::transition`]), which every implementation asks, and
//! [`crate::lifecycle::check_conformance`] tests an implementation against it.

use crate::sample::{SampleFields, SensorSample, ValveCommand};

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
    /// The controller needs a sample field the rig does not provide;
    /// found before the rig is configured, so no output has moved.
    #[error(
        "the controller needs `SensorSample::{field}`, which this rig does not provide \
         (refused before the rig was configured)"
    )]
    MissingSignal {
        /// The field, by its name in `SensorSample`.
        field: &'static str,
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
            RigError::Lifecycle { .. } | RigError::MissingSignal { .. } => Severity::Stop,
            RigError::Hardware { severity, .. } => *severity,
        }
    }
}

/// What [`Rig::wait`] woke for: the start of a control period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tick {
    /// Time of the period's start on the rig's clock [s] (simulated time, or
    /// the wall clock since activation).
    pub time: f64,
    /// Whole periods that passed unserved before this one (0 when on time).
    pub missed: u64,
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
    /// The optional sample fields the rig fills.
    pub provides: SampleFields,
    /// Whether the rig can dump its supply ([`Rig::dump_supply`]).
    pub supply_dump: bool,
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
    /// advances the physics by one period in simulation) and says which.
    ///
    /// # Errors
    /// [`RigError`] when the rig fails meanwhile.
    fn wait(&mut self) -> Result<Tick, RigError>;

    /// `Active → Parking`: the caller will now drive the parking move.
    ///
    /// # Errors
    /// [`RigError::Lifecycle`] from another state.
    fn park(&mut self) -> Result<(), RigError>;

    /// `Inactive | Active | Parking → Inactive`, writing zero to every
    /// channel.
    ///
    /// # Errors
    /// [`RigError`] when zero cannot be written.
    fn deactivate(&mut self) -> Result<(), RigError>;

    /// `Unconfigured | Inactive → Finalized`: releases the hardware.
    ///
    /// # Errors
    /// [`RigError::Lifecycle`] from another state (deactivate first).
    fn shutdown(&mut self) -> Result<(), RigError>;

    /// Opens the supply's dump (or shut-off) valve and stops the pump, for a
    /// leg that cannot be driven: the legs lose their drive and the platform
    /// sinks through the valves onto the cylinders' end cushions. Latches
    /// until the rig is restarted. Only rigs with
    /// [`RigInfo::supply_dump`] have one.
    ///
    /// Every rig implements it, so that no wrapper can forget to pass it on;
    /// one without a dump valve returns [`RigError::Hardware`].
    ///
    /// # Errors
    /// [`RigError::Hardware`] (severity [`Severity::Stop`]) on a rig without
    /// one, or when the output cannot be set.
    fn dump_supply(&mut self) -> Result<(), RigError>;
}

/// A borrowed rig is a rig: the caller keeps it, to read what it recorded
/// (a pacer's jitter, a simulation's truth) after the loop.
impl<R: Rig + ?Sized> Rig for &mut R {
    fn info(&self) -> RigInfo {
        (**self).info()
    }
    fn state(&self) -> Lifecycle {
        (**self).state()
    }
    fn configure(&mut self) -> Result<(), RigError> {
        (**self).configure()
    }
    fn activate(&mut self) -> Result<(), RigError> {
        (**self).activate()
    }
    fn read(&mut self) -> Result<SensorSample, RigError> {
        (**self).read()
    }
    fn write(&mut self, command: &ValveCommand) -> Result<(), RigError> {
        (**self).write(command)
    }
    fn wait(&mut self) -> Result<Tick, RigError> {
        (**self).wait()
    }
    fn park(&mut self) -> Result<(), RigError> {
        (**self).park()
    }
    fn deactivate(&mut self) -> Result<(), RigError> {
        (**self).deactivate()
    }
    fn shutdown(&mut self) -> Result<(), RigError> {
        (**self).shutdown()
    }
    fn dump_supply(&mut self) -> Result<(), RigError> {
        (**self).dump_supply()
    }
}
