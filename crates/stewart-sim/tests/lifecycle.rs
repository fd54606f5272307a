//! The simulated rig follows the rig lifecycle of `stewart-rig`: every call
//! in every state, allowed or refused as the table says (issue 17).

mod common;

use stewart_rig::lifecycle::check_conformance;
use stewart_sim::actuator::hydraulic::HydraulicParameters;
use stewart_sim::rig::{ActuatorChoice, SimRigBuilder};

#[test]
fn the_simulated_rigs_follow_the_lifecycle_table() {
    let g = common::rig();
    check_conformance(|| SimRigBuilder::new(&g).build_unsupervised().unwrap());
    let hydraulic = ActuatorChoice::Hydraulic(Box::new(HydraulicParameters::reference()));
    check_conformance(|| {
        SimRigBuilder::new(&g)
            .actuators(hydraulic.clone())
            .build_unsupervised()
            .unwrap()
    });
}
