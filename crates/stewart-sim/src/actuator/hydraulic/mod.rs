//! The servo-hydraulic legs: per leg a two-stage servo valve, a
//! double-acting cylinder with leakage, friction and end cushions; one
//! supply (pump, relief, accumulator) shared by the six. The plant's input is
//! the valve current; the legs push the mechanics with their oil force.
//!
//! Pressures are absolute inside this module; the model file gives supply
//! settings as gauge pressures, as a pressure gauge reads them.

pub mod circuit;
pub mod cylinder;
pub mod fault;
pub mod friction;
pub mod oil;
pub mod orifice;
pub mod paper;
pub mod parameters;
pub mod supply;
pub mod valve;

pub use circuit::{HydraulicActuators, HydraulicTruth, OilInventory};
pub use fault::HydraulicFault;
pub use parameters::{HydraulicParameters, HydraulicsFileError};
