//! The plain data that crosses the hardware boundary.

use nalgebra::Vector6;

/// One timestamped reading of the leg sensors, in SI after the A/D.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorSample {
    /// Time of the reading [s], on the rig's clock (simulated or wall).
    pub time: f64,
    /// Leg lengths, joint centre to joint centre [m].
    pub leg_length: Vector6<f64>,
    /// Leg extension rates [m/s].
    pub leg_rate: Vector6<f64>,
    /// True where the channel's sample was lost and the previous one repeated.
    pub dropped: [bool; 6],
    /// Leg deflections `z1 = qm − q` [m] (the paper's eq. 1) where the rig
    /// measures them: a deflection transducer across the compliance on the
    /// paper-model rig; `None` on rigs without.
    pub deflection: Option<Vector6<f64>>,
    /// Deflection rates `ż1` [m/s], with `deflection`.
    pub deflection_rate: Option<Vector6<f64>>,
    /// Chamber pressures, absolute [Pa], `[cap side A, rod side B]`, where
    /// the rig has pressure transducers.
    pub chamber_pressure: Option<[Vector6<f64>; 2]>,
    /// Supply pressure, absolute [Pa], with `chamber_pressure`.
    pub supply_pressure: Option<f64>,
}

/// The optional fields of a [`SensorSample`]: which a rig fills
/// ([`RigInfo::provides`](crate::rig::RigInfo)) and which a controller
/// needs ([`Controller::needs`](crate::controller::Controller::needs)).
/// Leg lengths and rates are always there.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SampleFields {
    /// `deflection` and `deflection_rate`.
    pub deflection: bool,
    /// `chamber_pressure` and `supply_pressure`.
    pub pressure: bool,
}

impl SampleFields {
    /// The first field `needs` asks for that `self` does not provide, by
    /// its name in [`SensorSample`].
    pub fn first_missing(&self, needs: &SampleFields) -> Option<&'static str> {
        if needs.deflection && !self.deflection {
            Some("deflection")
        } else if needs.pressure && !self.pressure {
            Some("chamber_pressure")
        } else {
            None
        }
    }
}

/// The six valve commands, in the units the D/A drives: volts, ±10 V full
/// scale. Zero is the safe output (valves centred).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValveCommand {
    /// Command per leg [V].
    pub volts: Vector6<f64>,
}

impl ValveCommand {
    /// All six channels at zero volts.
    pub fn zero() -> Self {
        Self {
            volts: Vector6::zeros(),
        }
    }
}
