//! What the plant tests share: the reference rig and a platform at rest.
// Each test crate uses its own part of this module.
#![allow(dead_code)]

use std::path::Path;

use nalgebra::Vector3;
use stewart_model::geometry::Geometry;
use stewart_model::pose::Twist;

/// The reference rig from `models/`.
pub fn rig() -> Geometry {
    stewart_model::urdf::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/reference-rig.urdf"
    )))
    .unwrap()
}

/// No motion.
pub fn still() -> Twist {
    Twist {
        linear: Vector3::zeros(),
        angular: Vector3::zeros(),
    }
}
