//! A dummy rig: the mock hardware for tests of controllers, loops and the
//! supervisor. It returns the samples it is given, records every write, and
//! fails on the calls a test scripts.

use std::collections::VecDeque;

use nalgebra::Vector6;

use crate::lifecycle::{Call, transition};
use crate::rig::{Lifecycle, Rig, RigError, RigInfo, Severity, Tick};
use crate::sample::{SampleFields, SensorSample, ValveCommand};

/// A rig whose sensors read whatever [`DummyRig::sample`] holds and whose
/// valves only record. `wait` advances the sample's time by one period, or
/// by more where [`DummyRig::late`] says.
#[derive(Debug, Clone)]
pub struct DummyRig {
    /// What `read` returns; `wait` advances its `time`.
    pub sample: SensorSample,
    /// Every command written, oldest first (each `deactivate` writes zero).
    pub written: Vec<ValveCommand>,
    /// Number of `deactivate` calls.
    pub deactivations: usize,
    /// Scripted failures: the n-th call (0-based, per kind) fails with the
    /// error given, e.g. `(Call::Read, 3, Severity::Retry)`.
    pub failures: Vec<(Call, usize, Severity)>,
    /// Periods each `wait` misses before it returns, in order (then none).
    pub late: VecDeque<u64>,
    /// Whether the supply was dumped (only with `info.supply_dump`).
    pub dumped: bool,
    calls: [usize; 8],
    info: RigInfo,
    state: Lifecycle,
}

impl DummyRig {
    /// A dummy with `info`, reading `sample`.
    pub fn new(info: RigInfo, sample: SensorSample) -> Self {
        Self {
            sample,
            written: Vec::new(),
            deactivations: 0,
            failures: Vec::new(),
            late: VecDeque::new(),
            dumped: false,
            calls: [0; 8],
            info,
            state: Lifecycle::Unconfigured,
        }
    }

    /// [`DummyRig::example`] with a supply dump valve.
    pub fn with_supply_dump() -> Self {
        let mut dummy = Self::example();
        dummy.info.supply_dump = true;
        dummy
    }

    /// A 1 ms rig with a 0.5…0.75 m stroke and ±10 V outputs, its legs
    /// standing still at mid-stroke.
    pub fn example() -> Self {
        let info = RigInfo {
            period: 1e-3,
            length_min: [0.5; 6],
            length_max: [0.75; 6],
            max_volts: 10.0,
            provides: SampleFields::default(),
            supply_dump: false,
        };
        let sample = SensorSample {
            time: 0.0,
            leg_length: Vector6::repeat(0.625),
            leg_rate: Vector6::zeros(),
            dropped: [false; 6],
            deflection: None,
            deflection_rate: None,
            chamber_pressure: None,
            supply_pressure: None,
        };
        Self::new(info, sample)
    }

    /// How many times `call` was made (allowed or not).
    pub fn calls(&self, call: Call) -> usize {
        self.calls[Call::ALL.iter().position(|c| *c == call).expect("a call")]
    }

    /// Checks the lifecycle, counts the call and fails it where scripted.
    fn enter(&mut self, call: Call) -> Result<Lifecycle, RigError> {
        let i = Call::ALL.iter().position(|c| *c == call).expect("a call");
        let n = self.calls[i];
        self.calls[i] += 1;
        let next = transition(call, self.state)?;
        if let Some((_, _, severity)) = self.failures.iter().find(|(c, k, _)| *c == call && *k == n)
        {
            return Err(RigError::Hardware {
                message: format!("scripted failure of {} #{n}", call.name()),
                severity: *severity,
            });
        }
        Ok(next)
    }
}

impl Rig for DummyRig {
    fn info(&self) -> RigInfo {
        self.info
    }
    fn state(&self) -> Lifecycle {
        self.state
    }
    fn configure(&mut self) -> Result<(), RigError> {
        self.state = self.enter(Call::Configure)?;
        Ok(())
    }
    fn activate(&mut self) -> Result<(), RigError> {
        self.state = self.enter(Call::Activate)?;
        Ok(())
    }
    fn read(&mut self) -> Result<SensorSample, RigError> {
        self.enter(Call::Read)?;
        Ok(self.sample)
    }
    fn write(&mut self, command: &ValveCommand) -> Result<(), RigError> {
        self.enter(Call::Write)?;
        self.written.push(*command);
        Ok(())
    }
    fn wait(&mut self) -> Result<Tick, RigError> {
        self.enter(Call::Wait)?;
        let missed = self.late.pop_front().unwrap_or(0);
        self.sample.time += self.info.period * (missed + 1) as f64;
        Ok(Tick {
            time: self.sample.time,
            missed,
        })
    }
    fn park(&mut self) -> Result<(), RigError> {
        self.state = self.enter(Call::Park)?;
        Ok(())
    }
    fn deactivate(&mut self) -> Result<(), RigError> {
        let next = transition(Call::Deactivate, self.state)?;
        // Zero is written even when a failure is scripted: it is the one
        // write that must reach the valves.
        self.written.push(ValveCommand::zero());
        self.deactivations += 1;
        self.state = next;
        self.enter(Call::Deactivate).map(drop)
    }
    fn shutdown(&mut self) -> Result<(), RigError> {
        self.state = self.enter(Call::Shutdown)?;
        Ok(())
    }
    fn dump_supply(&mut self) -> Result<(), RigError> {
        if !self.info.supply_dump {
            return Err(RigError::Hardware {
                message: "this dummy has no supply dump valve".into(),
                severity: Severity::Stop,
            });
        }
        self.dumped = true;
        Ok(())
    }
}
