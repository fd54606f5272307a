//! The six legs' hydraulic circuit and its integration: spools, chambers
//! and the shared supply as one stiff system, stepped inside the plant's
//! period.
//!
//! # Method
//! The states are the spools (exact zero-order-hold map) and the oil held in
//! each of the 13 volumes (12 chambers, the supply), as mass over the
//! atmospheric density. Each substep (default 4 per 1 ms step, h = 0.25 ms)
//! is linearly implicit (Rosenbrock–Euler): with the flows `Q(p)` and
//! capacitances `C = ∂oil/∂p` taken at the present pressures `p`, and `p̃`
//! the pressures the oil would have in the substep's end volumes without
//! flow, `(C/h − ∂Q/∂p) δp = Q(p) + C/h (p̃ − p)`; then every volume takes
//! `h (Q + ∂Q/∂p δp)` and its pressure follows from the equation of state.
//! In steady motion inflow and displacement cancel, `δp` is small and the
//! linearisation nearly exact. The orifice slope near a closed land and a
//! small chamber make the pressure poles reach 10⁴ s⁻¹; this scheme is
//! L-stable for them. Every flow
//! leaves one volume and enters another with the same linearised value, so
//! the oil is conserved to rounding; pressures come from the equation of
//! state, which keeps them positive. The Jacobian is an arrowhead (each
//! leg's two chambers couple to each other and to the supply), solved by
//! eliminating the supply: O(legs).
//!
//! The mechanics sees each leg as the oil force with the hydraulic
//! stiffness `K_h` linearised about it (the chambers' compression by the
//! leg's own motion, implicit in the mechanics' step), the spring's anchor
//! moving with the oil column, and friction held over the step
//! ([`HydraulicActuators::drive`]).

use nalgebra::{Matrix2, Matrix3, Vector2, Vector3, Vector6};

use super::fault::HydraulicFault;
use super::oil::ATMOSPHERIC_PRESSURE;
use super::parameters::HydraulicParameters;
use super::valve::SpoolStep;
use crate::error::SimError;
use crate::mechanics::{LegDrive, LegMotion};

mod substep;

/// Hydraulic state of the six legs and the supply, for recorders and tests.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HydraulicTruth {
    /// Chamber A (cap side) absolute pressures [Pa].
    pub pressure_a: Vector6<f64>,
    /// Chamber B (rod side) absolute pressures [Pa].
    pub pressure_b: Vector6<f64>,
    /// Supply absolute pressure [Pa].
    pub supply_pressure: f64,
    /// Spool openings, −1…1.
    pub spool: Vector6<f64>,
    /// Oil force per leg [N], extending positive.
    pub oil_force: Vector6<f64>,
    /// Friction per leg [N], opposing the leg rate.
    pub friction: Vector6<f64>,
    /// Hydraulic stiffness per leg [N/m].
    pub stiffness: Vector6<f64>,
    /// Leakage per leg, across the piston and past the rod seal [m³/s].
    pub leakage: Vector6<f64>,
    /// Pump flow [m³/s].
    pub pump_flow: f64,
    /// The pump's full flow [m³/s].
    pub pump_flow_limit: f64,
    /// Relief flow [m³/s].
    pub relief_flow: f64,
    /// Oil temperature [°C].
    pub temperature: f64,
}

/// Where the oil is [m³ at atmospheric pressure]; the sum
/// `chambers + supply + tank − pumped` stays constant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OilInventory {
    /// In the twelve chambers.
    pub chambers: f64,
    /// In the supply line and accumulator.
    pub supply: f64,
    /// Returned to tank (valves, leakage, relief, pilot) since the start.
    pub tank: f64,
    /// Delivered by the pump since the start.
    pub pumped: f64,
}

/// A linearised flow's entries: net inflow into each volume and the
/// Jacobian's arrowhead.
#[derive(Default, Clone, Copy)]
struct Leg {
    inflow: Vector2<f64>,
    /// ∂(inflow A, B)/∂(p_A, p_B).
    own: Matrix2<f64>,
    /// ∂(inflow A, B)/∂p_s.
    from_supply: Vector2<f64>,
    /// ∂(supply inflow)/∂(p_A, p_B).
    to_supply: Vector2<f64>,
    /// Flow to tank and its slope in (p_A, p_B).
    tank: f64,
    tank_slope: Vector2<f64>,
}

