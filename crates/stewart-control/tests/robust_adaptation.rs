//! The adaptive controller's update laws rest while the supervisor clips
//! its command, and no estimate leaves its box however long the errors
//! push it (issue 14, point 3).

use std::path::Path;

use nalgebra::Vector6;
use stewart_control::adaptive::bounds::{ACTUATOR_SPAN, MASS_FLOOR, RIGID_BODY_SPAN};
use stewart_control::adaptive::{AdaptiveBackstepping, AdaptiveGains, Estimates};
use stewart_model::dynamics::InertialParameters;
use stewart_model::geometry::Geometry;
use stewart_model::kinematics::leg_lengths;
use stewart_rig::controller::{Controller, Reference};
use stewart_rig::sample::{SensorSample, ValveCommand};

fn rig() -> Geometry {
    stewart_model::urdf::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/reference-rig.urdf"
    )))
    .unwrap()
}

fn controller(g: &Geometry, gains: AdaptiveGains) -> (AdaptiveBackstepping, Estimates) {
    let theta = InertialParameters::from_geometry(g).theta;
    let initial = Estimates::uniform(theta, 4.0e7, 20.0, 4000.0);
    let c = AdaptiveBackstepping::new(g.clone(), gains, initial.clone(), &theta, 1000.0);
    (c, initial)
}

/// The platform held `offset` [m] off the reference on every leg, at time
/// `t` [s], with a deflection `z1` [m].
fn sample(g: &Geometry, t: f64, offset: f64, z1: f64) -> (SensorSample, Reference) {
    let q = leg_lengths(g, &g.neutral_pose);
    let sample = SensorSample {
        time: t,
        leg_length: q + Vector6::repeat(offset),
        leg_rate: Vector6::zeros(),
        dropped: [false; 6],
        deflection: Some(Vector6::repeat(z1)),
        deflection_rate: Some(Vector6::zeros()),
        chamber_pressure: None,
        supply_pressure: None,
    };
    let zero = Vector6::zeros();
    let reference = Reference {
        time: t,
        leg: [q, zero, zero, zero, zero],
    };
    (sample, reference)
}

#[test]
fn the_laws_rest_while_the_command_is_clipped() {
    let g = rig();
    let (mut free, _) = controller(&g, AdaptiveGains::default());
    let (mut clipped, initial) = controller(&g, AdaptiveGains::default());
    for k in 0..200 {
        let (s, r) = sample(&g, k as f64 * 1e-3, 2e-5, 5e-7);
        let asked = free.update(&s, &r);
        free.applied(&asked);
        clipped.update(&s, &r);
        // The supervisor let through a tenth of it.
        clipped.applied(&ValveCommand {
            volts: asked.volts * 0.1,
        });
    }
    // What one unclipped period moves them, for scale.
    let moved = |e: &Estimates| (e.rigid_body - initial.rigid_body).norm();
    let after_one = {
        let (mut c, _) = controller(&g, AdaptiveGains::default());
        for k in 0..2 {
            let (s, r) = sample(&g, k as f64 * 1e-3, 2e-5, 5e-7);
            let asked = c.update(&s, &r);
            c.applied(&asked);
        }
        moved(c.estimates())
    };
    assert!(after_one > 0.0);
    assert!(
        moved(free.estimates()) > 50.0 * after_one,
        "the free laws adapt: {} vs one period's {after_one}",
        moved(free.estimates())
    );
    // Clipped from the first period on (which has no time step): nothing moved.
    assert_eq!(moved(clipped.estimates()), 0.0);
    assert_eq!(clipped.estimates(), &initial);
}

#[test]
fn no_estimate_leaves_its_box() {
    let g = rig();
    // Rates a thousand times the defaults and a large error held for 20 s:
    // the laws push every estimate as far as they can.
    let d = AdaptiveGains::default();
    let gains = AdaptiveGains {
        gamma_r: d.gamma_r * 1e3,
        gamma_k: d.gamma_k * 1e3,
        gamma_k2: d.gamma_k2 * 1e3,
        gamma_j: d.gamma_j * 1e3,
        gamma_b: d.gamma_b * 1e3,
        ..d
    };
    let (mut c, initial) = controller(&g, gains);
    let theta = initial.rigid_body;
    let scale = theta.map(|v| v.abs().max(1.0));
    let mut extremes = (f64::INFINITY, 0.0f64);
    for k in 0..20_000 {
        let sign = if (k / 2000) % 2 == 0 { 1.0 } else { -1.0 };
        let (s, r) = sample(&g, k as f64 * 1e-3, sign * 5e-3, -sign * 2e-4);
        let asked = c.update(&s, &r);
        c.applied(&asked);
        let e = c.estimates();
        extremes = (
            extremes.0.min(e.rigid_body[0]),
            extremes.1.max(e.rigid_body[0]),
        );
        for i in 0..theta.len() {
            let v = e.rigid_body[i];
            assert!(v.is_finite(), "θ[{i}] at period {k}");
            assert!(
                (v - theta[i]).abs() <= RIGID_BODY_SPAN * scale[i] + 1e-9,
                "θ[{i}] = {v} at period {k}"
            );
        }
        assert!(e.rigid_body[0] >= MASS_FLOOR * scale[0] - 1e-9);
        for i in 0..6 {
            assert!(e.stiffness[i] <= ACTUATOR_SPAN * 4.0e7 + 1e-3);
            assert!(e.stiffness[i] >= d.stiffness_lower_bound * 0.99);
            assert!(e.actuator_inertia[i] <= ACTUATOR_SPAN * 20.0 + 1e-9);
            assert!((0.0..=ACTUATOR_SPAN * 4000.0 + 1e-9).contains(&e.actuator_damping[i]));
        }
    }
    println!(
        "mass estimate ranged {:.0} … {:.0} kg",
        extremes.0, extremes.1
    );
    // The push was real: the mass estimate reached a bound.
    assert!(
        extremes.1 >= theta[0] + RIGID_BODY_SPAN * scale[0] - 1.0
            || extremes.0 <= MASS_FLOOR * scale[0] + 1.0
    );
}
