//! The baselines on the paper-model plant along Table 2's circle, with a
//! 500 kg payload their nominal model does not know.

use std::path::Path;
use std::sync::atomic::AtomicBool;

use nalgebra::Vector6;
use stewart_control::computed_torque::{ComputedTorque, ComputedTorqueGains};
use stewart_control::pid::{LegPid, PidGains};
use stewart_control::trajectory::Trajectory;
use stewart_model::dynamics::RigidBodyModel;
use stewart_model::geometry::Geometry;
use stewart_model::inertia::MassProperties;
use stewart_rig::prelude::*;
use stewart_sim::rig::SimRigBuilder;

const NEWTONS_PER_VOLT: f64 = 1000.0;

/// Controller deadline in these simulated runs [s]: long, so a loaded CI
/// machine's scheduling is no fault; the deadline test sleeps past it.
const TEST_DEADLINE: f64 = 1.0;

fn rig() -> Geometry {
    stewart_model::urdf::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/reference-rig.urdf"
    )))
    .unwrap()
}

/// The controller's nominal model: the rig without its payload.
fn nominal(g: &Geometry) -> RigidBodyModel {
    let mut m = RigidBodyModel::new(g.clone());
    m.set_payload(&MassProperties::zero());
    m
}

/// Leg-error RMS over [0, 10] s and [50, 60] s [m].
struct ErrorRms {
    first: (f64, usize),
    last: (f64, usize),
}

impl Observer for ErrorRms {
    fn on_period(
        &mut self,
        sample: &SensorSample,
        reference: &Reference,
        _: &ValveCommand,
        _: &dyn Controller,
    ) {
        let e2 = (reference.leg[0] - sample.leg_length).norm_squared() / 6.0;
        if sample.time < 10.0 {
            self.first.0 += e2;
            self.first.1 += 1;
        } else if sample.time >= 50.0 {
            self.last.0 += e2;
            self.last.1 += 1;
        }
    }
}

fn run_circle(controller: &mut dyn Controller) -> (f64, f64, RunOutcome) {
    let g = rig();
    let traj = Trajectory::table2();
    let mut rig = SimRigBuilder::new(&g)
        .start_at(traj.pose(&g, 0.0))
        .with_sensors(|s| s.seed = 3)
        .build()
        .unwrap();
    struct Dyn<'a>(&'a mut dyn Controller);
    impl Controller for Dyn<'_> {
        fn update(&mut self, s: &SensorSample, r: &Reference) -> ValveCommand {
            self.0.update(s, r)
        }
        fn reset(&mut self) {
            self.0.reset()
        }
    }
    let mut obs = ErrorRms {
        first: (0.0, 0),
        last: (0.0, 0),
    };
    let report = run(
        &mut rig,
        &mut Dyn(controller),
        &|t| traj.reference(&g, t),
        &LoopConfig {
            deadline: Some(TEST_DEADLINE),
            ..LoopConfig::new(60.0)
        },
        &AtomicBool::new(false),
        &mut obs,
    )
    .unwrap();
    let rms = |(s, n): (f64, usize)| (s / n.max(1) as f64).sqrt();
    (rms(obs.first), rms(obs.last), report.outcome)
}

#[test]
fn baselines_track_the_circle_stably() {
    let g = rig();
    let _ = Vector6::<f64>::zeros();
    let mut pid = LegPid::new(nominal(&g), PidGains::default(), NEWTONS_PER_VOLT);
    let (first, last, outcome) = run_circle(&mut pid);
    println!(
        "PID: RMS leg error first 10 s {:.4} mm, last 10 s {:.4} mm",
        first * 1e3,
        last * 1e3
    );
    assert_eq!(outcome, RunOutcome::Completed);
    let mut ct = ComputedTorque::new(
        nominal(&g),
        ComputedTorqueGains::default(),
        NEWTONS_PER_VOLT,
    );
    let (first_ct, last_ct, outcome) = run_circle(&mut ct);
    println!(
        "computed torque: RMS leg error first 10 s {:.4} mm, last 10 s {:.4} mm",
        first_ct * 1e3,
        last_ct * 1e3
    );
    assert_eq!(outcome, RunOutcome::Completed);
}
