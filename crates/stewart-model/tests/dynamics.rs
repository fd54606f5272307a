//! The leg-space rigid-body model against its properties (Properties 1 and 2
//! of the seed paper), an independent Lagrangian and energy, a hand
//! calculation, and a long free-motion integration.

mod common;

use nalgebra::{Matrix6, Vector3, Vector6};
use num_dual::Dual64;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use stewart_model::dynamics::{InertialParameters, RigidBodyModel, lift, lift_along};
use stewart_model::geometry::Geometry;
use stewart_model::kinematics::leg_vectors;
use stewart_model::pose::{Pose, Twist};

/// Random states over the workspace, with twists up to 0.5 m/s and 1 rad/s.
fn random_states(count: usize, seed: u64) -> Vec<(Pose, Twist)> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    common::random_reachable_poses(count, seed)
        .into_iter()
        .map(|pose| {
            let v = Vector3::from_fn(|_, _| rng.random_range(-0.3..0.3));
            let w = Vector3::from_fn(|_, _| rng.random_range(-0.6..0.6));
            (
                pose,
                Twist {
                    linear: v,
                    angular: w,
                },
            )
        })
        .collect()
}

fn dual_twist(twist: &Twist) -> Twist<Dual64> {
    Twist {
        linear: twist.linear.map(Dual64::from),
        angular: twist.angular.map(Dual64::from),
    }
}

fn model() -> RigidBodyModel {
    RigidBodyModel::new(common::reference_rig())
}

/// `d/dt M(q(t))` along the motion, exactly, by one dual-number evaluation.
fn mass_rate(model: &RigidBodyModel, pose: &Pose, twist: &Twist) -> Matrix6<f64> {
    let terms = model
        .leg_space_terms(&lift(pose, twist), &dual_twist(twist))
        .unwrap();
    terms.mass.map(|d| d.eps)
}

#[test]
fn mass_matrix_is_symmetric_positive_definite_over_the_workspace() {
    let model = model();
    for (pose, twist) in random_states(2000, 10) {
        let m = model.leg_space_terms(&pose, &twist).unwrap().mass;
        assert!(
            (m - m.transpose()).amax() <= 1e-9 * m.amax(),
            "asymmetric: {m}"
        );
        let smallest = m.symmetric_eigenvalues().min();
        // The legs' own inertia alone bounds M from below by m_rod ≈ 7 kg.
        assert!(smallest > 1.0, "smallest eigenvalue {smallest} kg");
    }
}

#[test]
fn mass_rate_minus_twice_coriolis_is_skew_symmetric() {
    let model = model();
    for (pose, twist) in random_states(500, 11) {
        let terms = model.leg_space_terms(&pose, &twist).unwrap();
        let n = mass_rate(&model, &pose, &twist) - terms.coriolis * 2.0;
        let scale = terms.coriolis.amax().max(1.0);
        // Exact in exact arithmetic; the bound is rounding in ~10³ flops.
        assert!(
            (n + n.transpose()).amax() <= 1e-10 * scale,
            "{}",
            n + n.transpose()
        );
    }
}

#[test]
fn coriolis_vector_matches_the_lagrangian_in_leg_coordinates() {
    // In the true coordinates q the Euler–Lagrange equations give
    // C q̇ = Ṁ q̇ − ½ ∇_q (q̇ᵀ M q̇), with ∂/∂q_i the derivative along the pose
    // direction A e_i. This does not use C at all.
    let model = model();
    for (pose, twist) in random_states(300, 12) {
        let terms = model.leg_space_terms(&pose, &twist).unwrap();
        let q_dot = terms.leg_rates;
        let mut gradient = Vector6::zeros();
        for i in 0..6 {
            let direction = terms.jacobian_inverse.column(i).into_owned();
            let lifted = lift_along(
                &pose,
                &direction.fixed_rows::<3>(0).into(),
                &direction.fixed_rows::<3>(3).into(),
            );
            let dm = model
                .leg_space_terms(&lifted, &dual_twist(&twist))
                .unwrap()
                .mass
                .map(|d| d.eps);
            gradient[i] = q_dot.dot(&(dm * q_dot));
        }
        let expected = mass_rate(&model, &pose, &twist) * q_dot - gradient * 0.5;
        let got = terms.coriolis * q_dot;
        assert!(
            (got - expected).amax() <= 1e-9 * expected.amax().max(1.0),
            "{got} vs {expected}"
        );
    }
}

