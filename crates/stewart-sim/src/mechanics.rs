//! The mechanical part of a plant: platform, payload and legs driven by the
//! six axial leg forces. Implemented by the Rapier multibody
//! ([`crate::rapier::RapierMechanics`]) and the analytic leg-space model
//! ([`crate::analytic::AnalyticMechanics`]).

use nalgebra::Vector6;
use stewart_model::inertia::MassProperties;
use stewart_model::pose::{Pose, Twist};

use crate::error::SimError;

/// Leg lengths and rates as the mechanics has them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegMotion {
    /// Leg lengths, joint centre to joint centre [m].
    pub length: Vector6<f64>,
    /// Leg extension rates [m/s].
    pub rate: Vector6<f64>,
}

/// What drives the legs over one step: per leg the axial force
/// `f = force + stiffness · (reference_length + reference_rate · t − q)` [N],
/// `t` the time into the step, positive extending, acting between barrel
/// and rod. The spring part is integrated implicitly (stiff legs at tens of
/// MN/m need that at a millisecond step); the rest is held over the step.
/// The moving anchor is the hydraulic leg's oil column, which the valve
/// keeps filling while the leg moves: held still, it would take
/// `K_h q̇ h` ≈ 4 kN out of the force at 0.16 m/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegDrive {
    /// Force held over the step [N].
    pub force: Vector6<f64>,
    /// Spring stiffness [N/m]; zero for a pure force.
    pub stiffness: Vector6<f64>,
    /// Length the spring pulls towards at the step's start [m].
    pub reference_length: Vector6<f64>,
    /// Rate at which that length moves over the step [m/s].
    pub reference_rate: Vector6<f64>,
}

impl LegDrive {
    /// Pure forces `force` [N], no spring.
    pub fn force(force: Vector6<f64>) -> Self {
        Self {
            force,
            stiffness: Vector6::zeros(),
            reference_length: Vector6::zeros(),
            reference_rate: Vector6::zeros(),
        }
    }

    /// A spring of `stiffness` [N/m] towards `reference_length` [m] plus
    /// `force` [N].
    pub fn spring(
        force: Vector6<f64>,
        stiffness: Vector6<f64>,
        reference_length: Vector6<f64>,
    ) -> Self {
        Self {
            force,
            stiffness,
            reference_length,
            reference_rate: Vector6::zeros(),
        }
    }

    /// The axial forces [N] at leg lengths `q` [m], `t` [s] into the step.
    pub fn forces_at(&self, q: &Vector6<f64>, t: f64) -> Vector6<f64> {
        let anchor = self.reference_length + self.reference_rate * t;
        self.force + self.stiffness.component_mul(&(anchor - q))
    }
}

/// A rigid-body simulation of the rig driven by axial leg forces.
pub trait Mechanics {
    /// Advances by `dt` [s] under `drive`.
    ///
    /// # Errors
    /// [`SimError`] when the state stops being finite or the model breaks down.
    fn step(&mut self, drive: &LegDrive, dt: f64) -> Result<(), SimError>;

    /// Leg lengths and rates now.
    fn legs(&self) -> LegMotion;

    /// Platform pose now.
    fn pose(&self) -> Pose;

    /// Platform twist now.
    fn twist(&self) -> Twist;

    /// Largest loop-closure gap [m] (0 where closures are exact).
    fn closure_gap(&self) -> f64;

    /// Replaces the payload (mass properties in the platform frame).
    fn set_payload(&mut self, payload: &MassProperties);
}
