//! The 3D scene: the URDF's visual shapes on every body, placed from the
//! simulation's truth, the desired platform as a ghost, leg forces as
//! arrows.

use anyhow::{Context, Result};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rerun::RecordingStream;
use stewart_model::geometry::Geometry;
use stewart_model::kinematics::leg_vectors;
use stewart_model::pose::Pose;
use stewart_sim::plant::PlantTruth;

/// Arrow length per newton of leg force [m/N]: 1 m per 10 kN.
const ARROW_PER_NEWTON: f64 = 1e-4;

/// A leg body's shape: a cylinder along its link's z axis.
#[derive(Debug, Clone, Copy, PartialEq)]
struct LegShape {
    /// Centre along the link's z [m].
    centre: f64,
    /// Length [m].
    length: f64,
    /// Radius [m].
    radius: f64,
}

/// The rig's shapes and how to place them. The platform and payload move
/// as one transform; the twelve leg bodies are drawn as one batch of
/// capsules from their URDF cylinders (one log call a frame, not twelve).
pub struct Scene {
    geometry: Geometry,
    /// Per leg: the barrel's and the rod's shapes.
    legs: Vec<(usize, bool, LegShape)>,
}

fn quaternion(q: &UnitQuaternion<f64>) -> rerun::Quaternion {
    let c = q.coords;
    rerun::Quaternion::from_xyzw([c.x as f32, c.y as f32, c.z as f32, c.w as f32])
}

fn transform(pose: &Isometry3<f64>) -> rerun::Transform3D {
    let t = pose.translation.vector;
    rerun::Transform3D::from_translation_rotation(
        [t.x as f32, t.y as f32, t.z as f32],
        quaternion(&pose.rotation),
    )
}

fn isometry(pose: &Pose) -> Isometry3<f64> {
    Isometry3::from_parts(Translation3::from(pose.position), pose.orientation)
}

impl Scene {
    /// Logs the URDF's visual shapes (static) and returns the scene that
    /// moves them.
    ///
    /// # Errors
    /// When the URDF text does not parse or the stream refuses a shape.
    pub fn new(stream: &RecordingStream, urdf: &str, geometry: &Geometry) -> Result<Self> {
        let robot = urdf_rs::read_from_string(urdf).context("reading the model's shapes")?;
        stream.log_static("world", &rerun::ViewCoordinates::RIGHT_HAND_Z_UP())?;
        let mut legs = Vec::new();
        for link in &robot.links {
            let name = link.name.as_str();
            let (parent, colour) = match name {
                "base_link" => ("world/base", rerun::Color::from_rgb(90, 90, 100)),
                // The payload is fixed to the platform: its shapes ride along.
                "platform" | "payload" => ("world/platform", rerun::Color::from_rgb(70, 110, 170)),
                _ => {
                    if let Some((leg, rod)) = leg_body(name) {
                        for visual in &link.visual {
                            if let urdf_rs::Geometry::Cylinder { radius, length } = visual.geometry
                            {
                                let centre = visual.origin.xyz[2];
                                legs.push((
                                    leg,
                                    rod,
                                    LegShape {
                                        centre,
                                        length,
                                        radius,
                                    },
                                ));
                            }
                        }
                    }
                    continue;
                }
            };
            for (k, visual) in link.visual.iter().enumerate() {
                let entity = format!("{parent}/{name}_visual{k}");
                let o = &visual.origin;
                let local = Isometry3::from_parts(
                    Translation3::new(o.xyz[0], o.xyz[1], o.xyz[2]),
                    UnitQuaternion::from_euler_angles(o.rpy[0], o.rpy[1], o.rpy[2]),
                );
                stream.log_static(entity.as_str(), &transform(&local))?;
                match &visual.geometry {
                    urdf_rs::Geometry::Box { size } => stream.log_static(
                        entity.as_str(),
                        &rerun::Boxes3D::from_half_sizes([half(size)]).with_colors([colour]),
                    )?,
                    urdf_rs::Geometry::Cylinder { radius, length } => stream.log_static(
                        entity.as_str(),
                        &rerun::Cylinders3D::from_lengths_and_radii(
                            [*length as f32],
                            [*radius as f32],
                        )
                        .with_colors([colour]),
                    )?,
                    urdf_rs::Geometry::Sphere { radius } => stream.log_static(
                        entity.as_str(),
                        &rerun::Ellipsoids3D::from_radii([*radius as f32]).with_colors([colour]),
                    )?,
                    // Meshes and capsules would need files or a shape Rerun
                    // lacks; the reference rig has none.
                    _ => {}
                }
            }
        }
        // The ghost: the platform's own boxes, translucent, at the desired pose.
        if let Some(platform) = robot.links.iter().find(|l| l.name == "platform") {
            for (k, visual) in platform.visual.iter().enumerate() {
                if let urdf_rs::Geometry::Box { size } = &visual.geometry {
                    let o = &visual.origin;
                    stream.log_static(
                        format!("world/desired/visual{k}"),
                        &rerun::Boxes3D::from_centers_and_half_sizes(
                            [[o.xyz[0] as f32, o.xyz[1] as f32, o.xyz[2] as f32]],
                            [half(size)],
                        )
                        .with_colors([rerun::Color::from_unmultiplied_rgba(80, 200, 120, 70)]),
                    )?;
                }
            }
        }
        let colours: Vec<rerun::Color> = legs
            .iter()
            .map(|(_, rod, _)| {
                if *rod {
                    rerun::Color::from_rgb(210, 210, 215)
                } else {
                    rerun::Color::from_rgb(150, 150, 160)
                }
            })
            .collect();
        stream.log_static(
            "world/legs",
            &rerun::Capsules3D::update_fields().with_colors(colours),
        )?;
        Ok(Self {
            geometry: geometry.clone(),
            legs,
        })
    }