/// Kinetic energy from each body's own velocity, independent of the model's
/// matrices: platform with payload, and per leg barrel and rod, spin-free.
fn kinetic_energy_of_bodies(g: &Geometry, pose: &Pose, twist: &Twist) -> f64 {
    let r = pose.orientation.to_rotation_matrix();
    let body = |m: &stewart_model::inertia::MassProperties| {
        let c = r * m.center_of_mass;
        let v = twist.linear + twist.angular.cross(&c);
        let i = r.matrix() * m.inertia_at_com * r.matrix().transpose();
        0.5 * m.mass * v.norm_squared() + 0.5 * twist.angular.dot(&(i * twist.angular))
    };
    let mut energy = body(&g.platform) + body(&g.payload);
    for (leg, s) in g.legs.iter().zip(leg_vectors(g, pose)) {
        let l = s.norm();
        let u = s / l;
        let s_dot = twist.linear
            + twist
                .angular
                .cross(&(pose.orientation * leg.platform_anchor));
        let l_dot = u.dot(&s_dot);
        let u_dot = (s_dot - u * l_dot) / l;
        let omega = u.cross(&u_dot);
        let c_cyl = leg.cylinder.center_of_mass.z;
        let c_rod = leg.neutral_length - leg.rod.center_of_mass.z;
        let v_cyl = u_dot * c_cyl;
        let v_rod = u * l_dot + u_dot * (l - c_rod);
        energy += 0.5 * leg.cylinder.mass * v_cyl.norm_squared()
            + 0.5 * leg.cylinder.inertia_at_com[(0, 0)] * omega.norm_squared();
        energy += 0.5 * leg.rod.mass * v_rod.norm_squared()
            + 0.5 * leg.rod.inertia_at_com[(0, 0)] * omega.norm_squared();
    }
    energy
}

#[test]
fn mass_matrix_gives_the_kinetic_energy_of_the_bodies() {
    let model = model();
    for (pose, twist) in random_states(500, 13) {
        let terms = model.leg_space_terms(&pose, &twist).unwrap();
        let from_model = 0.5 * terms.leg_rates.dot(&(terms.mass * terms.leg_rates));
        let from_bodies = kinetic_energy_of_bodies(model.geometry(), &pose, &twist);
        assert!(
            (from_model - from_bodies).abs() <= 1e-10 * from_bodies,
            "{from_model} vs {from_bodies} J"
        );
    }
}

/// Potential energy from each body's centre of mass height [J], in dual
/// numbers so that its derivative comes out exactly.
fn potential_energy(g: &Geometry, pose: &Pose<Dual64>, gravity: f64) -> Dual64 {
    type T = Dual64;
    let height = |m: &stewart_model::inertia::MassProperties| {
        pose.transform_point(&m.center_of_mass.map(T::from)).z * T::from(m.mass * gravity)
    };
    let mut v = height(&g.platform) + height(&g.payload);
    for (leg, s) in g.legs.iter().zip(leg_vectors(g, pose)) {
        let u = s / s.norm();
        let c_rod = leg.neutral_length - leg.rod.center_of_mass.z;
        v += u.z * T::from(leg.cylinder.center_of_mass.z * leg.cylinder.mass * gravity);
        v += (u * (s.norm() - T::from(c_rod))).z * T::from(leg.rod.mass * gravity);
    }
    v
}

#[test]
fn gravity_is_the_gradient_of_the_potential_energy() {
    let model = model();
    let g = model.geometry().clone();
    for (pose, twist) in random_states(300, 14) {
        let terms = model.leg_space_terms(&pose, &twist).unwrap();
        for i in 0..6 {
            let d = terms.jacobian_inverse.column(i).into_owned();
            let lifted = lift_along(
                &pose,
                &d.fixed_rows::<3>(0).into(),
                &d.fixed_rows::<3>(3).into(),
            );
            let dv = potential_energy(&g, &lifted, model.gravity).eps;
            assert!(
                (terms.gravity[i] - dv).abs() <= 1e-9 * dv.abs().max(1.0),
                "leg {i}: {} vs {dv} N",
                terms.gravity[i]
            );
        }
    }
}

