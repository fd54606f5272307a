//! The inertial parameter vector θ of the rigid-body model.

use nalgebra::{SVector, Vector3};

use crate::geometry::{Geometry, LEG_COUNT, Leg};
use crate::inertia::MassProperties;

/// Parameters of the platform with its payload.
pub const PLATFORM_PARAMETERS: usize = 10;
/// Parameters per leg.
pub const LEG_PARAMETERS: usize = 4;
/// Length of θ: platform plus six legs.
pub const PARAMETER_COUNT: usize = PLATFORM_PARAMETERS + LEG_COUNT * LEG_PARAMETERS;

/// The parameter vector θ.
pub type Theta = SVector<f64, PARAMETER_COUNT>;

/// θ with its meaning. Every model term is linear in it.
///
/// | index | symbol | meaning | unit |
/// |---|---|---|---|
/// | 0 | m | mass of platform and payload | kg |
/// | 1…3 | m·c | first moment `m·c` of platform and payload, platform frame | kg·m |
/// | 4…9 | I_O | inertia about the platform origin, platform frame: Ixx, Iyy, Izz, Ixy, Ixz, Iyz (tensor entries, as URDF writes them) | kg·m² |
/// | 10+4i | m_rod | rod mass of leg i (0-based) | kg |
/// | 11+4i | A | `I_cyl` (transverse, about the base joint) + `I_rod` (transverse, about its centre) + `m_rod·c_rod²` | kg·m² |
/// | 12+4i | B | `−2·m_rod·c_rod` | kg·m |
/// | 13+4i | E | `m_cyl·c_cyl − m_rod·c_rod` | kg·m |
///
/// with `c_cyl` the distance from the base joint to the barrel's centre of
/// mass and `c_rod` from the rod's centre of mass to the platform joint. A leg
/// of length `l` then has kinetic energy `½ m_rod l̇² + ½ (A + B l + m_rod l²) |u̇|²`
/// and potential energy `g (E + m_rod l) u_z`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InertialParameters {
    /// The vector θ.
    pub theta: Theta,
}

impl InertialParameters {
    /// θ of a rig from its geometry, payload included.
    pub fn from_geometry(geometry: &Geometry) -> Self {
        Self::from_bodies(geometry, &geometry.payload)
    }

    /// θ of a rig with `payload` (mass properties in the platform frame)
    /// instead of the geometry's own.
    pub fn from_bodies(geometry: &Geometry, payload: &MassProperties) -> Self {
        let mut theta = Theta::zeros();
        let platform = platform_parameters(&geometry.platform) + platform_parameters(payload);
        theta
            .fixed_rows_mut::<PLATFORM_PARAMETERS>(0)
            .copy_from(&platform);
        for (i, leg) in geometry.legs.iter().enumerate() {
            theta
                .fixed_rows_mut::<LEG_PARAMETERS>(PLATFORM_PARAMETERS + LEG_PARAMETERS * i)
                .copy_from(&leg_parameters(leg));
        }
        Self { theta }
    }

    /// Mass of platform and payload [kg].
    pub fn platform_mass(&self) -> f64 {
        self.theta[0]
    }

    /// First moment `m·c` of platform and payload, platform frame [kg·m].
    pub fn platform_first_moment(&self) -> Vector3<f64> {
        self.theta.fixed_rows::<3>(1).into_owned()
    }

    /// The four parameters `[m_rod, A, B, E]` of leg `index` (0-based).
    pub fn leg(&self, index: usize) -> [f64; LEG_PARAMETERS] {
        let k = PLATFORM_PARAMETERS + LEG_PARAMETERS * index;
        [
            self.theta[k],
            self.theta[k + 1],
            self.theta[k + 2],
            self.theta[k + 3],
        ]
    }
}

/// `[m, m·c, Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` about the platform origin.
fn platform_parameters(body: &MassProperties) -> SVector<f64, PLATFORM_PARAMETERS> {
    let first_moment = body.center_of_mass * body.mass;
    let i = body.inertia_at_origin();
    SVector::from([
        body.mass,
        first_moment.x,
        first_moment.y,
        first_moment.z,
        i[(0, 0)],
        i[(1, 1)],
        i[(2, 2)],
        i[(0, 1)],
        i[(0, 2)],
        i[(1, 2)],
    ])
}

fn leg_parameters(leg: &Leg) -> SVector<f64, LEG_PARAMETERS> {
    let c_cyl = leg.cylinder.center_of_mass.z;
    let c_rod = leg.neutral_length - leg.rod.center_of_mass.z;
    // Axisymmetric about the leg axis: the transverse moment is Ixx = Iyy.
    let cylinder_about_joint =
        leg.cylinder.inertia_at_com[(0, 0)] + leg.cylinder.mass * c_cyl * c_cyl;
    let rod_transverse = leg.rod.inertia_at_com[(0, 0)];
    let m_rod = leg.rod.mass;
    SVector::from([
        m_rod,
        cylinder_about_joint + rod_transverse + m_rod * c_rod * c_rod,
        -2.0 * m_rod * c_rod,
        leg.cylinder.mass * c_cyl - m_rod * c_rod,
    ])
}
