//! The rig's sensors as the A/D card sees them: per leg a length and a rate
//! transducer ([`leg`]), on hydraulic legs the chamber and supply pressure
//! transducers ([`pressure`]), each on the channel the rig description gives.

mod leg;
mod pressure;

pub use leg::{DEFAULT_NOISE_VOLTS, LegSample, LegSensors, SensorFault, SensorSettings};
pub use pressure::{PressureSample, PressureSensors};
