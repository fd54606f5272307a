//! Observers off the loop thread: the loop hands each call to a bounded
//! queue and goes on; a thread of its own applies them. When the queue is
//! full the record is dropped and counted, never waited for, so a slow disk
//! or viewer cannot stall the control loop.

use std::sync::mpsc::{SyncSender, TrySendError, sync_channel};
use std::thread::JoinHandle;

use crate::controller::{Controller, Reference, Signals};
use crate::sample::{SensorSample, ValveCommand};
use crate::step_loop::Observer;
use crate::supervisor::SafetyEvent;

/// What a queue passed on and what it dropped.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct QueueStats {
    /// Records handed to the worker.
    pub sent: usize,
    /// Records dropped because the queue was full.
    pub dropped: usize,
}

/// A bounded queue to a worker thread that feeds each record to a sink.
pub struct Queue<T: Send + 'static> {
    sender: Option<SyncSender<T>>,
    worker: Option<JoinHandle<()>>,
    stats: QueueStats,
}

impl<T: Send + 'static> Queue<T> {
    /// A queue of `capacity` records to a thread running `sink` on each.
    pub fn spawn(capacity: usize, mut sink: impl FnMut(T) + Send + 'static) -> Self {
        let (sender, receiver) = sync_channel::<T>(capacity);
        let worker = std::thread::Builder::new()
            .name("stewart-recorder".into())
            .spawn(move || {
                for record in receiver {
                    sink(record);
                }
            })
            .expect("the recorder thread starts");
        Self {
            sender: Some(sender),
            worker: Some(worker),
            stats: QueueStats::default(),
        }
    }

    /// Queues `record`, or drops it when the queue is full (or the worker
    /// has died); never blocks.
    pub fn push(&mut self, record: T) {
        let Some(sender) = &self.sender else { return };
        match sender.try_send(record) {
            Ok(()) => self.stats.sent += 1,
            Err(TrySendError::Full(_) | TrySendError::Disconnected(_)) => self.stats.dropped += 1,
        }
    }

    /// What was passed on and dropped so far.
    pub fn stats(&self) -> QueueStats {
        self.stats
    }

    /// Closes the queue and waits until the worker has applied everything
    /// queued.
    pub fn finish(&mut self) -> QueueStats {
        self.sender = None;
        if let Some(worker) = self.worker.take() {
            // A sink that panicked has lost its records; the loop is unharmed.
            let _ = worker.join();
        }
        self.stats
    }
}

impl<T: Send + 'static> Drop for Queue<T> {
    fn drop(&mut self) {
        self.finish();
    }
}

/// Passes at most one instant per `1/rate` of the rig's clock: the recorder
/// decimates with it, and the loop side with the same one, so that only
/// what will be logged crosses the queue.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decimator {
    interval: f64,
    next: f64,
}

impl Decimator {
    /// At `rate` [Hz] of the rig's clock.
    pub fn new(rate: f64) -> Self {
        Self {
            interval: 1.0 / rate,
            next: 0.0,
        }
    }

    /// Whether `time` [s] is due, and if so the next slot.
    pub fn due(&mut self, time: f64) -> bool {
        // Half a microsecond of slack absorbs the rounding of summed
        // periods, both in the test and in the next slot's index (without it
        // 1.8999999 s falls in slot 113 and 1.901 s is logged again).
        let slack = 5e-7;
        if time + slack >= self.next {
            self.next = ((time + slack) / self.interval).floor() * self.interval + self.interval;
            true
        } else {
            false
        }
    }
}

/// One call of the step loop, as data.
// Nearly every record is a period: boxing it would allocate every period.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Record {
    /// A controlled period: the sample, the reference, the command and,
    /// where they were due, the controller's signals.
    Period {
        /// The sample read.
        sample: SensorSample,
        /// The reference.
        reference: Reference,
        /// The command written.
        command: ValveCommand,
        /// The controller's signals, at the offloader's signal rate.
        signals: Option<Signals>,
    },
    /// A parking period.
    Parking {
        /// The sample read.
        sample: SensorSample,
        /// The parking command.
        command: ValveCommand,
    },
    /// A supervisor event.
    Event(SafetyEvent),
}

