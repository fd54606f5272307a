//! The Rapier plant: the rig as rigid bodies with impulse joints, the six
//! loops closed by spherical joints, f64 throughout (`rapier3d-f64`).
//!
//! Bodies: the fixed base, the platform (carrying the payload as additional
//! mass properties, so it can be swapped at run time), and per leg a barrel on
//! a universal joint at the base and a rod on a prismatic joint in the barrel,
//! its tip on a spherical joint at the platform. Everything comes from the
//! [`Geometry`](stewart_model::geometry::Geometry) loaded from the URDF. No
//! colliders: the rig's parts never touch, and the end stops are joint limits.
//!
//! The axial leg force acts between barrel and rod: its held part as an
//! external force pair at each body's centre of mass (both lie on the leg
//! axis, so the line of action is the leg's), its spring part as the
//! prismatic joint's force-based motor, which Rapier's solver treats
//! implicitly. An explicit spring held over a 1 ms step is unstable at these
//! stiffnesses (the step map grows by `√(1 + (ωh)²/2)` per step, ω ≈ 600 rad/s),
//! so the implicit motor is the stable choice. Measured cost: the motor's
//! soft-constraint formulation makes the springs about 12% softer than
//! nominal (compliance modes ring 5–6% low, tests/plants.rs).

mod convert;
mod mechanics;

pub use mechanics::{RapierMechanics, RapierSettings};
