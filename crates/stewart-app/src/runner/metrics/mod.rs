//! `metrics.json` (schema version 1) and `timeseries.csv` of a run.
//!
//! Schema 1, every field always present:
//!
//! | field | meaning |
//! |---|---|
//! | `schema_version` | 1 |
//! | `scenario`, `file` | name and path of the scenario |
//! | `complete` | false when the run stopped early (fault, Ctrl-C) |
//! | `outcome` | `completed`, `faulted` or `interrupted` |
//! | `duration_s`, `simulated_s` | asked and simulated time, before parking |
//! | `wall_time_s`, `real_time_factor` | cost of the run |
//! | `window_start_s` | start of the window the error figures cover |
//! | `legs[i]` | `leg`, `rms_error_mm`, `max_error_mm`, `final_error_mm`: true leg length against the reference |
//! | `dof` | per axis `surge`…`yaw`: `rms`, `max`, `final` of the true pose's error, mm or degrees |
//! | `saturation_time_s` | time with any valve command saturated |
//! | `peak_flow_demand_l_min` | largest Σ A·|q̇| over the six legs, A the 63 mm bore |
//! | `hydraulics` | null on the paper model; else `pump_saturated_s` (time at the pump's full flow), `peak_pump_flow_l_min`, `min_supply_pressure_mpa`, `peak_chamber_pressure_mpa` (gauge) |
//! | `events` | supervisor events: `time_s`, `leg` (or null), `reason` |
//! | `criteria` | per criterion: `name` (`rms_leg_error_mm`, `max_leg_error_mm`, `rms_translation_error_mm`, `rms_rotation_error_deg`, `settling_time_s`, `no_supervisor_fault` `supervisor_fault_expected` or `min_pump_saturated_s`), `limit`, `value`, `pass` |
//! | `pass` | every criterion passed |

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};
use nalgebra::Vector6;
use serde_json::json;
use stewart_rig::step_loop::{RunOutcome, RunReport};
use stewart_sim::plant::PlantTruth;

use crate::scenario::Scenario;

/// Piston area assumed for the flow demand [m²] (63 mm bore, models/README.md).
const PISTON_AREA: f64 = std::f64::consts::PI * 0.0315 * 0.0315;

/// What the hydraulics did over a run.
struct HydraulicFigures {
    /// Time at the pump's full flow [s].
    pump_saturated: f64,
    /// Largest pump flow [m³/s].
    peak_pump_flow: f64,
    /// Lowest supply pressure, gauge [Pa].
    min_supply_gauge: f64,
    /// Highest chamber pressure, gauge [Pa].
    peak_chamber_gauge: f64,
}

fn hydraulic_figures(truth: &[PlantTruth], period: f64) -> Option<HydraulicFigures> {
    let atm = stewart_sim::hydraulics::oil::ATMOSPHERIC_PRESSURE;
    let mut f = HydraulicFigures {
        pump_saturated: 0.0,
        peak_pump_flow: 0.0,
        min_supply_gauge: f64::INFINITY,
        peak_chamber_gauge: f64::NEG_INFINITY,
    };
    truth.first()?.hydraulics?;
    let mut peak = 0.0f64;
    for h in truth.iter().filter_map(|t| t.hydraulics) {
        peak = peak.max(h.pump_flow);
        f.min_supply_gauge = f.min_supply_gauge.min(h.supply_pressure - atm);
        f.peak_chamber_gauge = f
            .peak_chamber_gauge
            .max(h.pressure_a.max().max(h.pressure_b.max()) - atm);
    }
    f.peak_pump_flow = peak;
    f.pump_saturated = truth
        .iter()
        .filter_map(|t| t.hydraulics)
        .filter(|h| h.pump_flow >= 0.999 * h.pump_flow_limit)
        .count() as f64
        * period;
    Some(f)
}

/// The figures of one run.
#[derive(Debug, Clone)]
pub struct Metrics {
    /// The JSON document.
    pub json: serde_json::Value,
    /// Every criterion passed.
    pub pass: bool,
}

fn stats(values: &[f64]) -> (f64, f64, f64) {
    if values.is_empty() {
        return (0.0, 0.0, 0.0);
    }
    let rms = (values.iter().map(|v| v * v).sum::<f64>() / values.len() as f64).sqrt();
    let max = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    (rms, max, values[values.len() - 1].abs())
}

