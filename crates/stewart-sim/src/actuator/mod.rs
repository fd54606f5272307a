//! The actuator side of a plant, behind one trait: the paper's eq. (1b)
//! ([`PaperActuator`]) and the servo-hydraulic legs ([`hydraulic`]).

pub mod hydraulic;
mod paper;

use nalgebra::Vector6;

use crate::error::SimError;
use crate::mechanics::{LegDrive, LegMotion};
use hydraulic::{HydraulicFault, HydraulicTruth};

pub use paper::{PaperActuator, PaperActuatorParameters};

/// The actuator side of a plant: turns its input (per leg, in the unit the
/// servo amplifier delivers) into what drives the mechanics.
pub trait Actuators {
    /// What drives the mechanics over the next step from `legs`.
    fn drive(&self, legs: &LegMotion) -> LegDrive;

    /// Advances by `dt` [s] with `input` held, the legs having moved from
    /// `before` to `after` in the mechanics' step.
    ///
    /// # Errors
    /// [`SimError`] when the state stops being finite.
    fn advance(
        &mut self,
        input: &Vector6<f64>,
        before: &LegMotion,
        after: &LegMotion,
        dt: f64,
    ) -> Result<(), SimError>;

    /// Axial leg forces [N] at `legs`.
    fn leg_forces(&self, legs: &LegMotion) -> Vector6<f64>;

    /// Leg stiffness `K` [N/m] at `legs`.
    fn leg_stiffness(&self, legs: &LegMotion) -> Vector6<f64>;

    /// Actuator positions `qm` [m] and velocities `q̇m` [m/s] at `legs`.
    fn actuator_state(&self, legs: &LegMotion) -> (Vector6<f64>, Vector6<f64>);

    /// The hydraulic state, where there is one.
    fn hydraulics(&self, legs: &LegMotion) -> Option<HydraulicTruth>;

    /// Injects a hydraulic fault; false where there are no hydraulics.
    fn inject(&mut self, fault: &HydraulicFault) -> bool;

    /// Whether there is a supply to dump (a hydraulic power unit).
    fn has_supply_dump(&self) -> bool {
        false
    }

    /// Opens the supply's dump valve and stops the pump; false where there
    /// is no supply to dump.
    fn dump_supply(&mut self) -> bool {
        false
    }
}
