//! Figures of the seed paper's reference rig (Table 1), for comparison.

use crate::workspace::Axis;

/// Table 1's single-axis excursions `(axis, min, max)` in [m] and [rad].
/// Heave is counted from the settled pose (every leg at its shortest); the
/// others are offsets from the neutral pose.
pub const TABLE1_EXCURSIONS: [(Axis, f64, f64); 6] = [
    (Axis::Surge, -0.244758, 0.244758),
    (Axis::Sway, -0.211198, 0.211198),
    (Axis::Heave, 0.0, 0.221518),
    (Axis::Roll, -10.821 * DEG, 10.821 * DEG),
    (Axis::Pitch, -12.960 * DEG, 12.960 * DEG),
    (Axis::Yaw, -18.474 * DEG, 18.474 * DEG),
];

/// Payload of Table 1 [kg].
pub const PAYLOAD_MASS: f64 = 500.0;

/// Net weight of the motion platform of Table 1 [kg].
pub const MOTION_PLATFORM_MASS: f64 = 600.0;

/// Footprint of the motion platform, length (x) × width (y) [m].
pub const FOOTPRINT: [f64; 2] = [1.35, 1.20];

const DEG: f64 = std::f64::consts::PI / 180.0;

/// Relative deviation of a model extent from Table 1's: the difference over
/// the Table 1 figure's magnitude, or over the whole heave range for heave's
/// zero end.
pub fn relative_deviation(axis: Axis, model: f64, table: f64) -> f64 {
    let scale = if table == 0.0 {
        TABLE1_EXCURSIONS[axis.index()].2 - TABLE1_EXCURSIONS[axis.index()].1
    } else {
        table.abs()
    };
    (model - table) / scale
}