impl Metrics {
    /// The figures of `report` and the truth log of the run.
    pub fn compute(
        scenario: &Scenario,
        report: &RunReport,
        truth: &[PlantTruth],
        saturated_periods: usize,
        wall_time: f64,
    ) -> Self {
        let g = &scenario.geometry;
        let controlled = &truth[..report.periods.min(truth.len())];
        let window: Vec<&PlantTruth> = controlled
            .iter()
            .filter(|t| t.time >= scenario.criteria.window_start)
            .collect();
        let mut leg_errors: Vec<Vec<f64>> =
            (0..6).map(|_| Vec::with_capacity(window.len())).collect();
        let mut dof_errors: Vec<Vec<f64>> =
            (0..6).map(|_| Vec::with_capacity(window.len())).collect();
        for t in &window {
            let r = scenario.trajectory.reference(g, t.time);
            let desired = scenario.trajectory.pose(g, t.time);
            for (i, errors) in leg_errors.iter_mut().enumerate() {
                errors.push(r.leg[0][i] - t.legs.length[i]);
            }
            let e = crate::units::pose_to_mm_deg(&desired, &t.pose);
            for (errors, value) in dof_errors.iter_mut().zip(e) {
                errors.push(value);
            }
        }
        let legs: Vec<_> = (0..6)
            .map(|i| {
                let (rms, max, fin) = stats(&leg_errors[i]);
                json!({"leg": i + 1, "rms_error_mm": rms * 1e3, "max_error_mm": max * 1e3, "final_error_mm": fin * 1e3})
            })
            .collect();
        let mut dof = serde_json::Map::new();
        for (i, name) in ["surge", "sway", "heave", "roll", "pitch", "yaw"]
            .iter()
            .enumerate()
        {
            let (rms, max, fin) = stats(&dof_errors[i]);
            dof.insert(
                (*name).into(),
                json!({"rms": rms, "max": max, "final": fin}),
            );
        }
        let worst_rms = (0..6).map(|i| stats(&leg_errors[i]).0).fold(0.0, f64::max);
        let worst_max = (0..6).map(|i| stats(&leg_errors[i]).1).fold(0.0, f64::max);
        let flow = controlled
            .iter()
            .map(|t| t.legs.rate.abs().sum() * PISTON_AREA)
            .fold(0.0, f64::max)
            * 60_000.0;
        let faulted = matches!(report.outcome, RunOutcome::Faulted(_));
        // Settling: from the step's end, the last time any leg is outside the band.
        let settling = scenario.criteria.settling.map(|(limit, band)| {
            let end = match scenario.trajectory {
                stewart_control::trajectory::Trajectory::Step { start, rise, .. } => start + rise,
                _ => 0.0,
            };
            let last_out = controlled
                .iter()
                .filter(|t| t.time >= end)
                .filter(|t| {
                    (scenario.trajectory.reference(g, t.time).leg[0] - t.legs.length).amax() > band
                })
                .map(|t| t.time)
                .fold(end, f64::max);
            (limit, last_out - end)
        });
        let c = &scenario.criteria;
        let mut criteria = Vec::new();
        if let Some(limit) = c.rms_leg_error {
            criteria.push((
                "rms_leg_error_mm",
                limit * 1e3,
                worst_rms * 1e3,
                worst_rms <= limit,
            ));
        }
        if let Some(limit) = c.max_leg_error {
            criteria.push((
                "max_leg_error_mm",
                limit * 1e3,
                worst_max * 1e3,
                worst_max <= limit,
            ));
        }
        let worst_dof = |axes: std::ops::Range<usize>| {
            axes.map(|i| stats(&dof_errors[i]).0).fold(0.0, f64::max)
        };
        if let Some(limit) = c.rms_translation_error {
            let value = worst_dof(0..3) * 1e-3;
            criteria.push((
                "rms_translation_error_mm",
                limit * 1e3,
                value * 1e3,
                value <= limit,
            ));
        }
        if let Some(limit) = c.rms_rotation_error {
            let value = worst_dof(3..6).to_radians();
            criteria.push((
                "rms_rotation_error_deg",
                limit.to_degrees(),
                value.to_degrees(),
                value <= limit,
            ));
        }
        if let Some((limit, time)) = settling {
            criteria.push(("settling_time_s", limit, time, time <= limit));
        }
        if c.expect_supervisor_fault {
            criteria.push((
                "supervisor_fault_expected",
                1.0,
                f64::from(u8::from(faulted)),
                faulted,
            ));
        } else if c.no_supervisor_fault {
            criteria.push((
                "no_supervisor_fault",
                0.0,
                report.events.len() as f64,
                report.events.is_empty(),
            ));
        }
        let hydraulics = hydraulic_figures(controlled, scenario.period);
        if let Some(limit) = c.min_pump_saturated {
            let value = hydraulics.as_ref().map_or(0.0, |h| h.pump_saturated);
            criteria.push(("min_pump_saturated_s", limit, value, value >= limit));
        }
        let pass = criteria.iter().all(|c| c.3);
        let outcome = match report.outcome {
            RunOutcome::Completed => "completed",
            RunOutcome::Faulted(_) => "faulted",
            RunOutcome::Interrupted => "interrupted",
        };
        let simulated = report.periods as f64 * scenario.period;
        let json = json!({
            "schema_version": 1,
            "scenario": scenario.name,
            "file": scenario.path.display().to_string(),
            "complete": matches!(report.outcome, RunOutcome::Completed),
            "outcome": outcome,
            "duration_s": scenario.duration,
            "simulated_s": simulated,
            "wall_time_s": wall_time,
            "real_time_factor": if wall_time > 0.0 { simulated / wall_time } else { 0.0 },
            "window_start_s": c.window_start,
            "legs": legs,
            "dof": dof,
            "saturation_time_s": saturated_periods as f64 * scenario.period,
            "peak_flow_demand_l_min": flow,
            "hydraulics": hydraulics.map(|h| json!({
                "pump_saturated_s": h.pump_saturated,
                "peak_pump_flow_l_min": h.peak_pump_flow * 60_000.0,
                "min_supply_pressure_mpa": h.min_supply_gauge * 1e-6,
                "peak_chamber_pressure_mpa": h.peak_chamber_gauge * 1e-6,
            })),
            "events": report.events.iter().map(|e| json!({"time_s": e.time, "leg": e.leg, "reason": e.reason.to_string()})).collect::<Vec<_>>(),
            "criteria": criteria.iter().map(|(n, l, v, p)| json!({"name": n, "limit": l, "value": v, "pass": p})).collect::<Vec<_>>(),
            "pass": pass,
        });
        Self { json, pass }
    }

