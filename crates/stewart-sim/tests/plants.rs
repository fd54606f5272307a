//! Validity of the Rapier plant against the analytic leg-space model, and of
//! the paper-model plant at rest and in its compliance modes (issue 4).

use nalgebra::{SymmetricEigen, Vector6};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use stewart_model::dynamics::RigidBodyModel;
use stewart_model::geometry::Geometry;
use stewart_model::kinematics::ForwardKinematics;
use stewart_model::pose::Pose;
use stewart_model::workspace::{boundary_along, single_axis_excursions};
use stewart_rig::description::RigDescription;
use stewart_sim::analytic::{AnalyticMechanics, AnalyticSettings};
use stewart_sim::mechanics::{LegDrive, Mechanics};
use stewart_sim::rapier::{RapierMechanics, RapierSettings};

mod common;
use common::{rig, still};

const PERIOD: f64 = 1e-3;

/// Random poses, half-way to the workspace boundary in random directions.
fn random_poses(g: &Geometry, count: usize, seed: u64) -> Vec<Pose> {
    let ex = single_axis_excursions(g);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let d = Vector6::from_fn(|i, _| rng.random_range(-1.0..1.0) * ex[i].max);
            let (reach, _) = boundary_along(g, &d);
            g.neutral_pose.offset_by(&(d * (0.5 * reach)))
        })
        .collect()
}

#[test]
fn rapier_plant_follows_the_analytic_dynamics_for_the_same_leg_forces() {
    // Both plants get the same force law on their own legs: the static forces
    // at the start, a stiff spring-damper about the start lengths (2 MN/m,
    // 4 kN·s/m, so the motion stays bounded; constant forces alone would let
    // the platform run away with a time constant of about 0.25 s) and a
    // 1…3 Hz drive of up to ±1 kN per leg (70% of the static load), which
    // accelerates the platform by up to about 0.7 g, inside Table 1's ±1 g. The reference is the analytic model at 200 substeps.
    let g = rig();
    let model = RigidBodyModel::new(g.clone());
    let mut rng = ChaCha8Rng::seed_from_u64(40);
    for start in random_poses(&g, 3, 41) {
        let f0 = model
            .inverse_dynamics(&start, &still(), &Vector6::zeros())
            .unwrap();
        let amplitude = Vector6::from_fn(|_, _| rng.random_range(-1.0e3..1.0e3));
        let omega = Vector6::from_fn(|_, _| {
            rng.random_range(2.0 * std::f64::consts::PI..6.0 * std::f64::consts::PI)
        });
        let mut rapier = RapierMechanics::at_pose(&g, &start, RapierSettings::default());
        let mut reference =
            AnalyticMechanics::at_pose(&g, &start, AnalyticSettings { substeps: 200 });
        let l0 = reference.legs().length;
        let law = |m: &dyn Mechanics, t: f64| {
            let legs = m.legs();
            f0 + amplitude.component_mul(&omega.map(|w| (w * t).sin())) + (l0 - legs.length) * 2e6
                - legs.rate * 4e3
        };
        let (mut worst_position, mut worst_angle, mut worst_gap, mut moved): (f64, f64, f64, f64) =
            (0.0, 0.0, 0.0, 0.0);
        for k in 0..2000 {
            let t = k as f64 * PERIOD;
            let (fr, fa) = (law(&rapier, t), law(&reference, t));
            rapier.step(&LegDrive::force(fr), PERIOD).unwrap();
            reference.step(&LegDrive::force(fa), PERIOD).unwrap();
            worst_position =
                worst_position.max((rapier.pose().position - reference.pose().position).norm());
            worst_angle = worst_angle.max(
                rapier
                    .pose()
                    .orientation
                    .angle_to(&reference.pose().orientation),
            );
            worst_gap = worst_gap.max(rapier.closure_gap());
            moved = moved.max((reference.pose().position - start.position).norm());
        }
        println!(
            "pose error {worst_position:.3e} m, {:.3e}°, gap {worst_gap:.3e} m, moved {moved:.4} m",
            worst_angle.to_degrees()
        );
        // The motion must dwarf the tolerance (0.1 mm) by an order of magnitude.
        assert!(moved > 2e-3, "the drive must move the platform: {moved} m");
        assert!(worst_position <= 1e-4, "position error {worst_position} m");
        assert!(
            worst_angle.to_degrees() <= 0.01,
            "angle error {}°",
            worst_angle.to_degrees()
        );
        assert!(worst_gap <= 1e-5, "loop-closure gap {worst_gap} m");
    }
}

