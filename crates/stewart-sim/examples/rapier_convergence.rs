//! What converging Rapier's closed loops costs: for solver substeps ×
//! Gauss–Seidel passes, the wall time of one 1 ms step and the standing error
//! of the leg forces that hold the 500 kg payload still (the table in
//! `benches/README.md`).
//!
//! The legs are locked springs of 40 MN/m whose anchors put exactly the
//! rigid-body model's gravity forces `G(q)` on the legs at the start pose;
//! after 3 s the spring forces are compared with `G(q)` at the pose reached.
//! Exact joints would leave them equal; the Gauss–Seidel solver's unconverged
//! impulses stand in for part of the load. Times are one run's mean, a guide
//! only: the criterion benchmark `plant_period/rapier*` is the measurement.
//!
//! `cargo run --release -p stewart-sim --example rapier_convergence`

use std::time::Instant;

use nalgebra::Vector6;
use stewart_model::dynamics::RigidBodyModel;
use stewart_model::pose::Twist;
use stewart_sim::mechanics::{LegDrive, Mechanics};
use stewart_sim::rapier::{RapierMechanics, RapierSettings};

fn main() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/reference-rig.urdf"
    );
    let g = stewart_model::urdf::load(std::path::Path::new(path)).expect("reference rig");
    let model = RigidBodyModel::new(g.clone());
    let still = Twist::from_vector(&Vector6::zeros());
    let stiffness = Vector6::repeat(4.0e7);
    println!("| substeps × passes | µs per 1 ms step | leg force error | platform moved |");
    println!("|---|---|---|---|");
    for (substeps, passes) in [
        (1, 1),
        (1, 32),
        (2, 8),
        (2, 16),
        (3, 4),
        (3, 6),
        (4, 1),
        (4, 4),
    ] {
        let settings = RapierSettings {
            solver_iterations: substeps,
            pgs_iterations: passes,
            ..Default::default()
        };
        let mut mechanics = RapierMechanics::new(&g, settings);
        let start = mechanics.pose();
        let load = model
            .inverse_dynamics(&start, &still, &Vector6::zeros())
            .expect("neutral is regular");
        let anchor = mechanics.legs().length + load.component_div(&stiffness);
        let drive = LegDrive::spring(Vector6::zeros(), stiffness, anchor);
        let steps = 3000;
        let clock = Instant::now();
        for _ in 0..steps {
            mechanics.step(&drive, 1e-3).expect("finite");
        }
        let per_step = clock.elapsed().as_secs_f64() / steps as f64;
        let pose = mechanics.pose();
        let force = stiffness.component_mul(&(anchor - mechanics.legs().length));
        let held = model
            .inverse_dynamics(&pose, &still, &Vector6::zeros())
            .expect("near neutral");
        let error = (force - held).component_div(&held).amax();
        println!(
            "| {substeps} × {passes} | {:.1} | {:.2}% | {:.1} µm |",
            per_step * 1e6,
            error * 100.0,
            (pose.position - start.position).norm() * 1e6
        );
    }
}
