//! Simulated Stewart platforms: the Rapier multibody plant and the analytic
//! leg-space plant behind one [`Mechanics`](mechanics::Mechanics) interface,
//! the paper's compliant actuator (eq. 1b), the servo-hydraulic legs, and
//! the rig's sensors.
#![warn(missing_docs)]

pub mod actuator;
pub mod analytic;
pub mod error;
pub mod mechanics;
pub mod plant;
pub mod rapier;
pub mod rig;
pub mod sensors;
