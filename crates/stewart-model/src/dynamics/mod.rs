//! Leg-space rigid-body dynamics `M(q) q̈ + C(q, q̇) q̇ + G(q) = f` (seed paper
//! eq. 1a with `f = K z1`) and its linear-in-parameters regressor.
//!
//! `q` are the six leg lengths [m] and `f` the six actuator forces along the
//! legs [N], positive extending. The model is derived in task space with the
//! platform twist `w = [v; ω]` (base frame) as velocity, `q̇ = J w`, then mapped
//! to leg space with `A = J⁻¹`:
//!
//! ```text
//! M = Aᵀ M_x A,   C = Aᵀ (C_x A + M_x Ȧ),   G = Aᵀ G_x,   Ȧ = −A J̇ A
//! ```
//!
//! Bodies: the platform with its payload as one rigid body (see
//! [`platform`](self::InertialParameters)), and per leg a cylinder turning about
//! its base joint and a rod sliding in it. Legs are modelled spin-free: their
//! angular velocity is `u × u̇`, perpendicular to the leg; the spin about the
//! leg axis that a universal joint imposes when both its angles are non-zero
//! is neglected (its inertia, ½·m·r² of a 45 mm barrel, is about 0.02 kg·m²,
//! against hundreds for the platform).
//!
//! `C_x` is chosen so that `Ṁ_x − 2 C_x` is skew-symmetric (platform: the
//! rigid-body choice; legs: Christoffel symbols of their 3×3 inertia in the
//! anchor position), and the congruence with `A` keeps that property in leg
//! space (Property 2 of the paper). Every term is linear in the parameter
//! vector θ ([`InertialParameters`]), which the regressor exposes.
//!
//! The code is generic over `nalgebra::RealField`, so that time derivatives
//! (for example `Ṁ`) come out exactly with dual numbers (see [`lift`]).

mod leg;
mod lift;
mod model;
mod parameters;
mod platform;
mod simulation;

pub use lift::{lift, lift_along};
pub use model::{LegSpaceTerms, RigidBodyModel, TaskSpaceTerms};
pub use parameters::{
    InertialParameters, LEG_PARAMETERS, PARAMETER_COUNT, PLATFORM_PARAMETERS, Theta,
};
pub use simulation::TaskSpaceDynamics;

/// Standard gravity [m/s²], acting along −z of the base frame.
pub const STANDARD_GRAVITY: f64 = 9.80665;
