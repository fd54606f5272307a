//! The task-space equations of motion as a simulator needs them: `M_x` and
//! the bias `C_x w + G_x` as a vector, with none of the leg-space mapping
//! (no `J⁻¹`, no `J̇`) and none of the matrices a controller needs.
//!
//! Each leg's `Sᵀ H S` is assembled in closed form: with `H = βI + γ s sᵀ`
//! and `Sᵀ s = l j` (`j` the leg's Jacobian row `[u; r × u]`),
//!
//! ```text
//! Sᵀ H S = β SᵀS + γ l² j jᵀ,   SᵀS = [ I      −[r]× ]
//!                                      [ [r]×   |r|² I − r rᵀ ]
//! ```
//!
//! and `Sᵀ(H Ṡ + C_s S) w = Sᵀ(H (ω × ṙ) + C_s ṡ)`: the same terms as
//! [`RigidBodyModel::task_space_terms`], at a fraction of the cost.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

use super::leg::{Coefficients, LegMotion, gravity_gradient};
use super::model::RigidBodyModel;
use super::platform::PlatformBody;
use crate::geometry::LEG_COUNT;
use crate::kinematics::leg_vectors;
use crate::pose::{Pose, Twist};

/// `M_x ẇ + bias = Jᵀ f` at one pose and twist.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskSpaceDynamics {
    /// Inertia `M_x` [kg, kg·m, kg·m²].
    pub mass: Matrix6<f64>,
    /// `C_x w + G_x` [N, N·m].
    pub bias: Vector6<f64>,
    /// Leg Jacobian `J`, `q̇ = J w`.
    pub jacobian: Matrix6<f64>,
    /// Leg lengths [m].
    pub leg_lengths: Vector6<f64>,
}

impl RigidBodyModel {
    /// `M_x`, `C_x w + G_x`, `J` and the leg lengths at `pose` moving with
    /// `twist` (see [the module](self)). Never fails: nothing is inverted.
    pub fn task_space_dynamics(&self, pose: &Pose, twist: &Twist) -> TaskSpaceDynamics {
        let g = self.gravity;
        let geometry = self.geometry();
        let parameters = self.parameters();
        let body = PlatformBody::new(parameters.theta.as_slice(), &pose.orientation);
        let omega = twist.angular;
        let w = twist.to_vector();
        let mut mass = body.mass_matrix();
        let mut bias = body.coriolis(&omega) * w + body.gravity(g);
        let mut jacobian = Matrix6::zeros();
        let mut leg_lengths = Vector6::zeros();
        // Σβ, Σβr and Σβ(|r|²I − r rᵀ) of the legs' β SᵀS blocks.
        let (mut beta, mut beta_arm, mut beta_arm2) = (0.0, Vector3::zeros(), Matrix3::zeros());
        let vectors = leg_vectors(geometry, pose);
        for i in 0..LEG_COUNT {
            let s = vectors[i];
            let length = s.norm();
            let arm = pose.orientation * geometry.legs[i].platform_anchor;
            let leg = LegMotion {
                s,
                length,
                u: s / length,
                arm,
                s_dot: twist.linear + omega.cross(&arm),
            };
            let [m_rod, a, b, e] = parameters.leg(i);
            let k = Coefficients::new(m_rod, a, b, length);
            let row = leg.wrench(&leg.u);
            jacobian.set_row(i, &row.transpose());
            leg_lengths[i] = length;
            mass.ger(k.gamma * length * length, &row, &row, 1.0);
            beta += k.beta;
            beta_arm += arm * k.beta;
            beta_arm2 +=
                (Matrix3::identity() * arm.norm_squared() - arm * arm.transpose()) * k.beta;
            let arm_rate = omega.cross(&arm);
            let anchor_accel = omega.cross(&arm_rate);
            bias += leg.wrench(
                &(k.inertia_times(&leg, &anchor_accel)
                    + k.coriolis_times(&leg, &leg.s_dot)
                    + gravity_gradient(&leg, m_rod, e, g)),
            );
        }
        let cross = beta_arm.cross_matrix();
        let mut block = Matrix6::zeros();
        block
            .fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * beta));
        block.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-cross));
        block.fixed_view_mut::<3, 3>(3, 0).copy_from(&cross);
        block.fixed_view_mut::<3, 3>(3, 3).copy_from(&beta_arm2);
        TaskSpaceDynamics {
            mass: mass + block,
            bias,
            jacobian,
            leg_lengths,
        }
    }
}
