//! Sweeps: one scenario over a grid or a seeded Monte Carlo of varied
//! figures, every run checked before any runs, run in parallel on all
//! cores, summarised in `sweep.csv`; shards for batch schedulers and the
//! merge that joins them.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use anyhow::{Context, Result, anyhow, bail};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::recording::RecordingOptions;
use crate::runner::{RunHooks, run_scenario};
use crate::scenario::Scenario;
use crate::scenario::vary::Range;

/// One run of a sweep: its index in the whole sweep, its varied values (in
/// the order of the ranges), its checked scenario.
#[derive(Debug, Clone)]
pub struct SweepRun {
    /// Index in the whole sweep, shards included.
    pub index: usize,
    /// The varied figures' values, in the units of
    /// [`VARIABLES`](crate::scenario::vary::VARIABLES).
    pub values: Vec<f64>,
    /// The scenario with those values, its own seed and name.
    pub scenario: Scenario,
}

/// A shard: slice `k` of `n` (1-based), the runs whose index is `k − 1`
/// modulo `n`.
pub type Shard = (usize, usize);

/// `K/N` with 1 ≤ K ≤ N.
///
/// # Errors
/// Text of another form.
pub fn parse_shard(text: &str) -> Result<Shard> {
    let err = || anyhow!("--shard {text}: expected K/N with 1 ≤ K ≤ N");
    let (k, n) = text.split_once('/').ok_or_else(err)?;
    let (k, n): (usize, usize) = (k.parse().map_err(|_| err())?, n.parse().map_err(|_| err())?);
    if k == 0 || n == 0 || k > n {
        return Err(err());
    }
    Ok((k, n))
}

/// Most runs one sweep (or comparison) may plan: each run writes its own
/// folder and keeps its metrics in memory until the table is written.
pub const MAX_RUNS: usize = 10_000;

/// Checks that `ranges` (or `monte_carlo` draws) make at least one and at
/// most [`MAX_RUNS`] runs.
///
/// # Errors
/// A Monte Carlo count of 0 or above the limit, or a grid above it, named.
pub fn check_size(ranges: &[Range], monte_carlo: Option<usize>) -> Result<usize> {
    let runs = match monte_carlo {
        Some(0) => bail!("--monte-carlo 0: must be at least 1"),
        Some(n) => n,
        None => ranges
            .iter()
            .try_fold(1usize, |n, r| n.checked_mul(r.count))
            .unwrap_or(usize::MAX),
    };
    if runs > MAX_RUNS {
        let what = match monte_carlo {
            Some(n) => format!("--monte-carlo {n}"),
            None => format!(
                "the grid {}",
                ranges
                    .iter()
                    .map(|r| format!("{}:{}", r.name, r.count))
                    .collect::<Vec<_>>()
                    .join(" × ")
            ),
        };
        bail!("{what}: {runs} runs, more than the {MAX_RUNS} a sweep may plan");
    }
    Ok(runs)
}

/// Every run's values, in a fixed order: the grid (last figure fastest) or
/// `monte_carlo` uniform draws seeded by `seed`.
pub fn points(ranges: &[Range], monte_carlo: Option<usize>, seed: u64) -> Vec<Vec<f64>> {
    if let Some(n) = monte_carlo {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        return (0..n)
            .map(|_| {
                ranges
                    .iter()
                    .map(|r| {
                        if r.from == r.to {
                            r.from
                        } else {
                            rng.random_range(r.from.min(r.to)..r.from.max(r.to))
                        }
                    })
                    .collect()
            })
            .collect();
    }
    let mut out = vec![vec![]];
    for r in ranges {
        let values: Vec<f64> = (0..r.count)
            .map(|i| {
                if r.count == 1 {
                    r.from
                } else {
                    r.from + (r.to - r.from) * i as f64 / (r.count - 1) as f64
                }
            })
            .collect();
        out = out
            .into_iter()
            .flat_map(|p| values.iter().map(move |v| [p.clone(), vec![*v]].concat()))
            .collect();
    }
    out
}

