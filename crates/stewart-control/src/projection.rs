//! The smooth projection of Section III of the seed paper.
//!
//! The estimate `θ̂ ∈ Rʰ` must keep `dᵀθ̂ ≥ θ̲` (for a stiffness, `d = 1`: the
//! estimate stays above its lower bound, so `K̂` is invertible). With
//!
//! ```text
//! ℓ(θ̂) = (θ̲^μ − (dᵀθ̂)^μ) / (θ̲^μ − (θ̲ − δ)^μ),   μ ≥ 2,   0 < δ < θ̲
//! ```
//!
//! `ℓ ≤ 0` on `Π = {dᵀθ̂ ≥ θ̲}`, `ℓ = 1` at `dᵀθ̂ = θ̲ − δ`, and
//!
//! ```text
//! Proj(θ̂, ψ) = ψ                                  if ℓ ≤ 0 or p_ℓᵀψ ≤ 0
//!            = (I − ℓ(θ̂) p_ℓ p_ℓᵀ / ‖p_ℓ‖²) ψ      otherwise,   p_ℓ = ∂ℓ/∂θ̂
//! ```
//!
//! The paper's case list writes the first two cases as `ℓ ≤ 0` and `ℓ ≥ 0,
//! p_ℓᵀψ ≤ 0`; together they are the `or` above (docs/adaptive-backstepping.md,
//! deviation P1). Properties M1–M4 hold and are tested in this module.

use nalgebra::DVector;

/// The convex bound `dᵀθ̂ ≥ θ̲` with its boundary layer `δ` and exponent `μ`.
#[derive(Debug, Clone, PartialEq)]
pub struct SmoothProjection {
    /// The direction `d` of the bounded combination.
    pub direction: DVector<f64>,
    /// The lower bound `θ̲` (> 0), in the unit of `dᵀθ̂`.
    pub lower_bound: f64,
    /// Thickness `δ` of the boundary layer, `0 < δ < θ̲`.
    pub thickness: f64,
    /// Exponent `μ ≥ 2`.
    pub exponent: f64,
}

/// Why a projection cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ProjectionError {
    /// The figures break `θ̲ > δ > 0`, `μ ≥ 2` or a non-zero `d`.
    #[error(
        "smooth projection needs lower bound > thickness > 0, exponent >= 2 and d != 0; got lower bound {lower_bound}, thickness {thickness}, exponent {exponent}"
    )]
    BadFigures {
        /// θ̲.
        lower_bound: f64,
        /// δ.
        thickness: f64,
        /// μ.
        exponent: f64,
    },
}

impl SmoothProjection {
    /// The projection for `dᵀθ̂ ≥ lower_bound` with layer `thickness` and
    /// exponent `exponent`.
    ///
    /// # Errors
    /// [`ProjectionError::BadFigures`] unless `lower_bound > thickness > 0`,
    /// `exponent ≥ 2` and `d ≠ 0`.
    pub fn new(
        direction: DVector<f64>,
        lower_bound: f64,
        thickness: f64,
        exponent: f64,
    ) -> Result<Self, ProjectionError> {
        let ok = lower_bound.is_finite()
            && thickness > 0.0
            && lower_bound > thickness
            && exponent >= 2.0
            && exponent.is_finite()
            && direction.norm() > 0.0;
        if !ok {
            return Err(ProjectionError::BadFigures {
                lower_bound,
                thickness,
                exponent,
            });
        }
        Ok(Self {
            direction,
            lower_bound,
            thickness,
            exponent,
        })
    }

    /// The scalar case `θ̂ ≥ lower_bound` (`d = 1`), as for a stiffness.
    ///
    /// # Errors
    /// As [`SmoothProjection::new`].
    pub fn scalar(
        lower_bound: f64,
        thickness: f64,
        exponent: f64,
    ) -> Result<Self, ProjectionError> {
        Self::new(
            DVector::from_element(1, 1.0),
            lower_bound,
            thickness,
            exponent,
        )
    }

