//! Real-time factor of each plant at its chosen step (issues 4 and 5).
//!
//! One benchmark iteration is one 1 ms control period (mechanics, then the
//! actuators, then one sensor sample): the real-time factor is 1 ms over the
//! measured time. Targets: paper model Rapier ≥ 50×, analytic ≥ 2000×;
//! hydraulic legs Rapier ≥ 20×, analytic ≥ 500×. Figures in
//! `benches/README.md`.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector6;
use stewart_sim::actuator::PaperActuatorParameters;
use stewart_sim::analytic::{AnalyticMechanics, AnalyticSettings};
use stewart_sim::hydraulics::HydraulicParameters;
use stewart_sim::mechanics::Mechanics;
use stewart_sim::plant::{HydraulicPlant, PaperPlant};
use stewart_sim::rapier::{RapierMechanics, RapierSettings};
use stewart_sim::sensor::SensorSettings;

/// Times one 1 ms period: `period(k)` steps the plant through its `k`-th.
fn time_periods(c: &mut Criterion, name: &str, mut period: impl FnMut(u64)) {
    let mut k = 0u64;
    c.bench_function(name, |b| {
        b.iter(|| {
            k += 1;
            period(k);
        })
    });
}

/// A gentle 1 Hz sine at period `k` (unit amplitude) keeps the rig moving.
fn sine(k: u64) -> f64 {
    (k as f64 * 2e-3 * std::f64::consts::PI).sin()
}

fn run<M: Mechanics>(
    c: &mut Criterion,
    name: &str,
    mechanics: M,
    geometry: &stewart_model::geometry::Geometry,
) {
    let sensors =
        SensorSettings::for_stroke(geometry.legs[0].length_min, geometry.legs[0].length_max);
    let mut plant = PaperPlant::settled(
        mechanics,
        geometry,
        [PaperActuatorParameters::default(); 6],
        sensors,
        1e-3,
    )
    .unwrap();
    // ±50 N about the hold forces.
    let hold = plant.truth().leg_forces;
    time_periods(c, name, |k| {
        let tau = hold + Vector6::repeat(50.0 * sine(k));
        plant.step(black_box(&tau)).unwrap();
        black_box(plant.sample());
    });
}

fn run_hydraulic<M: Mechanics>(
    c: &mut Criterion,
    name: &str,
    mechanics: M,
    geometry: &stewart_model::geometry::Geometry,
) {
    let sensors =
        SensorSettings::for_stroke(geometry.legs[0].length_min, geometry.legs[0].length_max);
    let (mut plant, hold) = HydraulicPlant::settled_hydraulic(
        mechanics,
        geometry,
        HydraulicParameters::reference(),
        sensors,
        1e-3,
    )
    .unwrap();
    // ±1% of rated current about the hold: a few mm of stroke, no end stops.
    let rated = HydraulicParameters::reference().valve.rated_current;
    time_periods(c, name, |k| {
        let current = hold + Vector6::repeat(0.01 * rated * sine(k));
        plant.step(black_box(&current)).unwrap();
        let truth = plant.truth();
        black_box(plant.sample_of(&truth));
        black_box(plant.pressures_of(&truth));
    });
}

fn plants(c: &mut Criterion) {
    let path = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/reference-rig.urdf"
    ));
    let g = stewart_model::urdf::load(path).expect("reference rig");
    run(
        c,
        "plant_period/rapier",
        RapierMechanics::new(&g, RapierSettings::default()),
        &g,
    );
    run(
        c,
        "plant_period/rapier_1_iteration",
        RapierMechanics::new(
            &g,
            RapierSettings {
                solver_iterations: 1,
                ..Default::default()
            },
        ),
        &g,
    );
    run(
        c,
        "plant_period/analytic",
        AnalyticMechanics::new(&g, AnalyticSettings::default()),
        &g,
    );
    run(
        c,
        "plant_period/analytic_1_substep",
        AnalyticMechanics::new(&g, AnalyticSettings { substeps: 1 }),
        &g,
    );
    run_hydraulic(
        c,
        "hydraulic_period/rapier",
        RapierMechanics::new(&g, RapierSettings::default()),
        &g,
    );
    run_hydraulic(
        c,
        "hydraulic_period/analytic",
        AnalyticMechanics::new(&g, AnalyticSettings::default()),
        &g,
    );
    run_hydraulic(
        c,
        "hydraulic_period/analytic_1_substep",
        AnalyticMechanics::new(&g, AnalyticSettings { substeps: 1 }),
        &g,
    );
}

criterion_group!(benches, plants);
criterion_main!(benches);
