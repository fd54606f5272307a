//! The Stewart bench as a library: scenario files checked into SI
//! [`Scenario`]s, the runner that plays one on any [`Rig`](stewart_rig::rig::Rig)
//! (a simulated one today, the valve cards later), the metrics and time
//! series of a run, and, with the `rerun` feature, its Rerun recording;
//! sweeps over varied figures ([`sweep`]) and controllers side by side on
//! the same plant ([`compare`]).
//!
//! The `stewart` command is a thin layer over this crate: flags, printing,
//! exit codes.
//!
//! ```no_run
//! use std::sync::atomic::AtomicBool;
//! use stewart_app::prelude::*;
//! let scenario = Scenario::load(std::path::Path::new("scenarios/paper-circle.toml"))?;
//! let metrics = run_scenario(&scenario, std::path::Path::new("out/paper-circle"),
//!     &AtomicBool::new(false), &mut RunHooks::default())?;
//! assert!(metrics.pass);
//! # Ok::<(), anyhow::Error>(())
//! ```
#![warn(missing_docs)]

pub mod compare;
pub mod files;
pub mod model;
pub mod perf;
pub mod recording;
pub mod runner;
pub mod scenario;
pub mod sweep;
pub mod units;

/// What most callers need.
pub mod prelude {
    pub use crate::runner::{Metrics, RunHooks, run_scenario};
    pub use crate::scenario::Scenario;
}
