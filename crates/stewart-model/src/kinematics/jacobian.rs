//! The leg Jacobian `J` with `l̇ = J [v; ω]` and its condition number.

use nalgebra::{Matrix6, RealField, Vector3, convert};

use crate::geometry::Geometry;
use crate::pose::Pose;

use super::leg_vectors;

/// The leg Jacobian at `pose`: row `i` is `[u_iᵀ, (R p_i × u_i)ᵀ]`, so that
/// `l̇ = J [v; ω]` with `v` [m/s] and `ω` [rad/s] in the base frame.
/// Translational columns are dimensionless, rotational ones in [m].
pub fn leg_jacobian<T: RealField + Copy>(geometry: &Geometry, pose: &Pose<T>) -> Matrix6<T> {
    let v = leg_vectors(geometry, pose);
    let mut j = Matrix6::zeros();
    for (i, leg) in geometry.legs.iter().enumerate() {
        let u = v[i].normalize();
        let arm: Vector3<T> = pose.orientation * leg.platform_anchor.map(convert::<f64, T>);
        let m = arm.cross(&u);
        for k in 0..3 {
            j[(i, k)] = u[k];
            j[(i, k + 3)] = m[k];
        }
    }
    j
}

/// Condition number (ratio of largest to smallest singular value) of the
/// Jacobian with its rotational columns divided by `characteristic_length` [m],
/// which makes it dimensionless. Infinite at a singular pose, and for a
/// non-finite Jacobian or a zero length.
pub fn condition_number(jacobian: &Matrix6<f64>, characteristic_length: f64) -> f64 {
    let mut scaled = *jacobian;
    for r in 0..6 {
        for c in 3..6 {
            scaled[(r, c)] /= characteristic_length;
        }
    }
    // nalgebra's SVD does not terminate on non-finite input.
    if !scaled.iter().all(|v| v.is_finite()) {
        return f64::INFINITY;
    }
    let s = scaled.singular_values();
    let (max, min) = (s.max(), s.min());
    if min <= 0.0 { f64::INFINITY } else { max / min }
}
