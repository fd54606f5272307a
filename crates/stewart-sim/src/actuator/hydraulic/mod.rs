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

use nalgebra::Vector6;

use super::Actuators;
use crate::error::SimError;
use crate::mechanics::{LegDrive, LegMotion};

impl Actuators for HydraulicActuators {
    fn drive(&self, legs: &LegMotion) -> LegDrive {
        HydraulicActuators::drive(self, legs)
    }

    fn advance(
        &mut self,
        input: &Vector6<f64>,
        before: &LegMotion,
        after: &LegMotion,
        dt: f64,
    ) -> Result<(), SimError> {
        HydraulicActuators::advance(self, input, before, after, dt)
    }

    fn leg_forces(&self, _legs: &LegMotion) -> Vector6<f64> {
        HydraulicActuators::leg_forces(self)
    }

    fn leg_stiffness(&self, legs: &LegMotion) -> Vector6<f64> {
        Vector6::from_fn(|i, _| self.stiffness(i, legs.length[i]))
    }

    fn actuator_state(&self, legs: &LegMotion) -> (Vector6<f64>, Vector6<f64>) {
        let rate = self.force_rate();
        let mut position = legs.length;
        let mut velocity = legs.rate;
        for i in 0..6 {
            let k = self.stiffness(i, legs.length[i]);
            position[i] += self.oil_force(i) / k;
            velocity[i] += rate[i] / k;
        }
        (position, velocity)
    }

    fn hydraulics(&self, legs: &LegMotion) -> Option<HydraulicTruth> {
        Some(self.truth(legs))
    }

    fn inject(&mut self, fault: &HydraulicFault) -> bool {
        HydraulicActuators::inject(self, fault);
        true
    }

    fn has_supply_dump(&self) -> bool {
        true
    }

    fn dump_supply(&mut self) -> bool {
        self.dump();
        true
    }
}
