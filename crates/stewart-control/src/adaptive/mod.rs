//! The adaptive backstepping controller of the seed paper (Section IV), in
//! the consistent version derived in `docs/adaptive-backstepping.md`.
//!
//! Stage 1 (eqs. 3, 6a, 6b): `z1d = K̂⁻¹ (Y_d θ̂_r − (K_s + ‖e‖² K_sp) s − K_p e)`,
//! `θ̂̇_r = −Γ_r Y_dᵀ s`, `k̂̇ = Proj(k̂, Γ_k z1 ∘ s)`, with `K_s = κ M̄`
//! weighted by the rated inertia and `q` from the leg-length filter.
//! Stage 2 (eq. 14 in the deviation D2): `z2d = ż1d − K_z1 z̃1 − K̂ s / c`.
//! Control (eq. 21 in deviation D3): `τ = Ĵm (q̈̂ + ż2d) − K_z2 z̃2 − c z̃1
//! + B̂m q̇m + K̂₂ z1`, with gradient laws for `Ĵm`, `B̂m`, `K̂₂`.
//! `ż1d`, `z̈1d` and `ż2d` are exact: analytic in the controller's own
//! variables, with `Ẏ_d`, `Ÿ_d`, `J̇`, `J̈` and the model's rates by dual
//! numbers; the unmeasured link acceleration is the estimated model's
//! `q̈̂ = M̂⁻¹ (K̂ z1 − Ĉ q̇ − Ĝ)` (deviation D2).
//!
//! Robustness beyond the paper: every estimate stays in a box
//! ([`bounds`]), and the update laws stop while the supervisor clips the
//! command (the controller learns the applied command through
//! [`Controller::applied`](stewart_rig::controller::Controller::applied)):
//! an error the valves could not act on is no evidence about the parameters.

pub mod bounds;
mod controller;
mod gains;
mod lift;

pub use controller::{AdaptiveBackstepping, Estimates};
pub use gains::AdaptiveGains;
