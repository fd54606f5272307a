//! The rig's geometry: joint anchors, leg limits, joint limits, mass properties.

use nalgebra::{UnitQuaternion, Vector3};

use crate::error::PayloadError;
use crate::inertia::MassProperties;
use crate::pose::Pose;

/// Number of legs of a Stewart platform.
pub const LEG_COUNT: usize = 6;

/// The universal joint at a leg's base end: two revolute axes in series.
///
/// The joint frame has its z axis along the leg at the neutral pose. The first
/// axis is the frame's x axis; the second is the y axis after the first rotation,
/// so a leg direction `d` in the joint frame is `Rx(a1) · Ry(a2) · ez`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UniversalJoint {
    /// Rotation from the joint frame to the base frame.
    pub frame_in_base: UnitQuaternion<f64>,
    /// Range `[lower, upper]` of the first axis' angle [rad].
    pub range_axis1: [f64; 2],
    /// Range `[lower, upper]` of the second axis' angle [rad].
    pub range_axis2: [f64; 2],
}

impl UniversalJoint {
    /// The two joint angles `(a1, a2)` [rad] that point the joint's z axis along
    /// the unit leg direction `direction_in_base`.
    pub fn angles(&self, direction_in_base: &Vector3<f64>) -> (f64, f64) {
        let d = self
            .frame_in_base
            .inverse_transform_vector(direction_in_base);
        // d = Rx(a1) Ry(a2) ez = (sin a2, -sin a1 cos a2, cos a1 cos a2)
        let a2 = d.x.clamp(-1.0, 1.0).asin();
        let a1 = (-d.y).atan2(d.z);
        (a1, a2)
    }
}

/// One leg: its anchors, its stroke and the joint at its base.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Leg {
    /// Centre of the base joint, in the base frame [m].
    pub base_anchor: Vector3<f64>,
    /// Centre of the platform joint, in the platform frame [m].
    pub platform_anchor: Vector3<f64>,
    /// Shortest leg length, joint centre to joint centre, rod fully retracted [m].
    pub length_min: f64,
    /// Longest leg length, rod fully extended [m].
    pub length_max: f64,
    /// The base universal joint and its limits.
    pub base_joint: UniversalJoint,
    /// Mass properties of the cylinder (moves with the base joint), in the
    /// universal joint's frame (z along the leg, origin at the base anchor).
    pub cylinder: MassProperties,
    /// Mass properties of the rod, in a frame that slides with it along the leg
    /// axis and whose origin is at the base anchor when the leg has length
    /// `neutral_length`.
    pub rod: MassProperties,
    /// Leg length at the rig's neutral pose [m], the rod frame's reference.
    pub neutral_length: f64,
}

impl Leg {
    /// Stroke: `length_max − length_min` [m].
    pub fn stroke(&self) -> f64 {
        self.length_max - self.length_min
    }
}

/// Geometry and mass properties of a 6-6 Stewart platform.
#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    /// The six legs, in the order of the model file (leg 1 first).
    pub legs: [Leg; LEG_COUNT],
    /// Neutral pose of the platform frame in the base frame, mid-heave.
    pub neutral_pose: Pose,
    /// The moving platform's mass properties in the platform frame.
    pub platform: MassProperties,
    /// The payload's mass properties in the platform frame.
    pub payload: MassProperties,
    /// The fixed base's mass properties (reported, never moves) in the base frame.
    pub base: MassProperties,
}

impl Geometry {
    /// Total mass of the motion platform without payload: base, legs and
    /// moving platform [kg].
    pub fn motion_platform_mass(&self) -> f64 {
        self.base.mass
            + self.platform.mass
            + self
                .legs
                .iter()
                .map(|l| l.cylinder.mass + l.rod.mass)
                .sum::<f64>()
    }

    /// The payload at `mass` [kg]: this model's payload body scaled, its
    /// centre of mass kept and its inertia times `mass / m_payload`. The one
    /// rule every command, scenario and sweep uses.
    ///
    /// # Errors
    /// [`PayloadError`] for a mass that is not finite and ≥ 0, or a mass
    /// above zero on a model without a payload body.
    pub fn payload_scaled_to(&self, mass: f64) -> Result<MassProperties, PayloadError> {
        if !(mass.is_finite() && (0.0..=crate::urdf::MAX_BODY_MASS).contains(&mass)) {
            return Err(PayloadError::NotAMass { mass_kg: mass });
        }
        let base = self.payload;
        if base.mass <= 0.0 {
            return if mass == 0.0 {
                Ok(base)
            } else {
                Err(PayloadError::NoPayload { mass_kg: mass })
            };
        }
        Ok(MassProperties {
            mass,
            center_of_mass: base.center_of_mass,
            inertia_at_com: base.inertia_at_com * (mass / base.mass),
        })
    }

    /// Shortest leg lengths of all six legs [m].
    pub fn lengths_min(&self) -> [f64; LEG_COUNT] {
        self.legs.map(|l| l.length_min)
    }

    /// Longest leg lengths of all six legs [m].
    pub fn lengths_max(&self) -> [f64; LEG_COUNT] {
        self.legs.map(|l| l.length_max)
    }
}