/// The six legs' hydraulics: input valve currents [A].
#[derive(Debug, Clone)]
pub struct HydraulicActuators {
    parameters: HydraulicParameters,
    length_min: [f64; 6],
    stroke: [f64; 6],
    viscosity_ratio: f64,
    spool: [f64; 6],
    spool_rate: [f64; 6],
    oil_a: [f64; 6],
    oil_b: [f64; 6],
    oil_supply: f64,
    pressure_a: [f64; 6],
    pressure_b: [f64; 6],
    supply_pressure: f64,
    force_rate: [f64; 6],
    /// Leg rates over the last step, from the lengths [m/s].
    stroke_rate: [f64; 6],
    pumped: f64,
    tank: f64,
    pump_flow: f64,
    relief_flow: f64,
    spool_step: Option<(f64, SpoolStep)>,
    stuck: [bool; 6],
    extra_leakage: [f64; 6],
    /// The dump valve is open and the pump stopped (a safety stop).
    dumped: bool,
}

impl HydraulicActuators {
    /// The six legs at rest at `leg_lengths` [m], each holding `leg_forces`
    /// [N] with its spool at the small opening that feeds the leakage, and
    /// the supply where the pump's flow meets the leakage. Returns the
    /// actuators and the valve currents [A] that hold them.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] when a leg cannot hold its force inside
    /// the supply pressure.
    pub fn holding(
        parameters: HydraulicParameters,
        length_min: [f64; 6],
        length_max: [f64; 6],
        leg_lengths: &Vector6<f64>,
        leg_forces: &Vector6<f64>,
    ) -> Result<(Self, Vector6<f64>), SimError> {
        let stroke = std::array::from_fn(|i| length_max[i] - length_min[i]);
        let mut this = Self {
            viscosity_ratio: parameters.oil.viscosity_ratio(parameters.temperature),
            parameters,
            length_min,
            stroke,
            spool: [0.0; 6],
            spool_rate: [0.0; 6],
            oil_a: [0.0; 6],
            oil_b: [0.0; 6],
            oil_supply: 0.0,
            pressure_a: [0.0; 6],
            pressure_b: [0.0; 6],
            supply_pressure: parameters.supply.pressure,
            force_rate: [0.0; 6],
            stroke_rate: [0.0; 6],
            pumped: 0.0,
            tank: 0.0,
            pump_flow: 0.0,
            relief_flow: 0.0,
            spool_step: None,
            stuck: [false; 6],
            extra_leakage: [0.0; 6],
            dumped: false,
        };
        let p = parameters;
        let pt = ATMOSPHERIC_PRESSURE;
        for _ in 0..8 {
            let mut demand = 6.0 * p.valve.pilot_coefficient() * (this.supply_pressure - pt).sqrt();
            for i in 0..6 {
                let (pa, pb, x) = this.hold_leg(i, leg_lengths[i], leg_forces[i])?;
                this.pressure_a[i] = pa;
                this.pressure_b[i] = pb;
                this.spool[i] = x;
                demand += this
                    .leg_flows(i, leg_lengths[i], this.supply_pressure)
                    .supply_out;
            }
            // The compensator's flow matches the demand inside its droop band.
            let s = p.supply;
            this.supply_pressure = s.pressure - demand / s.pump_flow * s.compensator_droop;
            this.pump_flow = demand;
        }
        for i in 0..6 {
            let (va, vb) = this.volumes(i, leg_lengths[i]);
            this.oil_a[i] = p.oil.oil_at(this.pressure_a[i], va);
            this.oil_b[i] = p.oil.oil_at(this.pressure_b[i], vb);
        }
        this.oil_supply = p.supply.oil_at(&p.oil, this.supply_pressure).0;
        let current = Vector6::from_fn(|i, _| this.spool[i] * p.valve.rated_current);
        Ok((this, current))
    }

