//! Tuning of the safety supervisor.

/// Limits and parking settings of the [`Supervisor`](super::Supervisor). Each
/// default is chosen for the reference rig and documented with its unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SafetyConfig {
    /// Largest slew of a valve command [V/s]. Default 2000 (full scale in 10 ms).
    pub slew_volts_per_second: f64,
    /// Soft margin inside each end of the stroke [m]. Default 0.010.
    pub soft_margin: f64,
    /// Deceleration assumed for the braking distance [m/s²]. Default 5.
    pub braking_deceleration: f64,
    /// Largest leg speed [m/s]. Default 0.30.
    pub max_leg_speed: f64,
    /// Largest jump between two samples beyond what `max_leg_speed` allows [m].
    /// Default 0.005.
    pub jump_tolerance: f64,
    /// A length reading unchanged for this many samples while its rate reads
    /// above `stuck_rate` is stuck. Default 100.
    pub stuck_samples: usize,
    /// Rate above which an unchanged length is implausible [m/s]. Default 0.005.
    pub stuck_rate: f64,
    /// How far outside the stroke a reading may lie [m]. Default 0.002.
    pub range_tolerance: f64,
    /// Consecutive dropped samples tolerated on one channel. Default 10.
    pub max_dropped: usize,
    /// Largest distance between a leg's commanded and measured length while
    /// the controller drives [m], checked on each leg once it has come
    /// within it. Default 0.050: under half a leg's margin to its stroke
    /// ends at neutral (113 mm); at 20 mm computed torque and the example
    /// sliding-mode law already trip on the short hydraulic circle.
    pub following_error: f64,
    /// Largest distance between a leg and the parking move [m]; past it
    /// the leg is taken as not driven. Default 0.060: the parking move
    /// starts where the legs are, braking a leg from the largest leg speed
    /// at the braking deceleration takes 9 mm, and a leg still carries its
    /// run's following error.
    pub park_following_error: f64,
    /// Samples of the window over which the length reading's change must
    /// match the rate reading's integral. Default 20.
    pub consistency_samples: usize,
    /// Largest mismatch between the two over the window [m]. Default 0.001:
    /// sixteen counts of a 12-bit length channel, well above the noise.
    pub consistency_tolerance: f64,
    /// Parking target above each leg's shortest length [m]. Default 0.005.
    pub park_margin: f64,
    /// Parking speed [m/s]. Default 0.02.
    pub park_speed: f64,
    /// Parking position gain [V/m]. Default 2000 (2 MN/m through the
    /// reference rig's 1000 N/V amplifier: a 1 kN hold mismatch leaves 0.5 mm).
    pub park_position_gain: f64,
    /// Parking velocity gain [V/(m/s)]. Default 100.
    pub park_velocity_gain: f64,
    /// How long a stop holds the last good command before deactivating [s].
    /// Default 0.5.
    pub hold_time: f64,
    /// Longest parking move before giving up and deactivating [s]. Default 30.
    pub park_timeout: f64,
}

impl Default for SafetyConfig {
    fn default() -> Self {
        Self {
            slew_volts_per_second: 2000.0,
            soft_margin: 0.010,
            braking_deceleration: 5.0,
            max_leg_speed: 0.30,
            jump_tolerance: 0.005,
            stuck_samples: 100,
            stuck_rate: 0.005,
            range_tolerance: 0.002,
            max_dropped: 10,
            following_error: 0.050,
            park_following_error: 0.060,
            consistency_samples: 20,
            consistency_tolerance: 0.001,
            park_margin: 0.005,
            park_speed: 0.02,
            park_position_gain: 2000.0,
            park_velocity_gain: 100.0,
            hold_time: 0.5,
            park_timeout: 30.0,
        }
    }
}
