//! Inverse and forward kinematics and the Jacobian on the reference rig.

mod common;

use nalgebra::{UnitQuaternion, Vector3, Vector6};
use stewart_model::error::KinematicsError;
use stewart_model::kinematics::{ForwardKinematics, leg_jacobian, leg_lengths, leg_rates};
use stewart_model::pose::{Pose, Twist};

#[test]
fn forward_of_inverse_is_identity_on_10000_reachable_poses() {
    let g = common::reference_rig();
    let fk = ForwardKinematics::default();
    let mut worst_position: f64 = 0.0;
    let mut worst_angle: f64 = 0.0;
    for pose in common::random_reachable_poses(10_000, 1) {
        let lengths = leg_lengths(&g, &pose);
        let solution = fk
            .solve(&g, &lengths, &g.neutral_pose)
            .expect("reachable pose converges");
        worst_position = worst_position.max((solution.pose.position - pose.position).norm());
        worst_angle = worst_angle.max(solution.pose.orientation.angle_to(&pose.orientation));
        assert!(solution.residual <= 1e-10);
    }
    // The leg residual is ≤ 1e-10 m and the Jacobian is well conditioned over
    // the workspace (condition < 20), so the pose error is ≤ 20 × 1e-10 m.
    assert!(
        worst_position <= 1e-9,
        "worst position error {worst_position:e} m"
    );
    assert!(worst_angle <= 1e-9, "worst angle error {worst_angle:e} rad");
}

#[test]
fn jacobian_matches_central_finite_differences() {
    let g = common::reference_rig();
    let h = 1e-6;
    for pose in common::random_reachable_poses(200, 2) {
        let j = leg_jacobian(&g, &pose);
        for k in 0..6 {
            let mut step = Vector6::zeros();
            step[k] = h;
            let moved = |s: f64| Pose {
                position: pose.position + s * Vector3::new(step[0], step[1], step[2]),
                orientation: UnitQuaternion::from_scaled_axis(
                    s * Vector3::new(step[3], step[4], step[5]),
                ) * pose.orientation,
            };
            let fd = (leg_lengths(&g, &moved(1.0)) - leg_lengths(&g, &moved(-1.0))) / (2.0 * h);
            // Central differences err by h²/6 · l''' ~ 1e-12 · O(1/m); rounding
            // adds ε·l/h ~ 1e-10.
            assert!(
                (fd - j.column(k)).amax() < 1e-8,
                "column {k}: {fd} vs {}",
                j.column(k)
            );
        }
    }
}

#[test]
fn leg_rates_are_the_jacobian_times_the_twist() {
    let g = common::reference_rig();
    let pose = common::random_reachable_poses(1, 3)[0];
    let twist = Twist {
        linear: Vector3::new(0.1, -0.2, 0.05),
        angular: Vector3::new(0.3, 0.1, -0.2),
    };
    let rates = leg_rates(&g, &pose, &twist);
    let expected = leg_jacobian(&g, &pose) * twist.to_vector();
    assert!((rates - expected).amax() < 1e-14);
}

#[test]
fn forward_kinematics_fails_rather_than_returning_a_wrong_pose() {
    let g = common::reference_rig();
    let target = g
        .neutral_pose
        .offset_by(&Vector6::new(0.05, -0.04, 0.03, 0.05, 0.04, -0.1));
    let lengths = leg_lengths(&g, &target);
    let one_step = ForwardKinematics {
        max_iterations: 1,
        ..Default::default()
    };
    match one_step.solve(&g, &lengths, &g.neutral_pose) {
        Err(KinematicsError::NotConverged {
            iterations: 1,
            residual_m,
        }) => assert!(residual_m > 1e-10),
        other => panic!("expected NotConverged, got {other:?}"),
    }
    let mut bad = lengths;
    bad[2] = f64::NAN;
    assert!(matches!(
        ForwardKinematics::default().solve(&g, &bad, &g.neutral_pose),
        Err(KinematicsError::NotFinite { .. })
    ));
    // Legs far too short to reach the platform from above: Newton either
    // fails or lands on a mode the rig cannot be in, and says which.
    let short = Vector6::repeat(0.05);
    let result = ForwardKinematics::default().solve(&g, &short, &g.neutral_pose);
    assert!(result.is_err(), "got {result:?}");
}

#[test]
fn singular_geometry_is_reported() {
    // All platform anchors at the platform origin: no leg resists rotation, so
    // the Jacobian's rotational columns vanish.
    let mut g = common::reference_rig();
    for leg in &mut g.legs {
        leg.platform_anchor = Vector3::zeros();
    }
    let lengths = leg_lengths(&g, &g.neutral_pose);
    match ForwardKinematics::default().solve(&g, &lengths, &g.neutral_pose) {
        Err(KinematicsError::Singular { .. }) => {}
        other => panic!("expected Singular, got {other:?}"),
    }
}
