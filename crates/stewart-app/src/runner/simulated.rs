//! The scenario's simulated rig: its mechanics, actuators, sensors and
//! period through [`SimRigBuilder`], its faults scheduled.

use anyhow::Result;
use stewart_sim::actuator::PaperActuatorParameters;
use stewart_sim::analytic::AnalyticSettings;
use stewart_sim::rapier::RapierSettings;
use stewart_sim::rig::{ActuatorChoice, MechanicsChoice, SimRigBuilder, SimulatedRig};

use crate::scenario::{ActuatorKind, MechanicsKind, Scenario};

/// The builder of `scenario`'s rig, started at the trajectory's first pose.
pub fn rig_builder(scenario: &Scenario) -> SimRigBuilder {
    let g = &scenario.geometry;
    let mechanics = match scenario.mechanics {
        MechanicsKind::Rapier => MechanicsChoice::Rapier(RapierSettings::default()),
        MechanicsKind::Analytic => MechanicsChoice::Analytic(AnalyticSettings::default()),
    };
    let actuators = match &scenario.actuator {
        // The simulated paper actuators are built exactly to the rig's rating.
        ActuatorKind::Paper => {
            ActuatorChoice::Paper([PaperActuatorParameters::rated(&scenario.rig.rating); 6])
        }
        ActuatorKind::Hydraulic(parameters) => ActuatorChoice::Hydraulic(parameters.clone()),
    };
    SimRigBuilder::new(g)
        .rig(scenario.rig.clone())
        .start_at(scenario.trajectory.pose(g, 0.0))
        .mechanics(mechanics)
        .actuators(actuators)
        .with_sensors(|s| {
            s.noise_volts = scenario.sensor_noise;
            s.delay_samples = scenario.sensor_delay;
            s.dropout_probability = scenario.dropout;
            s.seed = scenario.seed;
        })
        .period(scenario.period)
}

/// `scenario`'s simulated rig, without its supervisor, faults scheduled.
///
/// # Errors
/// When the plant cannot be built (bad parameters, a load the supply cannot
/// hold) or a fault does not fit it.
pub fn simulated_rig(scenario: &Scenario) -> Result<SimulatedRig> {
    let mut rig = rig_builder(scenario).build_unsupervised()?;
    for f in &scenario.faults {
        rig.schedule_fault(f.at, f.fault)?;
    }
    Ok(rig)
}
