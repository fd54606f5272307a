//! The scenario's built-in controller, with the nominal model it may know.

use stewart_control::adaptive::{AdaptiveBackstepping, Estimates};
use stewart_control::computed_torque::{ComputedTorque, ComputedTorqueGains};
use stewart_control::pid::LegPid;
use stewart_model::dynamics::{InertialParameters, RigidBodyModel};
use stewart_model::inertia::MassProperties;
use stewart_rig::controller::Controller;

use crate::scenario::{ControllerKind, Scenario};

/// The controller `scenario` names, built from its gains and the nominal
/// model it may know (the payload only where the scenario says it is known).
pub fn controller_for(scenario: &Scenario) -> Box<dyn Controller> {
    let g = &scenario.geometry;
    let mut nominal = RigidBodyModel::new(g.clone());
    if !scenario.payload_known {
        nominal.set_payload(&MassProperties::zero());
    }
    match scenario.controller {
        ControllerKind::Pid => Box::new(LegPid::new(
            nominal,
            scenario.pid_gains,
            scenario.newtons_per_volt,
        )),
        ControllerKind::ComputedTorque => Box::new(ComputedTorque::new(
            nominal,
            ComputedTorqueGains::default(),
            scenario.newtons_per_volt,
        )),
        ControllerKind::AdaptiveBackstepping => {
            // The rig's rated actuator figures, from its description.
            let rating = &scenario.rig.rating;
            let initial = Estimates::uniform(
                nominal.parameters().theta,
                rating.leg_stiffness * scenario.stiffness_estimate_factor,
                rating.actuator_inertia,
                rating.actuator_damping,
            );
            // Adaptation rates scale with the rig's rated parameters (its model
            // file's own payload), not with the scenario's true one.
            let rated = InertialParameters::from_geometry(&scenario.rated_geometry).theta;
            Box::new(AdaptiveBackstepping::new(
                g.clone(),
                scenario.adaptive_gains,
                initial,
                &rated,
                scenario.newtons_per_volt,
            ))
        }
    }
}
