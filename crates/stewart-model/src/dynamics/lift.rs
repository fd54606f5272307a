//! Lifting a pose and twist into dual numbers, to differentiate along a motion.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use num_dual::Dual64;

use crate::pose::{Pose, Twist};

/// The pose moving with `twist` as a dual number: real part `pose`, dual part
/// its time derivative. Any function of it evaluated generically yields its
/// value and its exact time derivative along the motion.
pub fn lift(pose: &Pose, twist: &Twist) -> Pose<Dual64> {
    lift_along(pose, &twist.linear, &twist.angular)
}

/// As [`lift`] with the derivative direction given by a linear velocity [m/s]
/// and a base-frame angular velocity [rad/s].
pub fn lift_along(pose: &Pose, linear: &Vector3<f64>, angular: &Vector3<f64>) -> Pose<Dual64> {
    let q = pose.orientation.quaternion();
    // q̇ = ½ [0, ω] ⊗ q for ω in the base frame.
    let q_dot = Quaternion::from_imag(*angular) * q * 0.5;
    let dual = |re: f64, eps: f64| Dual64::new(re, eps);
    Pose {
        position: Vector3::from_fn(|i, _| dual(pose.position[i], linear[i])),
        orientation: UnitQuaternion::new_unchecked(Quaternion::new(
            dual(q.w, q_dot.w),
            dual(q.i, q_dot.i),
            dual(q.j, q_dot.j),
            dual(q.k, q_dot.k),
        )),
    }
}