    fn denominator(&self) -> f64 {
        self.lower_bound.powf(self.exponent)
            - (self.lower_bound - self.thickness).powf(self.exponent)
    }

    /// `ℓ(θ̂)`: ≤ 0 inside `Π`, 1 on the outer edge of the layer.
    pub fn ell(&self, estimate: &DVector<f64>) -> f64 {
        let x = self.direction.dot(estimate).max(0.0);
        (self.lower_bound.powf(self.exponent) - x.powf(self.exponent)) / self.denominator()
    }

    /// `p_ℓ = ∂ℓ/∂θ̂ = −μ (dᵀθ̂)^(μ−1) d / (θ̲^μ − (θ̲−δ)^μ)`.
    pub fn gradient(&self, estimate: &DVector<f64>) -> DVector<f64> {
        let x = self.direction.dot(estimate).max(0.0);
        &self.direction * (-self.exponent * x.powf(self.exponent - 1.0) / self.denominator())
    }

    /// `ℓ` and `∂ℓ/∂θ̂` for a one-dimensional estimate, without allocating.
    ///
    /// # Panics
    /// When the projection is not one-dimensional.
    pub fn ell_and_gradient_scalar(&self, estimate: f64) -> (f64, f64) {
        assert_eq!(self.direction.len(), 1, "scalar projection");
        let d = self.direction[0];
        let x = (d * estimate).max(0.0);
        let den = self.denominator();
        (
            (self.lower_bound.powf(self.exponent) - x.powf(self.exponent)) / den,
            -self.exponent * x.powf(self.exponent - 1.0) * d / den,
        )
    }

    /// `Proj(θ̂, ψ)` for a one-dimensional estimate, without allocating; the
    /// same as [`SmoothProjection::project`].
    ///
    /// # Panics
    /// When the projection is not one-dimensional.
    pub fn project_scalar(&self, estimate: f64, update: f64) -> f64 {
        let (ell, p) = self.ell_and_gradient_scalar(estimate);
        if ell <= 0.0 || p * update <= 0.0 {
            update
        } else {
            update * (1.0 - ell.min(1.0))
        }
    }

    /// `Proj(θ̂, ψ)`.
    pub fn project(&self, estimate: &DVector<f64>, update: &DVector<f64>) -> DVector<f64> {
        let ell = self.ell(estimate);
        let p = self.gradient(estimate);
        if ell <= 0.0 || p.dot(update) <= 0.0 {
            return update.clone();
        }
        let weight = ell.min(1.0) * p.dot(update) / p.norm_squared();
        update - p * weight
    }
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    use super::*;

    fn random_projection(rng: &mut ChaCha8Rng, h: usize) -> SmoothProjection {
        let d = DVector::from_fn(h, |_, _| rng.random_range(0.2..2.0));
        let lower = rng.random_range(1.0..10.0);
        SmoothProjection::new(
            d,
            lower,
            lower * rng.random_range(0.05..0.5),
            rng.random_range(2.0..6.0),
        )
        .unwrap()
    }

    /// A point with `dᵀθ̂` at `level`, the rest random.
    fn point_at(rng: &mut ChaCha8Rng, p: &SmoothProjection, level: f64) -> DVector<f64> {
        let h = p.direction.len();
        let mut x = DVector::from_fn(h, |_, _| rng.random_range(-3.0..3.0));
        let shift = (level - p.direction.dot(&x)) / p.direction.norm_squared();
        x += &p.direction * shift;
        x
    }

