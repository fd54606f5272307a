//! Forward kinematics: leg lengths → pose, by Newton–Raphson on SE(3).

use nalgebra::{UnitQuaternion, Vector3, Vector6};

use crate::error::KinematicsError;
use crate::geometry::Geometry;
use crate::pose::Pose;

use super::{condition_number, leg_jacobian, leg_lengths};

/// Settings of the Newton–Raphson forward kinematics solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForwardKinematics {
    /// Largest leg-length residual accepted as converged [m]. Default 1e-10 m,
    /// a margin of ten under the 1e-9 m the bench promises.
    pub tolerance: f64,
    /// Iteration limit. Default 30; from a pose a few centimetres away Newton
    /// needs four to six.
    pub max_iterations: usize,
    /// Largest accepted condition number of the scaled Jacobian (see
    /// [`condition_number`]). Default 1e6. Infinite skips the SVD that
    /// computes it (about 2 µs): a tracking loop warm-started each period may
    /// rely on the Newton step's LU failing at a singular pose instead; the
    /// solution's `condition` is then NaN.
    pub max_condition: f64,
}

impl Default for ForwardKinematics {
    fn default() -> Self {
        Self {
            tolerance: 1e-10,
            max_iterations: 30,
            max_condition: 1e6,
        }
    }
}

/// A converged forward-kinematics solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForwardSolution {
    /// The platform pose.
    pub pose: Pose,
    /// Newton iterations used.
    pub iterations: usize,
    /// Largest leg-length residual left [m].
    pub residual: f64,
    /// Condition number of the scaled Jacobian at the solution.
    pub condition: f64,
}

impl ForwardKinematics {
    /// The pose whose leg lengths are `lengths` [m], searched from `start`
    /// (the previous solution, or the neutral pose).
    ///
    /// # Errors
    /// [`KinematicsError::NotFinite`] for a non-finite length,
    /// [`KinematicsError::Singular`] when the Jacobian is too badly conditioned,
    /// [`KinematicsError::NotConverged`] after `max_iterations`, and
    /// [`KinematicsError::OtherAssemblyMode`] when the solution has the platform
    /// below the base or turned over. It never returns an unconverged pose.
    pub fn solve(
        &self,
        geometry: &Geometry,
        lengths: &Vector6<f64>,
        start: &Pose,
    ) -> Result<ForwardSolution, KinematicsError> {
        if let Some(i) = lengths.iter().position(|l| !l.is_finite()) {
            return Err(KinematicsError::NotFinite {
                what: format!("length of leg {}", i + 1),
            });
        }
        let scale = characteristic_length(geometry);
        let mut pose = *start;
        let mut residual = f64::INFINITY;
        for iteration in 0..=self.max_iterations {
            let error = leg_lengths(geometry, &pose) - lengths;
            residual = error.amax();
            if residual <= self.tolerance {
                return self.accept(geometry, pose, iteration, residual, scale);
            }
            if iteration == self.max_iterations || !residual.is_finite() {
                break;
            }
            let jacobian = leg_jacobian(geometry, &pose);
            let Some(step) = jacobian.lu().solve(&(-error)) else {
                return Err(KinematicsError::Singular {
                    condition: f64::INFINITY,
                    limit: self.max_condition,
                });
            };
            pose.position += Vector3::new(step[0], step[1], step[2]);
            pose.orientation =
                UnitQuaternion::from_scaled_axis(Vector3::new(step[3], step[4], step[5]))
                    * pose.orientation;
        }
        Err(KinematicsError::NotConverged {
            iterations: self.max_iterations,
            residual_m: residual,
        })
    }

    fn accept(
        &self,
        geometry: &Geometry,
        pose: Pose,
        iterations: usize,
        residual: f64,
        scale: f64,
    ) -> Result<ForwardSolution, KinematicsError> {
        let condition = if self.max_condition.is_infinite() {
            f64::NAN
        } else {
            condition_number(&leg_jacobian(geometry, &pose), scale)
        };
        if !self.max_condition.is_infinite()
            && (condition.is_nan() || condition > self.max_condition)
        {
            return Err(KinematicsError::Singular {
                condition,
                limit: self.max_condition,
            });
        }
        if pose.position.z <= 0.0 {
            return Err(KinematicsError::OtherAssemblyMode {
                why: format!(
                    "platform origin at z = {:.4} m, below the base",
                    pose.position.z
                ),
            });
        }
        let up = pose.orientation * Vector3::z();
        if up.z <= 0.0 {
            return Err(KinematicsError::OtherAssemblyMode {
                why: "platform turned over".to_string(),
            });
        }
        Ok(ForwardSolution {
            pose,
            iterations,
            residual,
            condition,
        })
    }
}

/// Mean distance of the platform anchors from the platform origin [m]; scales
/// the Jacobian's rotational columns for a dimensionless condition number.
pub(crate) fn characteristic_length(geometry: &Geometry) -> f64 {
    geometry
        .legs
        .iter()
        .map(|l| l.platform_anchor.norm())
        .sum::<f64>()
        / 6.0
}
