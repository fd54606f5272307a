//! `metrics.json` (schema version 1) of a run, assembled from the loop's
//! tracking figures ([`tracking`]) and, on a simulated rig, the truth's
//! ([`truth`]); `timeseries.csv` is streamed by [`timeseries`].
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
//! | `legs[i]` | `leg`, `rms_error_mm`, `max_error_mm`, `final_error_mm`: true leg length against the reference (on a rig without truth, the measured one) |
//! | `measured` | `legs[i]` as above from the measured leg lengths, which a real rig reports too; `worst_rms_error_mm` |
//! | `recording` | null without a recording; else `records` handed to the recorder threads and `dropped` because their queues were full |
//! | `dof` | per axis `surge`…`yaw`: `rms`, `max`, `final` of the true pose's error, mm or degrees |
//! | `saturation_time_s` | time with any valve command saturated or slew-limited by the supervisor, parking excluded |
//! | `command` | the controller's command over the controlled periods (parking excluded): `periods`, `rms_step_v` (RMS change from one period to the next over the six legs, null before two periods), `saturated_fraction` (periods with a command clipped to the D/A's range), `slew_limited_fraction` (periods with a command held back by the slew limit) |
//! | `loop` | the step loop's own figures: `overruns` (periods whose read-to-write work outran the period), `missed_ticks` (periods the rig's clock passed unserved), `retries` (samples lost, command held), `worst_period_ms` (longest read-to-write), `parked` (false when the rig stopped without a parking move), `parking_s` (time spent parking), `realtime`, `jitter_us` (`p50`, `p99`, `max` of each period's start against its wall-clock deadline [µs], on a `--realtime` run; else null) |
//! | `peak_flow_demand_l_min` | largest Σ A·|q̇| over the six legs, A the 63 mm bore |
//! | `hydraulics` | null on the paper model; else `pump_saturated_s` (time at the pump's full flow), `peak_pump_flow_l_min`, `min_supply_pressure_mpa`, `peak_chamber_pressure_mpa` (gauge) |
//! | `end_stops` | null without the truth; else over the whole run, parking included: `contacts` (arrivals beyond a leg's stroke), `fastest_m_s`, `hits` (`leg`, `time_s`, `speed_m_s`, `long_end`: arrivals at either end faster than the cushions' landing speed, 50 mm/s) |
//! | `events` | supervisor events: `time_s`, `leg` (or null), `reason` |
//! | `criteria` | per criterion (`value` null and `evaluated` false when the run ended before the criterion's window or the step's end: never a pass): `name` (`rms_leg_error_mm`, `max_leg_error_mm`, `rms_translation_error_mm`, `rms_rotation_error_deg`, `settling_time_s`, `command_rms_step_v`, `saturated_fraction`, `slew_limited_fraction`, `no_supervisor_fault` `supervisor_fault_expected`, `min_pump_saturated_s`, or `no_end_stop_hit`, implicit in every simulated run: the number of hits, limit 0), `limit`, `value`, `evaluated`, `pass` |
//! | `pass` | every criterion passed |

pub mod end_stops;
mod stats;
pub mod timeseries;
pub mod tracking;
pub mod truth;

use std::path::Path;

use anyhow::{Context, Result};
use serde_json::json;
use stewart_rig::offload::QueueStats;
use stewart_rig::pacer::Jitter;
use stewart_rig::step_loop::{RunOutcome, RunReport};
use stewart_rig::supervisor::CommandLimits;

use crate::scenario::Scenario;
use stats::Stats;
pub use timeseries::TimeSeries;
pub use tracking::TrackingMetrics;
pub use truth::TruthMetrics;

/// The figures of one run.
#[derive(Debug, Clone)]
pub struct Metrics {
    /// The JSON document.
    pub json: serde_json::Value,
    /// Every criterion passed.
    pub pass: bool,
}

/// What the loop reported beside the observers' figures.
#[derive(Debug, Clone)]
pub struct LoopFigures<'a> {
    /// The step loop's report.
    pub report: &'a RunReport,
    /// How often the supervisor saturated or slew-limited the commands.
    pub limits: CommandLimits,
    /// Wall-clock time of the run [s].
    pub wall_time: f64,
    /// Period jitter, where the run was paced to the wall clock.
    pub jitter: Option<Jitter>,
    /// What the recording's queues passed on and dropped, where recorded.
    pub recorded: Option<QueueStats>,
}

