//! Cost of inverse and forward kinematics on the reference rig.
//!
//! Targets (issue 2): IK ≤ 1 µs, FK ≤ 20 µs when started from the previous
//! solution. Run with `cargo bench --bench kinematics`; figures measured on the
//! project's 2-core machine are in `benches/README.md`.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector6;
use stewart_model::kinematics::{ForwardKinematics, leg_jacobian, leg_lengths};

fn kinematics(c: &mut Criterion) {
    let path = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/reference-rig.urdf"
    ));
    let g = stewart_model::urdf::load(path).expect("reference rig");
    let pose = g
        .neutral_pose
        .offset_by(&Vector6::new(0.05, -0.04, 0.03, 0.05, 0.04, -0.1));
    c.bench_function("ik/leg_lengths", |b| {
        b.iter(|| leg_lengths(&g, black_box(&pose)))
    });
    c.bench_function("ik/jacobian", |b| {
        b.iter(|| leg_jacobian(&g, black_box(&pose)))
    });
    // One control period (1 ms) of a fast motion (0.5 m/s, 1 rad/s) away
    // from the previous solution, as a 1 kHz loop would ask.
    let previous = pose.offset_by(&Vector6::new(5e-4, 0.0, -3e-4, 1e-3, 0.0, 5e-4));
    let lengths = leg_lengths(&g, &pose);
    let fk = ForwardKinematics::default();
    c.bench_function("fk/from_previous_solution", |b| {
        b.iter(|| {
            fk.solve(&g, black_box(&lengths), black_box(&previous))
                .expect("converges")
        })
    });
    c.bench_function("fk/from_neutral", |b| {
        b.iter(|| {
            fk.solve(&g, black_box(&lengths), black_box(&g.neutral_pose))
                .expect("converges")
        })
    });
}

criterion_group!(benches, kinematics);
criterion_main!(benches);