#[test]
fn regressor_times_theta_is_the_model() {
    let model = model();
    let mut rng = ChaCha8Rng::seed_from_u64(15);
    for (pose, twist) in random_states(500, 15) {
        let nu = Vector6::from_fn(|_, _| rng.random_range(-0.5..0.5));
        let nu_dot = Vector6::from_fn(|_, _| rng.random_range(-5.0..5.0));
        let (terms, y) = model
            .terms_and_regressor(&pose, &twist, &nu, &nu_dot)
            .unwrap();
        let expected = terms.mass * nu_dot + terms.coriolis * nu + terms.gravity;
        let got = y * model.parameters().theta;
        assert!(
            (got - expected).amax() <= 1e-9 * expected.amax(),
            "{got} vs {expected}"
        );
    }
}

#[test]
fn forward_dynamics_inverts_inverse_dynamics() {
    let model = model();
    let mut rng = ChaCha8Rng::seed_from_u64(16);
    for (pose, twist) in random_states(200, 16) {
        let accel = Vector6::from_fn(|_, _| rng.random_range(-5.0..5.0));
        let forces = model.inverse_dynamics(&pose, &twist, &accel).unwrap();
        let (back, q_ddot) = model.forward_dynamics(&pose, &twist, &forces).unwrap();
        assert!((back - accel).amax() < 1e-8, "{back} vs {accel}");
        // q̈ against the leg-space equation M q̈ + C q̇ + G = f.
        let t = model.leg_space_terms(&pose, &twist).unwrap();
        let residual = t.mass * q_ddot + t.coriolis * t.leg_rates + t.gravity - forces;
        assert!(residual.amax() < 1e-8 * forces.amax(), "{residual}");
    }
}

#[test]
fn static_leg_forces_at_neutral_match_a_hand_calculation() {
    // By the layout's three-fold symmetry, with the payload's centre of mass on
    // the z axis, the six legs carry equal forces f at the neutral pose. Virtual
    // work along pure heave (δl = u_z δz for every leg, δs_z = δz):
    //   6 f u_z = (m_platform + m_payload) g
    //             + 6 g [m_cyl c_cyl (1 − u_z²)/l + m_rod ((1 − u_z²)(l − c_rod)/l + u_z² )]
    // since a leg's weight moment changes as u_z = s_z/l does.
    let model = model();
    let g = model.geometry();
    let grav = model.gravity;
    let pose = g.neutral_pose;
    let forces = model
        .inverse_dynamics(
            &pose,
            &Twist {
                linear: Vector3::zeros(),
                angular: Vector3::zeros(),
            },
            &Vector6::zeros(),
        )
        .unwrap();
    let leg = &g.legs[0];
    let s = leg_vectors(g, &pose)[0];
    let (l, uz) = (s.norm(), s.z / s.norm());
    let c_cyl = leg.cylinder.center_of_mass.z;
    let c_rod = leg.neutral_length - leg.rod.center_of_mass.z;
    let d_uz = (1.0 - uz * uz) / l; // ∂u_z/∂z at fixed horizontal offset
    let per_leg_weight =
        leg.cylinder.mass * c_cyl * d_uz + leg.rod.mass * (d_uz * (l - c_rod) + uz * uz);
    let f = ((g.platform.mass + g.payload.mass) * grav + 6.0 * grav * per_leg_weight) / (6.0 * uz);
    // The URDF stores coordinates to 1e-9 m, which breaks the symmetry at a
    // relative 1e-9 / 0.5 m; the tolerance is five times that.
    for (i, fi) in forces.iter().enumerate() {
        assert!(
            (fi - f).abs() < 1e-8 * f,
            "leg {}: {fi} N vs hand {f} N",
            i + 1
        );
    }
    // The load is well inside a 4.5 MPa supply on a 50 mm bore (8.8 kN).
    assert!(f > 1000.0 && f < 2000.0, "{f}");
}

#[test]
fn payload_changes_at_run_time() {
    let mut model = model();
    let still = Twist {
        linear: Vector3::zeros(),
        angular: Vector3::zeros(),
    };
    let pose = model.geometry().neutral_pose;
    let with = model
        .inverse_dynamics(&pose, &still, &Vector6::zeros())
        .unwrap();
    let payload = model.geometry().payload;
    model.set_payload(&stewart_model::inertia::MassProperties {
        mass: 0.0,
        inertia_at_com: nalgebra::Matrix3::zeros(),
        ..payload
    });
    let without = model
        .inverse_dynamics(&pose, &still, &Vector6::zeros())
        .unwrap();
    let lifted: f64 = (with - without)
        .iter()
        .zip(leg_vectors(model.geometry(), &pose))
        .map(|(df, s)| df * s.z / s.norm())
        .sum();
    assert!(
        (lifted - payload.mass * model.gravity).abs() < 1e-8 * lifted,
        "{lifted} N"
    );
    assert_eq!(
        model.parameters().platform_mass(),
        model.geometry().platform.mass
    );
    assert_eq!(
        *model.parameters(),
        InertialParameters::from_geometry(model.geometry())
    );
}

