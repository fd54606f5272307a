//! Rerun recordings of a run: the 3D scene, the time series and the
//! supervisor's events, saved to an `.rrd` file or streamed to a viewer.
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

mod blueprint;
mod scene;
mod series;

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

pub use series::{ControlRecorder, FirstError, TruthRecorder};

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

/// Where a recording goes: `save=PATH.rrd`, `spawn` or `connect=ADDR`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RerunTarget {
    /// Write an `.rrd` file.
    Save(PathBuf),
    /// Start a viewer (`rerun` on PATH) and stream to it.
    Spawn,
    /// Stream to a viewer at a gRPC address, e.g.
    /// `rerun+http://127.0.0.1:9876/proxy`.
    Connect(String),
}

impl std::str::FromStr for RerunTarget {
    type Err = anyhow::Error;

    fn from_str(s: &str) -> Result<Self> {
        if s == "spawn" {
            Ok(Self::Spawn)
        } else if let Some(path) = s.strip_prefix("save=") {
            if path.is_empty() {
                bail!("--rerun save= needs a path");
            }
            Ok(Self::Save(PathBuf::from(path)))
        } else if let Some(addr) = s.strip_prefix("connect=") {
            if addr.is_empty() {
                bail!("--rerun connect= needs an address");
            }
            Ok(Self::Connect(addr.to_owned()))
        } else {
            bail!("--rerun {s:?}: expected save=PATH.rrd, spawn or connect=ADDR")
        }
    }
}

impl RerunTarget {
    /// The target for one run `name` of a sweep: a file of that name inside
    /// the `save=` folder; live targets are shared.
    pub fn for_run(&self, name: &str) -> Self {
        match self {
            Self::Save(dir) => Self::Save(dir.join(format!("{name}.rrd"))),
            other => other.clone(),
        }
    }
}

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn targets_parse_and_bad_ones_are_named() {
        assert_eq!("spawn".parse::<RerunTarget>().unwrap(), RerunTarget::Spawn);
        assert_eq!(
            "save=out/a.rrd".parse::<RerunTarget>().unwrap(),
            RerunTarget::Save("out/a.rrd".into())
        );
        assert_eq!(
            "connect=rerun+http://127.0.0.1:9876/proxy"
                .parse::<RerunTarget>()
                .unwrap(),
            RerunTarget::Connect("rerun+http://127.0.0.1:9876/proxy".into())
        );
        let e = "save".parse::<RerunTarget>().unwrap_err().to_string();
        assert!(e.contains("\"save\""), "{e}");
        assert_eq!(
            RerunTarget::Save("runs".into()).for_run("r3"),
            RerunTarget::Save("runs/r3.rrd".into())
        );
    }
}
