//! The Rerun recording of a run, where the crate is built with it: the
//! truth side observes the simulated rig, the control side the loop, each
//! through a bounded queue to a thread of its own.

#[cfg(feature = "rerun")]
use std::cell::RefCell;
#[cfg(feature = "rerun")]
use std::rc::Rc;

use anyhow::Result;
use stewart_rig::offload::QueueStats;
#[cfg(feature = "rerun")]
use stewart_rig::offload::{Decimator, Offloaded, Queue};
use stewart_rig::prelude::*;
#[cfg(feature = "rerun")]
use stewart_sim::plant::PlantTruth;
use stewart_sim::rig::SimulatedRig;
#[cfg(feature = "rerun")]
use stewart_sim::rig::TruthObserver;

use crate::recording::RecordingOptions;
use crate::scenario::Scenario;

/// Records each queue holds before it drops: four seconds of a 1 kHz loop.
#[cfg(feature = "rerun")]
const QUEUE_CAPACITY: usize = 4096;

/// The truth side's queue, shared by the rig's observer and the recording.
#[cfg(feature = "rerun")]
type TruthQueue = Rc<RefCell<Queue<(PlantTruth, Lifecycle)>>>;

/// Hands the rig's truth to the recorder's queue at the recording's rate
/// (the recorder's own decimation, so only what it logs crosses).
#[cfg(feature = "rerun")]
struct QueuedTruth {
    queue: TruthQueue,
    decimator: Decimator,
}

#[cfg(feature = "rerun")]
impl TruthObserver for QueuedTruth {
    fn on_truth(&mut self, truth: &PlantTruth, phase: Lifecycle) {
        if self.decimator.due(truth.time) {
            self.queue.borrow_mut().push((*truth, phase));
        }
    }
}

/// A run's recording, or none. Both sides log on threads of their own,
/// fed through bounded queues: a slow disk or viewer drops records (counted)
/// rather than stall the loop.
#[cfg(feature = "rerun")]
pub(super) struct Recording {
    open: Option<Open>,
}

#[cfg(feature = "rerun")]
struct Open {
    stream: rerun::RecordingStream,
    control: Offloaded,
    truth: TruthQueue,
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
        let mut truth_recorder = TruthRecorder::new(
            &stream,
            &scenario.urdf,
            &scenario.geometry,
            &scenario.trajectory,
            options.rate,
            errors.clone(),
        )?;
        let truth = Rc::new(RefCell::new(Queue::spawn(
            QUEUE_CAPACITY,
            move |(t, phase): (PlantTruth, Lifecycle)| truth_recorder.on_truth(&t, phase),
        )));
        rig.observe_truth(Box::new(QueuedTruth {
            queue: truth.clone(),
            decimator: Decimator::new(options.rate),
        }));
        let mut control_recorder = ControlRecorder::new(&stream, options.rate, errors.clone())?;
        let control = Offloaded::spawn(QUEUE_CAPACITY, Some(options.rate), move |r| {
            control_recorder.record(r)
        });
        let path = match &options.target {
            RerunTarget::Save(p) => Some(p.clone()),
            _ => None,
        };
        Ok(Self {
            open: Some(Open {
                stream,
                control,
                truth,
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

    /// Waits for both sides to log what they queued, flushes, and reports
    /// the first logging error; returns what the queues passed and dropped.
    ///
    /// # Errors
    /// When the sink cannot be flushed or logging failed during the run.
    pub fn finish(&mut self) -> Result<Option<QueueStats>> {
        let Some(open) = &mut self.open else {
            return Ok(None);
        };
        let control = open.control.finish();
        let truth = open.truth.borrow_mut().finish();
        crate::recording::finish(&open.stream, open.path.as_deref())?;
        if let Some(e) = open.errors.lock().ok().and_then(|e| e.clone()) {
            anyhow::bail!("recording: {e}");
        }
        Ok(Some(QueueStats {
            sent: control.sent + truth.sent,
            dropped: control.dropped + truth.dropped,
        }))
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
    pub fn finish(&mut self) -> Result<Option<QueueStats>> {
        Ok(None)
    }
}
