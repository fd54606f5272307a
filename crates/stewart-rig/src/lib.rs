//! The bench's hardware boundary: the [`Rig`](rig::Rig) trait that simulated
//! plants and real valve cards implement, the [`Controller`](controller::Controller)
//! trait, the one [step loop](step_loop) every run uses, the
//! [safety supervisor](supervisor) that wraps any rig, its
//! [lifecycle](lifecycle) as data, and the wall-clock [pacer](pacer).
//!
//! Plain data crosses the boundaries: a [`SensorSample`](sample::SensorSample)
//! in, a [`ValveCommand`](sample::ValveCommand) out. Nothing here knows about a
//! simulator.
#![warn(missing_docs)]

pub mod channels;
pub mod controller;
pub mod description;
pub mod dummy;
pub mod lifecycle;
pub mod offload;
pub mod pacer;
pub mod rig;
pub mod sample;
pub mod step_loop;
pub mod supervisor;

/// The types most callers need.
pub mod prelude {
    pub use crate::controller::{Controller, Reference, Signals};
    pub use crate::rig::{Lifecycle, Rig, RigError, RigInfo, Severity, Tick};
    pub use crate::sample::{SampleFields, SensorSample, ValveCommand};
    pub use crate::step_loop::{LoopConfig, NoObserver, Observer, RunOutcome, RunReport, run};
    pub use crate::supervisor::{SafetyConfig, SafetyEvent, Supervisor};
}
