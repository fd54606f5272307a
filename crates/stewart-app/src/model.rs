//! Choosing and loading the rig model.

use std::path::{Path, PathBuf};

use anyhow::Result;
use stewart_model::geometry::Geometry;

/// The reference rig, built in so that the bench works from any directory.
const REFERENCE_RIG: &str = include_str!("../../../models/reference-rig.urdf");

/// Name under which the built-in reference rig appears in messages.
pub const REFERENCE_RIG_NAME: &str = "models/reference-rig.urdf";

/// A rig model: a URDF file following the bench's loop-closure convention,
/// or the built-in reference rig.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ModelSource {
    /// The URDF file; the built-in reference rig when `None`.
    pub path: Option<PathBuf>,
}

impl ModelSource {
    /// The model's URDF text (for the recorder's shapes).
    ///
    /// # Errors
    /// When the file cannot be read.
    pub fn urdf_text(&self) -> Result<String> {
        Ok(match &self.path {
            Some(path) => {
                crate::files::read_capped(path, crate::files::MAX_MODEL_BYTES, "URDF file")?
            }
            None => REFERENCE_RIG.to_owned(),
        })
    }

    /// Loads the model.
    ///
    /// # Errors
    /// A message naming the file and what is wrong with it.
    pub fn load(&self) -> Result<Geometry> {
        Ok(match &self.path {
            Some(path) => stewart_model::urdf::load(path)?,
            None => stewart_model::urdf::load_str(REFERENCE_RIG, Path::new(REFERENCE_RIG_NAME))?,
        })
    }
}