#[test]
fn locked_actuators_hold_the_500_kg_payload_at_neutral_without_drift_for_60_s() {
    // Actuators locked at qm = q + f/K, f the static leg forces from the
    // rigid-body model: the legs are springs (K = 40 MN/m) whose equilibrium
    // is exactly the neutral pose. The plant must stay there: static
    // equilibrium under gravity, and no drift.
    let g = rig();
    assert!((g.payload.mass - 500.0).abs() < 1e-12);
    let model = RigidBodyModel::new(g.clone());
    let f_eq = model
        .inverse_dynamics(&g.neutral_pose, &still(), &Vector6::zeros())
        .unwrap();
    let q_eq = stewart_model::kinematics::leg_lengths(&g, &g.neutral_pose);
    let stiffness = RigDescription::reference().rating.leg_stiffness;
    let drive = LegDrive::spring(
        Vector6::zeros(),
        Vector6::repeat(stiffness),
        q_eq + f_eq / stiffness,
    );
    let mut rapier = RapierMechanics::new(&g, RapierSettings::default());
    let (mut worst, mut gap): (f64, f64) = (0.0, 0.0);
    let mut settled = None;
    for n in 0..60_000 {
        rapier.step(&drive, PERIOD).unwrap();
        worst = worst.max((rapier.pose().position - g.neutral_pose.position).norm());
        gap = gap.max(rapier.closure_gap());
        if n == 999 {
            settled = Some(rapier.pose());
        }
    }
    let settled = settled.unwrap();
    let drift = (rapier.pose().position - settled.position).norm();
    println!(
        "60 s: worst offset from neutral {worst:.3e} m, drift after 1 s {drift:.3e} m, gap {gap:.3e} m"
    );
    // Static equilibrium: the springs' static deflection is f/K = 36 µm.
    // Rapier's joint solver leaves a standing error of about 0.3% of the
    // leg forces (tests/hydraulics.rs), so the platform settles within
    // 0.003 × 36 µm ≈ 0.1 µm of neutral (measured 0.24 µm); 1 µm bounds
    // that, 2% of one A/D count's worth of stroke (55 µm).
    assert!(worst <= 1e-6, "platform moved {worst} m from neutral");
    // No drift: once settled, it stays put to well under a micrometre.
    assert!(drift <= 1e-7, "drifted {drift} m between 1 s and 60 s");
    // Rapier's solver leaves a velocity jitter at rest, measured at about
    // 0.6 mm/s (2.5 counts of the ±0.5 m/s velocity channel) with no net
    // motion; bound it at 1 mm/s.
    let jitter = rapier.legs().rate.amax();
    assert!(jitter <= 1e-3, "leg rates at rest {jitter} m/s");
    assert!(gap <= 1e-5);
}

