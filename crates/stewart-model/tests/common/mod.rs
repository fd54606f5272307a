//! Shared fixtures: the reference rig from `models/`.
#![allow(dead_code)]

use std::path::PathBuf;

use nalgebra::Vector6;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use stewart_model::geometry::Geometry;
use stewart_model::pose::Pose;
use stewart_model::workspace::{boundary_along, is_reachable, single_axis_excursions};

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

/// Random reachable poses spread over the whole workspace: a random
/// direction in offset space (each axis scaled by its excursion), a uniform
/// fraction of the distance to the boundary along it.
pub fn random_reachable_poses(count: usize, seed: u64) -> Vec<Pose> {
    let g = reference_rig();
    let ex = single_axis_excursions(&g);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let direction = Vector6::from_fn(|i, _| rng.random_range(-1.0..1.0) * ex[i].max);
            let (reach, _) = boundary_along(&g, &direction);
            let pose = g
                .neutral_pose
                .offset_by(&(direction * (reach * rng.random_range(0.0..1.0))));
            assert!(is_reachable(&g, &pose));
            pose
        })
        .collect()
}
