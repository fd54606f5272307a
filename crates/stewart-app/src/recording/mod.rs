//! Rerun recordings of a run: the 3D scene, the time series and the
//! supervisor's events, saved to an `.rrd` file or streamed to a viewer.
//!
//! Everything that writes needs the crate's `rerun` feature; the options
//! and targets are plain data and always there.
//!
//! Entities (all on the `sim_time` timeline, seconds of simulated time):
//!
//! | entity | what |
//! |---|---|
//! | `world/<link>` | every body of the URDF, moving; `world/desired` the desired platform as a ghost |
//! | `world/forces` | leg forces as arrows at the platform joints (1 m per 10 kN) |
//! | `legs/length/desired`, `legs/length/actual` | leg lengths [m], six series each |
//! | `legs/error` | desired − measured leg length [m] |
//! | `legs/command` | valve command [V] |
//! | `legs/force` | axial leg force [N] |
//! | `hydraulics/pressure_a`, `hydraulics/pressure_b`, `hydraulics/supply` | absolute pressures [Pa] |
//! | `controller/<signal>` | the controller's signals: estimates, the Lyapunov function; `controller/theta` the 34 entries of θ̂ |
//! | `truth/<signal>` | the true values the estimates aim at, where the plant knows them; `truth/theta` θ |
//! | `supervisor/events` | supervisor events as log entries |

#[cfg(feature = "rerun")]
mod blueprint;
#[cfg(feature = "rerun")]
mod scene;
#[cfg(feature = "rerun")]
mod series;
mod target;

#[cfg(feature = "rerun")]
use std::path::Path;

#[cfg(feature = "rerun")]
use anyhow::{Context, Result};

#[cfg(feature = "rerun")]
pub use series::{ControlRecorder, FirstError, TruthRecorder};
pub use target::RerunTarget;

/// The timeline every entity is logged on.
pub const TIMELINE: &str = "sim_time";

/// Display rate of the recording by default [Hz of simulated time].
pub const DEFAULT_RATE: f64 = 60.0;

/// What to record and where.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordingOptions {
    /// Where it goes.
    pub target: RerunTarget,
    /// Samples per second of simulated time [Hz].
    pub rate: f64,
}

#[cfg(feature = "rerun")]
/// Opens a recording named `name` with the default layout.
///
/// # Errors
/// When the file cannot be created or the viewer cannot be reached.
pub fn open(target: &RerunTarget, name: &str) -> Result<rerun::RecordingStream> {
    let builder = rerun::RecordingStreamBuilder::new("stewart")
        .recording_name(name)
        .with_blueprint(blueprint::default_layout());
    match target {
        RerunTarget::Save(path) => {
            if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                std::fs::create_dir_all(dir)
                    .with_context(|| format!("creating {}", dir.display()))?;
            }
            builder
                .save(path)
                .with_context(|| format!("creating {}", path.display()))
        }
        RerunTarget::Spawn => builder
            .spawn()
            .context("spawning the Rerun viewer (is `rerun` on PATH? see the README)"),
        RerunTarget::Connect(addr) => builder
            .connect_grpc_opts(addr.clone())
            .with_context(|| format!("connecting to the Rerun viewer at {addr}")),
    }
}

#[cfg(feature = "rerun")]
/// Flushes everything logged so far (the file is complete and readable
/// after this, however the run ended).
///
/// # Errors
/// When the sink cannot be flushed.
pub fn finish(stream: &rerun::RecordingStream, path: Option<&Path>) -> Result<()> {
    stream.flush_blocking().with_context(|| match path {
        Some(p) => format!("flushing {}", p.display()),
        None => "flushing the recording".to_owned(),
    })
}
