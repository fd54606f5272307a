//! Geometry and kinematics of a hydraulic 6-6 Stewart platform.
//!
//! The rig is loaded from a URDF that follows the loop-closure convention of
//! [`urdf`]; [`kinematics`] maps poses to leg lengths and back, and
//! [`workspace`] says which poses the rig can reach and what stops it.
//!
//! All quantities are SI: m, kg, s, rad. Angles follow the motion-simulator
//! convention (roll about x, pitch about y, yaw about z, `R = Rz·Ry·Rx`).
//!
//! ```
//! use stewart_model::prelude::*;
//! let geometry = stewart_model::urdf::load(std::path::Path::new(
//!     concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/reference-rig.urdf"),
//! ))?;
//! let lengths = leg_lengths(&geometry, &geometry.neutral_pose);
//! let back = ForwardKinematics::default().solve(&geometry, &lengths, &geometry.neutral_pose)?;
//! assert!((back.pose.position - geometry.neutral_pose.position).norm() < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![warn(missing_docs)]

pub mod dynamics;
pub mod error;
pub mod geometry;
pub mod inertia;
pub mod kinematics;
pub mod layout;
pub mod pose;
pub mod reference;
pub mod urdf;
pub mod workspace;

/// The types and functions most callers need.
pub mod prelude {
    pub use crate::error::{KinematicsError, ModelError, PayloadError};
    pub use crate::geometry::{Geometry, LEG_COUNT, Leg};
    pub use crate::kinematics::{ForwardKinematics, leg_jacobian, leg_lengths, leg_rates};
    pub use crate::pose::{Pose, Twist};
    pub use crate::workspace::{Axis, Limit, check_reachable, single_axis_excursions};
}
