//! Platform pose and twist from the measured legs, as a controller sees them.

use nalgebra::Vector6;
use stewart_model::geometry::Geometry;
use stewart_model::kinematics::{ForwardKinematics, leg_jacobian};
use stewart_model::pose::{Pose, Twist};

/// Forward kinematics warm-started from the previous period, and the twist
/// `w = J⁻¹ q̇`. Keeps the last good pose when a solve fails.
#[derive(Debug, Clone)]
pub struct PoseEstimator {
    geometry: Geometry,
    solver: ForwardKinematics,
    pose: Pose,
}

impl PoseEstimator {
    /// An estimator starting from the neutral pose.
    pub fn new(geometry: Geometry) -> Self {
        let pose = geometry.neutral_pose;
        Self {
            geometry,
            solver: ForwardKinematics::default(),
            pose,
        }
    }

    /// Back to the neutral pose.
    pub fn reset(&mut self) {
        self.pose = self.geometry.neutral_pose;
    }

    /// Pose and twist for leg lengths [m] and rates [m/s].
    pub fn update(&mut self, lengths: &Vector6<f64>, rates: &Vector6<f64>) -> (Pose, Twist) {
        if let Ok(solution) = self.solver.solve(&self.geometry, lengths, &self.pose) {
            self.pose = solution.pose;
        }
        let w = leg_jacobian(&self.geometry, &self.pose)
            .lu()
            .solve(rates)
            .unwrap_or_else(Vector6::zeros);
        (self.pose, Twist::from_vector(&w))
    }
}
