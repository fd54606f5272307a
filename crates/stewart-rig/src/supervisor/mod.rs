//! The safety supervisor: a [`Rig`](crate::rig::Rig) that wraps any rig and
//! sits between the controller and the valves.
//!
//! On every command: non-finite values are a fault; saturation to the D/A's
//! range; a slew limit. On every sample: range, jump, stuck and dropout
//! checks; the length reading's change against the rate reading's integral
//! (a frozen transducer repeats both); leg speed; stroke soft limits with the
//! braking distance `q̇²/(2 a_brake)` looked ahead; and, given the
//! commanded lengths ([`Supervisor::follow`]), the following error. The
//! first fault latches; the loop then parks (a controlled move to the
//! settled position) or, when a leg's sensor itself is bad, brakes (that
//! leg on the last good command, the others held still). A leg that does
//! not follow the parking move has lost its valve: on a rig with a supply
//! dump the supervisor dumps the supply and centres every valve, and the
//! platform settles onto an end cushion of the free leg; on others it stops. Dropping the supervisor deactivates the
//! rig, which writes zero to every valve: on exit, on panic (unwinding) and
//! after Ctrl-C alike.

mod config;
mod event;
mod parking;
mod supervisor_rig;
#[cfg(test)]
mod tests;

pub use config::SafetyConfig;
pub use event::{FaultReason, SafetyEvent};
pub use supervisor_rig::{CommandLimits, Supervisor};
