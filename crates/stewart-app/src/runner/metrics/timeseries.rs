//! `timeseries.csv`, streamed: every 10th period's truth (desired and true
//! leg lengths, leg forces, platform position) and its `phase` (`run` while
//! the controller drives, `parking` after), parking included, written as
//! the run goes and flushed every simulated second, so that a run that stops
//! early, or is killed, keeps what it had up to its last second.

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
    /// The next whole simulated second at which the file is flushed [s].
    next_flush: f64,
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
        // A second of rows is about 25 kB: a large buffer leaves the writes
        // to the flush every simulated second.
        let mut out = BufWriter::with_capacity(1 << 20, file);
        let mut header = String::from("time_s");
        for i in 1..=6 {
            header += &format!(",leg{i}_desired_m,leg{i}_length_m,leg{i}_force_n");
        }
        writeln!(out, "{header},x_m,y_m,z_m,phase")
            .with_context(|| format!("writing {}", path.display()))?;
        Ok(Self {
            path,
            out,
            geometry: geometry.clone(),
            trajectory: trajectory.clone(),
            count: 0,
            next_flush: 1.0,
            error: None,
        })
    }

    fn row(&mut self, t: &PlantTruth, phase: Lifecycle) -> std::io::Result<()> {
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
        let phase = if phase == Lifecycle::Active {
            "run"
        } else {
            "parking"
        };
        writeln!(w, ",{:.9},{:.9},{:.9},{phase}", p.x, p.y, p.z)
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
    fn on_truth(&mut self, truth: &PlantTruth, phase: Lifecycle) {
        if self.count.is_multiple_of(EVERY)
            && self.error.is_none()
            && let Err(e) = self.row(truth, phase)
        {
            self.error = Some(e);
        }
        self.count += 1;
        if truth.time >= self.next_flush && self.error.is_none() {
            self.next_flush = truth.time.floor() + 1.0;
            if let Err(e) = self.out.flush() {
                self.error = Some(e);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::ModelSource;
    use stewart_sim::rig::SimRigBuilder;

    #[test]
    fn every_simulated_second_reaches_the_file_before_the_run_ends() {
        let dir = std::env::temp_dir().join(format!("stewart-timeseries-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let g = ModelSource::default().load().unwrap();
        let trajectory = Trajectory::table2();
        let mut series = TimeSeries::create(&dir, &g, &trajectory).unwrap();
        let truth = SimRigBuilder::new(&g).build_unsupervised().unwrap().truth();
        let rows = |dir: &Path| {
            std::fs::read_to_string(dir.join("timeseries.csv"))
                .unwrap()
                .lines()
                .count()
        };
        for k in 0..2500 {
            let t = PlantTruth {
                time: (k + 1) as f64 * 1e-3,
                ..truth
            };
            series.on_truth(&t, Lifecycle::Active);
        }
        // 2.5 s in, not finished: the header and the rows up to 2 s (every
        // 10th period: 200) are on disk, the half second since is buffered.
        assert_eq!(rows(&dir), 1 + 200);
        series.on_truth(
            &PlantTruth {
                time: 2.501,
                ..truth
            },
            Lifecycle::Parking,
        );
        series.finish().unwrap();
        let text = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
        assert_eq!(text.lines().count(), 1 + 251);
        assert!(text.lines().next().unwrap().ends_with(",phase"));
        assert!(text.lines().nth(250).unwrap().ends_with(",run"));
        assert!(text.lines().nth(251).unwrap().ends_with(",parking"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
