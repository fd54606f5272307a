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
//! The axial leg force acts between barrel and rod: its value at the
//! step's start as an external force pair at each body's centre of mass
//! (both lie on the leg axis, so the line of action is the leg's), its
//! change over the step through the spring as the prismatic joint's
//! force-based motor, which Rapier's solver treats implicitly. An explicit
//! spring held over a 1 ms step is unstable at these stiffnesses (the step
//! map grows by `√(1 + (ωh)²/2)` per step, ω ≈ 600 rad/s), so the implicit
//! motor is the stable choice; the compliance modes ring within 0.5% of
//! `√(K/m)` and decay with the backward-Euler step's numerical damping,
//! `ζ ≈ ωh/2` per substep: 1.1% at the 88 rad/s modes, up to 7% at 600 rad/s
//! with 0.25 ms substeps, where the paper model's springs have none
//! (tests/plants.rs).
//!
//! The closed loops need several Gauss–Seidel passes per substep
//! ([`RapierSettings::pgs_iterations`]): with one, the joints carry a
//! standing error that made the legs hold the platform with 12% more force
//! than its weight needs.

mod convert;
mod mechanics;

pub use mechanics::{RapierMechanics, RapierSettings};
