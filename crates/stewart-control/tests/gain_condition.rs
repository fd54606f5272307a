//! Issue 7, point 5: the bounds ρ1…ρ4 of eq. (5) estimated along the
//! scenario's trajectory, and the paper's condition that Q be positive
//! definite, checked for the chosen gains.
//!
//! `‖ΔY θ_r‖ ≤ ρ1‖s‖ + ρ2‖s‖‖e‖ + ρ3‖e‖ + ρ4‖e‖²` with `ΔY = Y(q, q̇, q_r, q̇_r) −
//! Y(q_d, q̇_d, q̇_d, q̈_d)`, in the norms weighted by the controller's `M̄`
//! (docs/adaptive-backstepping.md, "Gains"): a scalar `K_s` cannot satisfy
//! Q > 0 together with deviation D5 (ρ1 ≈ Λ·λ_max(M) against leg-space
//! inertias from 112 to 5100 kg), `K_s = κM̄` can. Along Table 2's circle
//! (every 0.5 s over 60 s): ρ1 and ρ3 exactly, as the largest weighted
//! singular values of ΔYθ's derivatives in `s` and `e`; ρ2 and ρ4 the largest
//! second-order remainders at random errors `e` up to 1 mm and `s` up to
//! 10 mm/s. The circle's worst case, with a 20% margin on each ρ.

use std::path::Path;

use nalgebra::{Matrix3, Matrix6, Vector6};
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
    let delta_y_theta = |t: f64, e: &Vector6<f64>, s: &Vector6<f64>| -> Vector6<f64> {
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
        (y - y_d) * theta
    };
    // The controller's weight M̄: leg-space inertia at neutral with the rated
    // payload (the test's rated θ is the true one). ‖s‖_W = ‖Lᵀs‖ for
    // W = M̄ = L Lᵀ; forces in the dual norm ‖L⁻¹f‖.
    let weight = model
        .leg_space_terms(&g.neutral_pose, &Twist::from_vector(&Vector6::zeros()))
        .unwrap()
        .mass;
    let chol = weight.cholesky().unwrap();
    let l = chol.l();
    let l_inv = l.try_inverse().unwrap();
    let w_norm = |v: &Vector6<f64>| (l.transpose() * v).norm();
    let dual_norm = |v: &Vector6<f64>| (l_inv * v).norm();
    let weight_max = weight.symmetric_eigenvalues().max();
    // ΔYθ is linear in (e, s) to first order: its two 6×6 derivatives by
    // central differences (step 1e-7 of a mm-sized problem), and ρ1, ρ3 the
    // largest singular values in the weighted norms, the worst over the
    // circle, exactly rather than by random directions.
    let linear = |t: f64, of_s: bool| -> Matrix6<f64> {
        let h = 1e-7;
        Matrix6::from_fn(|row, col| {
            let d = Vector6::from_fn(|k, _| if k == col { h } else { 0.0 });
            let z = Vector6::zeros();
            let (plus, minus) = if of_s {
                (delta_y_theta(t, &z, &d), delta_y_theta(t, &z, &(-d)))
            } else {
                (delta_y_theta(t, &d, &z), delta_y_theta(t, &(-d), &z))
            };
            (plus[row] - minus[row]) / (2.0 * h)
        })
    };
    let unit =
        |rng: &mut ChaCha8Rng| Vector6::from_fn(|_, _| rng.random_range(-1.0..1.0)).normalize();
    let (mut rho1, mut rho2, mut rho3, mut rho4): (f64, f64, f64, f64) = (0.0, 0.0, 0.0, 0.0);
    // λ(M⁻¹M̄) over the circle: the per-mode gains of D5's neglected loop are
    // κ times these.
    let (mut lowest_relative, mut highest_relative): (f64, f64) = (f64::INFINITY, 0.0);
    let scaled = |m: &Matrix6<f64>| (l_inv * m * l_inv.transpose()).singular_values().max();
    for k in 0..120 {
        let t = 0.5 * k as f64;
        let (d_s, d_e) = (linear(t, true), linear(t, false));
        rho1 = rho1.max(scaled(&d_s));
        rho3 = rho3.max(scaled(&d_e));
        let r = traj.reference(&g, t);
        let (p, w) = state(&r.leg[0], &r.leg[1], &traj.pose(&g, t));
        let mass = model.leg_space_terms(&p, &w).unwrap().mass;
        let relative = (l_inv * mass * l_inv.transpose()).symmetric_eigenvalues();
        lowest_relative = lowest_relative.min(1.0 / relative.max());
        highest_relative = highest_relative.max(1.0 / relative.min());
        for _ in 0..8 {
            let (de, ds) = (unit(&mut rng), unit(&mut rng));
            let (e, s) = (
                de * rng.random_range(0.0..1e-3),
                ds * rng.random_range(0.0..1e-2),
            );
            let (e_size, s_size) = (w_norm(&e), w_norm(&s));
            let full = dual_norm(&delta_y_theta(t, &e, &s));
            let remainder = (full - rho1 * s_size - rho3 * e_size).max(0.0);
            if e_size > 1e-6 {
                rho4 = rho4.max(remainder / (e_size * e_size) * 0.5);
                if s_size > 1e-6 {
                    rho2 = rho2.max(remainder / (s_size * e_size) * 0.5);
                }
            }
        }
    }
    let margin = 1.2;
    let (rho1, rho2, rho3, rho4) = (rho1 * margin, rho2 * margin, rho3 * margin, rho4 * margin);
    println!(
        "weighted: rho1 {rho1:.3e} /s, rho2 {rho2:.3e} /(s·√kg·m), rho3 {rho3:.3e} /s², rho4 {rho4:.3e} /(s²·√kg·m)"
    );
    // Q of eq. (12) in the weighted norms: K_s = κ M̄ gives exactly κ; the
    // scalar ΛK_p and K_sp at least ΛK_p/λmax(M̄) and K_sp/λmax(M̄)². The x
    // vector is (‖s‖_W, ‖e‖_W, ‖e‖_W‖s‖_W).
    let k_s = gains.damping_rate;
    let k_p = lambda * gains.k_p / weight_max;
    let k_sp = gains.k_sp / (weight_max * weight_max);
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
        "Q eigenvalues {:.3e} {:.3e} {:.3e}; κ {k_s} /s, ΛK_p/λmax {k_p:.3e} /s³, K_sp/λmax² {k_sp:.3e}",
        eig[0], eig[1], eig[2]
    );
    assert!(eig.iter().all(|v| *v > 0.0), "Q not positive definite");
    // D5: the neglected K̂⁻¹K_s ṡ loop, κ λ(M⁻¹M̄) per mode, stays under K_z1.
    let (slowest, fastest) = (k_s * lowest_relative, k_s * highest_relative);
    println!(
        "D5 loop gains {slowest:.0}…{fastest:.0} /s, K_z1 {} /s",
        gains.k_z1
    );
    assert!(fastest < 0.5 * gains.k_z1, "{fastest} /s");
    // ρ1's leading term: Λ times the largest inertia on the circle relative
    // to M̄; the Coriolis part adds a few per cent at the circle's speeds.
    let leading = lambda / lowest_relative;
    println!("Λ·λmax(M̄⁻¹M) = {leading:.3} /s");
    assert!(
        (rho1 / margin / leading - 1.0).abs() < 0.1,
        "rho1 {} vs {leading}",
        rho1 / margin
    );
}
