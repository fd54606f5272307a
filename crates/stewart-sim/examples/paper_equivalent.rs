//! The paper-model parameters (eq. 1b) of one hydraulic leg of the reference
//! rig along its stroke, at rest and holding the static load, at three oil
//! temperatures: the table in `docs/hydraulics.md`.
//!
//! `cargo run --release -p stewart-sim --example paper_equivalent`

use nalgebra::Vector6;
use stewart_sim::actuator::hydraulic::paper::paper_equivalent;
use stewart_sim::actuator::hydraulic::{HydraulicActuators, HydraulicParameters};

fn main() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/reference-rig.urdf"
    );
    let g = stewart_model::urdf::load(std::path::Path::new(path)).expect("reference rig");
    let (lo, hi) = (g.legs[0].length_min, g.legs[0].length_max);
    println!("| stroke position | K [MN/m] | Bm [MN·s/m] | Jm [t] | τ per mA [kN] | temperature |");
    println!("|---|---|---|---|---|---|");
    for temperature in [10.0, 40.0, 50.0] {
        for fraction in [0.05, 0.25, 0.5, 0.75, 0.95] {
            let mut p = HydraulicParameters::reference();
            p.temperature = temperature;
            let q = lo + fraction * (hi - lo);
            let (a, _) = HydraulicActuators::holding(
                p,
                g.lengths_min(),
                g.lengths_max(),
                &Vector6::repeat(q),
                &Vector6::repeat(1432.0),
            )
            .expect("holds the static load");
            let e = paper_equivalent(&a, 0, q);
            println!(
                "| {:.0}% | {:.1} | {:.2} | {:.1} | {:.0} | {temperature:.0} °C |",
                fraction * 100.0,
                e.stiffness * 1e-6,
                e.damping * 1e-6,
                e.inertia * 1e-3,
                e.force_per_ampere * 1e-6,
            );
        }
    }
}
