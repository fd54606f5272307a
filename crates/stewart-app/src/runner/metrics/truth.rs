//! Figures only a simulation has: the true legs and pose against the
//! reference, the flow the legs demand, the hydraulics, over the controlled
//! periods (parking excluded); the end-stop contacts over the whole run. An
//! observer of the simulated rig's truth.

use stewart_control::trajectory::Trajectory;
use stewart_model::geometry::Geometry;
use stewart_rig::rig::Lifecycle;
use stewart_sim::actuator::hydraulic::oil::ATMOSPHERIC_PRESSURE;
use stewart_sim::plant::PlantTruth;
use stewart_sim::rig::TruthObserver;

use super::end_stops::EndStops;
use super::stats::Stats;
use crate::scenario::Scenario;

/// Piston area assumed for the flow demand [m²] (63 mm bore, models/README.md).
const PISTON_AREA: f64 = std::f64::consts::PI * 0.0315 * 0.0315;

/// What the hydraulics did over a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HydraulicFigures {
    /// Time at the pump's full flow [s].
    pub pump_saturated: f64,
    /// Largest pump flow [m³/s].
    pub peak_pump_flow: f64,
    /// Lowest supply pressure, gauge [Pa].
    pub min_supply_gauge: f64,
    /// Highest chamber pressure, gauge [Pa].
    pub peak_chamber_gauge: f64,
}

/// The truth figures of a run so far.
#[derive(Debug, Clone)]
pub struct TruthMetrics {
    geometry: Geometry,
    trajectory: Trajectory,
    window_start: f64,
    /// Start of the settling check [s] and its band [m].
    settling: Option<(f64, f64)>,
    period: f64,
    /// Per leg, desired − true length over the window [m].
    pub legs: [Stats; 6],
    /// Per axis (surge … yaw), the true pose's error over the window [mm, deg].
    pub dof: [Stats; 6],
    /// Largest Σ A·|q̇| over the six legs [m³/s].
    pub peak_flow_demand: f64,
    /// The last time after the step's end that a leg was outside the band [s].
    settling_last_out: f64,
    /// Controlled periods after the step's end.
    settling_periods: usize,
    /// Hydraulic figures, from the first period on a hydraulic plant.
    hydraulics: Option<HydraulicFigures>,
    pump_saturated_periods: usize,
    periods: usize,
    /// End-stop contacts over the whole run, parking included.
    pub end_stops: EndStops,
}

impl TruthMetrics {
    /// Figures of a run of `scenario`.
    pub fn new(scenario: &Scenario) -> Self {
        let settling = scenario.criteria.settling.map(|(_, band)| {
            let end = match scenario.trajectory {
                Trajectory::Step { start, rise, .. } => start + rise,
                _ => 0.0,
            };
            (end, band)
        });
        Self {
            geometry: scenario.geometry.clone(),
            trajectory: scenario.trajectory.clone(),
            window_start: scenario.criteria.window_start,
            settling,
            period: scenario.period,
            legs: [Stats::default(); 6],
            dof: [Stats::default(); 6],
            peak_flow_demand: 0.0,
            settling_last_out: settling.map_or(0.0, |(end, _)| end),
            settling_periods: 0,
            hydraulics: None,
            pump_saturated_periods: 0,
            periods: 0,
            end_stops: EndStops::new(&scenario.geometry),
        }
    }

    /// Time after the step's end until the legs stayed within the band [s];
    /// `None` without a settling criterion or when the run ended before the
    /// step did.
    pub fn settling_time(&self) -> Option<f64> {
        let (end, _) = self.settling?;
        (self.settling_periods > 0).then_some(self.settling_last_out - end)
    }

    /// What the hydraulics did, on a hydraulic plant.
    pub fn hydraulics(&self) -> Option<HydraulicFigures> {
        self.hydraulics.map(|h| HydraulicFigures {
            pump_saturated: self.pump_saturated_periods as f64 * self.period,
            ..h
        })
    }

    fn hydraulic(&mut self, t: &PlantTruth) {
        let Some(h) = t.hydraulics else { return };
        let f = self.hydraulics.get_or_insert(HydraulicFigures {
            pump_saturated: 0.0,
            peak_pump_flow: 0.0,
            min_supply_gauge: f64::INFINITY,
            peak_chamber_gauge: f64::NEG_INFINITY,
        });
        f.peak_pump_flow = f.peak_pump_flow.max(h.pump_flow);
        f.min_supply_gauge = f
            .min_supply_gauge
            .min(h.supply_pressure - ATMOSPHERIC_PRESSURE);
        f.peak_chamber_gauge = f
            .peak_chamber_gauge
            .max(h.pressure_a.max().max(h.pressure_b.max()) - ATMOSPHERIC_PRESSURE);
        if h.pump_flow >= 0.999 * h.pump_flow_limit {
            self.pump_saturated_periods += 1;
        }
    }
}

impl TruthObserver for TruthMetrics {
    fn on_truth(&mut self, t: &PlantTruth, phase: Lifecycle) {
        self.end_stops.push(t);
        if phase != Lifecycle::Active {
            return;
        }
        // A plant that starts without hydraulics has none to report.
        if self.periods == 0 || self.hydraulics.is_some() {
            self.hydraulic(t);
        }
        self.periods += 1;
        self.peak_flow_demand = self
            .peak_flow_demand
            .max(t.legs.rate.abs().sum() * PISTON_AREA);
        // The reference only where the window or the settling check needs it.
        let g = &self.geometry;
        let in_window = t.time >= self.window_start;
        let settling = self.settling.filter(|(end, _)| t.time >= *end);
        if !in_window && settling.is_none() {
            return;
        }
        let desired_legs = self.trajectory.reference(g, t.time).leg[0];
        if in_window {
            let desired = self.trajectory.pose(g, t.time);
            for (i, stats) in self.legs.iter_mut().enumerate() {
                stats.push(desired_legs[i] - t.legs.length[i]);
            }
            let e = crate::units::pose_to_mm_deg(&desired, &t.pose);
            for (stats, value) in self.dof.iter_mut().zip(e) {
                stats.push(value);
            }
        }
        if let Some((_, band)) = settling {
            self.settling_periods += 1;
            if (desired_legs - t.legs.length).amax() > band {
                self.settling_last_out = self.settling_last_out.max(t.time);
            }
        }
    }
}
