//! A parametric 6-6 layout with three-fold symmetry, used to design a rig and
//! write its URDF (see `models/README.md` for the reference rig's figures).

use std::f64::consts::PI;

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

use crate::geometry::{Geometry, LEG_COUNT, Leg, UniversalJoint};
use crate::inertia::MassProperties;
use crate::pose::Pose;

/// Design figures of a three-fold symmetric ("semi-regular hexagon") 6-6 rig.
///
/// Base joints sit in pairs on a circle, the pair centres at
/// `pair_azimuth + k·120°`, each joint `±base_half_spacing` from its pair centre.
/// Platform joints sit in pairs centred half-way (60°) between base pairs, each
/// `±platform_half_spacing` from that centre. Leg `2k+1` joins base joint
/// `c_k + base_half_spacing` to platform joint `c_k + 60° − platform_half_spacing`;
/// the neutral pose is at mid-heave.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SymmetricLayout {
    /// Radius of the base joint circle [m].
    pub base_radius: f64,
    /// Radius of the platform joint circle [m].
    pub platform_radius: f64,
    /// Half the angle between the two joints of a base pair [rad].
    pub base_half_spacing: f64,
    /// Half the angle between the two joints of a platform pair [rad].
    pub platform_half_spacing: f64,
    /// Azimuth of the first base pair's centre from the x axis [rad].
    pub pair_azimuth: f64,
    /// Shortest leg length, joint centre to joint centre [m].
    pub length_min: f64,
    /// Stroke [m].
    pub stroke: f64,
    /// Symmetric range `±` of the base universal joints' first axis [rad].
    pub base_joint_range_axis1: f64,
    /// Symmetric range `±` of the base universal joints' second axis [rad].
    pub base_joint_range_axis2: f64,
    /// Masses of the bodies.
    pub masses: LayoutMasses,
}

/// Masses [kg] and sizes [m] of the rig's bodies, modelled as uniform solids.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LayoutMasses {
    /// Base frame [kg], a plate under the base joint plane.
    pub base: f64,
    /// Moving platform [kg], a plate above the platform joint plane.
    pub platform: f64,
    /// Platform plate size `[length x, width y, thickness z]` [m].
    pub platform_size: [f64; 3],
    /// Payload [kg], a block on the platform.
    pub payload: f64,
    /// Payload block size `[x, y, z]` [m], standing on the platform plate.
    pub payload_size: [f64; 3],
    /// One cylinder barrel [kg].
    pub cylinder: f64,
    /// Barrel outer radius [m].
    pub cylinder_radius: f64,
    /// One rod with piston [kg].
    pub rod: f64,
    /// Rod radius [m].
    pub rod_radius: f64,
}

impl SymmetricLayout {
    /// Horizontal distance between a leg's base and platform joints [m]; the
    /// same for all six legs at any pure heave.
    pub fn horizontal_reach(&self) -> f64 {
        let (b, p) = self.anchors();
        (p[0] - b[0]).xy().norm()
    }

    /// Base anchors (base frame) and platform anchors (platform frame) [m].
    pub fn anchors(&self) -> ([Vector3<f64>; LEG_COUNT], [Vector3<f64>; LEG_COUNT]) {
        let on_circle = |r: f64, a: f64| Vector3::new(r * a.cos(), r * a.sin(), 0.0);
        let third = 2.0 * PI / 3.0;
        let base = std::array::from_fn(|i| {
            let centre = self.pair_azimuth + third * (i / 2) as f64;
            let side = if i % 2 == 0 { -1.0 } else { 1.0 };
            on_circle(self.base_radius, centre + side * self.base_half_spacing)
        });
        let platform = std::array::from_fn(|i| {
            let centre = self.pair_azimuth + third * (i / 2) as f64;
            let side = if i % 2 == 0 { -1.0 } else { 1.0 };
            let platform_centre = centre + side * PI / 3.0;
            on_circle(
                self.platform_radius,
                platform_centre - side * self.platform_half_spacing,
            )
        });
        (base, platform)
    }

    /// Heights of the platform origin at the shortest and longest legs, pure
    /// heave [m]. `None` when the legs cannot reach across.
    pub fn heave_range(&self) -> Option<(f64, f64)> {
        let r = self.horizontal_reach();
        let lmax = self.length_min + self.stroke;
        (self.length_min > r).then(|| {
            (
                (self.length_min.powi(2) - r * r).sqrt(),
                (lmax * lmax - r * r).sqrt(),
            )
        })
    }

    /// The rig geometry, its neutral pose at mid-heave. `None` when the legs
    /// cannot reach across.
    pub fn geometry(&self) -> Option<Geometry> {
        let (z_low, z_high) = self.heave_range()?;
        let neutral_height = 0.5 * (z_low + z_high);
        let neutral_pose = Pose {
            position: Vector3::new(0.0, 0.0, neutral_height),
            orientation: UnitQuaternion::identity(),
        };
        let (base, platform) = self.anchors();
        let m = &self.masses;
        let legs = std::array::from_fn(|i| {
            let leg_vector = neutral_pose.transform_point(&platform[i]) - base[i];
            let neutral_length = leg_vector.norm();
            let axis = leg_vector / neutral_length;
            let barrel = self.stroke + 0.15;
            let rod_length = self.stroke + 0.10;
            Leg {
                base_anchor: base[i],
                platform_anchor: platform[i],
                length_min: self.length_min,
                length_max: self.length_min + self.stroke,
                base_joint: UniversalJoint {
                    frame_in_base: joint_frame(&axis),
                    range_axis1: [-self.base_joint_range_axis1, self.base_joint_range_axis1],
                    range_axis2: [-self.base_joint_range_axis2, self.base_joint_range_axis2],
                },
                cylinder: MassProperties::solid_cylinder(
                    m.cylinder,
                    m.cylinder_radius,
                    barrel,
                    Vector3::new(0.0, 0.0, 0.5 * barrel),
                ),
                rod: MassProperties::solid_cylinder(
                    m.rod,
                    m.rod_radius,
                    rod_length,
                    Vector3::new(0.0, 0.0, neutral_length - 0.5 * rod_length),
                ),
                neutral_length,
            }
        });
        let [px, py, pz] = m.platform_size;
        let [lx, ly, lz] = m.payload_size;
        Some(Geometry {
            legs,
            neutral_pose,
            platform: MassProperties::solid_box(
                m.platform,
                Vector3::new(px, py, pz),
                Vector3::new(0.0, 0.0, 0.5 * pz),
            ),
            payload: MassProperties::solid_box(
                m.payload,
                Vector3::new(lx, ly, lz),
                Vector3::new(0.0, 0.0, pz + 0.5 * lz),
            ),
            base: MassProperties::solid_box(
                m.base,
                Vector3::new(2.0 * self.base_radius, 2.0 * self.base_radius, 0.1),
                Vector3::new(0.0, 0.0, -0.05),
            ),
        })
    }
}

/// Rotation of a universal joint frame whose z axis is `axis` and whose first
/// (x) axis is horizontal, so axis 1 tilts the leg in its vertical plane's normal
/// direction and axis 2 tilts it in that plane.
fn joint_frame(axis: &Vector3<f64>) -> UnitQuaternion<f64> {
    let horizontal = Vector3::z().cross(axis);
    let x = if horizontal.norm() > 1e-9 {
        horizontal.normalize()
    } else {
        Vector3::x()
    };
    let y = axis.cross(&x);
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(
        &[x, y, *axis],
    )))
}
