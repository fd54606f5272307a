//! Building and stepping the Rapier world of the rig.

use nalgebra::{UnitQuaternion, Vector3, Vector6};
use rapier3d_f64::dynamics::{
    GenericJointBuilder, ImpulseJointHandle, JointAxesMask, JointAxis, MotorModel,
    RigidBodyBuilder, RigidBodyHandle,
};
use rapier3d_f64::math::{Pose as RapierPose, Rotation, Vector};
use rapier3d_f64::pipeline::PhysicsWorld;
use rapier3d_f64::prelude::MassProperties as RapierMass;
use stewart_model::dynamics::STANDARD_GRAVITY;
use stewart_model::geometry::{Geometry, LEG_COUNT};
use stewart_model::inertia::MassProperties;
use stewart_model::kinematics::leg_vectors;
use stewart_model::pose::{Pose, Twist};

use super::convert::{matrix_to_glam, pose_to_glam, pose_to_na, rotation_to_glam, to_glam, to_na};
use crate::error::SimError;
use crate::mechanics::{LegDrive, LegMotion, Mechanics};

/// Solver settings of the Rapier plant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RapierSettings {
    /// Solver iterations (substeps) per step. Default 4: at a 1 ms step the
    /// loop-closure gap stays under 1 µm and the pose within 0.1 mm of the
    /// analytic model (tests/plants.rs).
    pub solver_iterations: usize,
    /// Gauss–Seidel passes over the joints in each substep. Default 4. The
    /// closed loops converge slowly: with 1 pass the joints carry a standing
    /// error, and the legs hold the platform with 12% more force than its
    /// weight needs (1 substep: 370%); 4 passes bring that to 0.3%, 16
    /// substeps of 1 pass to 0.1% at twice the cost (tests/hydraulics.rs).
    pub pgs_iterations: usize,
    /// Gravitational acceleration along −z [m/s²]. Default [`STANDARD_GRAVITY`].
    pub gravity: f64,
}

impl Default for RapierSettings {
    fn default() -> Self {
        Self {
            solver_iterations: 4,
            pgs_iterations: 4,
            gravity: STANDARD_GRAVITY,
        }
    }
}

/// The handles and fixed data of one leg.
#[derive(Debug, Clone, Copy)]
struct LegBodies {
    cylinder: RigidBodyHandle,
    rod: RigidBodyHandle,
    slide: ImpulseJointHandle,
    /// Rod tip (platform joint centre) in the rod frame [m].
    tip_in_rod: Vector,
    /// Platform joint centre in the platform frame [m].
    anchor_in_platform: Vector,
    neutral_length: f64,
}

/// The rig in Rapier: see [the module docs](super).
pub struct RapierMechanics {
    world: PhysicsWorld,
    platform: RigidBodyHandle,
    legs: [LegBodies; LEG_COUNT],
    platform_body: MassProperties,
    time: f64,
}

fn rapier_mass(m: &MassProperties) -> RapierMass {
    RapierMass::with_inertia_matrix(
        to_glam(&m.center_of_mass),
        m.mass,
        matrix_to_glam(&m.inertia_at_com),
    )
}

/// The prismatic joint's free axis is its frame's x; ours is the leg's z.
fn x_to_z() -> Rotation {
    Rotation::from_rotation_y(-std::f64::consts::FRAC_PI_2)
}

impl RapierMechanics {
    /// The rig at rest at the neutral pose.
    pub fn new(geometry: &Geometry, settings: RapierSettings) -> Self {
        Self::at_pose(geometry, &geometry.neutral_pose, settings)
    }

    /// The rig at rest at `pose`, every body placed to match it (the pose
    /// should be reachable; joint limits are not checked here).
    pub fn at_pose(geometry: &Geometry, pose: &Pose, settings: RapierSettings) -> Self {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::new(0.0, 0.0, -settings.gravity);
        world.integration_parameters.num_solver_iterations = settings.solver_iterations;
        // No colliders: nothing for continuous collision detection to do.
        world.integration_parameters.max_ccd_substeps = 0;
        world.integration_parameters.num_internal_pgs_iterations = settings.pgs_iterations;
        let base = world.insert_body(RigidBodyBuilder::fixed());
        let platform = world.insert_body(
            RigidBodyBuilder::dynamic()
                .pose(pose_to_glam(pose))
                .additional_mass_properties(rapier_mass(
                    &geometry.platform.combined(&geometry.payload),
                ))
                .can_sleep(false),
        );
        let vectors = leg_vectors(geometry, pose);
        let legs = std::array::from_fn(|i| {
            let leg = &geometry.legs[i];
            let length = vectors[i].norm();
            let direction = vectors[i] / length;
            let (a1, a2) = leg.base_joint.angles(&direction);
            let rotation = leg.base_joint.frame_in_base
                * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), a1)
                * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), a2);
            let body_at = |position: Vector3<f64>, mass: &MassProperties| {
                RigidBodyBuilder::dynamic()
                    .pose(RapierPose::from_parts(
                        to_glam(&position),
                        rotation_to_glam(&rotation),
                    ))
                    .additional_mass_properties(rapier_mass(mass))
                    .can_sleep(false)
            };
            let cylinder = world.insert_body(body_at(leg.base_anchor, &leg.cylinder));
            let rod_origin =
                leg.base_anchor + rotation * Vector3::z() * (length - leg.neutral_length);
            let rod = world.insert_body(body_at(rod_origin, &leg.rod));
            let joint_frame = RapierPose::from_parts(
                to_glam(&leg.base_anchor),
                rotation_to_glam(&leg.base_joint.frame_in_base),
            );
            let [lo1, hi1] = leg.base_joint.range_axis1;
            let [lo2, hi2] = leg.base_joint.range_axis2;
            let universal =
                GenericJointBuilder::new(JointAxesMask::LIN_AXES | JointAxesMask::ANG_Z)
                    .local_frame1(joint_frame)
                    .local_frame2(RapierPose::IDENTITY)
                    .limits(JointAxis::AngX, [lo1, hi1])
                    .limits(JointAxis::AngY, [lo2, hi2]);
            world.insert_impulse_joint(base, cylinder, universal);
            let slide = GenericJointBuilder::new(JointAxesMask::LOCKED_PRISMATIC_AXES)
                .local_frame1(RapierPose::from_rotation(x_to_z()))
                .local_frame2(RapierPose::from_rotation(x_to_z()))
                .limits(
                    JointAxis::LinX,
                    [
                        leg.length_min - leg.neutral_length,
                        leg.length_max - leg.neutral_length,
                    ],
                );
            let slide = world.insert_impulse_joint(
                cylinder,
                rod,
                slide.motor_model(JointAxis::LinX, MotorModel::ForceBased),
            );
            let tip_in_rod = Vector::new(0.0, 0.0, leg.neutral_length);
            let anchor_in_platform = to_glam(&leg.platform_anchor);
            let ball = GenericJointBuilder::new(JointAxesMask::LOCKED_SPHERICAL_AXES)
                .local_anchor1(tip_in_rod)
                .local_anchor2(anchor_in_platform);
            world.insert_impulse_joint(rod, platform, ball);
            LegBodies {
                cylinder,
                rod,
                slide,
                tip_in_rod,
                anchor_in_platform,
                neutral_length: leg.neutral_length,
            }
        });
        Self {
            world,
            platform,
            legs,
            platform_body: geometry.platform,
            time: 0.0,
        }
    }

    /// Simulated time [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The leg axis (barrel z) in the base frame.
    fn axis(&self, leg: &LegBodies) -> Vector {
        self.world.bodies[leg.cylinder].rotation() * Vector::Z
    }
}

