//! Controllers of the Stewart bench behind the
//! [`Controller`](stewart_rig::controller::Controller) trait.
//!
//! - [`projection`]: the smooth projection of the seed paper's Section III;
//! - [`pid`]: independent per-leg PID with gravity feedforward, the baseline
//!   rigs ship with;
//! - [`computed_torque`]: computed torque on the rated model, with integral action;
//! - [`length_filter`]: leg lengths from the length and rate channels;
//! - [`deflection`]: `z1` and `ż1` from a hydraulic rig's chamber pressures.
#![warn(missing_docs)]

pub mod adaptive;
pub mod computed_torque;
pub mod deflection;
pub mod estimator;
pub mod jet;
pub mod length_filter;
pub mod pid;
pub mod pose_table;
pub mod projection;
pub mod trajectory;
