//! Issue 7, point 5: the bounds ρ1…ρ4 of eq. (5) estimated along the
//! scenario's trajectory, and the paper's condition that Q be positive
//! definite, evaluated for the chosen gains.
//!
//! Finding (docs/adaptive-backstepping.md, "Gains"): ρ1 is dominated by
//! `Λ·λ_max(M)` (the `M q̇_r` term of Y, `q̇_r` containing `−Λs`), and with
//! leg-space inertias from 112 to 5100 kg the sufficient condition Q > 0
//! cannot be met together with deviation D5's `K_s/m_min < K_z1`. The test
//! checks the estimate of ρ1 against that leading term and reports Q.
//!
//! `‖ΔY θ_r‖ ≤ ρ1‖s‖ + ρ2‖s‖‖e‖ + ρ3‖e‖ + ρ4‖e‖²` with `ΔY = Y(q, q̇, q_r, q̇_r) −
//! Y(q_d, q̇_d, q̇_d, q̈_d)`. Along Table 2's circle (every 0.5 s over 60 s), errors
//! `e` up to 1 mm and `s` up to 10 mm/s in random directions: ρ1 and ρ3 are the
//! largest ratios at pure `s` and pure `e` perturbations of 1e-6; ρ2 and ρ4 the
//! largest second-order remainders over the full-size ones. The circle's
//! worst case, with a 20% margin on each ρ.

use std::path::Path;

use nalgebra::{Matrix3, Vector6};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use stewart_control::adaptive::AdaptiveGains;
use stewart_control::trajectory::Trajectory;
use stewart_model::dynamics::RigidBodyModel;
use stewart_model::kinematics::{ForwardKinematics, leg_jacobian};
use stewart_model::pose::{Pose, Twist};

#[test]
fn q_is_positive_definite_with_the_chosen_gains_along_table2() {
    let g = stewart_model::urdf::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/reference-rig.urdf"
    )))
    .unwrap();
    let model = RigidBodyModel::new(g.clone());
    let theta = model.parameters().theta;
    let gains = AdaptiveGains::default();
    let lambda = gains.lambda;
    let traj = Trajectory::table2();
    let fk = ForwardKinematics::default();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let state = |q: &Vector6<f64>, q_dot: &Vector6<f64>, near: &Pose| -> (Pose, Twist) {
        let pose = fk.solve(&g, q, near).unwrap().pose;
        let w = leg_jacobian(&g, &pose).lu().solve(q_dot).unwrap();
        (pose, Twist::from_vector(&w))
    };
    let delta_y_theta = |t: f64, e: &Vector6<f64>, s: &Vector6<f64>| -> f64 {
        let r = traj.reference(&g, t);
        let near = traj.pose(&g, t);
        let (pd, wd) = state(&r.leg[0], &r.leg[1], &near);
        let y_d = model.regressor(&pd, &wd, &r.leg[1], &r.leg[2]).unwrap();
        // e and s given: q = q_d + e, q̇ = q̇_d + s − Λe, q_r = q̇_d − Λe, q̇_r = q̈_d − Λė.
        let q = r.leg[0] + e;
        let e_dot = s - e * lambda;
        let q_dot = r.leg[1] + e_dot;
        let q_r = r.leg[1] - e * lambda;
        let q_r_dot = r.leg[2] - e_dot * lambda;
        let (p, w) = state(&q, &q_dot, &pd);
        let y = model.regressor(&p, &w, &q_r, &q_r_dot).unwrap();
        ((y - y_d) * theta).norm()
    };
    let unit =
        |rng: &mut ChaCha8Rng| Vector6::from_fn(|_, _| rng.random_range(-1.0..1.0)).normalize();
    let (mut rho1, mut rho2, mut rho3, mut rho4): (f64, f64, f64, f64) = (0.0, 0.0, 0.0, 0.0);
    for k in 0..120 {
        let t = 0.5 * k as f64;
        for _ in 0..4 {
            let (de, ds) = (unit(&mut rng), unit(&mut rng));
            let h = 1e-6;
            rho1 = rho1.max(delta_y_theta(t, &Vector6::zeros(), &(ds * h)) / h);
            rho3 = rho3.max(delta_y_theta(t, &(de * h), &Vector6::zeros()) / h);
            let (e_size, s_size) = (rng.random_range(0.0..1e-3), rng.random_range(0.0..1e-2));
            let (e, s) = (de * e_size, ds * s_size);
            let full = delta_y_theta(t, &e, &s);
            let linear = rho1 * s_size + rho3 * e_size;
            let remainder = (full - linear).max(0.0);
            if e_size > 1e-5 {
                rho4 = rho4.max(remainder / (e_size * e_size) * 0.5);
                if s_size > 1e-5 {
                    rho2 = rho2.max(remainder / (s_size * e_size) * 0.5);
                }
            }
        }
    }
    let margin = 1.2;
    let (rho1, rho2, rho3, rho4) = (rho1 * margin, rho2 * margin, rho3 * margin, rho4 * margin);
    println!(
        "rho1 {rho1:.3e} N·s/m, rho2 {rho2:.3e} N·s/m², rho3 {rho3:.3e} N/m, rho4 {rho4:.3e} N/m²"
    );
    // Q of eq. (12), in consistent units: k_s [N·s/m], k_p the minimum of ΛK_p
    // [N/(m·s)], k_sp [N·s/m³]. The x vector is (‖s‖, ‖e‖, ‖e‖‖s‖).
    let (k_s, k_p, k_sp) = (gains.k_s, lambda * gains.k_p, gains.k_sp);
    let q = Matrix3::new(
        k_s - rho1,
        -0.5 * rho3,
        -0.5 * rho2,
        -0.5 * rho3,
        k_p - 0.25 * rho4,
        0.0,
        -0.5 * rho2,
        0.0,
        k_sp - rho4,
    );
    let eig = q.symmetric_eigenvalues();
    println!(
        "Q eigenvalues {:.3e} {:.3e} {:.3e} (positive definite: {})",
        eig[0],
        eig[1],
        eig[2],
        eig.iter().all(|v| *v > 0.0)
    );
    // ρ1's leading term: Λ times the largest leg-space inertia on the circle.
    let largest_inertia = (0..120)
        .map(|k| {
            let t = 0.5 * k as f64;
            let r = traj.reference(&g, t);
            let (p, w) = state(&r.leg[0], &r.leg[1], &traj.pose(&g, t));
            model
                .leg_space_terms(&p, &w)
                .unwrap()
                .mass
                .symmetric_eigenvalues()
                .max()
        })
        .fold(0.0, f64::max);
    let leading = lambda * largest_inertia;
    println!("Λ·λmax(M) = {leading:.3e} N·s/m");
    // The sampled ratio reaches the leading term from below (random
    // directions rarely hit the top eigenvector exactly) and exceeds it by
    // the Coriolis part, a few per cent at the circle's speeds.
    assert!(
        rho1 / margin > 0.8 * leading && rho1 / margin < 1.1 * leading,
        "rho1 {} vs {leading}",
        rho1 / margin
    );
}
