//! Safety events: time, leg and reason.

use std::fmt;

/// Why the supervisor stepped in.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum FaultReason {
    /// The controller returned a NaN or infinite command.
    CommandNotFinite,
    /// The controller panicked.
    ControllerPanicked(String),
    /// The controller took longer than its deadline [s].
    DeadlineMissed {
        /// Time taken [s].
        took: f64,
        /// Deadline [s].
        deadline: f64,
    },
    /// The leg would not stop before the soft limit at the braking deceleration.
    StrokeSoftLimit {
        /// Predicted stopping length [m].
        stopping_length: f64,
    },
    /// The leg moves faster than allowed [m/s].
    LegSpeed {
        /// Measured speed [m/s].
        speed: f64,
    },
    /// The length reading lies outside the stroke [m].
    SensorOutOfRange {
        /// The reading [m].
        length: f64,
    },
    /// The length reading jumped between two samples [m].
    SensorJump {
        /// The jump [m].
        jump: f64,
    },
    /// The length reading stopped changing while its rate says it moves.
    SensorStuck {
        /// Samples unchanged.
        samples: usize,
    },
    /// Too many consecutive samples lost.
    SensorDropout {
        /// Samples lost in a row.
        samples: usize,
    },
    /// Over the consistency window the length reading moved by `moved`
    /// while the rate reading integrates to `integrated` [m]: one of the
    /// two channels is lying (a frozen transducer repeats both).
    SensorRateMismatch {
        /// Change of the length reading [m].
        moved: f64,
        /// Integral of the rate reading [m].
        integrated: f64,
    },
    /// The leg is farther from where it was commanded than the following
    /// limit allows [m, commanded − measured].
    FollowingError {
        /// The error [m].
        error: f64,
    },
    /// During parking the leg does not follow the parking move [m]: its
    /// valve no longer drives it (stuck spool, broken coil).
    LegNotDriven {
        /// Parking reference − measured length [m].
        error: f64,
    },
    /// The supervisor dumped the supply and centred every valve: the
    /// platform settles onto the end cushions.
    SupplyDumped,
    /// A stop was requested (Ctrl-C, SIGTERM).
    Interrupted,
    /// The rig reported an error it can park after.
    Rig(String),
    /// The rig reported that it is not usable: outputs zeroed, no parking
    /// move.
    RigStopped(String),
    /// The loop fell behind the rig's clock for too many periods in a row.
    LateTooLong {
        /// Periods late in a row (missed ticks and reads to retry).
        periods: u64,
    },
}

impl FaultReason {
    /// True when the leg's own sensor is the problem, so parking on it would
    /// not be safe: the supervisor stops instead.
    pub fn is_sensor_fault(&self) -> bool {
        matches!(
            self,
            FaultReason::SensorOutOfRange { .. }
                | FaultReason::SensorJump { .. }
                | FaultReason::SensorStuck { .. }
                | FaultReason::SensorDropout { .. }
                | FaultReason::SensorRateMismatch { .. }
        )
    }
}

impl fmt::Display for FaultReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FaultReason::CommandNotFinite => write!(f, "controller command not finite"),
            FaultReason::ControllerPanicked(m) => write!(f, "controller panicked: {m}"),
            FaultReason::DeadlineMissed { took, deadline } => {
                write!(
                    f,
                    "controller took {:.3} ms, deadline {:.3} ms",
                    took * 1e3,
                    deadline * 1e3
                )
            }
            FaultReason::StrokeSoftLimit { stopping_length } => {
                write!(
                    f,
                    "would stop at {:.1} mm, beyond the soft limit",
                    stopping_length * 1e3
                )
            }
            FaultReason::LegSpeed { speed } => {
                write!(f, "leg speed {:.3} m/s over the limit", speed)
            }
            FaultReason::SensorOutOfRange { length } => {
                write!(f, "length reading {:.1} mm out of range", length * 1e3)
            }
            FaultReason::SensorJump { jump } => {
                write!(f, "length reading jumped {:.2} mm", jump * 1e3)
            }
            FaultReason::SensorStuck { samples } => {
                write!(f, "length reading stuck for {samples} samples")
            }
            FaultReason::SensorDropout { samples } => write!(f, "{samples} samples lost in a row"),
            FaultReason::SensorRateMismatch { moved, integrated } => write!(
                f,
                "length reading moved {:.2} mm while the rate reading integrates to {:.2} mm",
                moved * 1e3,
                integrated * 1e3
            ),
            FaultReason::FollowingError { error } => {
                write!(f, "following error {:.2} mm over the limit", error * 1e3)
            }
            FaultReason::LegNotDriven { error } => write!(
                f,
                "does not follow the parking move ({:.1} mm off): its valve does not drive it",
                error * 1e3
            ),
            FaultReason::SupplyDumped => write!(
                f,
                "supply dumped, every valve centred: settling onto the cushions"
            ),
            FaultReason::Interrupted => write!(f, "stop requested"),
            FaultReason::Rig(m) => write!(f, "rig error: {m}"),
            FaultReason::RigStopped(m) => write!(f, "rig not usable: {m}"),
            FaultReason::LateTooLong { periods } => {
                write!(f, "{periods} periods late in a row")
            }
        }
    }
}

/// One safety event.
#[derive(Debug, Clone, PartialEq)]
pub struct SafetyEvent {
    /// Rig time [s].
    pub time: f64,
    /// Leg number 1…6, where one leg is concerned.
    pub leg: Option<usize>,
    /// What happened.
    pub reason: FaultReason,
}

impl fmt::Display for SafetyEvent {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.leg {
            Some(leg) => write!(f, "t = {:.3} s, leg {leg}: {}", self.time, self.reason),
            None => write!(f, "t = {:.3} s: {}", self.time, self.reason),
        }
    }
}
