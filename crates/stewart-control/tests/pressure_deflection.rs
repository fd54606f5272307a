//! On the hydraulic rig, which has no deflection transducers, the leg force
//! and `z1` come from the 12-bit chamber pressures through the estimator
//! in `stewart-control`; the adaptive controller declares what it needs
//! accordingly (issue 14, point 1).

use std::path::Path;
use std::sync::atomic::AtomicBool;

use nalgebra::Vector6;
use stewart_control::adaptive::{AdaptiveBackstepping, AdaptiveGains, Estimates};
use stewart_control::deflection::{CylinderRating, DeflectionEstimator};
use stewart_model::dynamics::InertialParameters;
use stewart_model::geometry::Geometry;
use stewart_rig::description::RigDescription;
use stewart_rig::prelude::*;
use stewart_sim::actuator::hydraulic::HydraulicParameters;
use stewart_sim::rig::{ActuatorChoice, SimRigBuilder};

fn rig() -> Geometry {
    stewart_model::urdf::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/reference-rig.urdf"
    )))
    .unwrap()
}

/// The estimator as the rig file rates the cylinders.
fn estimator() -> (DeflectionEstimator, CylinderRating) {
    let rating = RigDescription::reference().rating;
    let (bore, rod) = rating
        .cylinder
        .expect("the hydraulic rig rates its cylinders");
    let cylinder = CylinderRating::from_diameters(bore, rod, rating.leg_stiffness);
    (DeflectionEstimator::new(cylinder, 200.0), cylinder)
}

fn hydraulic() -> SimRigBuilder {
    SimRigBuilder::new(&rig()).actuators(ActuatorChoice::Hydraulic(Box::new(
        HydraulicParameters::reference(),
    )))
}

#[test]
fn the_oil_force_from_the_pressures_is_within_their_resolution() {
    let (mut estimator, cylinder) = estimator();
    let mut sim = hydraulic().build_unsupervised().unwrap();
    sim.configure().unwrap();
    sim.activate().unwrap();
    let hold = sim.hold_command();
    let mut worst: f64 = 0.0;
    for k in 0..500 {
        let mut command = hold;
        command.volts += Vector6::repeat(0.3 * (k as f64 * 0.02).sin());
        sim.write(&command).unwrap();
        sim.wait().unwrap();
        let sample = sim.read().unwrap();
        assert!(sample.deflection.is_none());
        let (z1, _) = estimator.update(&sample).unwrap();
        let h = sim.truth().hydraulics.unwrap();
        let truth = cylinder.oil_force(&[h.pressure_a, h.pressure_b]);
        worst = worst.max((z1 * cylinder.stiffness - truth).amax());
    }
    // A count is 7.8 kPa; with the 8 kPa of noise, three counts on each of
    // the two chambers of a 3.1e-3 m² piston are under 150 N.
    println!("worst oil-force error from the pressures: {worst:.1} N");
    assert!(worst < 150.0, "{worst} N");
}

#[test]
fn the_adaptive_controller_asks_for_pressures_when_it_estimates_from_them() {
    let g = rig();
    let theta = InertialParameters::from_geometry(&g).theta;
    let initial = Estimates::uniform(theta, 4e7, 20.0, 4000.0);
    let make = || {
        AdaptiveBackstepping::new(
            g.clone(),
            AdaptiveGains::default(),
            initial.clone(),
            &theta,
            150_000.0,
        )
    };
    let still = |t: f64| {
        let q = stewart_model::kinematics::leg_lengths(&g, &g.neutral_pose);
        let zero = Vector6::zeros();
        Reference {
            time: t,
            leg: [q, zero, zero, zero, zero],
        }
    };
    let fly = |controller: &mut AdaptiveBackstepping| {
        let mut rig = Supervisor::new(
            hydraulic().build_unsupervised().unwrap(),
            SafetyConfig::default(),
        );
        run(
            &mut rig,
            controller,
            &still,
            &LoopConfig::new(0.05),
            &AtomicBool::new(false),
            &mut NoObserver,
        )
    };
    let e = fly(&mut make()).unwrap_err();
    assert!(
        matches!(
            e,
            RigError::MissingSignal {
                field: "deflection"
            }
        ),
        "{e}"
    );
    let mut with_pressures = make().with_pressure_deflection(estimator().0);
    assert!(with_pressures.needs().pressure && !with_pressures.needs().deflection);
    let report = fly(&mut with_pressures).unwrap();
    // It runs on what the rig gives; how well is the hydraulic issue's.
    assert!(report.periods > 0);
}
