//! One substep of the circuit (the method in the parent's docs): the flows
//! of each leg linearised at the present pressures, the arrowhead solve,
//! the oil moved; and the flows at probed pressures for the (1b) mapping.

use nalgebra::{Matrix2, Vector2, Vector6};

use super::super::oil::ATMOSPHERIC_PRESSURE;
use super::super::orifice;
use super::{HydraulicActuators, Leg};

impl HydraulicActuators {
    pub(super) fn substep(&mut self, current: &Vector6<f64>, lengths: &Vector6<f64>, h: f64) {
        let p = self.parameters;
        let (_, spool_step) = self.spool_step.expect("set in advance");
        for i in (0..6).filter(|i| !self.stuck[*i]) {
            spool_step.advance(
                &mut self.spool[i],
                &mut self.spool_rate[i],
                current[i] / p.valve.rated_current,
            );
        }
        // p̃: the pressures the oil would have in the substep's end volumes
        // with no flow; the flows and their slopes are taken at the present
        // pressures p, and the unknown is the whole change δ = p⁺ − p.
        let volumes: [(f64, f64); 6] = std::array::from_fn(|i| self.volumes(i, lengths[i]));
        let squeezed: [(f64, f64); 6] = std::array::from_fn(|i| {
            (
                p.oil.pressure(self.oil_a[i], volumes[i].0),
                p.oil.pressure(self.oil_b[i], volumes[i].1),
            )
        });
        let ps = self.supply_pressure;
        let pt = ATMOSPHERIC_PRESSURE;
        let (pump, pump_slope) = if self.dumped {
            (0.0, 0.0)
        } else {
            p.supply.pump(ps)
        };
        let (relief, relief_slope) = p.supply.relief(ps);
        let (pilot, pilot_slope) = orifice::flow(
            p.valve.pilot_coefficient(),
            ps - pt,
            p.valve.laminar_transition,
        );
        let dump_coefficient = if self.dumped {
            p.supply.dump_coefficient
        } else {
            0.0
        };
        let (dump, dump_slope) =
            orifice::flow(dump_coefficient, ps - pt, p.valve.laminar_transition);
        // Supply to tank directly: relief, dump and the six pilot stages.
        let supply_tank = relief + dump + 6.0 * pilot;
        let supply_tank_slope = relief_slope + dump_slope + 6.0 * pilot_slope;
        let mut supply_inflow = pump - supply_tank;
        let mut supply_slope = pump_slope - supply_tank_slope;
        let flows: [LegFlows; 6] = std::array::from_fn(|i| self.leg_flows(i, lengths[i], ps));
        // Eliminate the chambers: δ_i = M_i⁻¹ (r_i − u_i δ_s), M_i = C_i/h − ∂Q_i/∂p_i.
        let mut inverses = [Matrix2::zeros(); 6];
        let mut rhs = [Vector2::zeros(); 6];
        let mut schur = 0.0;
        let mut reduced = 0.0;
        for (i, f) in flows.iter().enumerate() {
            supply_inflow -= f.supply_out;
            supply_slope -= f.supply_out_slope;
            let (pa, pb) = squeezed[i];
            let ca = volumes[i].0 / p.oil.bulk_modulus_at(pa);
            let cb = volumes[i].1 / p.oil.bulk_modulus_at(pb);
            let m = Matrix2::new(ca / h, 0.0, 0.0, cb / h) - f.leg.own;
            inverses[i] = m
                .try_inverse()
                .expect("capacitance and outflow slopes dominate");
            // (C/h − ∂Q/∂p) δ = Q(p) + C/h (p̃ − p).
            rhs[i] = f.leg.inflow
                + Vector2::new(
                    ca / h * (pa - self.pressure_a[i]),
                    cb / h * (pb - self.pressure_b[i]),
                );
            let (u, v) = (-f.leg.from_supply, -f.leg.to_supply);
            schur -= v.dot(&(inverses[i] * u));
            reduced -= v.dot(&(inverses[i] * rhs[i]));
        }
        let c_s = p.supply.oil_at(&p.oil, ps).1;
        let delta_s = (supply_inflow + reduced) / (c_s / h - supply_slope + schur);
        let mut supply_change = supply_inflow + supply_slope * delta_s;
        let mut to_tank = supply_tank + supply_tank_slope * delta_s;
        for (i, f) in flows.iter().enumerate() {
            let leg = &f.leg;
            let delta = inverses[i] * (rhs[i] + leg.from_supply * delta_s);
            let change = leg.inflow + leg.own * delta + leg.from_supply * delta_s;
            supply_change += leg.to_supply.dot(&delta);
            to_tank += leg.tank + leg.tank_slope.dot(&delta);
            self.oil_a[i] += h * change[0];
            self.oil_b[i] += h * change[1];
            self.pressure_a[i] = p.oil.pressure(self.oil_a[i], volumes[i].0);
            self.pressure_b[i] = p.oil.pressure(self.oil_b[i], volumes[i].1);
        }
        self.oil_supply += h * supply_change;
        self.pump_flow = pump + pump_slope * delta_s;
        self.relief_flow = relief + relief_slope * delta_s;
        self.pumped += h * self.pump_flow;
        self.tank += h * to_tank;
        self.supply_pressure = p.supply.pressure(&p.oil, self.oil_supply, ps);
    }

