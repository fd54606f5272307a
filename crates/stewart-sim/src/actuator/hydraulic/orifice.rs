//! Turbulent orifice flow, `Q = k √Δp`, made safe at zero and reversed
//! pressure drop.

/// Flow [m³/s] and its slope `dQ/dΔp` [m³/(s·Pa)] of an orifice of
/// coefficient `k` [m³/(s·√Pa)] at pressure drop `drop` [Pa], with a laminar
/// transition below `transition` [Pa]:
///
/// `Q = k Δp / (Δp² + Δp_t²)^¼`.
///
/// Far above `Δp_t` this is the square-root law with the sign of the drop;
/// near zero it is linear with the finite slope `k / √Δp_t`, where the pure
/// law's slope is infinite and would make the chamber equations unsolvable
/// at a closed valve.
pub fn flow(k: f64, drop: f64, transition: f64) -> (f64, f64) {
    let d2 = drop * drop + transition * transition;
    let root4 = d2.sqrt().sqrt();
    let q = k * drop / root4;
    let slope = k / root4 * (1.0 - 0.5 * drop * drop / d2);
    (q, slope)
}

/// The coefficient of two turbulent orifices in series [m³/(s·√Pa)]:
/// the drops add, `Δp = Q²/k₁² + Q²/k₂²`. An infinite coefficient is no
/// restriction.
pub fn in_series(k1: f64, k2: f64) -> f64 {
    if k1 <= 0.0 || k2 <= 0.0 {
        0.0
    } else if k2.is_infinite() {
        k1
    } else if k1.is_infinite() {
        k2
    } else {
        k1 * k2 / (k1 * k1 + k2 * k2).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_root_law_far_from_zero_odd_and_finite_at_zero() {
        let (k, t) = (3e-7, 1e4);
        let (q, _) = flow(k, 3.5e6, t);
        assert!((q / (k * 3.5e6f64.sqrt()) - 1.0).abs() < 1e-5);
        let (qn, _) = flow(k, -3.5e6, t);
        assert_eq!(qn, -q);
        let (q0, s0) = flow(k, 0.0, t);
        assert_eq!(q0, 0.0);
        assert!((s0 - k / t.sqrt()).abs() < 1e-20);
        // The slope is the derivative.
        for drop in [-2e5, -3e3, 0.0, 5e3, 1e6] {
            let h = 1e-3;
            let numeric = (flow(k, drop + h, t).0 - flow(k, drop - h, t).0) / (2.0 * h);
            let (_, slope) = flow(k, drop, t);
            assert!((numeric - slope).abs() <= 1e-6 * slope.abs(), "{drop}");
        }
    }

    #[test]
    fn series_orifices_add_their_drops() {
        let (k1, k2) = (2e-7, 5e-7);
        let k = in_series(k1, k2);
        let q = 1e-4;
        let drop = (q / k1).powi(2) + (q / k2).powi(2);
        assert!((k * drop.sqrt() / q - 1.0).abs() < 1e-12);
        assert_eq!(in_series(0.0, k2), 0.0);
    }
}
