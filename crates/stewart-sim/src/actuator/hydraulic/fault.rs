//! Faults of the hydraulics, injected at a time by scenarios.

/// A hydraulic fault (legs 0-based here).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HydraulicFault {
    /// The valve's spool sticks where it is (silt, a broken feedback wire)
    /// and no longer follows its current.
    StuckValve {
        /// Leg index 0…5.
        leg: usize,
    },
    /// A worn piston seal: extra laminar leakage across the piston at 40 °C
    /// [m³/(s·Pa)], scaling with viscosity like the rest.
    LeakingLeg {
        /// Leg index 0…5.
        leg: usize,
        /// Extra leakage conductance [m³/(s·Pa)].
        conductance: f64,
    },
    /// The supply's compensator setting falls to `pressure` (absolute [Pa]):
    /// a failing pump or a mis-set compensator.
    SupplyDrop {
        /// New setting, absolute [Pa].
        pressure: f64,
    },
}
