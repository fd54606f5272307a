//! The hydraulic leg read as the paper's flexible joint, eq. (1):
//! `M q̈ + C q̇ + G = K z1` and `Jm q̈m + Bm q̇m + K z1 = τ`.
//!
//! With `qm` the displaced-oil position, the leg force is `F = K_h (qm − q)`:
//! differentiating `F = p_A A_A − p_B A_B` with `ṗ = β/V (Q − V̇)` gives
//! `Ḟ = K_h (q̇m − q̇)`, `K_h = β (A_A²/V_A + A_B²/V_B)`, with the
//! oil-position rate `q̇m = β (A_A Q_A/V_A − A_B Q_B/V_B) / K_h`, `Q_A`, `Q_B`
//! the chambers' net inflows. Linearising the valve's flows about the
//! operating point, `q̇m = a x − b F` (`a` the flow gain, `b` the
//! flow-pressure coefficient, both in leg-length units), which is (1b) with
//!
//! - `K = K_h`: varies with stroke through `V_A`, `V_B` and with pressure
//!   through `β` (it collapses where a chamber cavitates);
//! - `Bm = 1/b`: the valve's flow-pressure coefficient and the leakage; tiny
//!   `b` at a closed critical-centre spool makes `Bm` huge at null and it
//!   falls as the spool opens and as the drop across the land falls;
//! - `τ = (a/b) x`: the blocked force the spool opening asks for, so the
//!   input per ampere is `a / (b I_rated)`;
//! - `Jm ≈ Bm · 2ζ/ω`: the spool's lag read as a first-order lag `T = 2ζ/ω`
//!   multiplies (1b)'s left side by `1 + T s`; keeping its `T Bm q̈m` term
//!   gives `Jm`, dropping `T K ż1` is the approximation.

use super::circuit::HydraulicActuators;

/// The paper-model parameters equivalent to one hydraulic leg at its
/// present operating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperEquivalent {
    /// `K` [N/m]: the hydraulic stiffness.
    pub stiffness: f64,
    /// `Bm` [N·s/m].
    pub damping: f64,
    /// `Jm` [kg].
    pub inertia: f64,
    /// `τ` per ampere of valve current [N/A].
    pub force_per_ampere: f64,
    /// Flow gain `a` [m/s per unit spool opening].
    pub flow_gain: f64,
    /// Flow-pressure coefficient `b` [m/(s·N)].
    pub flow_pressure: f64,
}

/// The equivalent of leg `i` (0-based) at `length` [m], rate zero.
pub fn paper_equivalent(actuators: &HydraulicActuators, i: usize, length: f64) -> PaperEquivalent {
    let p = actuators.parameters();
    let truth_legs = crate::mechanics::LegMotion {
        length: nalgebra::Vector6::repeat(length),
        rate: nalgebra::Vector6::zeros(),
    };
    let truth = actuators.truth(&truth_legs);
    let (pa, pb, x) = (truth.pressure_a[i], truth.pressure_b[i], truth.spool[i]);
    let (va, vb) = actuators.volumes(i, length);
    let cyl = &p.cylinder;
    let (ba, bb) = (p.oil.bulk_modulus_at(pa), p.oil.bulk_modulus_at(pb));
    let k = cyl.stiffness(ba, bb, va, vb);
    let oil_rate = |pa: f64, pb: f64, x: f64| {
        let (qa, qb) = actuators.chamber_inflows(i, length, pa, pb, x);
        (ba * cyl.area_a() * qa / va - bb * cyl.area_b() * qb / vb) / k
    };
    let here = oil_rate(pa, pb, x);
    let dx = 1e-4;
    let flow_gain = (oil_rate(pa, pb, x + dx) - here) / dx;
    // A force increment dF compresses the chambers as the leg would:
    // dp_A = β A_A/V_A · dF/K, dp_B = −β A_B/V_B · dF/K.
    let df = 10.0;
    let (dpa, dpb) = (
        ba * cyl.area_a() / va * df / k,
        -bb * cyl.area_b() / vb * df / k,
    );
    let flow_pressure = -(oil_rate(pa + dpa, pb + dpb, x) - here) / df;
    let damping = 1.0 / flow_pressure;
    let lag = 2.0 * p.valve.damping_ratio / p.valve.natural_frequency;
    PaperEquivalent {
        stiffness: k,
        damping,
        inertia: damping * lag,
        force_per_ampere: flow_gain / flow_pressure / p.valve.rated_current,
        flow_gain,
        flow_pressure,
    }
}