/// The runs of `base` over `ranges` (of `shard` only, if given), each
/// checked as a scenario of its own; each run's seed is the base seed plus
/// its index, its name the base name and the index.
///
/// # Errors
/// The first run whose values make a bad scenario (range, workspace,
/// envelope), before anything runs.
pub fn plan(
    base: &Scenario,
    ranges: &[Range],
    monte_carlo: Option<usize>,
    seed: u64,
    shard: Option<Shard>,
) -> Result<Vec<SweepRun>> {
    check_size(ranges, monte_carlo)?;
    points(ranges, monte_carlo, seed)
        .into_iter()
        .enumerate()
        .filter(|(i, _)| shard.is_none_or(|(k, n)| i % n == k - 1))
        .map(|(index, values)| {
            let mut s = base.clone();
            for (r, v) in ranges.iter().zip(&values) {
                s = s.with(&r.name, *v)?;
            }
            s.seed = base.seed + index as u64;
            s.name = format!("{}-{index:04}", base.name);
            Ok(SweepRun {
                index,
                values,
                scenario: s,
            })
        })
        .collect()
}

/// The outcome of a run a stopped sweep never started.
pub const NOT_RUN: &str = "not-run";

/// One finished run: its index, values and `metrics.json`.
pub type SweepResult = (usize, Vec<f64>, serde_json::Value);

/// Runs `runs` in parallel, each into `out/run-NNNN` (and its own recording
/// where `recording` asks), calling `done` after each; results in index
/// order. Once `stop` is set no run starts (its row's outcome is
/// `not-run`) and the running ones park, reported `interrupted`.
///
/// # Errors
/// The first run that could not run (a plant that cannot be built, an
/// output that cannot be written).
pub fn run_all(
    runs: &[SweepRun],
    out: &Path,
    recording: Option<&RecordingOptions>,
    stop: &AtomicBool,
    done: &(dyn Fn() + Sync),
) -> Result<Vec<SweepResult>> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let results: Vec<Result<SweepResult>> = runs
        .par_iter()
        .map(|run| {
            if stop.load(std::sync::atomic::Ordering::SeqCst) {
                let not_run = serde_json::json!({"outcome": NOT_RUN, "pass": false});
                return Ok((run.index, run.values.clone(), not_run));
            }
            let recording = recording.map(|r| RecordingOptions {
                target: r.target.for_run(&run.scenario.name),
                rate: r.rate,
            });
            let mut hooks = RunHooks {
                observer: None,
                recording: recording.as_ref(),
                realtime: false,
            };
            let dir = out.join(format!("run-{:04}", run.index));
            let m = run_scenario(&run.scenario, &dir, stop, &mut hooks)?;
            done();
            Ok((run.index, run.values.clone(), m.json))
        })
        .collect();
    let mut rows = results.into_iter().collect::<Result<Vec<_>>>()?;
    rows.sort_by_key(|r| r.0);
    Ok(rows)
}

/// The summary table of a sweep: the CSV header and one line per run.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// `run,<figures>,pass,outcome,worst_rms_leg_error_mm,worst_max_leg_error_mm,real_time_factor`.
    pub header: String,
    /// One line per run, in index order.
    pub lines: Vec<String>,
    /// Every run passed its criteria.
    pub all_pass: bool,
    /// Every run ran to its end: none interrupted, none left unstarted.
    pub complete: bool,
}

impl Table {
    /// The table of `rows` over `ranges`.
    pub fn new(ranges: &[Range], rows: &[SweepResult]) -> Self {
        let names: Vec<&str> = ranges.iter().map(|r| r.name.as_str()).collect();
        let header = format!(
            "run,{},pass,outcome,worst_rms_leg_error_mm,worst_max_leg_error_mm,real_time_factor",
            names.join(",")
        );
        let mut all_pass = true;
        let complete = rows
            .iter()
            .all(|(_, _, m)| !matches!(m["outcome"].as_str(), Some("interrupted" | NOT_RUN)));
        let lines = rows
            .iter()
            .map(|(i, values, m)| {
                let worst = |key: &str| {
                    m["legs"].as_array().map_or(f64::NAN, |l| {
                        l.iter().filter_map(|x| x[key].as_f64()).fold(0.0, f64::max)
                    })
                };
                let pass = m["pass"].as_bool() == Some(true);
                all_pass &= pass;
                let values: Vec<String> = values.iter().map(|v| format!("{v}")).collect();
                format!(
                    "{i},{},{pass},{},{:.5},{:.5},{:.1}",
                    values.join(","),
                    m["outcome"].as_str().unwrap_or("?"),
                    worst("rms_error_mm"),
                    worst("max_error_mm"),
                    m["real_time_factor"].as_f64().unwrap_or(0.0)
                )
            })
            .collect();
        Self {
            header,
            lines,
            all_pass,
            complete,
        }
    }

