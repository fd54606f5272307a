//! Two observers of the step loop as one: the runner's own metrics, a
//! recording, the caller's progress display.

use stewart_rig::prelude::*;

/// Sends each call to two observers, either of which may be absent.
pub(crate) struct Chain<'a, 'b> {
    pub first: Option<&'a mut dyn Observer>,
    pub second: Option<&'b mut dyn Observer>,
}

impl Observer for Chain<'_, '_> {
    fn on_period(
        &mut self,
        sample: &SensorSample,
        reference: &Reference,
        command: &ValveCommand,
        controller: &dyn Controller,
    ) {
        if let Some(o) = self.first.as_deref_mut() {
            o.on_period(sample, reference, command, controller);
        }
        if let Some(o) = self.second.as_deref_mut() {
            o.on_period(sample, reference, command, controller);
        }
    }

    fn on_parking(&mut self, sample: &SensorSample, command: &ValveCommand) {
        if let Some(o) = self.first.as_deref_mut() {
            o.on_parking(sample, command);
        }
        if let Some(o) = self.second.as_deref_mut() {
            o.on_parking(sample, command);
        }
    }

    fn on_event(&mut self, event: &SafetyEvent) {
        if let Some(o) = self.first.as_deref_mut() {
            o.on_event(event);
        }
        if let Some(o) = self.second.as_deref_mut() {
            o.on_event(event);
        }
    }
}
