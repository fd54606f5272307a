//! One leg (barrel about its base joint, rod sliding in it) as a point of
//! position-dependent inertia at the platform anchor.
//!
//! With `s` the leg vector (base anchor to platform anchor), `l = |s|`,
//! `u = s/l`, the leg's kinetic energy is `½ ṡᵀ H(s) ṡ` with
//!
//! ```text
//! H = β I + γ s sᵀ,   β = A/l² + B/l + m_rod,   γ = −A/l⁴ − B/l³
//! ```
//!
//! (θ entries `m_rod, A, B, E`, see [`super::InertialParameters`]), its
//! potential energy `g (E/l + m_rod) s_z`. `s` is a true coordinate, so the
//! Christoffel matrix of `H` gives `C_s` with `Ḣ − 2 C_s` skew-symmetric:
//!
//! ```text
//! C_s = ½ [ β'(u·ṡ) I + γ'(u·ṡ) s sᵀ + 2γ s ṡᵀ + β' (ṡ uᵀ − u ṡᵀ) ]
//! ```
//!
//! The anchor moves with the platform as `ṡ = S w`, `S = [I, −[r]×]`, `r` the
//! anchor's arm from the platform origin in the base frame.

use nalgebra::{Matrix3, RealField, SMatrix, Vector3, Vector6, convert};

/// Kinematics of one leg at a pose and twist.
#[derive(Debug, Clone, Copy)]
pub(crate) struct LegMotion<T: RealField + Copy> {
    /// Leg vector, base anchor to platform anchor, base frame [m].
    pub s: Vector3<T>,
    /// Length [m].
    pub length: T,
    /// Unit leg vector.
    pub u: Vector3<T>,
    /// Platform anchor's arm from the platform origin, base frame [m].
    pub arm: Vector3<T>,
    /// Platform anchor velocity [m/s].
    pub s_dot: Vector3<T>,
}

impl<T: RealField + Copy> LegMotion<T> {
    /// `S = [I, −[r]×]`: platform twist → anchor velocity.
    pub(crate) fn anchor_map(&self) -> SMatrix<T, 3, 6> {
        let mut s = SMatrix::<T, 3, 6>::zeros();
        s.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&Matrix3::identity());
        s.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-self.arm.cross_matrix()));
        s
    }

    /// `Sᵀ z = [z; r × z]`: a force at the anchor as a task-space wrench.
    pub(crate) fn wrench(&self, z: &Vector3<T>) -> Vector6<T> {
        let n = self.arm.cross(z);
        Vector6::new(z.x, z.y, z.z, n.x, n.y, n.z)
    }

    /// `Ṡ w_ν = −ṙ × ω_ν = ω_ν × ṙ` with `ṙ = ω × r`.
    pub(crate) fn anchor_map_rate_times(
        &self,
        omega: &Vector3<T>,
        w_nu: &Vector6<T>,
    ) -> Vector3<T> {
        let arm_rate = omega.cross(&self.arm);
        Vector3::new(w_nu[3], w_nu[4], w_nu[5]).cross(&arm_rate)
    }

    /// `Ṡ = [0, −[ṙ]×]`.
    pub(crate) fn anchor_map_rate(&self, omega: &Vector3<T>) -> SMatrix<T, 3, 6> {
        let mut s = SMatrix::<T, 3, 6>::zeros();
        s.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-omega.cross(&self.arm).cross_matrix()));
        s
    }
}

/// `β, γ` and their derivatives in `l` for inertia parameters `(m_rod, A, B)`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Coefficients<T: RealField + Copy> {
    pub(crate) beta: T,
    pub(crate) gamma: T,
    beta_prime: T,
    gamma_prime: T,
}

impl<T: RealField + Copy> Coefficients<T> {
    pub(crate) fn new(m_rod: T, a: T, b: T, length: T) -> Self {
        let inv = T::one() / length;
        let inv2 = inv * inv;
        let inv3 = inv2 * inv;
        let inv4 = inv2 * inv2;
        let two: T = convert(2.0);
        let three: T = convert(3.0);
        let four: T = convert(4.0);
        Self {
            beta: a * inv2 + b * inv + m_rod,
            gamma: -(a * inv4 + b * inv3),
            beta_prime: -(two * a * inv3 + b * inv2),
            gamma_prime: four * a * inv4 * inv + three * b * inv4,
        }
    }

    /// `H z = β z + γ s (s·z)`.
    pub(crate) fn inertia_times(&self, leg: &LegMotion<T>, z: &Vector3<T>) -> Vector3<T> {
        z * self.beta + leg.s * (self.gamma * leg.s.dot(z))
    }

    /// `H` as a matrix.
    pub(crate) fn inertia(&self, leg: &LegMotion<T>) -> Matrix3<T> {
        Matrix3::identity() * self.beta + leg.s * leg.s.transpose() * self.gamma
    }

    /// `C_s(s, ṡ)` as a matrix.
    pub(crate) fn coriolis(&self, leg: &LegMotion<T>) -> Matrix3<T> {
        let half: T = convert(0.5);
        let two: T = convert(2.0);
        let rate = leg.u.dot(&leg.s_dot);
        let (s, sd, u) = (&leg.s, &leg.s_dot, &leg.u);
        (Matrix3::identity() * (self.beta_prime * rate)
            + s * s.transpose() * (self.gamma_prime * rate)
            + s * sd.transpose() * (two * self.gamma)
            + (sd * u.transpose() - u * sd.transpose()) * self.beta_prime)
            * half
    }

    /// `C_s(s, ṡ) z`.
    pub(crate) fn coriolis_times(&self, leg: &LegMotion<T>, z: &Vector3<T>) -> Vector3<T> {
        let half: T = convert(0.5);
        let two: T = convert(2.0);
        let rate = leg.u.dot(&leg.s_dot);
        let (s, sd, u) = (&leg.s, &leg.s_dot, &leg.u);
        (z * (self.beta_prime * rate)
            + s * (self.gamma_prime * rate * s.dot(z))
            + s * (two * self.gamma * sd.dot(z))
            + (sd * u.dot(z) - u * sd.dot(z)) * self.beta_prime)
            * half
    }
}

/// Gradient of the leg's potential energy `g (E/l + m_rod) s_z` in `s` [N].
pub(crate) fn gravity_gradient<T: RealField + Copy>(
    leg: &LegMotion<T>,
    m_rod: T,
    e: T,
    g: T,
) -> Vector3<T> {
    let inv = T::one() / leg.length;
    let d_sz_over_l = Vector3::z() * inv - leg.s * (leg.s.z * inv * inv * inv);
    (d_sz_over_l * e + Vector3::z() * m_rod) * g
}
