//! Flags shared by several commands, turned into the library's plain types.

use std::path::PathBuf;

use anyhow::{Result, bail};
use stewart_app::model::ModelSource;
use stewart_app::recording::{DEFAULT_RATE, RecordingOptions, RerunTarget};

/// The `--model` option shared by every command that needs a rig.
#[derive(Debug, clap::Args)]
pub struct ModelArg {
    /// URDF of the rig (following the bench's loop-closure convention);
    /// the built-in reference rig when absent.
    #[arg(long, value_name = "PATH")]
    pub model: Option<PathBuf>,
}

impl ModelArg {
    /// The model the flag names.
    pub fn source(&self) -> ModelSource {
        ModelSource {
            path: self.model.clone(),
        }
    }

    /// Loads the model the flag names.
    ///
    /// # Errors
    /// A message naming the file and what is wrong with it.
    pub fn load(&self) -> Result<stewart_model::geometry::Geometry> {
        self.source().load()
    }
}

/// The `--rerun` flags shared by `run` and `sweep`.
#[derive(Debug, clap::Args)]
pub struct RerunArgs {
    /// Record the run for the Rerun viewer: `save=PATH.rrd` (in `sweep`: a
    /// folder, one file per run), `spawn` (start a viewer) or `connect=ADDR`.
    #[arg(long, value_name = "TARGET")]
    pub rerun: Option<RerunTarget>,
    /// Display rate of the recording [Hz of simulated time].
    #[arg(long, value_name = "HZ", default_value_t = DEFAULT_RATE)]
    pub rerun_rate: f64,
}

impl RerunArgs {
    /// The options, checked.
    ///
    /// # Errors
    /// A rate that is not positive and finite.
    pub fn options(&self) -> Result<Option<RecordingOptions>> {
        if !(self.rerun_rate.is_finite() && self.rerun_rate > 0.0) {
            bail!(
                "--rerun-rate {}: must be a positive number of Hz",
                self.rerun_rate
            );
        }
        Ok(self.rerun.clone().map(|target| RecordingOptions {
            target,
            rate: self.rerun_rate,
        }))
    }
}
