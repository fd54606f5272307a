//! Choosing and loading the rig model for a command.

use std::path::{Path, PathBuf};

use anyhow::Result;
use stewart_model::geometry::Geometry;

/// The reference rig, built in so that the binary works from any directory.
const REFERENCE_RIG: &str = include_str!("../models/reference-rig.urdf");

/// Name under which the built-in reference rig appears in messages.
pub const REFERENCE_RIG_NAME: &str = "models/reference-rig.urdf";

/// The `--model` option shared by every command that needs a rig.
#[derive(Debug, clap::Args)]
pub struct ModelArg {
    /// URDF of the rig (following the bench's loop-closure convention);
    /// the built-in reference rig when absent.
    #[arg(long, value_name = "PATH")]
    pub model: Option<PathBuf>,
}

impl ModelArg {
    /// The selected model's URDF text (for the recorder's shapes).
    ///
    /// # Errors
    /// When the file cannot be read.
    pub fn urdf_text(&self) -> Result<String> {
        Ok(match &self.model {
            Some(path) => std::fs::read_to_string(path)
                .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?,
            None => REFERENCE_RIG.to_owned(),
        })
    }

    /// Loads the selected model.
    pub fn load(&self) -> Result<Geometry> {
        Ok(match &self.model {
            Some(path) => stewart_model::urdf::load(path)?,
            None => stewart_model::urdf::load_str(REFERENCE_RIG, Path::new(REFERENCE_RIG_NAME))?,
        })
    }
}
