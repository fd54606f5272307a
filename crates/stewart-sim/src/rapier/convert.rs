//! The one place where nalgebra (model side) meets glam (Rapier side).

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use rapier3d_f64::math::{Matrix, Pose as RapierPose, Rotation, Vector};
use stewart_model::pose::Pose;

/// nalgebra vector → glam vector.
pub(crate) fn to_glam(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

/// glam vector → nalgebra vector.
pub(crate) fn to_na(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

/// nalgebra rotation → glam quaternion.
pub(crate) fn rotation_to_glam(q: &UnitQuaternion<f64>) -> Rotation {
    Rotation::from_xyzw(q.i, q.j, q.k, q.w)
}

/// glam quaternion → nalgebra rotation.
pub(crate) fn rotation_to_na(q: &Rotation) -> UnitQuaternion<f64> {
    UnitQuaternion::new_normalize(Quaternion::new(q.w, q.x, q.y, q.z))
}

/// Model pose → Rapier pose.
pub(crate) fn pose_to_glam(pose: &Pose) -> RapierPose {
    RapierPose::from_parts(to_glam(&pose.position), rotation_to_glam(&pose.orientation))
}

/// Rapier pose → model pose.
pub(crate) fn pose_to_na(pose: &RapierPose) -> Pose {
    Pose {
        position: to_na(pose.translation),
        orientation: rotation_to_na(&pose.rotation),
    }
}

/// nalgebra 3×3 → glam 3×3.
pub(crate) fn matrix_to_glam(m: &Matrix3<f64>) -> Matrix {
    Matrix::from_cols(
        Vector::new(m[(0, 0)], m[(1, 0)], m[(2, 0)]),
        Vector::new(m[(0, 1)], m[(1, 1)], m[(2, 1)]),
        Vector::new(m[(0, 2)], m[(1, 2)], m[(2, 2)]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_round_trip() {
        let pose = Pose::from_position_euler(Vector3::new(0.1, -0.2, 0.6), 0.1, -0.2, 0.3);
        let back = pose_to_na(&pose_to_glam(&pose));
        assert!((back.position - pose.position).norm() < 1e-15);
        assert!(back.orientation.angle_to(&pose.orientation) < 1e-15);
        let m = Matrix3::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0);
        let g = matrix_to_glam(&m);
        let v = Vector3::new(0.3, -1.0, 2.0);
        assert!((to_na(g * to_glam(&v)) - m * v).norm() < 1e-14);
    }
}
