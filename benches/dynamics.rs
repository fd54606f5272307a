//! Cost of one evaluation of the leg-space model: M, C, G and the regressor Y
//! together, as the adaptive controller needs them each period.
//!
//! Target (issue 3): ≤ 5 µs. Run with `cargo bench --bench dynamics`;
//! measured figures are in `benches/README.md`.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{Vector3, Vector6};
use stewart_model::dynamics::RigidBodyModel;
use stewart_model::pose::Twist;

fn dynamics(c: &mut Criterion) {
    let path = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/reference-rig.urdf"
    ));
    let model = RigidBodyModel::new(stewart_model::urdf::load(path).expect("reference rig"));
    let pose = model
        .geometry()
        .neutral_pose
        .offset_by(&Vector6::new(0.05, -0.04, 0.03, 0.05, 0.04, -0.1));
    let twist = Twist {
        linear: Vector3::new(0.1, -0.2, 0.05),
        angular: Vector3::new(0.3, 0.1, -0.2),
    };
    let nu = Vector6::new(0.1, -0.1, 0.05, 0.0, 0.02, -0.03);
    let nu_dot = Vector6::new(1.0, -2.0, 0.5, 0.3, -0.1, 0.7);
    c.bench_function("dynamics/terms_and_regressor", |b| {
        b.iter(|| {
            model
                .terms_and_regressor(
                    black_box(&pose),
                    black_box(&twist),
                    black_box(&nu),
                    black_box(&nu_dot),
                )
                .unwrap()
        })
    });
    c.bench_function("dynamics/terms", |b| {
        b.iter(|| {
            model
                .leg_space_terms(black_box(&pose), black_box(&twist))
                .unwrap()
        })
    });
    c.bench_function("dynamics/task_space_terms", |b| {
        b.iter(|| {
            model
                .task_space_terms(black_box(&pose), black_box(&twist))
                .unwrap()
        })
    });
    c.bench_function("dynamics/task_space_for_simulation", |b| {
        b.iter(|| model.task_space_dynamics(black_box(&pose), black_box(&twist)))
    });
    let accel = Vector6::new(1.0, -2.0, 0.5, 0.3, -0.1, 0.7);
    c.bench_function("dynamics/forward", |b| {
        b.iter(|| {
            model
                .forward_dynamics(black_box(&pose), black_box(&twist), black_box(&accel))
                .unwrap()
        })
    });
}

criterion_group!(benches, dynamics);
criterion_main!(benches);
