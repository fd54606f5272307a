//! A dummy rig: the mock hardware for tests of controllers, loops and the
//! supervisor. It returns the samples it is given and records every write.

use crate::rig::{Lifecycle, Rig, RigError, RigInfo};
use crate::sample::{SensorSample, ValveCommand};

/// A rig whose sensors read whatever [`DummyRig::sample`] holds and whose
/// valves only record.
#[derive(Debug, Clone)]
pub struct DummyRig {
    /// What `read` returns; advance `time` yourself or let `wait` do it.
    pub sample: SensorSample,
    /// Every command written, oldest first.
    pub written: Vec<ValveCommand>,
    /// Number of `deactivate` calls (each writes zero).
    pub deactivations: usize,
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
            info,
            state: Lifecycle::Unconfigured,
        }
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
        self.state = Lifecycle::Inactive;
        Ok(())
    }
    fn activate(&mut self) -> Result<(), RigError> {
        self.state = Lifecycle::Active;
        Ok(())
    }
    fn read(&mut self) -> Result<SensorSample, RigError> {
        Ok(self.sample)
    }
    fn write(&mut self, command: &ValveCommand) -> Result<(), RigError> {
        self.written.push(*command);
        Ok(())
    }
    fn wait(&mut self) -> Result<(), RigError> {
        self.sample.time += self.info.period;
        Ok(())
    }
    fn park(&mut self) -> Result<(), RigError> {
        self.state = Lifecycle::Parking;
        Ok(())
    }
    fn deactivate(&mut self) -> Result<(), RigError> {
        self.written.push(ValveCommand::zero());
        self.deactivations += 1;
        self.state = Lifecycle::Inactive;
        Ok(())
    }
}
