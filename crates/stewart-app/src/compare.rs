//! Comparisons: one scenario flown by several controllers on the same
//! plant, seed, sensors and rated model, each with its own gains, side by
//! side; over the cells of a sweep when figures are varied. The table is
//! `compare.csv` and `compare.json`.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use anyhow::{Context, Result};
use rayon::prelude::*;
use serde_json::{Value, json};

use stewart_rig::controller::Controller;

use crate::runner::{RunHooks, run_scenario, run_scenario_with};
use crate::scenario::vary::Range;
use crate::scenario::{ControllerKind, Scenario};
use crate::sweep::{self, NOT_RUN};

/// Builds a caller's controller for a scenario (each run gets its own).
pub type Factory = Arc<dyn Fn(&Scenario) -> Box<dyn Controller> + Send + Sync>;

/// A controller of the caller's in a comparison: its name in the table and
/// how to build it for each run's scenario (its rated model, its rig).
#[derive(Clone)]
pub struct Custom {
    /// Its name in the table and in the output folders.
    pub name: String,
    /// Builds it for a run.
    pub build: Factory,
}

impl std::fmt::Debug for Custom {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Custom").field("name", &self.name).finish()
    }
}

/// One run of a comparison: a cell of the sweep (0 without one), the varied
/// figures' values there, the controller, the scenario it flies.
#[derive(Debug, Clone)]
pub struct Entry {
    /// Index of the cell.
    pub cell: usize,
    /// The varied figures' values in the cell, in the order of the ranges.
    pub values: Vec<f64>,
    /// The controller's name.
    pub controller: String,
    /// The scenario as that controller flies it.
    pub scenario: Scenario,
    /// The caller's controller, where it is not a built-in one.
    pub custom: Option<Custom>,
}

/// The runs comparing `controllers` on `base`, over the cells of `ranges`
/// (one cell, the scenario itself, when empty): in each cell every
/// controller flies the same plant, seed and sensors.
///
/// # Errors
/// A cell that makes a bad scenario, or a controller its plant cannot take
/// (adaptive backstepping on hydraulic legs), before anything runs.
pub fn plan(
    base: &Scenario,
    controllers: &[ControllerKind],
    ranges: &[Range],
    monte_carlo: Option<usize>,
    seed: u64,
) -> Result<Vec<Entry>> {
    plan_with(base, &[], controllers, ranges, monte_carlo, seed)
}

/// [`plan`] with the caller's controllers `custom` first in every cell,
/// on exactly the scenario the built-in ones fly.
///
/// # Errors
/// As [`plan`], and a custom name that repeats one of the others.
pub fn plan_with(
    base: &Scenario,
    custom: &[Custom],
    controllers: &[ControllerKind],
    ranges: &[Range],
    monte_carlo: Option<usize>,
    seed: u64,
) -> Result<Vec<Entry>> {
    let mut names: Vec<&str> = custom.iter().map(|c| c.name.as_str()).collect();
    names.extend(controllers.iter().map(|k| k.name()));
    for (i, n) in names.iter().enumerate() {
        if names[..i].contains(n) {
            anyhow::bail!("compare: controller name {n:?} given twice");
        }
    }
    let cells: Vec<(usize, Vec<f64>, Scenario)> = if ranges.is_empty() {
        vec![(0, Vec::new(), base.clone())]
    } else {
        sweep::plan(base, ranges, monte_carlo, seed, None)?
            .into_iter()
            .map(|run| (run.index, run.values, run.scenario))
            .collect()
    };
    let mut entries = Vec::new();
    for (cell, values, scenario) in cells {
        for c in custom {
            let mut s = scenario.clone();
            s.name = format!("{}-{}", scenario.name, c.name);
            entries.push(Entry {
                cell,
                values: values.clone(),
                controller: c.name.clone(),
                scenario: s,
                custom: Some(c.clone()),
            });
        }
        for kind in controllers {
            let mut s = scenario.with_controller(*kind)?;
            s.name = format!("{}-{}", scenario.name, kind.name());
            entries.push(Entry {
                cell,
                values: values.clone(),
                controller: kind.name().to_owned(),
                scenario: s,
                custom: None,
            });
        }
    }
    Ok(entries)
}

/// Where an entry's `metrics.json` and `timeseries.csv` go under `out`:
/// `<controller>/`, or `cell-NNNN/<controller>/` over a sweep.
pub fn entry_dir(out: &Path, entry: &Entry, sweep: bool) -> PathBuf {
    if sweep {
        out.join(format!("cell-{:04}", entry.cell))
            .join(&entry.controller)
    } else {
        out.join(&entry.controller)
    }
}

/// One finished entry and its `metrics.json` (`{"outcome": "not-run"}` when
/// a stopped comparison never started it).
pub type Row<'a> = (&'a Entry, Value);

