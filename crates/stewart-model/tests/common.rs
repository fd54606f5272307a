//! Shared fixtures: the reference rig from `models/`.
#![allow(dead_code)]

use std::path::PathBuf;

use stewart_model::geometry::Geometry;

/// Path of the reference rig's URDF.
pub fn reference_rig_path() -> PathBuf {
    PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/reference-rig.urdf"
    ))
}

/// The reference rig's URDF text.
pub fn reference_rig_text() -> String {
    std::fs::read_to_string(reference_rig_path()).expect("models/reference-rig.urdf is readable")
}

/// The reference rig.
pub fn reference_rig() -> Geometry {
    stewart_model::urdf::load(&reference_rig_path()).expect("reference rig loads")
}
