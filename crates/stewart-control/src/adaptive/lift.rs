//! Second-order lifting of a motion into `Dual2` numbers (value, first and
//! second time derivative), for the desired regressor's `Ẏ_d` and `Ÿ_d`.

use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};
use num_dual::Dual2_64;
use stewart_model::pose::{Pose, Twist};

/// A vector with its first two time derivatives.
pub(crate) fn jet3(v: &Vector3<f64>, d1: &Vector3<f64>, d2: &Vector3<f64>) -> Vector3<Dual2_64> {
    Vector3::from_fn(|i, _| Dual2_64::new(v[i], d1[i], d2[i]))
}

/// A 6-vector with its first two time derivatives.
pub(crate) fn jet6(v: &Vector6<f64>, d1: &Vector6<f64>, d2: &Vector6<f64>) -> Vector6<Dual2_64> {
    Vector6::from_fn(|i, _| Dual2_64::new(v[i], d1[i], d2[i]))
}

/// The pose moving with twist `w = [v; ω]` and twist rate `ẇ`, to second
/// order: `q̇ = ½ ω ⊗ q`, `q̈ = ½ (ω̇ ⊗ q + ω ⊗ q̇)`.
pub(crate) fn lift2(pose: &Pose, w: &Vector6<f64>, w_dot: &Vector6<f64>) -> Pose<Dual2_64> {
    let q = *pose.orientation.quaternion();
    let omega = Quaternion::from_imag(Vector3::new(w[3], w[4], w[5]));
    let alpha = Quaternion::from_imag(Vector3::new(w_dot[3], w_dot[4], w_dot[5]));
    let q1 = omega * q * 0.5;
    let q2 = (alpha * q + omega * q1) * 0.5;
    let d = |a: f64, b: f64, c: f64| Dual2_64::new(a, b, c);
    Pose {
        position: jet3(
            &pose.position,
            &Vector3::new(w[0], w[1], w[2]),
            &Vector3::new(w_dot[0], w_dot[1], w_dot[2]),
        ),
        orientation: UnitQuaternion::new_unchecked(Quaternion::new(
            d(q.w, q1.w, q2.w),
            d(q.i, q1.i, q2.i),
            d(q.j, q1.j, q2.j),
            d(q.k, q1.k, q2.k),
        )),
    }
}

/// A twist with its first two time derivatives.
pub(crate) fn twist2(
    w: &Vector6<f64>,
    w_dot: &Vector6<f64>,
    w_ddot: &Vector6<f64>,
) -> Twist<Dual2_64> {
    Twist::from_vector(&jet6(w, w_dot, w_ddot))
}
