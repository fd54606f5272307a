//! Mass properties of the rig's rigid bodies.

use nalgebra::{Isometry3, Matrix3, Point3, Vector3};

/// Mass, centre of mass and inertia of one rigid body, in that body's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Mass [kg].
    pub mass: f64,
    /// Centre of mass in the body frame [m].
    pub center_of_mass: Vector3<f64>,
    /// Inertia tensor about the centre of mass, axes of the body frame [kg·m²].
    pub inertia_at_com: Matrix3<f64>,
}

impl MassProperties {
    /// A massless body (for frames that carry no mass).
    pub fn zero() -> Self {
        Self {
            mass: 0.0,
            center_of_mass: Vector3::zeros(),
            inertia_at_com: Matrix3::zeros(),
        }
    }

    /// A solid uniform cuboid of `mass` [kg] with edge lengths `size` [m] along
    /// the body axes, its centre at `center` [m].
    pub fn solid_box(mass: f64, size: Vector3<f64>, center: Vector3<f64>) -> Self {
        let s2 = size.component_mul(&size);
        let k = mass / 12.0;
        Self {
            mass,
            center_of_mass: center,
            inertia_at_com: Matrix3::from_diagonal(&Vector3::new(
                k * (s2.y + s2.z),
                k * (s2.x + s2.z),
                k * (s2.x + s2.y),
            )),
        }
    }

    /// A solid uniform cylinder of `mass` [kg], `radius` and `length` [m] along
    /// the body z axis, its centre at `center` [m].
    pub fn solid_cylinder(mass: f64, radius: f64, length: f64, center: Vector3<f64>) -> Self {
        let transverse = mass * (3.0 * radius * radius + length * length) / 12.0;
        Self {
            mass,
            center_of_mass: center,
            inertia_at_com: Matrix3::from_diagonal(&Vector3::new(
                transverse,
                transverse,
                0.5 * mass * radius * radius,
            )),
        }
    }

    /// The same body described in a parent frame, given the body frame's pose
    /// in that parent.
    pub fn transformed(&self, body_in_parent: &Isometry3<f64>) -> Self {
        let r = body_in_parent.rotation.to_rotation_matrix();
        Self {
            mass: self.mass,
            center_of_mass: (body_in_parent * Point3::from(self.center_of_mass)).coords,
            inertia_at_com: r.matrix() * self.inertia_at_com * r.matrix().transpose(),
        }
    }

    /// The rigid union of `self` and `other`, both described in the same frame.
    pub fn combined(&self, other: &Self) -> Self {
        let mass = self.mass + other.mass;
        if mass <= 0.0 {
            return Self::zero();
        }
        let center_of_mass =
            (self.center_of_mass * self.mass + other.center_of_mass * other.mass) / mass;
        let about = |b: &Self| {
            let d = b.center_of_mass - center_of_mass;
            b.inertia_at_com + b.mass * (Matrix3::identity() * d.norm_squared() - d * d.transpose())
        };
        Self {
            mass,
            center_of_mass,
            inertia_at_com: about(self) + about(other),
        }
    }

    /// Inertia tensor about the body frame's origin [kg·m²] (parallel axis theorem).
    pub fn inertia_at_origin(&self) -> Matrix3<f64> {
        let c = self.center_of_mass;
        self.inertia_at_com
            + self.mass * (Matrix3::identity() * c.norm_squared() - c * c.transpose())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parallel_axis_of_offset_point_mass() {
        let body = MassProperties {
            mass: 2.0,
            center_of_mass: Vector3::new(0.0, 0.0, 3.0),
            inertia_at_com: Matrix3::zeros(),
        };
        let i = body.inertia_at_origin();
        assert_eq!(i[(0, 0)], 18.0);
        assert_eq!(i[(1, 1)], 18.0);
        assert_eq!(i[(2, 2)], 0.0);
    }
}
