//! Platform pose and twist in the base frame.
//!
//! Frames: the base frame has z up and its origin at the centre of the base joint
//! plane; the platform frame has its origin at the centre of the platform joint
//! plane. Angles follow the motion-simulator convention: roll about x, pitch about
//! y, yaw about z, composed as `R = Rz(yaw) · Ry(pitch) · Rx(roll)` (extrinsic
//! x-y-z, the same as intrinsic z-y'-x'').

use nalgebra::{RealField, UnitQuaternion, Vector3, Vector6};

/// Pose of the platform frame in the base frame.
///
/// Generic over the scalar so that kinematics can be differentiated exactly with
/// dual numbers; `f64` is the default.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose<T: RealField + Copy = f64> {
    /// Platform origin in the base frame [m].
    pub position: Vector3<T>,
    /// Rotation from platform frame to base frame.
    pub orientation: UnitQuaternion<T>,
}

impl<T: RealField + Copy> Pose<T> {
    /// Builds a pose from a position [m] and roll, pitch, yaw [rad]
    /// (`R = Rz(yaw) · Ry(pitch) · Rx(roll)`).
    pub fn from_position_euler(position: Vector3<T>, roll: T, pitch: T, yaw: T) -> Self {
        Self {
            position,
            orientation: UnitQuaternion::from_euler_angles(roll, pitch, yaw),
        }
    }

    /// Builds a pose from the six coordinates `[x, y, z, roll, pitch, yaw]`
    /// in [m] and [rad] (`R = Rz(yaw) · Ry(pitch) · Rx(roll)`).
    pub fn from_coordinates(c: &Vector6<T>) -> Self {
        Self::from_position_euler(Vector3::new(c[0], c[1], c[2]), c[3], c[4], c[5])
    }

    /// The six coordinates `[x, y, z, roll, pitch, yaw]` in [m] and [rad]
    /// (`R = Rz(yaw) · Ry(pitch) · Rx(roll)`; pitch in [-π/2, π/2]).
    pub fn coordinates(&self) -> Vector6<T> {
        let (roll, pitch, yaw) = self.orientation.euler_angles();
        Vector6::new(
            self.position.x,
            self.position.y,
            self.position.z,
            roll,
            pitch,
            yaw,
        )
    }

    /// A point given in the platform frame, expressed in the base frame [m].
    pub fn transform_point(&self, point_in_platform: &Vector3<T>) -> Vector3<T> {
        self.position + self.orientation * point_in_platform
    }
}

impl Pose<f64> {
    /// The pose at the origin with no rotation.
    pub fn identity() -> Self {
        Self {
            position: Vector3::zeros(),
            orientation: UnitQuaternion::identity(),
        }
    }

    /// The pose displaced from `self` by `offset = [x, y, z, roll, pitch, yaw]`
    /// ([m], [rad]), the rotation applied about the platform origin and expressed
    /// in the base frame: `R = R(offset) · R(self)`.
    pub fn offset_by(&self, offset: &Vector6<f64>) -> Self {
        let delta = Self::from_coordinates(offset);
        Self {
            position: self.position + delta.position,
            orientation: delta.orientation * self.orientation,
        }
    }
}

/// Velocity of the platform in the base frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Twist<T: RealField + Copy = f64> {
    /// Velocity of the platform origin, in the base frame [m/s].
    pub linear: Vector3<T>,
    /// Angular velocity of the platform, in the base frame [rad/s].
    pub angular: Vector3<T>,
}

impl<T: RealField + Copy> Twist<T> {
    /// The twist as one vector `[v; ω]` ([m/s], [rad/s]).
    pub fn to_vector(&self) -> Vector6<T> {
        Vector6::new(
            self.linear.x,
            self.linear.y,
            self.linear.z,
            self.angular.x,
            self.angular.y,
            self.angular.z,
        )
    }

    /// A twist from `[v; ω]` ([m/s], [rad/s]).
    pub fn from_vector(v: &Vector6<T>) -> Self {
        Self {
            linear: Vector3::new(v[0], v[1], v[2]),
            angular: Vector3::new(v[3], v[4], v[5]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_sequence_is_z_y_x() {
        let (roll, pitch, yaw): (f64, f64, f64) = (0.1, -0.2, 0.3);
        let pose = Pose::from_position_euler(Vector3::zeros(), roll, pitch, yaw);
        let expected = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw)
            * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), pitch)
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), roll);
        assert!(pose.orientation.angle_to(&expected) < 1e-15);
        let c = pose.coordinates();
        assert!((c[3] - roll).abs() < 1e-14);
        assert!((c[4] - pitch).abs() < 1e-14);
        assert!((c[5] - yaw).abs() < 1e-14);
    }
}
