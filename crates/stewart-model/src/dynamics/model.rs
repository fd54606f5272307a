//! The leg-space rigid-body model: terms, regressor, forward and inverse dynamics.

use nalgebra::{Matrix6, RealField, SMatrix, Vector3, Vector6, convert};

use super::STANDARD_GRAVITY;
use super::leg::{Coefficients, LegMotion, gravity_gradient};
use super::parameters::{InertialParameters, LEG_PARAMETERS, PARAMETER_COUNT, PLATFORM_PARAMETERS};
use super::platform::{self, PlatformBody};
use crate::error::KinematicsError;
use crate::geometry::{Geometry, LEG_COUNT};
use crate::inertia::MassProperties;
use crate::kinematics::leg_vectors;
use crate::pose::{Pose, Twist};

/// The regressor `Y(q, q̇, ν, ν̇)` with `Y θ = M ν̇ + C ν + G` [N per unit of θ].
pub type Regressor<T> = SMatrix<T, LEG_COUNT, PARAMETER_COUNT>;

/// Model terms in task space (twist coordinates `w = [v; ω]`, base frame):
/// `M_x ẇ + C_x w + G_x = Jᵀ f`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskSpaceTerms<T: RealField + Copy> {
    /// Inertia `M_x` [kg, kg·m, kg·m²].
    pub mass: Matrix6<T>,
    /// Coriolis and centripetal matrix `C_x`, with `Ṁ_x − 2C_x` skew.
    pub coriolis: Matrix6<T>,
    /// Gravity wrench `G_x` [N, N·m].
    pub gravity: Vector6<T>,
    /// Leg Jacobian `J` at the pose, `q̇ = J w`.
    pub jacobian: Matrix6<T>,
    /// Leg lengths at the pose [m].
    pub leg_lengths: Vector6<T>,
}

/// Model terms in leg space: `M q̈ + C q̇ + G = f` (seed paper eq. 1a).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegSpaceTerms<T: RealField + Copy> {
    /// Inertia `M(q)`, symmetric positive definite [kg].
    pub mass: Matrix6<T>,
    /// `C(q, q̇)` with `Ṁ − 2C` skew-symmetric [kg/s].
    pub coriolis: Matrix6<T>,
    /// Gravity `G(q)`: the leg forces that hold the rig still [N].
    pub gravity: Vector6<T>,
    /// Leg Jacobian `J`, `q̇ = J w`.
    pub jacobian: Matrix6<T>,
    /// `A = J⁻¹`.
    pub jacobian_inverse: Matrix6<T>,
    /// `Ȧ = −A J̇ A`.
    pub jacobian_inverse_rate: Matrix6<T>,
    /// Leg rates `q̇` [m/s].
    pub leg_rates: Vector6<T>,
}

/// Rigid-body dynamics of platform, payload and legs in leg-length
/// coordinates. See [the module docs](super) for the equations.
#[derive(Debug, Clone, PartialEq)]
pub struct RigidBodyModel {
    geometry: Geometry,
    parameters: InertialParameters,
    /// Gravitational acceleration along −z [m/s²]. Default [`STANDARD_GRAVITY`].
    pub gravity: f64,
}

struct Motion<T: RealField + Copy> {
    legs: [LegMotion<T>; LEG_COUNT],
    omega: Vector3<T>,
    jacobian: Matrix6<T>,
    inverse: Matrix6<T>,
    inverse_rate: Matrix6<T>,
    leg_rates: Vector6<T>,
}

impl RigidBodyModel {
    /// The model of `geometry` with its own masses and payload.
    pub fn new(geometry: Geometry) -> Self {
        let parameters = InertialParameters::from_geometry(&geometry);
        Self::with_parameters(geometry, parameters)
    }

    /// The model of `geometry` with the parameters `parameters`, e.g. a
    /// controller's nominal or estimated θ.
    pub fn with_parameters(geometry: Geometry, parameters: InertialParameters) -> Self {
        Self {
            geometry,
            parameters,
            gravity: STANDARD_GRAVITY,
        }
    }