fn legs_json(legs: &[Stats; 6]) -> Vec<serde_json::Value> {
    (0..6)
        .map(|i| {
            let (rms, max, fin) = legs[i].summary();
            json!({"leg": i + 1, "rms_error_mm": rms * 1e3, "max_error_mm": max * 1e3, "final_error_mm": fin * 1e3})
        })
        .collect()
}

fn worst(stats: &[Stats], pick: impl Fn(&Stats) -> f64) -> f64 {
    stats.iter().map(pick).fold(0.0, f64::max)
}

impl Metrics {
    /// The figures of a run of `scenario`: the loop's, the measured
    /// tracking, and the truth where the rig is simulated. Criteria on the
    /// legs use the truth when there is one, the measured lengths otherwise.
    pub fn assemble(
        scenario: &Scenario,
        run: &LoopFigures,
        tracking: &TrackingMetrics,
        truth: Option<&TruthMetrics>,
    ) -> Self {
        let report = run.report;
        let leg_stats = truth.map_or(&tracking.legs, |t| &t.legs);
        let dof_stats = truth.map(|t| t.dof);
        let mut dof = serde_json::Map::new();
        for (i, name) in ["surge", "sway", "heave", "roll", "pitch", "yaw"]
            .iter()
            .enumerate()
        {
            let (rms, max, fin) = dof_stats.map_or((0.0, 0.0, 0.0), |d| d[i].summary());
            dof.insert(
                (*name).into(),
                json!({"rms": rms, "max": max, "final": fin}),
            );
        }
        let worst_rms = worst(leg_stats, |s| s.summary().0);
        let worst_max = worst(leg_stats, |s| s.summary().1);
        let faulted = matches!(report.outcome, RunOutcome::Faulted(_));
        let c = &scenario.criteria;
        // A criterion on the window is evaluated only when the run reached
        // it: one stopped before is not a pass (issue 20).
        let in_window = leg_stats[0].count() > 0;
        let windowed = |value: f64| in_window.then_some(value);
        let within = |value: Option<f64>, limit: f64| value.is_some_and(|v| v <= limit);
        let mut criteria: Vec<(&str, f64, Option<f64>, bool)> = Vec::new();
        if let Some(limit) = c.rms_leg_error {
            let value = windowed(worst_rms);
            criteria.push((
                "rms_leg_error_mm",
                limit * 1e3,
                value.map(|v| v * 1e3),
                within(value, limit),
            ));
        }
        if let Some(limit) = c.max_leg_error {
            let value = windowed(worst_max);
            criteria.push((
                "max_leg_error_mm",
                limit * 1e3,
                value.map(|v| v * 1e3),
                within(value, limit),
            ));
        }
        let worst_dof = |axes: std::ops::Range<usize>| {
            dof_stats
                .filter(|_| in_window)
                .map(|d| worst(&d[axes], Stats::rms))
        };
        if let Some(limit) = c.rms_translation_error {
            let value = worst_dof(0..3).map(|v| v * 1e-3);
            criteria.push((
                "rms_translation_error_mm",
                limit * 1e3,
                value.map(|v| v * 1e3),
                within(value, limit),
            ));
        }
        if let Some(limit) = c.rms_rotation_error {
            let value = worst_dof(3..6).map(f64::to_radians);
            criteria.push((
                "rms_rotation_error_deg",
                limit.to_degrees(),
                value.map(f64::to_degrees),
                within(value, limit),
            ));
        }
        if let Some((limit, _)) = c.settling {
            let time = truth.and_then(TruthMetrics::settling_time);
            criteria.push(("settling_time_s", limit, time, within(time, limit)));
        }
        if c.expect_supervisor_fault {
            criteria.push((
                "supervisor_fault_expected",
                1.0,
                Some(f64::from(u8::from(faulted))),
                faulted,
            ));
        } else if c.no_supervisor_fault {
            criteria.push((
                "no_supervisor_fault",
                0.0,
                Some(report.events.len() as f64),
                report.events.is_empty(),
            ));
        }
        let limits = run.limits;
        let fraction = |n: usize| (limits.periods > 0).then(|| n as f64 / limits.periods as f64);
        let rms_step = tracking.rms_command_step();
        for (name, limit, value) in [
            ("command_rms_step_v", c.command_rms_step, rms_step),
            (
                "saturated_fraction",
                c.saturated_fraction,
                fraction(limits.saturated),
            ),
            (
                "slew_limited_fraction",
                c.slew_limited_fraction,
                fraction(limits.slew_limited),
            ),
        ] {
            if let Some(limit) = limit {
                criteria.push((name, limit, value, within(value, limit)));
            }
        }
        let hydraulics = truth.and_then(TruthMetrics::hydraulics);
        if let Some(limit) = c.min_pump_saturated {
            let value = hydraulics.as_ref().map_or(0.0, |h| h.pump_saturated);
            criteria.push(("min_pump_saturated_s", limit, Some(value), value >= limit));
        }
        // Implicit in every scenario: no leg reaches an end stop faster than
        // a landing on its cushion (needs the truth; a real rig has none).
        let end_stops = truth.map(|t| &t.end_stops);
        if let Some(stops) = end_stops {
            let hits = stops.hits.len();
            criteria.push(("no_end_stop_hit", 0.0, Some(hits as f64), hits == 0));
        }
        let pass = criteria.iter().all(|c| c.3);
        let outcome = match report.outcome {
            RunOutcome::Completed => "completed",
            RunOutcome::Faulted(_) => "faulted",
            RunOutcome::Interrupted => "interrupted",
        };
        let simulated = report.periods as f64 * scenario.period;
        let wall_time = run.wall_time;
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
            "legs": legs_json(leg_stats),
            "measured": {
                "legs": legs_json(&tracking.legs),
                "worst_rms_error_mm": worst(&tracking.legs, Stats::rms) * 1e3,
            },
            "recording": run.recorded.map(|q| json!({"records": q.sent, "dropped": q.dropped})),
            "dof": dof,
            "saturation_time_s": limits.limited as f64 * scenario.period,
            "command": {
                "periods": limits.periods,
                "rms_step_v": rms_step,
                "saturated_fraction": fraction(limits.saturated).unwrap_or(0.0),
                "slew_limited_fraction": fraction(limits.slew_limited).unwrap_or(0.0),
            },
            "loop": {
                "overruns": report.overruns,
                "missed_ticks": report.missed_ticks,
                "retries": report.retries,
                "worst_period_ms": report.worst_period * 1e3,
                "parked": report.parked,
                "parking_s": report.parking_periods as f64 * scenario.period,
                "realtime": run.jitter.is_some(),
                "jitter_us": run.jitter.map(|j| json!({
                    "p50": j.p50 * 1e6,
                    "p99": j.p99 * 1e6,
                    "max": j.max * 1e6,
                })),
            },
            "peak_flow_demand_l_min": truth.map_or(0.0, |t| t.peak_flow_demand * 60_000.0),
            "end_stops": end_stops.map(|e| json!({
                "contacts": e.contacts,
                "fastest_m_s": e.fastest,
                "hits": e.hits.iter().map(|h| json!({"leg": h.leg, "time_s": h.time, "speed_m_s": h.speed, "long_end": h.long_end})).collect::<Vec<_>>(),
            })),
            "hydraulics": hydraulics.map(|h| json!({
                "pump_saturated_s": h.pump_saturated,
                "peak_pump_flow_l_min": h.peak_pump_flow * 60_000.0,
                "min_supply_pressure_mpa": h.min_supply_gauge * 1e-6,
                "peak_chamber_pressure_mpa": h.peak_chamber_gauge * 1e-6,
            })),
            "events": report.events.iter().map(|e| json!({"time_s": e.time, "leg": e.leg, "reason": e.reason.to_string()})).collect::<Vec<_>>(),
            "criteria": criteria.iter().map(|(n, l, v, p)| json!({"name": n, "limit": l, "value": v, "evaluated": v.is_some(), "pass": p})).collect::<Vec<_>>(),
            "pass": pass,
        });
        Self { json, pass }
    }

    /// Writes `metrics.json` into `out` atomically: a temporary file in the
    /// same folder, renamed over it, so a reader never sees half a file.
    ///
    /// # Errors
    /// When the file cannot be written.
    pub fn write(&self, out: &Path) -> Result<()> {
        let path = out.join("metrics.json");
        let partial = out.join("metrics.json.partial");
        std::fs::write(&partial, serde_json::to_string_pretty(&self.json)? + "\n")
            .with_context(|| format!("writing {}", partial.display()))?;
        std::fs::rename(&partial, &path).with_context(|| format!("writing {}", path.display()))
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use stewart_rig::step_loop::{RunOutcome, RunReport};

    use super::*;

    /// Issue 20: a run stopped before its window says so, and fails.
    #[test]
    fn criteria_whose_window_never_started_are_not_evaluated_and_fail() {
        let text = include_str!("../../../../../tests/fixtures/short-sine.toml").replace(
            "rms_leg_error_mm = 1.0",
            "rms_leg_error_mm = 1.0\nwindow_start_s = 2.0",
        );
        let scenario = Scenario::parse(Path::new("short.toml"), &text).unwrap();
        let report = RunReport {
            outcome: RunOutcome::Interrupted,
            periods: 1500,
            parked: true,
            ..RunReport::default()
        };
        let figures = LoopFigures {
            report: &report,
            limits: CommandLimits::default(),
            wall_time: 1.0,
            jitter: None,
            recorded: None,
        };
        let tracking = TrackingMetrics::new(2.0);
        let truth = TruthMetrics::new(&scenario);
        let m = Metrics::assemble(&scenario, &figures, &tracking, Some(&truth));
        let rms = &m.json["criteria"][0];
        assert_eq!(rms["name"], "rms_leg_error_mm");
        assert!(rms["value"].is_null());
        assert_eq!(rms["evaluated"], false);
        assert_eq!(rms["pass"], false);
        // The supervisor criterion is evaluated whatever the window.
        assert_eq!(m.json["criteria"][1]["evaluated"], true);
        assert!(!m.pass);
    }

    /// Issue 14: the command figures, and criteria that bound them.
    #[test]
    fn command_figures_are_reported_and_bounded() {
        let text = include_str!("../../../../../tests/fixtures/short-sine.toml").replace(
            "rms_leg_error_mm = 1.0",
            "rms_leg_error_mm = 1.0\nslew_limited_fraction = 0.1\nsaturated_fraction = 0.5\ncommand_rms_step_v = 0.25",
        );
        let scenario = Scenario::parse(Path::new("short.toml"), &text).unwrap();
        let report = RunReport {
            outcome: RunOutcome::Completed,
            periods: 3000,
            ..RunReport::default()
        };
        let figures = LoopFigures {
            report: &report,
            limits: CommandLimits {
                periods: 100,
                saturated: 10,
                slew_limited: 20,
                limited: 25,
            },
            wall_time: 1.0,
            jitter: None,
            recorded: None,
        };
        let mut tracking = TrackingMetrics::new(0.0);
        // Commands alternating ±0.1 V on every leg: steps of 0.2 V.
        let sample = stewart_rig::dummy::DummyRig::example().sample;
        let reference = stewart_rig::controller::Reference {
            time: 0.0,
            leg: [
                sample.leg_length,
                nalgebra::Vector6::zeros(),
                nalgebra::Vector6::zeros(),
                nalgebra::Vector6::zeros(),
                nalgebra::Vector6::zeros(),
            ],
        };
        let controller = stewart_control::pid::LegPid::new(
            stewart_model::dynamics::RigidBodyModel::new(scenario.geometry.clone()),
            stewart_control::pid::PidGains::default(),
            1000.0,
        );
        for k in 0..10 {
            let volts = nalgebra::Vector6::repeat(if k % 2 == 0 { 0.1 } else { -0.1 });
            stewart_rig::step_loop::Observer::on_period(
                &mut tracking,
                &sample,
                &reference,
                &stewart_rig::sample::ValveCommand { volts },
                &controller,
            );
        }
        let m = Metrics::assemble(&scenario, &figures, &tracking, None);
        let command = &m.json["command"];
        assert_eq!(command["periods"], 100);
        assert!((command["rms_step_v"].as_f64().unwrap() - 0.2).abs() < 1e-12);
        assert_eq!(command["saturated_fraction"], 0.1);
        assert_eq!(command["slew_limited_fraction"], 0.2);
        assert_eq!(m.json["saturation_time_s"], 0.025);
        let verdict = |name: &str| {
            let c = m.json["criteria"]
                .as_array()
                .unwrap()
                .iter()
                .find(|c| c["name"] == name)
                .unwrap()
                .clone();
            (c["value"].as_f64().unwrap(), c["pass"].as_bool().unwrap())
        };
        assert_eq!(verdict("slew_limited_fraction"), (0.2, false));
        assert_eq!(verdict("saturated_fraction"), (0.1, true));
        let (step, pass) = verdict("command_rms_step_v");
        assert!((step - 0.2).abs() < 1e-12 && pass);
        assert!(!m.pass);
    }
}