/// Rings each compliance mode on the plant `make` builds at a pose.
fn ring_compliance_modes<M: Mechanics>(label: &str, substeps: usize, make: impl Fn(&Pose) -> M) {
    // Actuators clamped (qm fixed), the six legs are springs of stiffness K on
    // the rig's inertia: in leg space M q̈ = −K (q − q_eq), so the modes are the
    // eigenvectors of M and ω_k = √(K / m_k), m_k the k-th eigenvalue of M
    // (the mode's effective mass). Each mode is started on its own and its
    // period measured from zero crossings, its decay from the peaks of the
    // first and the last 100 ms of 400 ms. The springs have no physical
    // damping; both plants' implicit spring, a backward-Euler step, adds
    // ζ ≈ ωh/2 per substep h (1.1% at 88 rad/s, 7% at 600 rad/s with h =
    // 0.25 ms), and no more may show.
    let g = rig();
    let model = RigidBodyModel::new(g.clone());
    let stiffness = RigDescription::reference().rating.leg_stiffness;
    let equilibrium = g.neutral_pose;
    let f_eq = model
        .inverse_dynamics(&equilibrium, &still(), &Vector6::zeros())
        .unwrap();
    let mass = model.leg_space_terms(&equilibrium, &still()).unwrap().mass;
    let modes = SymmetricEigen::new(mass);
    let q_eq = stewart_model::kinematics::leg_lengths(&g, &equilibrium);
    for k in 0..6 {
        let m_eff = modes.eigenvalues[k];
        let shape = modes.eigenvectors.column(k).into_owned();
        let predicted = (stiffness / m_eff).sqrt();
        let start = ForwardKinematics::default()
            .solve(&g, &(q_eq + shape * 1e-4), &equilibrium)
            .unwrap()
            .pose;
        let mut plant = make(&start);
        let mut crossings = Vec::new();
        let mut excursions = Vec::new();
        let mut previous = shape.dot(&(plant.legs().length - q_eq));
        for n in 0..400 {
            let drive = LegDrive::spring(f_eq, Vector6::repeat(stiffness), q_eq);
            plant.step(&drive, PERIOD).unwrap();
            let x = shape.dot(&(plant.legs().length - q_eq));
            excursions.push(x.abs());
            if previous.signum() != x.signum() {
                crossings.push((n as f64 + previous.abs() / (previous.abs() + x.abs())) * PERIOD);
            }
            previous = x;
        }
        assert!(
            crossings.len() >= 6,
            "{label} mode {k}: {} crossings",
            crossings.len()
        );
        let half_periods =
            (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
        let measured = std::f64::consts::PI / half_periods;
        // The largest excursion in each window and when it happened: the
        // decay over the time between the two peaks.
        let peak = |from: usize, to: usize| {
            (from..to)
                .map(|n| (n, excursions[n]))
                .fold((from, 0.0), |best, x| if x.1 > best.1 { x } else { best })
        };
        let (early, late) = (peak(0, 100), peak(300, 400));
        let damping = (early.1 / late.1).ln() / (measured * (late.0 - early.0) as f64 * PERIOD);
        let numerical = measured * PERIOD / substeps as f64 / 2.0;
        println!(
            "{label} mode {k}: m_eff {m_eff:.1} kg, predicted {predicted:.1} rad/s, measured {measured:.1} rad/s, damping ratio {damping:.4} (ωh/2 {numerical:.4})"
        );
        assert!(
            damping <= 1.2 * numerical,
            "{label} mode {k}: damping ratio {damping}"
        );
        // Measured within 0.5%: the modes couple weakly through the legs'
        // own rotation, which the leg-space mass at the equilibrium holds
        // fixed; 2% bounds it.
        assert!(
            (measured / predicted - 1.0).abs() <= 0.02,
            "{label} mode {k}: {measured} vs {predicted} rad/s"
        );
    }
}

#[test]
fn each_compliance_mode_rings_at_its_predicted_frequency() {
    let g = rig();
    ring_compliance_modes(
        "rapier",
        RapierSettings::default().solver_iterations,
        |pose| RapierMechanics::at_pose(&g, pose, RapierSettings::default()),
    );
    ring_compliance_modes("analytic", AnalyticSettings::default().substeps, |pose| {
        AnalyticMechanics::at_pose(&g, pose, AnalyticSettings::default())
    });
}
