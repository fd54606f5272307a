//! Hard bounds on every estimate, applied after each period's update: the
//! smooth projections keep the stiffness and inertia estimates above their
//! floors (M1–M4); these boxes keep every estimate finite and physical
//! whatever the errors feed the gradient laws (sensor faults, saturation,
//! a rated model far off). Each bound's reason is in
//! `docs/adaptive-backstepping.md`, "Bounds on the estimates".

use nalgebra::Vector6;
use stewart_model::dynamics::Theta;

use super::controller::Estimates;
use super::gains::AdaptiveGains;

/// How far a rigid-body parameter may move from its rated value, in units
/// of its scale `max(|θ_rated|, |θ_initial|, 1)`.
pub const RIGID_BODY_SPAN: f64 = 8.0;

/// The smallest mass estimate, as a fraction of the mass's scale.
pub const MASS_FLOOR: f64 = 0.1;

/// The largest stiffness, inertia and damping estimates, as multiples of
/// their initial values.
pub const ACTUATOR_SPAN: f64 = 4.0;

/// The boxes the estimates stay in.
#[derive(Debug, Clone, PartialEq)]
pub struct EstimateBounds {
    rigid_low: Theta,
    rigid_high: Theta,
    /// The projections' floors: the smooth projection holds them in
    /// continuous time, the clamp after an explicit Euler step that
    /// overshot its layer.
    stiffness_low: f64,
    inertia_low: f64,
    stiffness_high: Vector6<f64>,
    inertia_high: Vector6<f64>,
    damping_high: Vector6<f64>,
}

impl EstimateBounds {
    /// Around the `rated` rigid-body parameters with their `scale`, the
    /// actuator estimates between the gains' floors and [`ACTUATOR_SPAN`]
    /// times `initial`.
    pub fn new(rated: &Theta, scale: &Theta, initial: &Estimates, gains: &AdaptiveGains) -> Self {
        let mut rigid_low = Theta::from_fn(|i, _| rated[i] - RIGID_BODY_SPAN * scale[i]);
        let rigid_high = Theta::from_fn(|i, _| rated[i] + RIGID_BODY_SPAN * scale[i]);
        // θ[0] is the moving mass: never below a tenth of its scale.
        rigid_low[0] = rigid_low[0].max(MASS_FLOOR * scale[0]);
        Self {
            rigid_low,
            rigid_high,
            stiffness_low: gains.stiffness_lower_bound,
            inertia_low: gains.inertia_lower_bound,
            stiffness_high: initial.stiffness * ACTUATOR_SPAN,
            inertia_high: initial.actuator_inertia * ACTUATOR_SPAN,
            damping_high: initial.actuator_damping.map(f64::abs) * ACTUATOR_SPAN,
        }
    }

    /// `estimates` clamped into the boxes; true where one was clamped.
    pub fn clamp(&self, e: &mut Estimates) -> bool {
        let before = e.clone();
        for i in 0..e.rigid_body.len() {
            e.rigid_body[i] = e.rigid_body[i].clamp(self.rigid_low[i], self.rigid_high[i]);
        }
        for i in 0..6 {
            let (k_lo, j_lo) = (self.stiffness_low, self.inertia_low);
            e.stiffness[i] = e.stiffness[i].clamp(k_lo, self.stiffness_high[i].max(k_lo));
            e.stiffness_control[i] =
                e.stiffness_control[i].clamp(k_lo, self.stiffness_high[i].max(k_lo));
            e.actuator_inertia[i] =
                e.actuator_inertia[i].clamp(j_lo, self.inertia_high[i].max(j_lo));
            e.actuator_damping[i] = e.actuator_damping[i].clamp(0.0, self.damping_high[i]);
        }
        *e != before
    }
}