/// An [`Observer`] of the loop that sends its calls as [`Record`]s to a
/// queue: events always, periods and parking periods at most `rate` times
/// per second of the rig's clock (every one when `None`), a period with the
/// controller's signals, taken on the loop thread where the controller
/// lives. Decimating here keeps the queue, and the wake-ups of its thread,
/// to what the sink will use.
pub struct Offloaded {
    queue: Queue<Record>,
    decimator: Option<Decimator>,
}

impl Offloaded {
    /// Records to `sink` on its own thread through a queue of `capacity`,
    /// periods at `rate` [Hz] with the controller's signals, or every period
    /// without them when `None`.
    pub fn spawn(
        capacity: usize,
        rate: Option<f64>,
        sink: impl FnMut(Record) + Send + 'static,
    ) -> Self {
        Self {
            queue: Queue::spawn(capacity, sink),
            decimator: rate.map(Decimator::new),
        }
    }

    fn due(&mut self, time: f64) -> bool {
        self.decimator.as_mut().is_none_or(|d| d.due(time))
    }

    /// Closes the queue and waits for the sink to apply what was queued.
    pub fn finish(&mut self) -> QueueStats {
        self.queue.finish()
    }

    /// What was passed on and dropped so far.
    pub fn stats(&self) -> QueueStats {
        self.queue.stats()
    }
}

impl Observer for Offloaded {
    fn on_period(
        &mut self,
        sample: &SensorSample,
        reference: &Reference,
        command: &ValveCommand,
        controller: &dyn Controller,
    ) {
        if !self.due(sample.time) {
            return;
        }
        let signals = self.decimator.is_some().then(|| controller.signals());
        self.queue.push(Record::Period {
            sample: *sample,
            reference: *reference,
            command: *command,
            signals,
        });
    }

    fn on_parking(&mut self, sample: &SensorSample, command: &ValveCommand) {
        if !self.due(sample.time) {
            return;
        }
        self.queue.push(Record::Parking {
            sample: *sample,
            command: *command,
        });
    }

    fn on_event(&mut self, event: &SafetyEvent) {
        self.queue.push(Record::Event(event.clone()));
    }
}

#[cfg(test)]
mod tests {
    use std::sync::{Arc, Mutex};

    use super::*;

    #[test]
    fn the_decimator_passes_once_per_interval_of_simulated_time() {
        // 30 s of 1 kHz periods, the times summed as the plant sums them
        // (rounding drifts by ~1e-11 s): 60 Hz gives exactly one sample per
        // 1/60 s slot, 1800 in all, never two in a row.
        let mut d = Decimator::new(60.0);
        let mut time = 0.0;
        let mut due = Vec::new();
        for _ in 0..30_000 {
            if d.due(time) {
                due.push(time);
            }
            time += 1e-3;
        }
        assert_eq!(due.len(), 1800);
        assert!(due.windows(2).all(|w| w[1] - w[0] > 0.0155));
    }

    #[test]
    fn a_full_queue_drops_and_counts_and_the_rest_arrives_in_order() {
        let got = Arc::new(Mutex::new(Vec::new()));
        let sink = got.clone();
        let gate = Arc::new(Mutex::new(()));
        let held = gate.lock().unwrap();
        let worker_gate = gate.clone();
        let mut q = Queue::spawn(4, move |k: usize| {
            drop(worker_gate.lock().unwrap());
            sink.lock().unwrap().push(k);
        });
        // The worker blocks on the first record: four wait in the queue, the
        // rest are dropped.
        for k in 0..20 {
            q.push(k);
        }
        drop(held);
        let stats = q.finish();
        assert_eq!(stats.sent + stats.dropped, 20);
        assert!(stats.dropped >= 20 - 5, "{stats:?}");
        let got = got.lock().unwrap();
        assert_eq!(got.len(), stats.sent);
        assert!(got.windows(2).all(|w| w[0] < w[1]), "{got:?}");
    }
}
