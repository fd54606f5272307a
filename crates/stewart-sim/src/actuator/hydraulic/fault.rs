//! Faults of the hydraulics, injected at a time by scenarios.

/// A hydraulic fault (legs 0-based here).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HydraulicFault {
    /// The valve's spool sticks (silt, a broken feedback wire) and no
    /// longer follows its current: where it is, or jammed at `opening`.
    StuckValve {
        /// Leg index 0…5.
        leg: usize,
        /// Spool opening it sticks at, a fraction of full travel (−1…1,
        /// positive extends the leg); `None`: where it is.
        opening: Option<f64>,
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