    /// Chamber pressures and spool opening `(p_A, p_B, x)` at which leg `i`
    /// at `length` [m] holds `force` [N] still: both chambers' net flows
    /// zero. Newton's method on the three equations.
    fn hold_leg(&self, i: usize, length: f64, force: f64) -> Result<(f64, f64, f64), SimError> {
        let cyl = self.parameters.cylinder;
        let ps = self.supply_pressure;
        let pt = ATMOSPHERIC_PRESSURE;
        let scale = self.parameters.valve.land_leakage() * 1e6;
        let residual = |y: &Vector3<f64>| {
            let mut probe = self.clone();
            probe.pressure_a[i] = y[0];
            probe.pressure_b[i] = y[1];
            probe.spool[i] = y[2];
            let f = probe.leg_flows(i, length, ps);
            Vector3::new(
                f.leg.inflow[0] / scale,
                f.leg.inflow[1] / scale,
                (cyl.force(y[0], y[1], pt) - force) / cyl.area_a(),
            )
        };
        let pb0 = 0.5 * (ps + pt);
        let pa0 = (force + pb0 * cyl.area_b() + pt * cyl.area_rod()) / cyl.area_a();
        let mut y = Vector3::new(pa0, pb0, 0.0);
        for _ in 0..60 {
            let r = residual(&y);
            let steps = [1e3, 1e3, 1e-6];
            let jac = Matrix3::from_fn(|row, col| {
                let mut yp = y;
                yp[col] += steps[col];
                (residual(&yp)[row] - r[row]) / steps[col]
            });
            let Some(delta) = jac.lu().solve(&r) else {
                break;
            };
            y -= delta;
            if delta[0].abs() + delta[1].abs() < 1e-6 {
                break;
            }
        }
        if !(y[0] > pt && y[0] < ps && y[1] > pt && y[1] < ps && y[2].abs() < 1.0) {
            return Err(SimError::BadParameter {
                field: "leg force",
                value: force,
                why: "cannot be held inside the supply pressure",
            });
        }
        Ok((y[0], y[1], y[2]))
    }

    /// The parameters.
    pub fn parameters(&self) -> &HydraulicParameters {
        &self.parameters
    }

    /// Injects `fault` from now on.
    pub fn inject(&mut self, fault: &HydraulicFault) {
        match *fault {
            HydraulicFault::StuckValve { leg, opening } => {
                self.stuck[leg] = true;
                self.spool_rate[leg] = 0.0;
                if let Some(x) = opening {
                    self.spool[leg] = x.clamp(-1.0, 1.0);
                }
            }
            HydraulicFault::LeakingLeg { leg, conductance } => {
                self.extra_leakage[leg] += conductance;
            }
            HydraulicFault::SupplyDrop { pressure } => {
                self.parameters.supply.pressure = pressure;
            }
        }
    }

    /// Opens the dump valve and stops the pump, for good: the supply falls
    /// to tank through the dump orifice.
    pub fn dump(&mut self) {
        self.dumped = true;
    }

    /// Whether the supply has been dumped.
    pub fn is_dumped(&self) -> bool {
        self.dumped
    }

    /// Sets the oil temperature [°C]; viscosity, leakage and viscous
    /// friction follow.
    pub fn set_temperature(&mut self, temperature: f64) {
        self.parameters.temperature = temperature;
        self.viscosity_ratio = self.parameters.oil.viscosity_ratio(temperature);
    }

    /// Chamber volumes `(V_A, V_B)` [m³] of leg `i` at `length` [m].
    pub fn volumes(&self, i: usize, length: f64) -> (f64, f64) {
        self.parameters
            .cylinder
            .volumes(length - self.length_min[i], self.stroke[i])
    }

    /// Hydraulic stiffness `K_h` [N/m] of leg `i` at `length` [m].
    pub fn stiffness(&self, i: usize, length: f64) -> f64 {
        let oil = &self.parameters.oil;
        let (va, vb) = self.volumes(i, length);
        self.parameters.cylinder.stiffness(
            oil.bulk_modulus_at(self.pressure_a[i]),
            oil.bulk_modulus_at(self.pressure_b[i]),
            va,
            vb,
        )
    }

    /// Oil force of leg `i` [N], extending positive.
    pub fn oil_force(&self, i: usize) -> f64 {
        self.parameters
            .cylinder
            .force(self.pressure_a[i], self.pressure_b[i], ATMOSPHERIC_PRESSURE)
    }

    /// Axial leg forces [N]: oil force less friction.
    pub fn leg_forces(&self) -> Vector6<f64> {
        Vector6::from_fn(|i, _| self.oil_force(i) - self.friction(i))
    }

    /// Friction of leg `i` [N] at its rate over the last step.
    pub fn friction(&self, i: usize) -> f64 {
        self.parameters
            .friction
            .force(self.stroke_rate[i], self.viscosity_ratio)
            .0
    }

    /// Rate of change of the oil forces over the last step [N/s].
    pub fn force_rate(&self) -> Vector6<f64> {
        Vector6::from(self.force_rate)
    }