    /// Places every body from `truth` and the ghost at `desired`.
    ///
    /// # Errors
    /// When the stream refuses the data.
    pub fn log(&self, stream: &RecordingStream, truth: &PlantTruth, desired: &Pose) -> Result<()> {
        let g = &self.geometry;
        stream.log("world/platform", &transform(&isometry(&truth.pose)))?;
        stream.log("world/desired", &transform(&isometry(desired)))?;
        let vectors = leg_vectors(g, &truth.pose);
        // Each leg body's frame: the U-joint's rotation at the base anchor,
        // the rod's slid along it by the extension from neutral.
        let frames: Vec<(Vector3<f64>, Vector3<f64>, f64)> = g
            .legs
            .iter()
            .zip(&vectors)
            .map(|(leg, v)| {
                let length = v.norm();
                let (a1, a2) = leg.base_joint.angles(&(v / length));
                let rotation = leg.base_joint.frame_in_base
                    * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), a1)
                    * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), a2);
                (
                    leg.base_anchor,
                    rotation * Vector3::z(),
                    length - leg.neutral_length,
                )
            })
            .collect();
        let point = |p: Vector3<f64>| [p.x as f32, p.y as f32, p.z as f32];
        let mut starts = Vec::with_capacity(self.legs.len());
        let mut ends = Vec::with_capacity(self.legs.len());
        let mut radii = Vec::with_capacity(self.legs.len());
        for (leg, rod, shape) in &self.legs {
            let (anchor, axis, slide) = frames[*leg];
            let origin = if *rod { anchor + axis * slide } else { anchor };
            starts.push(point(origin + axis * (shape.centre - shape.length / 2.0)));
            ends.push(point(origin + axis * (shape.centre + shape.length / 2.0)));
            radii.push(shape.radius as f32);
        }
        stream.log(
            "world/legs",
            &rerun::Capsules3D::from_endpoints_and_radii(starts, ends, radii),
        )?;
        let mut origins = Vec::with_capacity(6);
        let mut arrows = Vec::with_capacity(6);
        for (i, leg) in g.legs.iter().enumerate() {
            let tip = truth.pose.position + truth.pose.orientation * leg.platform_anchor;
            let along = vectors[i].normalize() * (truth.leg_forces[i] * ARROW_PER_NEWTON);
            origins.push(point(tip));
            arrows.push(point(along));
        }
        stream.log(
            "world/forces",
            &rerun::Arrows3D::from_vectors(arrows)
                .with_origins(origins)
                .with_colors([rerun::Color::from_rgb(230, 90, 40)]),
        )?;
        Ok(())
    }
}

fn half(size: &urdf_rs::Vec3) -> [f32; 3] {
    [
        (size[0] / 2.0) as f32,
        (size[1] / 2.0) as f32,
        (size[2] / 2.0) as f32,
    ]
}

/// `leg{i}_cylinder` and `leg{i}_rod` (1-based in the file): the leg
/// index and whether it is the rod.
fn leg_body(name: &str) -> Option<(usize, bool)> {
    let rest = name.strip_prefix("leg")?;
    let (number, part) = rest.split_once('_')?;
    let i = number.parse::<usize>().ok()?.checked_sub(1)?;
    if i >= 6 {
        return None;
    }
    match part {
        "cylinder" => Some((i, false)),
        "rod" => Some((i, true)),
        _ => None,
    }
}