    /// Writes the table as `sweep.csv` (or `sweep-shard-K-of-N.csv`) into
    /// `out`; returns the file's path.
    ///
    /// # Errors
    /// When the file cannot be written.
    pub fn write(&self, out: &Path, shard: Option<Shard>) -> Result<PathBuf> {
        let file = match shard {
            Some((k, n)) => format!("sweep-shard-{k}-of-{n}.csv"),
            None => "sweep.csv".to_string(),
        };
        let path = out.join(file);
        let mut text = self.header.clone() + "\n";
        for line in &self.lines {
            text += line;
            text += "\n";
        }
        std::fs::write(&path, text).with_context(|| format!("writing {}", path.display()))?;
        Ok(path)
    }
}

/// Joins the shard tables `files` into `out/sweep.csv`; returns its path
/// and the number of runs.
///
/// # Errors
/// An unreadable or empty file, headers that differ, a row without an
/// index, a run in two shards, or an output that cannot be written.
pub fn merge(files: &[PathBuf], out: &Path) -> Result<(PathBuf, usize)> {
    let mut header: Option<String> = None;
    let mut rows: Vec<(usize, String)> = Vec::new();
    for file in files {
        let text = crate::files::read_capped(file, crate::files::MAX_MERGE_BYTES, "sweep.csv")?;
        let mut lines = text.lines();
        let h = lines
            .next()
            .ok_or_else(|| anyhow!("{}: empty", file.display()))?
            .to_string();
        if let Some(first) = &header
            && *first != h
        {
            bail!(
                "{}: header differs from {}'s",
                file.display(),
                files[0].display()
            );
        }
        header = Some(h);
        let columns = header.as_deref().map_or(0, |h| h.split(',').count());
        for (n, line) in lines.enumerate().filter(|(_, l)| !l.is_empty()) {
            let f = file.display();
            let row = n + 2;
            let values = line.split(',').count();
            if values != columns {
                bail!("{f}:{row}: {values} values, the header has {columns}");
            }
            let first = line.split(',').next().unwrap_or_default();
            let index: usize = first
                .parse()
                .map_err(|_| anyhow!("{f}:{row}: run index {first:?} is not a number"))?;
            rows.push((index, line.to_string()));
        }
    }
    rows.sort_by_key(|r| r.0);
    if rows.windows(2).any(|w| w[0].0 == w[1].0) {
        bail!("--merge: a run appears in two shards");
    }
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let path = out.join("sweep.csv");
    let body: Vec<&str> = rows.iter().map(|r| r.1.as_str()).collect();
    let text = header.unwrap_or_default() + "\n" + &body.join("\n") + "\n";
    std::fs::write(&path, text).with_context(|| format!("writing {}", path.display()))?;
    Ok((path, rows.len()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::vary::parse_range;

    #[test]
    fn the_grid_runs_the_last_figure_fastest_and_draws_repeat_per_seed() {
        let ranges = [
            parse_range("payload_kg=0..500:3").unwrap(),
            parse_range("f=0.25..0.5:2").unwrap(),
        ];
        let grid = points(&ranges, None, 0);
        assert_eq!(grid.len(), 6);
        assert_eq!(grid[0], vec![0.0, 0.25]);
        assert_eq!(grid[1], vec![0.0, 0.5]);
        assert_eq!(grid[5], vec![500.0, 0.5]);
        let a = points(&ranges, Some(4), 7);
        assert_eq!(a, points(&ranges, Some(4), 7));
        assert_ne!(a, points(&ranges, Some(4), 8));
        assert!(
            a.iter()
                .all(|p| (0.0..500.0).contains(&p[0]) && (0.25..0.5).contains(&p[1]))
        );
    }

    #[test]
    fn shards_parse_and_bad_ones_are_named() {
        assert_eq!(parse_shard("2/3").unwrap(), (2, 3));
        for bad in ["0/3", "4/3", "3", "a/b", "1/0"] {
            let e = parse_shard(bad).unwrap_err().to_string();
            assert!(e.contains(&format!("--shard {bad}")), "{e}");
        }
    }
}
