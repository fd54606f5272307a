//! Cost of one controller update at 1 kHz (issue 7): the adaptive
//! backstepping controller and the baselines. Target ≤ 20 µs for the
//! adaptive one. Figures in `benches/README.md`.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector6;
use stewart_control::adaptive::{AdaptiveBackstepping, AdaptiveGains, Estimates};
use stewart_control::pid::{LegPid, PidGains};
use stewart_control::trajectory::Trajectory;
use stewart_model::dynamics::{InertialParameters, RigidBodyModel};
use stewart_model::kinematics::leg_lengths;
use stewart_rig::controller::Controller;
use stewart_rig::sample::SensorSample;

fn controllers(c: &mut Criterion) {
    let g = stewart_model::urdf::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/reference-rig.urdf"
    )))
    .unwrap();
    let traj = Trajectory::table2();
    let t = 12.3;
    let reference = traj.reference(&g, t);
    let q = leg_lengths(&g, &traj.pose(&g, t)) + Vector6::repeat(2e-5);
    let sample = SensorSample {
        time: t,
        leg_length: q,
        leg_rate: reference.leg[1],
        dropped: [false; 6],
        deflection: Some(Vector6::repeat(3.6e-5)),
        deflection_rate: Some(Vector6::zeros()),
        chamber_pressure: None,
        supply_pressure: None,
    };
    let theta = InertialParameters::from_geometry(&g).theta;
    let initial = Estimates::uniform(theta, 2.8e7, 20.0, 4000.0);
    let mut adaptive =
        AdaptiveBackstepping::new(g.clone(), AdaptiveGains::default(), initial, &theta, 1000.0);
    let mut time = t;
    c.bench_function("controller/adaptive_backstepping", |b| {
        b.iter(|| {
            time += 1e-3;
            let s = SensorSample { time, ..sample };
            adaptive.update(black_box(&s), black_box(&reference))
        })
    });
    let mut pid = LegPid::new(RigidBodyModel::new(g.clone()), PidGains::default(), 1000.0);
    c.bench_function("controller/pid", |b| {
        b.iter(|| pid.update(black_box(&sample), black_box(&reference)))
    });
    c.bench_function("controller/reference_with_four_derivatives", |b| {
        b.iter(|| traj.reference(&g, black_box(t)))
    });
}

criterion_group!(benches, controllers);
criterion_main!(benches);