    #[test]
    fn m3_projection_never_lengthens_the_update() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        for _ in 0..10_000 {
            let p = random_projection(&mut rng, 3);
            let level = rng.random_range(p.lower_bound - p.thickness..p.lower_bound * 2.0);
            let x = point_at(&mut rng, &p, level);
            let psi = DVector::from_fn(3, |_, _| rng.random_range(-5.0..5.0));
            let out = p.project(&x, &psi);
            assert!(
                out.norm_squared() <= psi.norm_squared() * (1.0 + 1e-12),
                "{out} vs {psi}"
            );
        }
    }

    #[test]
    fn m4_projection_only_helps_the_lyapunov_function() {
        // −(θ − θ̂)ᵀ Proj ≤ −(θ − θ̂)ᵀ ψ for every θ in Π, θ̂ in Π_ℓ.
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        for _ in 0..10_000 {
            let p = random_projection(&mut rng, 3);
            let estimate_level = rng.random_range(p.lower_bound - p.thickness..p.lower_bound * 1.5);
            let estimate = point_at(&mut rng, &p, estimate_level);
            let truth_level = rng.random_range(p.lower_bound..p.lower_bound * 3.0);
            let truth = point_at(&mut rng, &p, truth_level);
            let psi = DVector::from_fn(3, |_, _| rng.random_range(-5.0..5.0));
            let err = &truth - &estimate;
            let lhs = -err.dot(&p.project(&estimate, &psi));
            let rhs = -err.dot(&psi);
            assert!(lhs <= rhs + 1e-9 * (1.0 + rhs.abs()), "{lhs} > {rhs}");
        }
    }

    #[test]
    fn m1_projection_is_lipschitz() {
        // Finite difference quotients stay bounded across the layer's edges.
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let p = SmoothProjection::scalar(2.0, 0.5, 2.0).unwrap();
        let mut worst: f64 = 0.0;
        for _ in 0..10_000 {
            let a = DVector::from_element(1, rng.random_range(1.4..2.6));
            let b = DVector::from_element(1, a[0] + rng.random_range(-1e-3..1e-3));
            let psi = DVector::from_element(1, rng.random_range(-1.0..1.0));
            let dq =
                (p.project(&a, &psi) - p.project(&b, &psi)).norm() / (a[0] - b[0]).abs().max(1e-15);
            worst = worst.max(dq);
        }
        // ∂Proj/∂θ̂ = −ℓ'ψ with |ℓ'| = μθ̂^(μ−1)/(θ̲^μ − (θ̲−δ)^μ) ≤ 2·2/1.75 ≈ 2.3 for |ψ| ≤ 1.
        assert!(worst <= 2.3 * 1.01, "Lipschitz quotient {worst}");
    }

    #[test]
    fn m2_estimate_never_leaves_the_set_in_a_long_run() {
        // θ̂̇ = Proj(θ̂, ψ(t)) with ψ pushing hard downwards most of the time.
        let p = SmoothProjection::scalar(1.0e7, 2.0e6, 2.0).unwrap();
        let mut estimate = DVector::from_element(1, 3.0e7);
        let dt = 1e-3;
        let mut lowest = f64::INFINITY;
        for k in 0..200_000 {
            let t = k as f64 * dt;
            let psi = DVector::from_element(1, -4.0e7 + 2.0e7 * (0.3 * t).sin());
            estimate += p.project(&estimate, &psi) * dt;
            lowest = lowest.min(estimate[0]);
            assert!(
                p.ell(&estimate) <= 1.0 + 1e-9,
                "left Π_ℓ at t = {t}: {}",
                estimate[0]
            );
        }
        assert!(lowest >= 1.0e7 - 2.0e6 - 1.0, "{lowest}");
        assert!(lowest < 1.0e7, "the run reached the layer: {lowest}");
    }

    #[test]
    fn scalar_path_equals_the_general_one() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let p = SmoothProjection::scalar(2.0, 0.5, 3.0).unwrap();
        for _ in 0..1000 {
            let (x, psi) = (rng.random_range(1.4..3.0), rng.random_range(-2.0..2.0));
            let general =
                p.project(&DVector::from_element(1, x), &DVector::from_element(1, psi))[0];
            assert!((p.project_scalar(x, psi) - general).abs() <= 1e-12 * (1.0 + general.abs()));
        }
    }

    #[test]
    fn bad_figures_are_rejected() {
        assert!(SmoothProjection::scalar(1.0, 1.0, 2.0).is_err());
        assert!(SmoothProjection::scalar(1.0, 0.5, 1.5).is_err());
    }
}
