//! Pacing any rig to the wall clock: [`Paced`] wraps a rig and makes its
//! `wait` end at the period's absolute deadline on the monotonic clock, so
//! a simulated rig runs in real time (`stewart run --realtime`) and a real
//! one keeps its period without drift. Each wake-up's lateness against its
//! deadline is kept for the jitter figures.

mod clock;

use crate::rig::{Lifecycle, Rig, RigError, RigInfo, Tick};
use crate::sample::{SensorSample, ValveCommand};

/// Period jitter of a paced run: how late each period started against its
/// deadline [s].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jitter {
    /// Median lateness [s].
    pub p50: f64,
    /// 99th percentile [s].
    pub p99: f64,
    /// Largest [s].
    pub max: f64,
    /// Periods measured.
    pub periods: usize,
}

/// `rig` paced to the wall clock: deadlines every period from the end of
/// the first period (whose work warms caches, allocates and takes the page
/// faults, on the real rig as in simulation). A wake-up later than a whole
/// period skips the deadlines it passed and reports them as missed ticks,
/// which the step loop counts against its tolerance.
pub struct Paced<R: Rig> {
    inner: R,
    period: f64,
    /// Clock time of deadline 0 [s], set by the first wait.
    start: Option<f64>,
    /// Index of the next deadline.
    next: u64,
    lateness: Vec<f64>,
}

impl<R: Rig> Paced<R> {
    /// Paces `inner` at its own period.
    pub fn new(inner: R) -> Self {
        let period = inner.info().period;
        Self {
            inner,
            period,
            start: None,
            next: 0,
            lateness: Vec::new(),
        }
    }

    /// The rig inside.
    pub fn inner(&self) -> &R {
        &self.inner
    }

    /// The jitter of the periods paced so far; `None` before the first.
    pub fn jitter(&self) -> Option<Jitter> {
        if self.lateness.is_empty() {
            return None;
        }
        let mut sorted = self.lateness.clone();
        sorted.sort_by(f64::total_cmp);
        let at = |q: f64| sorted[((sorted.len() - 1) as f64 * q).round() as usize];
        Some(Jitter {
            p50: at(0.5),
            p99: at(0.99),
            max: sorted[sorted.len() - 1],
            periods: sorted.len(),
        })
    }
}

impl<R: Rig> Rig for Paced<R> {
    fn info(&self) -> RigInfo {
        self.inner.info()
    }
    fn state(&self) -> Lifecycle {
        self.inner.state()
    }
    fn configure(&mut self) -> Result<(), RigError> {
        self.inner.configure()
    }
    fn activate(&mut self) -> Result<(), RigError> {
        self.inner.activate()?;
        self.start = None;
        self.next = 0;
        Ok(())
    }
    fn read(&mut self) -> Result<SensorSample, RigError> {
        self.inner.read()
    }
    fn write(&mut self, command: &ValveCommand) -> Result<(), RigError> {
        self.inner.write(command)
    }
    fn dump_supply(&mut self) -> Result<(), RigError> {
        self.inner.dump_supply()
    }
    fn wait(&mut self) -> Result<Tick, RigError> {
        let tick = self.inner.wait()?;
        let start = *self.start.get_or_insert_with(clock::now);
        let deadline = start + self.next as f64 * self.period;
        clock::sleep_until(deadline);
        let late = (clock::now() - deadline).max(0.0);
        // Deadlines passed while late are skipped, not served in a burst.
        let missed = (late / self.period).floor() as u64;
        self.next += 1 + missed;
        self.lateness.push(late);
        Ok(Tick {
            time: tick.time,
            missed: tick.missed + missed,
        })
    }
    fn park(&mut self) -> Result<(), RigError> {
        self.inner.park()
    }
    fn deactivate(&mut self) -> Result<(), RigError> {
        self.inner.deactivate()
    }
    fn shutdown(&mut self) -> Result<(), RigError> {
        self.inner.shutdown()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dummy::DummyRig;

    #[test]
    fn periods_end_on_their_deadlines_and_the_jitter_is_measured() {
        let mut rig = Paced::new(DummyRig::example());
        assert!(rig.jitter().is_none());
        rig.configure().unwrap();
        rig.activate().unwrap();
        let start = clock::now();
        for _ in 0..20 {
            rig.wait().unwrap();
        }
        // Deadlines 0 to 19, 1 ms apart from the first wait: the last cannot
        // pass before 19 ms.
        assert!(clock::now() - start >= 19e-3);
        let j = rig.jitter().unwrap();
        assert_eq!(j.periods, 20);
        assert!(j.p50 <= j.p99 && j.p99 <= j.max && j.p50 >= 0.0);
    }

    #[test]
    fn a_late_wake_up_skips_the_deadlines_it_passed() {
        let mut rig = Paced::new(DummyRig::example());
        rig.configure().unwrap();
        rig.activate().unwrap();
        rig.wait().unwrap();
        std::thread::sleep(std::time::Duration::from_millis(5));
        let tick = rig.wait().unwrap();
        // 5 ms asleep against 1 ms periods: at least three deadlines passed.
        assert!(tick.missed >= 3, "{tick:?}");
        // The skipped deadlines are not served late in a burst: the next
        // period waits for its own deadline.
        let next = rig.wait().unwrap();
        assert!(next.missed < tick.missed, "{next:?} after {tick:?}");
    }

    #[test]
    fn the_pacer_keeps_its_rigs_lifecycle() {
        crate::lifecycle::check_conformance(|| Paced::new(DummyRig::example()));
    }
}
