//! Real-time factor of each plant at its chosen step (issues 4 and 5).
//!
//! One benchmark iteration is one 1 ms control period of the simulated rig
//! (write the command, advance mechanics and actuators, read the sensors):
//! the real-time factor is 1 ms over the measured time. The cases and their
//! targets are `stewart_app::perf::plant_cases`, which `stewart bench` runs
//! too. Figures in `benches/README.md`.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use stewart_app::perf::{PlantPeriod, plant_cases};

fn plants(c: &mut Criterion) {
    let path = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/reference-rig.urdf"
    ));
    let g = stewart_model::urdf::load(path).expect("reference rig");
    for case in plant_cases(&g) {
        let mut rig = PlantPeriod::start(&case).expect("the rig builds");
        c.bench_function(case.name, |b| b.iter(|| black_box(rig.run_one())));
    }
}

criterion_group!(benches, plants);
criterion_main!(benches);
