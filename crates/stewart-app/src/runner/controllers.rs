//! The scenario's built-in controller, with the rated model it is given.

use stewart_control::adaptive::{AdaptiveBackstepping, Estimates};
use stewart_control::computed_torque::ComputedTorque;
use stewart_control::pid::LegPid;
use stewart_model::dynamics::RigidBodyModel;
use stewart_rig::controller::Controller;

use crate::scenario::{ControllerKind, Scenario};

/// The controller `scenario` names, built from its gains and its rated
/// model (`[controller] rated_payload_kg`, the rig file's actuator rating),
/// never from the plant.
pub fn controller_for(scenario: &Scenario) -> Box<dyn Controller> {
    let rated = &scenario.rated_geometry;
    let nominal = RigidBodyModel::new(rated.clone());
    match scenario.controller {
        ControllerKind::Pid => Box::new(LegPid::new(
            nominal,
            scenario.pid_gains,
            scenario.newtons_per_volt,
        )),
        ControllerKind::ComputedTorque => Box::new(ComputedTorque::new(
            nominal,
            scenario.ct_gains,
            scenario.newtons_per_volt,
        )),
        ControllerKind::AdaptiveBackstepping | ControllerKind::AdaptiveFixed => {
            // The rig's rated actuator figures, from its description.
            let rating = &scenario.rig.rating;
            let theta = nominal.parameters().theta;
            let initial = Estimates::uniform(
                theta,
                rating.leg_stiffness * scenario.stiffness_estimate_factor,
                rating.actuator_inertia,
                rating.actuator_damping,
            );
            let gains = if scenario.controller == ControllerKind::AdaptiveFixed {
                scenario.adaptive_gains.without_adaptation()
            } else {
                scenario.adaptive_gains
            };
            // Adaptation rates scale with the rated parameters too.
            Box::new(AdaptiveBackstepping::new(
                rated.clone(),
                gains,
                initial,
                &theta,
                scenario.newtons_per_volt,
            ))
        }
    }
}
