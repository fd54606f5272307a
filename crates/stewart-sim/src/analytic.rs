//! The analytic plant: the leg-space rigid-body model of `stewart-model`
//! integrated directly, for fast sweeps. Legs are spin-free and joints exact,
//! so there are no closure gaps; the end stops are stiff one-sided buffers.

use nalgebra::{UnitQuaternion, Vector3, Vector6};
use stewart_model::dynamics::RigidBodyModel;
use stewart_model::geometry::Geometry;
use stewart_model::inertia::MassProperties;
use stewart_model::kinematics::leg_lengths;
use stewart_model::pose::{Pose, Twist};

use crate::error::SimError;
use crate::mechanics::{LegDrive, LegMotion, Mechanics};

/// Stiffness of the end-of-stroke stops [N/m]: a buffer of 100 MN/m, well
/// above the 40 MN/m legs, stable in the 0.25 ms substeps (ω·h ≈ 0.24 on the
/// lightest leg mode).
pub const END_STOP_STIFFNESS: f64 = 1e8;
/// Damping of the end stops while compressed [N·s/m].
pub const END_STOP_DAMPING: f64 = 2e5;

/// Forces of the end-of-stroke stops [N], pushing a leg back into its
/// stroke when it is beyond an end; zero inside, and never pulling.
fn end_stop_forces(geometry: &Geometry, q: &Vector6<f64>, q_dot: &Vector6<f64>) -> Vector6<f64> {
    Vector6::from_fn(|i, _| {
        let leg = &geometry.legs[i];
        let below = leg.length_min - q[i];
        let above = q[i] - leg.length_max;
        if below > 0.0 {
            (END_STOP_STIFFNESS * below - END_STOP_DAMPING * q_dot[i]).max(0.0)
        } else if above > 0.0 {
            (-END_STOP_STIFFNESS * above - END_STOP_DAMPING * q_dot[i]).min(0.0)
        } else {
            0.0
        }
    })
}

/// Integration settings of the analytic plant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalyticSettings {
    /// Semi-implicit Euler substeps per step. Default 4, as many as the
    /// Rapier plant's solver substeps, so both resolve the same time scales.
    pub substeps: usize,
}

impl Default for AnalyticSettings {
    fn default() -> Self {
        Self { substeps: 4 }
    }
}

/// The leg-space model integrated in task space (pose, twist) by
/// semi-implicit Euler, linearly implicit in the leg springs: `w⁺` from the
/// momentum balance with the spring force at the predicted lengths, then
/// `x ⊕= h w⁺`. Like the Rapier plant's implicit motor, this damps the
/// compliance modes numerically by `ζ ≈ ωh/2`, so both plants ring alike.
#[derive(Debug, Clone)]
pub struct AnalyticMechanics {
    model: RigidBodyModel,
    settings: AnalyticSettings,
    pose: Pose,
    twist: Twist,
    time: f64,
}

impl AnalyticMechanics {
    /// The rig at rest at `pose`.
    pub fn at_pose(geometry: &Geometry, pose: &Pose, settings: AnalyticSettings) -> Self {
        Self {
            model: RigidBodyModel::new(geometry.clone()),
            settings,
            pose: *pose,
            twist: Twist {
                linear: Vector3::zeros(),
                angular: Vector3::zeros(),
            },
            time: 0.0,
        }
    }

    /// The rig at rest at the neutral pose.
    pub fn new(geometry: &Geometry, settings: AnalyticSettings) -> Self {
        Self::at_pose(geometry, &geometry.neutral_pose, settings)
    }

    /// The model the plant integrates.
    pub fn model(&self) -> &RigidBodyModel {
        &self.model
    }

    /// Sets the gravitational acceleration [m/s²].
    pub fn set_gravity(&mut self, gravity: f64) {
        self.model.gravity = gravity;
    }

    /// Simulated time [s].
    pub fn time(&self) -> f64 {
        self.time
    }
}

impl Mechanics for AnalyticMechanics {
    fn step(&mut self, drive: &LegDrive, dt: f64) -> Result<(), SimError> {
        let h = dt / self.settings.substeps as f64;
        for j in 1..=self.settings.substeps {
            // Linearly implicit in the spring: with q⁺ ≈ q + h J w⁺ and the
            // anchor where it is at the substep's end,
            // (M_x + h² Jᵀ K J) w⁺ = M_x w + h (Jᵀ f(q) − C_x w − G_x).
            let terms = self.model.task_space_dynamics(&self.pose, &self.twist);
            // The model's own Jacobian and lengths at this pose.
            let (jacobian, q) = (terms.jacobian, terms.leg_lengths);
            let w = self.twist.to_vector();
            let mut lhs = terms.mass;
            for i in 0..6 {
                let row = jacobian.row(i).transpose();
                lhs.ger(drive.stiffness[i] * h * h, &row, &row, 1.0);
            }
            let q_dot = jacobian * w;
            let stops = end_stop_forces(self.model.geometry(), &q, &q_dot);
            let rhs = terms.mass * w
                + (jacobian.tr_mul(&(drive.forces_at(&q, j as f64 * h) + stops)) - terms.bias) * h;
            let w = lhs
                .cholesky()
                .ok_or(SimError::Singular {
                    time_s: self.time,
                    source: stewart_model::error::KinematicsError::Singular {
                        condition: f64::INFINITY,
                        limit: f64::INFINITY,
                    },
                })?
                .solve(&rhs);
            self.twist = Twist::from_vector(&w);
            self.pose.position += self.twist.linear * h;
            self.pose.orientation =
                UnitQuaternion::from_scaled_axis(self.twist.angular * h) * self.pose.orientation;
            self.time += h;
        }
        if !(self.pose.position.iter().all(|v| v.is_finite())
            && self.twist.to_vector().iter().all(|v| v.is_finite()))
        {
            return Err(SimError::NotFinite {
                time_s: self.time,
                what: "platform state".into(),
            });
        }
        Ok(())
    }

    fn legs(&self) -> LegMotion {
        let geometry = self.model.geometry();
        LegMotion {
            length: leg_lengths(geometry, &self.pose),
            rate: stewart_model::kinematics::leg_rates(geometry, &self.pose, &self.twist),
        }
    }

    fn pose(&self) -> Pose {
        self.pose
    }

    fn twist(&self) -> Twist {
        self.twist
    }

    fn closure_gap(&self) -> f64 {
        0.0
    }

    fn set_payload(&mut self, payload: &MassProperties) {
        self.model.set_payload(payload);
    }
}
