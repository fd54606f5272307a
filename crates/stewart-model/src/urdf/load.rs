//! Loading a rig geometry from a URDF that follows the loop-closure convention.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};

use crate::error::ModelError;
use crate::geometry::{Geometry, LEG_COUNT, Leg, UniversalJoint};
use crate::inertia::MassProperties;
use crate::pose::Pose;

/// Largest distance between the two anchors of a closure at the zero
/// configuration [m].
pub const CLOSURE_TOLERANCE: f64 = 1e-6;

/// Largest URDF file read [bytes]: 4 MiB, two hundred times the reference
/// rig's (meshes are referenced, not inlined, so a rig's file stays small).
pub const MAX_URDF_BYTES: u64 = 4 << 20;

/// Loads the rig geometry from the URDF file at `path`.
///
/// # Errors
/// [`ModelError`] naming the file and the offending link or joint when the file
/// is unreadable, is not URDF, or breaks the convention of [`crate::urdf`].
pub fn load(path: &Path) -> Result<Geometry, ModelError> {
    use std::io::Read;
    let error = |message: String| ModelError::Urdf {
        path: path.to_owned(),
        message,
    };
    let mut text = String::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_URDF_BYTES + 1).read_to_string(&mut text))
        .map_err(|e| error(e.to_string()))?;
    if text.len() as u64 > MAX_URDF_BYTES {
        return Err(error(format!("larger than {MAX_URDF_BYTES} bytes")));
    }
    load_str(&text, path)
}

/// Loads the rig geometry from URDF text; `path` only names it in errors.
///
/// # Errors
/// As [`load`].
pub fn load_str(text: &str, path: &Path) -> Result<Geometry, ModelError> {
    super::validate::check_root(text, path)?;
    let robot = urdf_rs::read_from_string(text).map_err(|e| ModelError::Urdf {
        path: path.to_owned(),
        message: e.to_string(),
    })?;
    super::validate::check_robot(&robot, path)?;
    Tree::new(&robot, path)?.geometry()
}

struct Tree<'a> {
    path: PathBuf,
    links: HashMap<&'a str, &'a urdf_rs::Link>,
    joints: HashMap<&'a str, &'a urdf_rs::Joint>,
}

fn isometry(origin: &urdf_rs::Pose) -> Isometry3<f64> {
    let [x, y, z] = origin.xyz.0;
    let [r, p, yaw] = origin.rpy.0;
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(r, p, yaw),
    )
}

fn vector(v: &urdf_rs::Vec3) -> Vector3<f64> {
    Vector3::from(v.0)
}

impl<'a> Tree<'a> {
    fn new(robot: &'a urdf_rs::Robot, path: &Path) -> Result<Self, ModelError> {
        Ok(Self {
            path: path.to_owned(),
            links: robot.links.iter().map(|l| (l.name.as_str(), l)).collect(),
            joints: robot.joints.iter().map(|j| (j.name.as_str(), j)).collect(),
        })
    }

    fn link(&self, name: &str, why: &'static str) -> Result<&'a urdf_rs::Link, ModelError> {
        self.links
            .get(name)
            .copied()
            .ok_or_else(|| ModelError::MissingLink {
                path: self.path.clone(),
                link: name.to_owned(),
                why,
            })
    }

    fn bad_joint(&self, joint: &str, problem: String) -> ModelError {
        ModelError::BadJoint {
            path: self.path.clone(),
            joint: joint.to_owned(),
            problem,
        }
    }

    fn bad_link(&self, link: &str, problem: String) -> ModelError {
        ModelError::BadLink {
            path: self.path.clone(),
            link: link.to_owned(),
            problem,
        }
    }

    /// The joint `name`, checked for type, parent and child.
    fn joint(
        &self,
        name: &str,
        kind: urdf_rs::JointType,
        parent: &str,
        child: &str,
        why: &'static str,
    ) -> Result<&'a urdf_rs::Joint, ModelError> {
        let joint = self
            .joints
            .get(name)
            .copied()
            .ok_or_else(|| ModelError::MissingJoint {
                path: self.path.clone(),
                joint: name.to_owned(),
                why,
            })?;
        self.link(parent, why)?;
        self.link(child, why)?;
        if joint.joint_type != kind {
            return Err(self.bad_joint(
                name,
                format!(
                    "type is {:?}, the convention needs {kind:?}",
                    joint.joint_type
                ),
            ));
        }
        if joint.parent.link != parent || joint.child.link != child {
            return Err(self.bad_joint(
                name,
                format!(
                    "joins `{}` → `{}`, the convention needs `{parent}` → `{child}`",
                    joint.parent.link, joint.child.link
                ),
            ));
        }
        Ok(joint)
    }

