//! The rig's sensors as the A/D card sees them: per leg a length and a rate
//! transducer ([`leg`]), on hydraulic legs the chamber and supply pressure
//! transducers ([`pressure`]), all on 12-bit channels.

mod leg;
mod pressure;

pub use leg::{
    COUNTS, FULL_SCALE_VOLTS, LegSample, LegSensors, SensorFault, SensorSettings, counts_to_volts,
    volts_to_counts,
};
pub use pressure::{PRESSURE_FULL_SCALE, PressureSample, PressureSensors};
