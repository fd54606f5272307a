//! The Rerun recording of a run, where the crate is built with it: the
//! truth side observes the simulated rig, the control side the loop.

use anyhow::Result;
use stewart_rig::prelude::*;
use stewart_sim::rig::SimulatedRig;

use crate::recording::RecordingOptions;
use crate::scenario::Scenario;

/// A run's recording, or none.
#[cfg(feature = "rerun")]
pub(super) struct Recording {
    open: Option<Open>,
}

#[cfg(feature = "rerun")]
struct Open {
    stream: rerun::RecordingStream,
    control: crate::recording::ControlRecorder,
    errors: crate::recording::FirstError,
    path: Option<std::path::PathBuf>,
}

#[cfg(feature = "rerun")]
impl Recording {
    /// Opens the recording `options` asks for and hangs its truth side on
    /// `rig`.
    ///
    /// # Errors
    /// When the file cannot be created or the viewer cannot be reached.
    pub fn start(
        options: Option<&RecordingOptions>,
        scenario: &Scenario,
        rig: &mut SimulatedRig,
    ) -> Result<Self> {
        use crate::recording::{self, ControlRecorder, FirstError, RerunTarget, TruthRecorder};
        let Some(options) = options else {
            return Ok(Self { open: None });
        };
        let stream = recording::open(&options.target, &scenario.name)?;
        let errors = FirstError::default();
        let truth = TruthRecorder::new(
            &stream,
            &scenario.urdf,
            &scenario.geometry,
            &scenario.trajectory,
            options.rate,
            errors.clone(),
        )?;
        rig.observe_truth(Box::new(truth));
        let control = ControlRecorder::new(&stream, options.rate, errors.clone())?;
        let path = match &options.target {
            RerunTarget::Save(p) => Some(p.clone()),
            _ => None,
        };
        Ok(Self {
            open: Some(Open {
                stream,
                control,
                errors,
                path,
            }),
        })
    }

    /// The control side, an observer of the loop.
    pub fn observer(&mut self) -> Option<&mut dyn Observer> {
        self.open
            .as_mut()
            .map(|o| &mut o.control as &mut dyn Observer)
    }

    /// Flushes what was recorded and reports the first logging error.
    ///
    /// # Errors
    /// When the sink cannot be flushed or logging failed during the run.
    pub fn finish(&mut self) -> Result<()> {
        let Some(open) = &self.open else {
            return Ok(());
        };
        crate::recording::finish(&open.stream, open.path.as_deref())?;
        if let Some(e) = open.errors.borrow().as_ref() {
            anyhow::bail!("recording: {e}");
        }
        Ok(())
    }
}

/// Without the `rerun` feature there is nothing to record with.
#[cfg(not(feature = "rerun"))]
pub(super) struct Recording;

#[cfg(not(feature = "rerun"))]
impl Recording {
    /// Refuses a recording.
    ///
    /// # Errors
    /// When `options` asks for one.
    pub fn start(
        options: Option<&RecordingOptions>,
        _scenario: &Scenario,
        _rig: &mut SimulatedRig,
    ) -> Result<Self> {
        anyhow::ensure!(
            options.is_none(),
            "recording needs stewart-app built with its `rerun` feature"
        );
        Ok(Self)
    }

    /// No observer.
    pub fn observer(&mut self) -> Option<&mut dyn Observer> {
        None
    }

    /// Nothing to flush.
    ///
    /// # Errors
    /// Never.
    pub fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}