/// Runs `entries` in parallel into `out`, calling `done` after each; rows
/// in plan order. Once `stop` is set nothing starts and running ones park.
///
/// # Errors
/// The first run that could not run (a plant that cannot be built, an
/// output that cannot be written).
pub fn run_all<'a>(
    entries: &'a [Entry],
    out: &Path,
    sweep: bool,
    stop: &AtomicBool,
    done: &(dyn Fn() + Sync),
) -> Result<Vec<Row<'a>>> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    entries
        .par_iter()
        .map(|entry| {
            if stop.load(Ordering::SeqCst) {
                return Ok((entry, json!({"outcome": NOT_RUN, "pass": false})));
            }
            let mut hooks = RunHooks {
                observer: None,
                recording: None,
                realtime: false,
            };
            let dir = entry_dir(out, entry, sweep);
            let m = match &entry.custom {
                // The same runner as the built-in controllers: only the
                // controller object differs.
                Some(c) => {
                    let mut controller = (c.build)(&entry.scenario);
                    run_scenario_with(&entry.scenario, &dir, stop, &mut hooks, controller.as_mut())?
                }
                None => run_scenario(&entry.scenario, &dir, stop, &mut hooks)?,
            };
            done();
            Ok((entry, m.json))
        })
        .collect()
}

/// The figures compared, by their column names: from `metrics.json`.
pub const FIGURES: [&str; 8] = [
    "worst_rms_leg_error_mm",
    "worst_max_leg_error_mm",
    "rms_translation_error_mm",
    "rms_rotation_error_deg",
    "command_rms_step_v",
    "slew_limited_fraction",
    "saturated_fraction",
    "real_time_factor",
];

/// The compared figures of one run's `metrics.json`, in [`FIGURES`] order
/// (`None` where the run has none: not run, or no command period).
pub fn figures(metrics: &Value) -> [Option<f64>; 8] {
    let worst = |items: &Value, key: &str| {
        items
            .as_array()
            .and_then(|legs| legs.iter().filter_map(|l| l[key].as_f64()).reduce(f64::max))
    };
    let dof = |axes: &[&str]| {
        axes.iter()
            .filter_map(|a| metrics["dof"][a]["rms"].as_f64())
            .reduce(f64::max)
    };
    [
        worst(&metrics["legs"], "rms_error_mm"),
        worst(&metrics["legs"], "max_error_mm"),
        dof(&["surge", "sway", "heave"]),
        dof(&["roll", "pitch", "yaw"]),
        metrics["command"]["rms_step_v"].as_f64(),
        metrics["command"]["slew_limited_fraction"].as_f64(),
        metrics["command"]["saturated_fraction"].as_f64(),
        metrics["real_time_factor"].as_f64(),
    ]
}

/// The comparison's table: a CSV header, one line per run, and the same as
/// JSON.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// `cell,<figures varied>,controller,pass,outcome,<FIGURES>`.
    pub header: String,
    /// One line per run, in plan order.
    pub lines: Vec<String>,
    /// The rows as JSON objects, with the same keys.
    pub json: Value,
    /// Every run ran to its end (none interrupted or not run).
    pub complete: bool,
}

impl Comparison {
    /// The table of `rows`, whose cells vary `ranges`.
    pub fn new(ranges: &[Range], rows: &[Row]) -> Self {
        let mut header = vec!["cell".to_owned()];
        header.extend(ranges.iter().map(|r| r.name.clone()));
        header.extend(["controller", "pass", "outcome"].map(str::to_owned));
        header.extend(FIGURES.map(str::to_owned));
        let mut lines = Vec::new();
        let mut objects = Vec::new();
        let mut complete = true;
        for (entry, metrics) in rows {
            let outcome = metrics["outcome"].as_str().unwrap_or(NOT_RUN).to_owned();
            complete &= outcome == "completed" || outcome == "faulted";
            let pass = metrics["pass"].as_bool().unwrap_or(false);
            let figures = figures(metrics);
            let mut cells = vec![entry.cell.to_string()];
            cells.extend(entry.values.iter().map(|v| format!("{v}")));
            cells.extend([entry.controller.clone(), pass.to_string(), outcome.clone()]);
            cells.extend(
                figures
                    .iter()
                    .map(|f| f.map_or(String::new(), |v| format!("{v:.6}"))),
            );
            lines.push(cells.join(","));
            let mut object = serde_json::Map::new();
            object.insert("cell".into(), json!(entry.cell));
            for (r, v) in ranges.iter().zip(&entry.values) {
                object.insert(r.name.clone(), json!(v));
            }
            object.insert("controller".into(), json!(entry.controller));
            object.insert("pass".into(), json!(pass));
            object.insert("outcome".into(), json!(outcome));
            for (name, value) in FIGURES.iter().zip(figures) {
                object.insert((*name).into(), json!(value));
            }
            objects.push(Value::Object(object));
        }
        Self {
            header: header.join(","),
            lines,
            json: json!({"schema_version": 1, "complete": complete, "rows": objects}),
            complete,
        }
    }

    /// Writes `compare.csv` and `compare.json` into `out`; returns the CSV's
    /// path.
    ///
    /// # Errors
    /// When a file cannot be written.
    pub fn write(&self, out: &Path) -> Result<PathBuf> {
        let csv = out.join("compare.csv");
        let text = std::iter::once(self.header.clone())
            .chain(self.lines.iter().cloned())
            .collect::<Vec<_>>()
            .join("\n")
            + "\n";
        std::fs::write(&csv, text).with_context(|| format!("writing {}", csv.display()))?;
        let json = out.join("compare.json");
        std::fs::write(&json, serde_json::to_string_pretty(&self.json)? + "\n")
            .with_context(|| format!("writing {}", json.display()))?;
        Ok(csv)
    }
}
