//! Closed-form inverse kinematics: pose → leg lengths, twist → leg rates.

use nalgebra::{RealField, Vector3, Vector6, convert};

use crate::geometry::{Geometry, LEG_COUNT};
use crate::pose::{Pose, Twist};

/// The six leg vectors `x + R p_i − b_i`, from base anchor to platform anchor,
/// in the base frame [m].
pub fn leg_vectors<T: RealField + Copy>(
    geometry: &Geometry,
    pose: &Pose<T>,
) -> [Vector3<T>; LEG_COUNT] {
    std::array::from_fn(|i| {
        let leg = &geometry.legs[i];
        let p: Vector3<T> = leg.platform_anchor.map(convert);
        let b: Vector3<T> = leg.base_anchor.map(convert);
        pose.transform_point(&p) - b
    })
}

/// The six leg lengths, joint centre to joint centre [m].
pub fn leg_lengths<T: RealField + Copy>(geometry: &Geometry, pose: &Pose<T>) -> Vector6<T> {
    let v = leg_vectors(geometry, pose);
    Vector6::from_fn(|i, _| v[i].norm())
}

/// The six leg extension rates [m/s] for the platform moving with `twist`:
/// `l̇_i = u_i · (v + ω × R p_i)`, `u_i` the unit leg vector.
pub fn leg_rates<T: RealField + Copy>(
    geometry: &Geometry,
    pose: &Pose<T>,
    twist: &Twist<T>,
) -> Vector6<T> {
    let v = leg_vectors(geometry, pose);
    Vector6::from_fn(|i, _| {
        let arm = pose.orientation * geometry.legs[i].platform_anchor.map(convert::<f64, T>);
        let u = v[i].normalize();
        u.dot(&(twist.linear + twist.angular.cross(&arm)))
    })
}