    /// What drives the mechanics over the next step from `legs`: the oil
    /// force as a spring of stiffness `K_h` about it (the chambers'
    /// compression by the leg's own motion, implicit), friction held.
    ///
    /// Friction takes the leg rate from the last step's change of length,
    /// not the mechanics' velocity: Rapier's solver leaves about 1 mm/s of
    /// velocity at rest with no motion, which on a curve that turns over
    /// within a few mm/s would be a standing force of a few hundred newtons.
    /// Held over the step, friction is stable while its slope `c` keeps
    /// `c h` under twice the lightest leg-space mass (≈ 110 kg at 1 ms):
    /// the reference rig's 250 N over 2 mm/s gives `c h` = 125 kg.
    pub fn drive(&self, legs: &LegMotion) -> LegDrive {
        let mut drive = LegDrive::force(Vector6::zeros());
        for i in 0..6 {
            let q = legs.length[i];
            let k = self.stiffness(i, q);
            drive.force[i] = -self.friction(i);
            drive.stiffness[i] = k;
            drive.reference_length[i] = q + self.oil_force(i) / k;
            // The oil column keeps moving as it did over the last step.
            drive.reference_rate[i] = self.stroke_rate[i] + self.force_rate[i] / k;
        }
        drive
    }

    /// Advances the hydraulics by `dt` [s] with valve currents `current` [A]
    /// held, the legs moving linearly from `before` to `after` (the
    /// mechanics' step).
    ///
    /// # Errors
    /// [`SimError::NotFinite`] when a pressure stops being finite.
    pub fn advance(
        &mut self,
        current: &Vector6<f64>,
        before: &LegMotion,
        after: &LegMotion,
        dt: f64,
    ) -> Result<(), SimError> {
        let n = self.parameters.substeps;
        let h = dt / n as f64;
        if self.spool_step.as_ref().is_none_or(|(step, _)| *step != h) {
            self.spool_step = Some((h, SpoolStep::new(&self.parameters.valve, h)));
        }
        let force_before: [f64; 6] = std::array::from_fn(|i| self.oil_force(i));
        for j in 1..=n {
            let lengths = before.length.lerp(&after.length, j as f64 / n as f64);
            self.substep(current, &lengths, h);
        }
        for (i, before_force) in force_before.iter().enumerate() {
            self.force_rate[i] = (self.oil_force(i) - before_force) / dt;
            self.stroke_rate[i] = (after.length[i] - before.length[i]) / dt;
            if !(self.pressure_a[i].is_finite() && self.pressure_b[i].is_finite()) {
                return Err(SimError::NotFinite {
                    time_s: f64::NAN,
                    what: format!("chamber pressure of leg {}", i + 1),
                });
            }
        }
        if !self.supply_pressure.is_finite() {
            return Err(SimError::NotFinite {
                time_s: f64::NAN,
                what: "supply pressure".into(),
            });
        }
        Ok(())
    }
}

impl HydraulicActuators {
    /// The hydraulic state now.
    pub fn truth(&self, legs: &LegMotion) -> HydraulicTruth {
        let friction = Vector6::from_fn(|i, _| self.friction(i));
        HydraulicTruth {
            pressure_a: Vector6::from(self.pressure_a),
            pressure_b: Vector6::from(self.pressure_b),
            supply_pressure: self.supply_pressure,
            spool: Vector6::from(self.spool),
            oil_force: Vector6::from_fn(|i, _| self.oil_force(i)),
            friction,
            stiffness: Vector6::from_fn(|i, _| self.stiffness(i, legs.length[i])),
            leakage: Vector6::from_fn(|i, _| {
                let c = &self.parameters.cylinder;
                let (pa, pb) = (self.pressure_a[i], self.pressure_b[i]);
                ((c.internal_leakage + self.extra_leakage[i]) * (pa - pb).abs()
                    + c.external_leakage * (pb - ATMOSPHERIC_PRESSURE))
                    / self.viscosity_ratio
            }),
            pump_flow: self.pump_flow,
            pump_flow_limit: self.parameters.supply.pump_flow,
            relief_flow: self.relief_flow,
            temperature: self.parameters.temperature,
        }
    }

    /// Where the oil is, from the integrator's own accounts.
    pub fn inventory(&self) -> OilInventory {
        OilInventory {
            chambers: self.oil_a.iter().chain(&self.oil_b).sum(),
            supply: self.oil_supply,
            tank: self.tank,
            pumped: self.pumped,
        }
    }
}