    fn expect_axis(&self, joint: &urdf_rs::Joint, axis: Vector3<f64>) -> Result<(), ModelError> {
        let found = vector(&joint.axis.xyz);
        if (found.normalize() - axis).norm() > 1e-9 {
            return Err(self.bad_joint(
                &joint.name,
                format!(
                    "axis is {:?}, the convention needs {:?}",
                    found.as_slice(),
                    axis.as_slice()
                ),
            ));
        }
        Ok(())
    }

    fn expect_zero_origin(&self, joint: &urdf_rs::Joint) -> Result<(), ModelError> {
        let iso = isometry(&joint.origin);
        if iso.translation.vector.norm() > 1e-12 || iso.rotation.angle() > 1e-12 {
            return Err(self.bad_joint(
                &joint.name,
                "origin must be zero (the axes intersect at the joint centre)".into(),
            ));
        }
        Ok(())
    }

    fn expect_massless(&self, name: &str) -> Result<(), ModelError> {
        let link = self.link(name, "massless convention frame")?;
        if link.inertial.mass.value != 0.0 {
            return Err(self.bad_link(
                name,
                format!(
                    "has mass {} kg; convention frames must be massless",
                    link.inertial.mass.value
                ),
            ));
        }
        Ok(())
    }

    /// Mass properties of `name` in its own frame, checked to be physical.
    fn mass(&self, name: &str, why: &'static str) -> Result<MassProperties, ModelError> {
        let inertial = &self.link(name, why)?.inertial;
        let frame = isometry(&inertial.origin);
        let i = &inertial.inertia;
        let tensor = Matrix3::new(
            i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
        );
        let mass = inertial.mass.value;
        if !(mass.is_finite() && mass > 0.0) {
            return Err(self.bad_link(name, format!("mass {mass} kg must be positive")));
        }
        let eig = tensor.symmetric_eigenvalues();
        let (a, b, c) = (eig[0], eig[1], eig[2]);
        let triangle = a + b >= c - 1e-9 && a + c >= b - 1e-9 && b + c >= a - 1e-9;
        if eig.iter().any(|e| !e.is_finite() || *e <= 0.0) || !triangle {
            return Err(self.bad_link(
                name,
                format!("inertia tensor with principal moments {a:.4e}, {b:.4e}, {c:.4e} kg·m² is not physical"),
            ));
        }
        let r = frame.rotation.to_rotation_matrix();
        Ok(MassProperties {
            mass,
            center_of_mass: frame.translation.vector,
            inertia_at_com: r.matrix() * tensor * r.matrix().transpose(),
        })
    }