    /// Writes `metrics.json` and `timeseries.csv` (every 10th period) into `out`.
    ///
    /// # Errors
    /// When a file cannot be written.
    pub fn write(&self, out: &Path, scenario: &Scenario, truth: &[PlantTruth]) -> Result<()> {
        let path = out.join("metrics.json");
        std::fs::write(&path, serde_json::to_string_pretty(&self.json)? + "\n")
            .with_context(|| format!("writing {}", path.display()))?;
        let path = out.join("timeseries.csv");
        let file =
            std::fs::File::create(&path).with_context(|| format!("creating {}", path.display()))?;
        let mut w = std::io::BufWriter::new(file);
        write!(w, "time_s")?;
        for i in 1..=6 {
            write!(w, ",leg{i}_desired_m,leg{i}_length_m,leg{i}_force_n")?;
        }
        writeln!(w, ",x_m,y_m,z_m")?;
        for t in truth.iter().step_by(10) {
            let r = scenario.trajectory.reference(&scenario.geometry, t.time);
            write!(w, "{:.4}", t.time)?;
            let q: Vector6<f64> = t.legs.length;
            for i in 0..6 {
                write!(w, ",{:.9},{:.9},{:.3}", r.leg[0][i], q[i], t.leg_forces[i])?;
            }
            writeln!(
                w,
                ",{:.9},{:.9},{:.9}",
                t.pose.position.x, t.pose.position.y, t.pose.position.z
            )?;
        }
        w.flush()
            .with_context(|| format!("writing {}", path.display()))?;
        Ok(())
    }
}
