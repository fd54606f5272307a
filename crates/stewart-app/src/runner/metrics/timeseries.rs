//! `timeseries.csv`, streamed: every 10th period's truth (desired and true
//! leg lengths, leg forces, platform position), parking included, written as
//! the run goes so that a run that stops early keeps what it had.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use stewart_control::trajectory::Trajectory;
use stewart_model::geometry::Geometry;
use stewart_rig::rig::Lifecycle;
use stewart_sim::plant::PlantTruth;
use stewart_sim::rig::TruthObserver;

/// Every how many periods a row is written.
const EVERY: usize = 10;

/// The time series writer, an observer of the simulated rig's truth.
pub struct TimeSeries {
    path: PathBuf,
    out: BufWriter<File>,
    geometry: Geometry,
    trajectory: Trajectory,
    count: usize,
    error: Option<std::io::Error>,
}

impl TimeSeries {
    /// Creates `timeseries.csv` in `dir` with its header.
    ///
    /// # Errors
    /// When the file cannot be created.
    pub fn create(dir: &Path, geometry: &Geometry, trajectory: &Trajectory) -> Result<Self> {
        let path = dir.join("timeseries.csv");
        let file = File::create(&path).with_context(|| format!("creating {}", path.display()))?;
        let mut out = BufWriter::new(file);
        let mut header = String::from("time_s");
        for i in 1..=6 {
            header += &format!(",leg{i}_desired_m,leg{i}_length_m,leg{i}_force_n");
        }
        writeln!(out, "{header},x_m,y_m,z_m")
            .with_context(|| format!("writing {}", path.display()))?;
        Ok(Self {
            path,
            out,
            geometry: geometry.clone(),
            trajectory: trajectory.clone(),
            count: 0,
            error: None,
        })
    }

    fn row(&mut self, t: &PlantTruth) -> std::io::Result<()> {
        let r = self.trajectory.reference(&self.geometry, t.time);
        let w = &mut self.out;
        write!(w, "{:.4}", t.time)?;
        for i in 0..6 {
            write!(
                w,
                ",{:.9},{:.9},{:.3}",
                r.leg[0][i], t.legs.length[i], t.leg_forces[i]
            )?;
        }
        let p = &t.pose.position;
        writeln!(w, ",{:.9},{:.9},{:.9}", p.x, p.y, p.z)
    }

    /// Flushes the file and reports the first write error of the run.
    ///
    /// # Errors
    /// When a row could not be written or the file cannot be flushed.
    pub fn finish(&mut self) -> Result<()> {
        let flushed = self.out.flush();
        let path = self.path.display();
        if let Some(e) = self.error.take() {
            return Err(e).with_context(|| format!("writing {path}"));
        }
        flushed.with_context(|| format!("writing {path}"))
    }
}

impl TruthObserver for TimeSeries {
    fn on_truth(&mut self, truth: &PlantTruth, _phase: Lifecycle) {
        if self.count.is_multiple_of(EVERY)
            && self.error.is_none()
            && let Err(e) = self.row(truth)
        {
            self.error = Some(e);
        }
        self.count += 1;
    }
}
