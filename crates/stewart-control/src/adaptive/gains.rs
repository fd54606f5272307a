//! Gains and adaptation rates of the adaptive backstepping controller, with
//! the reasoning for each default (docs/adaptive-backstepping.md, "Gains").

/// Gains of [`AdaptiveBackstepping`](super::AdaptiveBackstepping). Scalar
/// gains stand for `gain · I`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveGains {
    /// `Λ` of `s = ė + Λe` [1/s]. Default 30.
    pub lambda: f64,
    /// `κ` of `K_s = κ M̄` [1/s], `M̄` the leg-space inertia at the neutral
    /// pose with the rated payload. Default 150: Q > 0 needs `K_s` above
    /// `Λ M(q)` along the trajectory (`M` spans 112…5100 kg, so no scalar
    /// `K_s` does), and the neglected `K̂⁻¹K_s ṡ` loop of the second stage,
    /// of gain `κ` on every mode, stays far under `K_z1`.
    pub damping_rate: f64,
    /// `K_sp`, the `‖e‖²`-scheduled damping of eq. (3) [N·s/m³]. Default 1e8.
    pub k_sp: f64,
    /// `K_p` [N/m]. Default 1e6.
    pub k_p: f64,
    /// `K_z1` of the second stage [1/s]. Default 600: above `K_s/m` of every
    /// mode, and `K_z1·h = 0.6` at the 1 ms period.
    pub k_z1: f64,
    /// `K_z2` of the control law [N·s/m]. Default 2e4.
    pub k_z2: f64,
    /// Weight `c` of `½ c ‖z̃1‖²` in `V2` [N/m]: makes the stages' units
    /// agree. Default 4e7, the nominal leg stiffness.
    pub stage_weight: f64,
    /// `γ_r` of `Γ_r = γ_r·diag(θ_rated²)`, rigid-body parameter adaptation
    /// (6a): `θ̂̇_i = −γ_r θ_rated,i² (Y_dᵀ s)_i`, so one figure tunes
    /// parameters of different units [1/(N·m) per unit² of θ_i]. Default 0.3:
    /// on Table 2 faster was better up to 1, the highest tried; slower only
    /// spreads the payload's transient (docs/adaptive-backstepping.md).
    pub gamma_r: f64,
    /// `Γ_k`, stiffness adaptation (6b), `k̂̇ = Proj(Γ_k z1 s)` [N/m³].
    /// Default 1e12: at 1e13 the estimates follow the sensor noise in `s`
    /// and the worst leg's last 10 s on Table 2 are 29% worse.
    pub gamma_k: f64,
    /// Adaptation of the third stage's stiffness estimate,
    /// `K̂₂̇ = Proj(−γ z1 z̃2)` [N/m³]. Default 1e13.
    pub gamma_k2: f64,
    /// Adaptation of `Ĵm`, `Ĵṁ = Proj(−γ (q̈ + ż2d) z̃2)` [kg·s²/m²]. Default 1e-2.
    pub gamma_j: f64,
    /// Adaptation of `B̂m`, `B̂ṁ = −γ q̇m z̃2` [kg/m²]. Default 1.
    pub gamma_b: f64,
    /// Lower bound of every stiffness estimate [N/m]. Default 1.5e7.
    pub stiffness_lower_bound: f64,
    /// Lower bound of every `Ĵm` [kg]. Default 2.
    pub inertia_lower_bound: f64,
    /// Exponent `μ` of the projection's convex function. Default 2.
    pub projection_exponent: f64,
    /// Crossover of the leg-length filter [rad/s]
    /// ([`LengthFilter`](crate::length_filter::LengthFilter)). Default 30:
    /// at Λ, so `s` takes its high-frequency part from the rate channel.
    pub length_filter_crossover: f64,
}

impl Default for AdaptiveGains {
    fn default() -> Self {
        Self {
            lambda: 30.0,
            damping_rate: 150.0,
            k_sp: 1e8,
            k_p: 1e6,
            k_z1: 600.0,
            k_z2: 2e4,
            stage_weight: 4e7,
            gamma_r: 0.3,
            gamma_k: 1e12,
            gamma_k2: 1e13,
            gamma_j: 1e-2,
            gamma_b: 1.0,
            stiffness_lower_bound: 1.5e7,
            inertia_lower_bound: 2.0,
            projection_exponent: 2.0,
            length_filter_crossover: 30.0,
        }
    }
}

impl AdaptiveGains {
    /// The same gains with every adaptation rate (γ_r, Γ_k, Γ_k2, γ_j,
    /// γ_b) at zero: the law on its initial estimates, for the ablation that
    /// shows what adaptation buys.
    pub fn without_adaptation(self) -> Self {
        Self {
            gamma_r: 0.0,
            gamma_k: 0.0,
            gamma_k2: 0.0,
            gamma_j: 0.0,
            gamma_b: 0.0,
            ..self
        }
    }
}
