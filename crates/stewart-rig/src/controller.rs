//! The controller interface: a sample and a reference in, a command out.

use nalgebra::Vector6;

use crate::sample::{SampleFields, SensorSample, ValveCommand};

/// The reference at one instant, in leg space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// Time [s].
    pub time: f64,
    /// Desired leg length and its first four time derivatives:
    /// `[q_d, q̇_d, q̈_d, q⃛_d, q⁗_d]` in [m], [m/s], [m/s²], [m/s³], [m/s⁴].
    /// Backstepping needs all four.
    pub leg: [Vector6<f64>; 5],
}

/// Named internal signals of a controller, for recording: estimates, errors,
/// the Lyapunov function. Each has a unit in its name where it has one.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Signals {
    /// `(name, value)` pairs, stable from one period to the next.
    pub values: Vec<(String, f64)>,
}

impl Signals {
    /// Adds one signal.
    pub fn push(&mut self, name: impl Into<String>, value: f64) {
        self.values.push((name.into(), value));
    }
}

/// A tracking controller. It sees the sensor sample and the reference, and
/// returns valve commands; it never touches the rig.
pub trait Controller {
    /// The command for this period.
    fn update(&mut self, sample: &SensorSample, reference: &Reference) -> ValveCommand;

    /// Back to the initial state (estimates, integrators).
    fn reset(&mut self);

    /// The command the valves actually got this period, after the
    /// supervisor's saturation and slew limits [V]: a controller with
    /// integrators or adaptation learns from it what it could not apply
    /// (anti-windup). Called after every controlled write; ignored by
    /// default.
    fn applied(&mut self, _command: &ValveCommand) {}

    /// The optional sample fields the controller cannot work without; the
    /// step loop refuses a rig that lacks one before it touches the
    /// outputs. None by default.
    fn needs(&self) -> SampleFields {
        SampleFields::default()
    }

    /// Internal signals after the last update; none by default.
    fn signals(&self) -> Signals {
        Signals::default()
    }
}

/// A borrowed controller is a controller: the loop stays generic while
/// callers hold `&mut dyn Controller`. Every method forwards, `needs`
/// included, so no wrapper loses a declaration.
impl<C: Controller + ?Sized> Controller for &mut C {
    fn update(&mut self, sample: &SensorSample, reference: &Reference) -> ValveCommand {
        (**self).update(sample, reference)
    }
    fn reset(&mut self) {
        (**self).reset()
    }
    fn applied(&mut self, command: &ValveCommand) {
        (**self).applied(command)
    }
    fn needs(&self) -> SampleFields {
        (**self).needs()
    }
    fn signals(&self) -> Signals {
        (**self).signals()
    }
}
