//! The platform with its payload as one rigid body, in twist coordinates.
//!
//! With `y = R (m c)` the first moment and `I = R I_O Rᵀ` the inertia about the
//! platform origin, both in the base frame, and `k = ω × y`:
//!
//! ```text
//! M_p = [ m·1    −[y]× ]     C_p = [ 0   −[k]×                          ]     G_p = [ m g e_z   ]
//!       [ [y]×    I    ]           [ 0   ½([ω]× I − I [ω]×) − ½[I ω]×   ]           [ g y × e_z ]
//! ```
//!
//! `C_p w` is the rigid body's bias `[m ω×(ω×c); ω × I ω]` and `Ṁ_p − 2 C_p`
//! is skew-symmetric.

use nalgebra::{Matrix3, Matrix6, RealField, SMatrix, UnitQuaternion, Vector3, Vector6, convert};

use super::parameters::PLATFORM_PARAMETERS;

/// Platform and payload in the base frame at one pose.
pub(crate) struct PlatformBody<T: RealField + Copy> {
    mass: T,
    first_moment: Vector3<T>,
    inertia: Matrix3<T>,
}

/// `I z` for the inertia entries `ι = [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]`,
/// as the 3×6 matrix `L(z)` with `I z = L(z) ι`.
fn inertia_action<T: RealField + Copy>(z: &Vector3<T>) -> SMatrix<T, 3, 6> {
    let o = T::zero();
    SMatrix::<T, 3, 6>::from_row_slice(&[
        z.x, o, o, z.y, z.z, o, //
        o, z.y, o, z.x, o, z.z, //
        o, o, z.z, o, z.x, z.y,
    ])
}

impl<T: RealField + Copy> PlatformBody<T> {
    /// From the first ten entries of θ and the platform orientation.
    pub(crate) fn new(theta: &[f64], orientation: &UnitQuaternion<T>) -> Self {
        let c = |i: usize| convert::<f64, T>(theta[i]);
        let inertia_platform = Matrix3::new(c(4), c(7), c(8), c(7), c(5), c(9), c(8), c(9), c(6));
        let r = orientation.to_rotation_matrix().into_inner();
        Self {
            mass: c(0),
            first_moment: r * Vector3::new(c(1), c(2), c(3)),
            inertia: r * inertia_platform * r.transpose(),
        }
    }

    pub(crate) fn mass_matrix(&self) -> Matrix6<T> {
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * self.mass));
        let y = self.first_moment.cross_matrix();
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-y));
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&y);
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.inertia);
        m
    }

    pub(crate) fn coriolis(&self, omega: &Vector3<T>) -> Matrix6<T> {
        let half: T = convert(0.5);
        let mut c = Matrix6::zeros();
        let k = omega.cross(&self.first_moment);
        c.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-k.cross_matrix()));
        let w = omega.cross_matrix();
        let block = (w * self.inertia - self.inertia * w) * half
            - (self.inertia * omega).cross_matrix() * half;
        c.fixed_view_mut::<3, 3>(3, 3).copy_from(&block);
        c
    }

    pub(crate) fn gravity(&self, g: T) -> Vector6<T> {
        let ez = Vector3::z();
        let f = ez * (self.mass * g);
        let n = self.first_moment.cross(&ez) * g;
        Vector6::new(f.x, f.y, f.z, n.x, n.y, n.z)
    }
}

/// The platform's ten regressor columns in task space:
/// `M_p a + C_p(ω) w_ν + G_p = Y_p θ_p`, with `a` and `w_ν` task-space images
/// of `ν̇` and `ν`.
pub(crate) fn regressor<T: RealField + Copy>(
    orientation: &UnitQuaternion<T>,
    omega: &Vector3<T>,
    w_nu: &Vector6<T>,
    a: &Vector6<T>,
    g: T,
) -> SMatrix<T, 6, PLATFORM_PARAMETERS> {
    let half: T = convert(0.5);
    let r = orientation.to_rotation_matrix().into_inner();
    let rt = r.transpose();
    let a_v = a.fixed_rows::<3>(0).into_owned();
    let a_w = a.fixed_rows::<3>(3).into_owned();
    let nu_w = w_nu.fixed_rows::<3>(3).into_owned();
    let lifted = a_v + Vector3::z() * g;
    let mut y = SMatrix::<T, 6, PLATFORM_PARAMETERS>::zeros();
    y.fixed_view_mut::<3, 1>(0, 0).copy_from(&lifted);
    let f_moment = (a_w.cross_matrix() + nu_w.cross_matrix() * omega.cross_matrix()) * r;
    y.fixed_view_mut::<3, 3>(0, 1).copy_from(&f_moment);
    y.fixed_view_mut::<3, 3>(3, 1)
        .copy_from(&(-lifted.cross_matrix() * r));
    let n_inertia = r * inertia_action(&(rt * a_w))
        + omega.cross_matrix() * r * inertia_action(&(rt * nu_w)) * half
        - r * inertia_action(&(rt * omega.cross(&nu_w))) * half
        + nu_w.cross_matrix() * r * inertia_action(&(rt * omega)) * half;
    y.fixed_view_mut::<3, 6>(3, 4).copy_from(&n_inertia);
    y
}
