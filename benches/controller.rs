//! Cost of one controller update at 1 kHz (issue 7): the adaptive
//! backstepping controller and the baselines, on the input of
//! `stewart_app::perf::controller_case` (which `stewart bench` times too).
//! Target ≤ 20 µs for the adaptive one. Figures in `benches/README.md`.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use stewart_app::perf::{adaptive_controller, controller_case, pid_controller};
use stewart_rig::controller::Controller;
use stewart_rig::sample::SensorSample;

fn controllers(c: &mut Criterion) {
    let g = stewart_model::urdf::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/reference-rig.urdf"
    )))
    .unwrap();
    let case = controller_case(&g);
    let (sample, reference) = (case.sample, case.reference);
    let mut adaptive = adaptive_controller(&g);
    let mut time = sample.time;
    c.bench_function("controller/adaptive_backstepping", |b| {
        b.iter(|| {
            time += 1e-3;
            let s = SensorSample { time, ..sample };
            adaptive.update(black_box(&s), black_box(&reference))
        })
    });
    let mut pid = pid_controller(&g);
    c.bench_function("controller/pid", |b| {
        b.iter(|| pid.update(black_box(&sample), black_box(&reference)))
    });
    let t = sample.time;
    c.bench_function("controller/reference_with_four_derivatives", |b| {
        b.iter(|| case.trajectory.reference(&g, black_box(t)))
    });
}

criterion_group!(benches, controllers);
criterion_main!(benches);
