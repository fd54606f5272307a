//! The safety supervisor: a [`Rig`](crate::rig::Rig) that wraps any rig and
//! sits between the controller and the valves.
//!
//! On every command: non-finite values are a fault; saturation to the D/A's
//! range; a slew limit. On every sample: range, jump, stuck and dropout
//! checks; leg speed; stroke soft limits with the braking distance
//! `q̇²/(2 a_brake)` looked ahead. The first fault latches; the loop then parks
//! (a controlled move to the settled position) or, when a leg's sensor itself
//! is bad, stops (holds the last good command). Dropping the supervisor
//! deactivates the rig, which writes zero to every valve: on exit, on panic
//! (unwinding) and after Ctrl-C alike.

mod config;
mod event;
mod parking;
mod supervisor_rig;

pub use config::SafetyConfig;
pub use event::{FaultReason, SafetyEvent};
pub use supervisor_rig::{CommandLimits, Supervisor};