impl Mechanics for RapierMechanics {
    fn step(&mut self, drive: &LegDrive, dt: f64) -> Result<(), SimError> {
        // The force at the step's start lengths is applied exactly, as an
        // external force pair; only its change over the step goes through the
        // prismatic joint's force-based motor, which the solver treats
        // implicitly but, as a soft constraint, not exactly.
        let start = self.legs().length;
        // The solver's substeps all pull towards one anchor: put it where the
        // moving anchor is on average at their ends, (n + 1)/(2n) of the step.
        let n = self.world.integration_parameters.num_solver_iterations as f64;
        let force = drive.forces_at(&start, dt * (n + 1.0) / (2.0 * n));
        for (i, leg) in self.legs.iter().enumerate() {
            if let Some(joint) = self.world.impulse_joints.get_mut(leg.slide, false) {
                if drive.stiffness[i] > 0.0 {
                    joint.data.set_motor(
                        JointAxis::LinX,
                        start[i] - leg.neutral_length,
                        0.0,
                        drive.stiffness[i],
                        0.0,
                    );
                } else {
                    // A motor with zero gains would hold the joint rigidly.
                    joint.data.motor_axes.remove(JointAxesMask::LIN_X);
                }
            }
            let push = self.axis(leg) * force[i];
            let bodies = &mut self.world.bodies;
            bodies[leg.rod].reset_forces(false);
            bodies[leg.rod].add_force(push, false);
            bodies[leg.cylinder].reset_forces(false);
            bodies[leg.cylinder].add_force(-push, false);
        }
        self.world.integration_parameters.dt = dt;
        self.world.step();
        self.time += dt;
        let p = self.world.bodies[self.platform].position();
        if !p.is_finite() {
            return Err(SimError::NotFinite {
                time_s: self.time,
                what: "platform pose".into(),
            });
        }
        Ok(())
    }

    fn legs(&self) -> LegMotion {
        let mut length = Vector6::zeros();
        let mut rate = Vector6::zeros();
        for (i, leg) in self.legs.iter().enumerate() {
            let cylinder = &self.world.bodies[leg.cylinder];
            let rod = &self.world.bodies[leg.rod];
            let axis = self.axis(leg);
            let rod_origin = rod.translation();
            length[i] = leg.neutral_length + (rod_origin - cylinder.translation()).dot(axis);
            rate[i] = (rod.velocity_at_point(rod_origin) - cylinder.velocity_at_point(rod_origin))
                .dot(axis);
        }
        LegMotion { length, rate }
    }

    fn pose(&self) -> Pose {
        pose_to_na(self.world.bodies[self.platform].position())
    }

    fn twist(&self) -> Twist {
        let body = &self.world.bodies[self.platform];
        Twist {
            linear: to_na(body.velocity_at_point(body.translation())),
            angular: to_na(body.angvel()),
        }
    }

    fn closure_gap(&self) -> f64 {
        let platform = self.world.bodies[self.platform].position();
        self.legs
            .iter()
            .map(|leg| {
                let tip = self.world.bodies[leg.rod]
                    .position()
                    .transform_point(leg.tip_in_rod);
                (tip - platform.transform_point(leg.anchor_in_platform)).length()
            })
            .fold(0.0, f64::max)
    }

    fn set_payload(&mut self, payload: &MassProperties) {
        let combined = self.platform_body.combined(payload);
        self.world.bodies[self.platform]
            .set_additional_mass_properties(rapier_mass(&combined), true);
    }
}

#[cfg(test)]
mod tests {
    use super::super::convert::rotation_to_na;
    use super::*;

    #[test]
    fn rotation_helpers_agree() {
        let r = rotation_to_na(&x_to_z());
        assert!((r * Vector3::x() - Vector3::z()).norm() < 1e-15);
    }
}
