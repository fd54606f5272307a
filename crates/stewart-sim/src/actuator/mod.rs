//! Actuator models: what turns the actuator input into the axial leg force.

mod paper;

pub use paper::{PaperActuator, PaperActuatorParameters};
