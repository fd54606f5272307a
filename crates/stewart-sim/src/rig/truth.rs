//! The plant's truth as a simulated rig hands it out: to observers after
//! every period, never to a controller.

use std::cell::RefCell;
use std::rc::Rc;

use stewart_rig::rig::Lifecycle;

use crate::plant::PlantTruth;

/// Sees the plant's truth after every period of a simulated rig: truth
/// metrics, the time series, recorders. No-op by default.
pub trait TruthObserver {
    /// The truth at the end of a period that ran in `phase` (`Active` while
    /// the controller drove, `Parking` during the supervisor's parking move).
    fn on_truth(&mut self, _truth: &PlantTruth, _phase: Lifecycle) {}
}

/// An observer shared with its owner, who reads it after the run.
impl<T: TruthObserver> TruthObserver for Rc<RefCell<T>> {
    fn on_truth(&mut self, truth: &PlantTruth, phase: Lifecycle) {
        self.borrow_mut().on_truth(truth, phase);
    }
}

/// Keeps every period's truth, for tests and short runs (a 60 s run at
/// 1 ms holds 60 000 entries). Clones share one log.
#[derive(Debug, Clone, Default)]
pub struct TruthLog {
    entries: Rc<RefCell<Vec<(PlantTruth, Lifecycle)>>>,
}

impl TruthLog {
    /// An empty log.
    pub fn new() -> Self {
        Self::default()
    }

    /// The truth of every controlled (`Active`) period so far, in order.
    pub fn controlled(&self) -> Vec<PlantTruth> {
        self.entries
            .borrow()
            .iter()
            .filter(|(_, phase)| *phase == Lifecycle::Active)
            .map(|(t, _)| *t)
            .collect()
    }
}

impl TruthObserver for TruthLog {
    fn on_truth(&mut self, truth: &PlantTruth, phase: Lifecycle) {
        self.entries.borrow_mut().push((*truth, phase));
    }
}