    /// The geometry.
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }

    /// The parameters θ.
    pub fn parameters(&self) -> &InertialParameters {
        &self.parameters
    }

    /// Replaces θ.
    pub fn set_parameters(&mut self, parameters: InertialParameters) {
        self.parameters = parameters;
    }

    /// Replaces the payload (mass properties in the platform frame); the
    /// platform's and legs' parameters stay.
    pub fn set_payload(&mut self, payload: &MassProperties) {
        self.geometry.payload = *payload;
        self.parameters = InertialParameters::from_bodies(&self.geometry, payload);
    }

    fn motion<T: RealField + Copy>(
        &self,
        pose: &Pose<T>,
        twist: &Twist<T>,
    ) -> Result<Motion<T>, KinematicsError> {
        let vectors = leg_vectors(&self.geometry, pose);
        let omega = twist.angular;
        let legs: [LegMotion<T>; LEG_COUNT] = std::array::from_fn(|i| {
            let s = vectors[i];
            let length = s.norm();
            let arm =
                pose.orientation * self.geometry.legs[i].platform_anchor.map(convert::<f64, T>);
            LegMotion {
                s,
                length,
                u: s / length,
                arm,
                s_dot: twist.linear + omega.cross(&arm),
            }
        });
        let mut jacobian = Matrix6::zeros();
        let mut jacobian_rate = Matrix6::zeros();
        for (i, leg) in legs.iter().enumerate() {
            let u_dot = (leg.s_dot - leg.u * leg.u.dot(&leg.s_dot)) / leg.length;
            let moment = leg.arm.cross(&leg.u);
            let moment_rate = omega.cross(&leg.arm).cross(&leg.u) + leg.arm.cross(&u_dot);
            for k in 0..3 {
                jacobian[(i, k)] = leg.u[k];
                jacobian[(i, k + 3)] = moment[k];
                jacobian_rate[(i, k)] = u_dot[k];
                jacobian_rate[(i, k + 3)] = moment_rate[k];
            }
        }
        let inverse = jacobian.try_inverse().ok_or(KinematicsError::Singular {
            condition: f64::INFINITY,
            limit: f64::INFINITY,
        })?;
        let inverse_rate = -(inverse * jacobian_rate * inverse);
        let leg_rates = jacobian * twist.to_vector();
        Ok(Motion {
            legs,
            omega,
            jacobian,
            inverse,
            inverse_rate,
            leg_rates,
        })
    }

    fn leg_coefficients<T: RealField + Copy>(
        &self,
        i: usize,
        length: T,
    ) -> (Coefficients<T>, T, T) {
        let [m_rod, a, b, e] = self.parameters.leg(i).map(convert::<f64, T>);
        (Coefficients::new(m_rod, a, b, length), m_rod, e)
    }

    fn task_terms<T: RealField + Copy>(
        &self,
        pose: &Pose<T>,
        motion: &Motion<T>,
    ) -> TaskSpaceTerms<T> {
        let g: T = convert(self.gravity);
        let body = PlatformBody::new(self.parameters.theta.as_slice(), &pose.orientation);
        let mut mass = body.mass_matrix();
        let mut coriolis = body.coriolis(&motion.omega);
        let mut gravity = body.gravity(g);
        for (i, leg) in motion.legs.iter().enumerate() {
            let (k, m_rod, e) = self.leg_coefficients(i, leg.length);
            let s = leg.anchor_map();
            let h = k.inertia(leg);
            mass += s.transpose() * h * s;
            coriolis +=
                s.transpose() * (h * leg.anchor_map_rate(&motion.omega) + k.coriolis(leg) * s);
            gravity += leg.wrench(&gravity_gradient(leg, m_rod, e, g));
        }
        TaskSpaceTerms {
            mass,
            coriolis,
            gravity,
            jacobian: motion.jacobian,
            leg_lengths: Vector6::from_fn(|i, _| motion.legs[i].length),
        }
    }

    /// The task-space terms at `pose` moving with `twist`.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] when the leg Jacobian is not invertible.
    pub fn task_space_terms<T: RealField + Copy>(
        &self,
        pose: &Pose<T>,
        twist: &Twist<T>,
    ) -> Result<TaskSpaceTerms<T>, KinematicsError> {
        Ok(self.task_terms(pose, &self.motion(pose, twist)?))
    }

    /// `M(q)`, `C(q, q̇)`, `G(q)` at `pose` moving with `twist`.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] when the leg Jacobian is not invertible.
    pub fn leg_space_terms<T: RealField + Copy>(
        &self,
        pose: &Pose<T>,
        twist: &Twist<T>,
    ) -> Result<LegSpaceTerms<T>, KinematicsError> {
        let motion = self.motion(pose, twist)?;
        Ok(self.leg_terms(&self.task_terms(pose, &motion), &motion))
    }

    fn leg_terms<T: RealField + Copy>(
        &self,
        task: &TaskSpaceTerms<T>,
        motion: &Motion<T>,
    ) -> LegSpaceTerms<T> {
        let a = &motion.inverse;
        let at = a.transpose();
        LegSpaceTerms {
            mass: at * task.mass * a,
            coriolis: at * (task.coriolis * a + task.mass * motion.inverse_rate),
            gravity: at * task.gravity,
            jacobian: motion.jacobian,
            jacobian_inverse: motion.inverse,
            jacobian_inverse_rate: motion.inverse_rate,
            leg_rates: motion.leg_rates,
        }
    }

    /// The regressor `Y` with `Y θ = M ν̇ + C(q, q̇) ν + G` at `pose` moving
    /// with `twist`, for leg-space `nu` [m/s] and `nu_dot` [m/s²].
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] when the leg Jacobian is not invertible.
    pub fn regressor<T: RealField + Copy>(
        &self,
        pose: &Pose<T>,
        twist: &Twist<T>,
        nu: &Vector6<T>,
        nu_dot: &Vector6<T>,
    ) -> Result<Regressor<T>, KinematicsError> {
        Ok(self.regressor_of(pose, &self.motion(pose, twist)?, nu, nu_dot))
    }

    /// Terms and regressor together, sharing the kinematics: the controller's
    /// per-period evaluation.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] when the leg Jacobian is not invertible.
    pub fn terms_and_regressor<T: RealField + Copy>(
        &self,
        pose: &Pose<T>,
        twist: &Twist<T>,
        nu: &Vector6<T>,
        nu_dot: &Vector6<T>,
    ) -> Result<(LegSpaceTerms<T>, Regressor<T>), KinematicsError> {
        let motion = self.motion(pose, twist)?;
        let terms = self.leg_terms(&self.task_terms(pose, &motion), &motion);
        Ok((terms, self.regressor_of(pose, &motion, nu, nu_dot)))
    }

    /// The regressor in task space with the leg Jacobian's inverse:
    /// `(Y_x, A)` with `Y = Aᵀ Y_x`. Products `Y θ = Aᵀ (Y_x θ)` and
    /// `Yᵀ s = Y_xᵀ (A s)` then cost a matrix-vector product each instead of
    /// the 6×6×34 product that forms `Y`.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] when the leg Jacobian is not invertible.
    pub fn task_space_regressor<T: RealField + Copy>(
        &self,
        pose: &Pose<T>,
        twist: &Twist<T>,
        nu: &Vector6<T>,
        nu_dot: &Vector6<T>,
    ) -> Result<(Regressor<T>, Matrix6<T>), KinematicsError> {
        let motion = self.motion(pose, twist)?;
        Ok((
            self.task_regressor(pose, &motion, nu, nu_dot),
            motion.inverse,
        ))
    }

    fn regressor_of<T: RealField + Copy>(
        &self,
        pose: &Pose<T>,
        motion: &Motion<T>,
        nu: &Vector6<T>,
        nu_dot: &Vector6<T>,
    ) -> Regressor<T> {
        motion.inverse.transpose() * self.task_regressor(pose, motion, nu, nu_dot)
    }

    fn task_regressor<T: RealField + Copy>(
        &self,
        pose: &Pose<T>,
        motion: &Motion<T>,
        nu: &Vector6<T>,
        nu_dot: &Vector6<T>,
    ) -> Regressor<T> {
        let g: T = convert(self.gravity);
        let w_nu = motion.inverse * nu;
        let a = motion.inverse * nu_dot + motion.inverse_rate * nu;
        let mut task = SMatrix::<T, 6, PARAMETER_COUNT>::zeros();
        task.fixed_view_mut::<6, PLATFORM_PARAMETERS>(0, 0)
            .copy_from(&platform::regressor(
                &pose.orientation,
                &motion.omega,
                &w_nu,
                &a,
                g,
            ));
        let (o, one) = (T::zero(), T::one());
        for (i, leg) in motion.legs.iter().enumerate() {
            let s = leg.anchor_map();
            let accel = s * a + leg.anchor_map_rate_times(&motion.omega, &w_nu);
            let sigma_nu = s * w_nu;
            // Unit values of m_rod, A, B in turn; E enters gravity only.
            let column = |m_rod: T, a_: T, b: T, e: T| {
                let k = Coefficients::new(m_rod, a_, b, leg.length);
                let phi = k.inertia_times(leg, &accel)
                    + k.coriolis_times(leg, &sigma_nu)
                    + gravity_gradient(leg, m_rod, e, g);
                leg.wrench(&phi)
            };
            let base = PLATFORM_PARAMETERS + LEG_PARAMETERS * i;
            task.set_column(base, &column(one, o, o, o));
            task.set_column(base + 1, &column(o, one, o, o));
            task.set_column(base + 2, &column(o, o, one, o));
            task.set_column(base + 3, &column(o, o, o, one));
        }
        task
    }

    /// Leg forces [N] that move the platform along `pose`, `twist`, `twist_rate`
    /// (`[v̇; ω̇]` in [m/s², rad/s²]): `f = J⁻ᵀ (M_x ẇ + C_x w + G_x)`.
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] when the leg Jacobian is not invertible.
    pub fn inverse_dynamics(
        &self,
        pose: &Pose,
        twist: &Twist,
        twist_rate: &Vector6<f64>,
    ) -> Result<Vector6<f64>, KinematicsError> {
        let motion = self.motion(pose, twist)?;
        let t = self.task_terms(pose, &motion);
        Ok(motion.inverse.transpose()
            * (t.mass * twist_rate + t.coriolis * twist.to_vector() + t.gravity))
    }

    /// The platform's acceleration `ẇ = [v̇; ω̇]` [m/s², rad/s²] and the leg
    /// accelerations `q̈ = J ẇ + J̇ w` [m/s²] under leg forces `leg_forces` [N].
    ///
    /// # Errors
    /// [`KinematicsError::Singular`] when the leg Jacobian is not invertible,
    /// or the inertia is not positive definite.
    pub fn forward_dynamics(
        &self,
        pose: &Pose,
        twist: &Twist,
        leg_forces: &Vector6<f64>,
    ) -> Result<(Vector6<f64>, Vector6<f64>), KinematicsError> {
        let motion = self.motion(pose, twist)?;
        let t = self.task_terms(pose, &motion);
        let w = twist.to_vector();
        let rhs = motion.jacobian.transpose() * leg_forces - t.coriolis * w - t.gravity;
        let twist_rate = t
            .mass
            .cholesky()
            .ok_or(KinematicsError::Singular {
                condition: f64::INFINITY,
                limit: f64::INFINITY,
            })?
            .solve(&rhs);
        // q̈ = J ẇ + J̇ w, and J̇ w = −J Ȧ J w.
        let jacobian_rate_times_w = -(motion.jacobian * motion.inverse_rate * motion.leg_rates);
        Ok((
            twist_rate,
            motion.jacobian * twist_rate + jacobian_rate_times_w,
        ))
    }
}