    /// Leg `i`'s flows at its present pressures, length `length` [m] and
    /// supply pressure `ps` [Pa], with their slopes.
    pub(super) fn leg_flows(&self, i: usize, length: f64, ps: f64) -> LegFlows {
        let p = &self.parameters;
        let (pa, pb) = (self.pressure_a[i], self.pressure_b[i]);
        let pt = ATMOSPHERIC_PRESSURE;
        let transition = p.valve.laminar_transition;
        let k = p.valve.land_coefficient();
        let g0 = p.valve.land_leakage();
        let x = self.spool[i];
        let (open_p, open_n) = (k * x.max(0.0), k * (-x).max(0.0));
        // Cushions restrict the flow out of a chamber near its end of stroke,
        // to tank or (with the supply below the chamber, as after a dump)
        // back through the supply land; the flow in passes their check valve.
        let extension = length - self.length_min[i];
        let cyl = &p.cylinder;
        let cushion_a = cyl.cushion(extension, k);
        let cushion_b = cyl.cushion(self.stroke[i] - extension, k);
        let out_a = orifice::in_series(open_n, cushion_a);
        let out_b = orifice::in_series(open_p, cushion_b);
        let (in_a, in_b) = (
            if pa > ps {
                orifice::in_series(open_p, cushion_a)
            } else {
                open_p
            },
            if pb > ps {
                orifice::in_series(open_n, cushion_b)
            } else {
                open_n
            },
        );
        let land = |coefficient: f64, drop: f64| {
            let (q, slope) = orifice::flow(coefficient, drop, transition);
            (q + g0 * drop, slope + g0)
        };
        let (q_sa, s_sa) = land(in_a, ps - pa);
        let (q_sb, s_sb) = land(in_b, ps - pb);
        let (q_at, s_at) = land(out_a, pa - pt);
        let (q_bt, s_bt) = land(out_b, pb - pt);
        let g_in = (cyl.internal_leakage + self.extra_leakage[i]) / self.viscosity_ratio;
        let g_ext = cyl.external_leakage / self.viscosity_ratio;
        let q_ab = g_in * (pa - pb);
        let q_ext = g_ext * (pb - pt);
        LegFlows {
            leg: Leg {
                inflow: Vector2::new(q_sa - q_at - q_ab, q_sb + q_ab - q_bt - q_ext),
                own: Matrix2::new(-s_sa - s_at - g_in, g_in, g_in, -s_sb - g_in - s_bt - g_ext),
                from_supply: Vector2::new(s_sa, s_sb),
                to_supply: Vector2::new(s_sa, s_sb),
                tank: q_at + q_bt + q_ext,
                tank_slope: Vector2::new(s_at, s_bt + g_ext),
            },
            supply_out: q_sa + q_sb,
            supply_out_slope: s_sa + s_sb,
        }
    }
    /// Net inflows `(Q_A, Q_B)` [m³/s] of leg `i` at `length` [m] if its
    /// chambers were at `pressure_a`, `pressure_b` [Pa] and its spool at
    /// `opening`, the rest as now (for the paper-model mapping).
    pub(in crate::actuator::hydraulic) fn chamber_inflows(
        &self,
        i: usize,
        length: f64,
        pressure_a: f64,
        pressure_b: f64,
        opening: f64,
    ) -> (f64, f64) {
        let mut probe = self.clone();
        probe.pressure_a[i] = pressure_a;
        probe.pressure_b[i] = pressure_b;
        probe.spool[i] = opening;
        let f = probe.leg_flows(i, length, self.supply_pressure);
        (f.leg.inflow[0], f.leg.inflow[1])
    }
}

/// One leg's linearised flows and what it draws from the supply.
pub(super) struct LegFlows {
    pub leg: Leg,
    /// Flow from the supply into the chambers [m³/s].
    pub supply_out: f64,
    /// Its slope in the supply pressure [m³/(s·Pa)].
    pub supply_out_slope: f64,
}