    fn geometry(&self) -> Result<Geometry, ModelError> {
        use urdf_rs::JointType::{Fixed, Floating, Prismatic, Revolute};
        let base = self.mass("base_link", "the fixed base")?;
        if let Some(j) = self.joints.values().find(|j| j.child.link == "base_link") {
            return Err(self.bad_joint(
                &j.name,
                "has `base_link` as child; `base_link` must be the tree's root".into(),
            ));
        }
        let float = self.joint(
            "platform_float",
            Floating,
            "base_link",
            "platform",
            "the platform's neutral pose",
        )?;
        let neutral = isometry(&float.origin);
        let platform = self.mass("platform", "the moving platform")?;
        let mount = self.joint(
            "payload_mount",
            Fixed,
            "platform",
            "payload",
            "the payload on the platform",
        )?;
        let payload = self
            .mass("payload", "the payload")?
            .transformed(&isometry(&mount.origin));

        let mut legs = Vec::with_capacity(LEG_COUNT);
        for n in 1..=LEG_COUNT {
            let cross = format!("leg{n}_cross");
            let cylinder = format!("leg{n}_cylinder");
            let rod = format!("leg{n}_rod");
            let rod_tip = format!("leg{n}_rod_tip");
            let anchor = format!("leg{n}_platform_anchor");
            let u1 = self.joint(
                &format!("leg{n}_u1"),
                Revolute,
                "base_link",
                &cross,
                "base universal joint, axis 1",
            )?;
            let u2 = self.joint(
                &format!("leg{n}_u2"),
                Revolute,
                &cross,
                &cylinder,
                "base universal joint, axis 2",
            )?;
            let slide = self.joint(
                &format!("leg{n}_slide"),
                Prismatic,
                &cylinder,
                &rod,
                "the leg's actuator",
            )?;
            let tip = self.joint(
                &format!("leg{n}_tip"),
                Fixed,
                &rod,
                &rod_tip,
                "rod-side closure anchor",
            )?;
            let socket = self.joint(
                &format!("leg{n}_platform_joint"),
                Fixed,
                "platform",
                &anchor,
                "platform-side closure anchor",
            )?;
            self.expect_axis(u1, Vector3::x())?;
            self.expect_axis(u2, Vector3::y())?;
            self.expect_axis(slide, Vector3::z())?;
            self.expect_zero_origin(u2)?;
            self.expect_zero_origin(slide)?;
            for link in [&cross, &rod_tip, &anchor] {
                self.expect_massless(link)?;
            }
            let tip_offset = vector(&tip.origin.xyz);
            if tip_offset.xy().norm() > 1e-9 || tip_offset.z <= 0.0 {
                return Err(self.bad_joint(
                    &tip.name,
                    format!(
                        "origin {:?} must lie on the rod's +z axis",
                        tip_offset.as_slice()
                    ),
                ));
            }
            let joint_frame = isometry(&u1.origin);
            let rod_tip_in_base = joint_frame * nalgebra::Point3::from(tip_offset);
            let anchor_in_platform = vector(&socket.origin.xyz);
            let anchor_in_base = neutral * nalgebra::Point3::from(anchor_in_platform);
            let gap = (rod_tip_in_base - anchor_in_base).norm();
            if gap.is_nan() || gap > CLOSURE_TOLERANCE {
                return Err(ModelError::ClosureGap {
                    path: self.path.clone(),
                    leg: n,
                    rod_tip,
                    platform_anchor: anchor,
                    gap_m: gap,
                    tolerance_m: CLOSURE_TOLERANCE,
                });
            }
            let neutral_length = tip_offset.z;
            let (lower, upper) = (slide.limit.lower, slide.limit.upper);
            if !(lower.is_finite()
                && upper.is_finite()
                && lower < 0.0
                && upper > 0.0
                && neutral_length + lower > 0.0)
            {
                return Err(self.bad_joint(
                    &slide.name,
                    format!("limits [{lower}, {upper}] m must be finite and bracket the neutral length {neutral_length} m"),
                ));
            }
            let range = |j: &urdf_rs::Joint| -> Result<[f64; 2], ModelError> {
                let (lo, hi) = (j.limit.lower, j.limit.upper);
                if lo.is_finite() && hi.is_finite() && lo < 0.0 && hi > 0.0 {
                    Ok([lo, hi])
                } else {
                    Err(self.bad_joint(
                        &j.name,
                        format!("limits [{lo}, {hi}] rad must be finite and bracket zero"),
                    ))
                }
            };
            legs.push(Leg {
                base_anchor: joint_frame.translation.vector,
                platform_anchor: anchor_in_platform,
                length_min: neutral_length + lower,
                length_max: neutral_length + upper,
                base_joint: UniversalJoint {
                    frame_in_base: joint_frame.rotation,
                    range_axis1: range(u1)?,
                    range_axis2: range(u2)?,
                },
                cylinder: self.mass(&cylinder, "the leg's cylinder barrel")?,
                rod: self.mass(&rod, "the leg's rod")?,
                neutral_length,
            });
        }
        Ok(Geometry {
            legs: legs.try_into().expect("six legs"),
            neutral_pose: Pose {
                position: neutral.translation.vector,
                orientation: neutral.rotation,
            },
            platform,
            payload,
            base,
        })
    }
}