/// RK4 step of the free task-space model `M_x ẇ = −C_x w` on (pose, twist);
/// the orientation is integrated as a quaternion and renormalised.
fn rk4_free_step(model: &RigidBodyModel, pose: &Pose, twist: &Twist, dt: f64) -> (Pose, Twist) {
    let rate = |p: &Pose, w: &Twist| -> (Vector3<f64>, nalgebra::Quaternion<f64>, Vector6<f64>) {
        let t = model.task_space_terms(p, w).unwrap();
        let accel = t
            .mass
            .cholesky()
            .unwrap()
            .solve(&(-(t.coriolis * w.to_vector())));
        let q_dot = nalgebra::Quaternion::from_imag(w.angular) * *p.orientation.quaternion() * 0.5;
        (w.linear, q_dot, accel)
    };
    let advance = |k: &(Vector3<f64>, nalgebra::Quaternion<f64>, Vector6<f64>), h: f64| {
        let p = Pose {
            position: pose.position + k.0 * h,
            orientation: nalgebra::UnitQuaternion::new_normalize(
                *pose.orientation.quaternion() + k.1 * h,
            ),
        };
        (p, Twist::from_vector(&(twist.to_vector() + k.2 * h)))
    };
    let k1 = rate(pose, twist);
    let s2 = advance(&k1, dt / 2.0);
    let k2 = rate(&s2.0, &s2.1);
    let s3 = advance(&k2, dt / 2.0);
    let k3 = rate(&s3.0, &s3.1);
    let s4 = advance(&k3, dt);
    let k4 = rate(&s4.0, &s4.1);
    let mean = (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) / 6.0;
    let mean_q = (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) / 6.0;
    let mean_w = (k1.2 + k2.2 * 2.0 + k3.2 * 2.0 + k4.2) / 6.0;
    advance(&(mean, mean_q, mean_w), dt)
}

#[test]
fn free_model_conserves_kinetic_energy_over_ten_seconds() {
    let mut model = model();
    model.gravity = 0.0;
    let mut pose = model.geometry().neutral_pose;
    let mut twist = Twist {
        linear: Vector3::new(0.008, -0.006, 0.004),
        angular: Vector3::new(0.01, -0.012, 0.02),
    };
    let energy = |p: &Pose, w: &Twist| {
        0.5 * w
            .to_vector()
            .dot(&(model.task_space_terms(p, w).unwrap().mass * w.to_vector()))
    };
    let start = energy(&pose, &twist);
    let mut worst: f64 = 0.0;
    // RK4 at 1 ms: the local error is O(dt⁵) with time scales ≥ 1 s, far
    // below the 1e-6 asked; the energy drifts only by integration error.
    for _ in 0..10_000 {
        (pose, twist) = rk4_free_step(&model, &pose, &twist, 1e-3);
        worst = worst.max((energy(&pose, &twist) - start).abs() / start);
    }
    assert!(worst <= 1e-6, "relative kinetic energy drift {worst:e}");
    assert!(
        (pose.position - model.geometry().neutral_pose.position).norm() > 0.05,
        "the platform moved"
    );
}

#[test]
fn the_simulators_task_space_dynamics_equal_the_full_terms() {
    // Two assemblies of the same sums: they agree to rounding, 1e-12 of
    // each quantity's largest entry.
    let model = model();
    for (pose, twist) in random_states(500, 21) {
        let full = model.task_space_terms(&pose, &twist).unwrap();
        let fast = model.task_space_dynamics(&pose, &twist);
        let bias = full.coriolis * twist.to_vector() + full.gravity;
        assert!((fast.mass - full.mass).amax() <= 1e-12 * full.mass.amax());
        assert!((fast.bias - bias).amax() <= 1e-12 * bias.amax());
        assert!((fast.jacobian - full.jacobian).amax() <= 1e-12);
        assert!((fast.leg_lengths - full.leg_lengths).amax() <= 1e-12);
    }
}
